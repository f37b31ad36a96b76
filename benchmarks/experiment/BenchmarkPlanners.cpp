#include "experiment/BenchmarkPlanners.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/planner/sst/DurationSST.h"
#include "ompl_dirt/planner/sst/SSTWithProgress.h"

#include <ompl/control/planners/rrt/RRT.h>

#include <algorithm>
#include <memory>

namespace ompl_dirt::benchmark
{
    namespace
    {
        /// The entry of `choices` (a table of structs with a `name`) named `name`; nullptr when none is.
        template <class Choice>
        const Choice *findNamed(const std::vector<Choice> &choices, const std::string &name)
        {
            for (const Choice &choice : choices)
                if (choice.name == name)
                    return &choice;
            return nullptr;
        }

        /// "" for no change from the defaults, else "[name=value,...]": appended to a planner's name in the log.
        std::string configurationLabel(const std::vector<cli::PlannerParameter> &parameters,
                                       const DirtProblemOptions &options = {})
        {
            std::vector<std::string> changes;
            for (const cli::PlannerParameter &parameter : parameters)
                changes.push_back(parameter.name + "=" + parameter.value);
            if (options.heuristicSpeed != 0.0)
                changes.push_back("heuristic_speed=" + cli::formatNumber(options.heuristicSpeed));
            if (changes.empty())
                return "";
            std::string label;
            for (const std::string &change : changes)
                label += (label.empty() ? "[" : ",") + change;
            return label + "]";
        }

        /// The parameters in `applied` with one entry per name, the last one set.
        std::vector<cli::PlannerParameter> lastPerName(const std::vector<cli::PlannerParameter> &applied)
        {
            std::vector<cli::PlannerParameter> result;
            for (const cli::PlannerParameter &parameter : applied)
            {
                const auto same = std::find_if(result.begin(), result.end(), [&](const cli::PlannerParameter &p) {
                    return p.name == parameter.name;
                });
                if (same != result.end())
                    result.erase(same);
                result.push_back(parameter);
            }
            return result;
        }

    }  // namespace

    const std::vector<TimedPlannerChoice> &timedPlannerChoices()
    {
        static const std::vector<TimedPlannerChoice> choices = {
            // SST as its authors run it: exact control durations, radii on the planar distance (DurationSST).
            {"sst", false,
             [](const TreadedVehicleProblem &problem, double budget) {
                 auto sst = std::make_shared<Budgeted<DurationSST>>(problem.spaceInformation(), budget);
                 configureDurationSst(*sst);
                 sst->setName("SST");
                 return sst;
             }},
            // OMPL 1.5.2's SST with its defaults: it ranks by the objective's motionCost, a lower bound of the
            // duration here, and so optimises that bound rather than the duration it reports.
            {"sst-ompl", false,
             [](const TreadedVehicleProblem &problem, double budget) {
                 auto sst = std::make_shared<Budgeted<SSTWithProgress>>(problem.spaceInformation(), budget);
                 sst->setName("SST-OMPL");
                 return sst;
             }},
            {"rrt", true,
             [](const TreadedVehicleProblem &problem, double budget) {
                 return std::make_shared<Budgeted<oc::RRT>>(problem.spaceInformation(), budget);
             }},
        };
        return choices;
    }

    const TimedPlannerChoice *findTimedPlanner(const std::string &name)
    {
        return findNamed(timedPlannerChoices(), name);
    }

    std::vector<const TimedPlannerChoice *> timedPlanners(const BenchmarkOptions &options)
    {
        std::vector<const TimedPlannerChoice *> timed;
        for (const std::string &name : options.planners)
            if (const TimedPlannerChoice *choice = findTimedPlanner(name))
                timed.push_back(choice);
        return timed;
    }

    std::vector<std::string> plannerKinds()
    {
        std::vector<std::string> kinds = {"dirt"};
        for (const TimedPlannerChoice &choice : timedPlannerChoices())
            kinds.push_back(choice.name);
        return kinds;
    }

    const std::vector<DirtConfiguration> &dirtConfigurations()
    {
        static const std::vector<DirtConfiguration> configurations = {
            {"default", {}, {}, "this project's defaults"},
            // The published algorithm: uniform selection among containing regions and uniform selection targets,
            // candidates tested at their end states only, and the paper's heuristic (planar distance over the top
            // speed). The mechanisms that are off by default (refinement_share, bounded_candidates,
            // f_ordered_blossoms) stay off.
            {"classic",
             {{"dirt", "state_cost_selection", "0"},
              {"dirt", "informed_sampling", "0"},
              {"dirt", "goal_truncation", "0"},
              {"dirt", "wavefront_heuristic", "0"},
              {"dirt", "acceleration_heuristic", "0"}},
             {},
             "the published algorithm: uniform selection and sampling, maneuvers tested at their ends, the paper's "
             "heuristic"},
            // What the research implementation does where the paper allows: uniform selection and sampling, no
            // pruning exemption for edges that improve the solution, and a weaker heuristic (the distance to the goal
            // disc at 1 m/s instead of over the top speed, 0.7 m/s).
            {"parity",
             {{"dirt", "state_cost_selection", "0"},
              {"dirt", "informed_sampling", "0"},
              {"dirt", "goal_truncation", "0"},
              {"dirt", "goal_pruning_exemption", "0"}},
             {1.0, {}},
             "the research implementation: uniform selection and sampling, goal_pruning_exemption=0, heuristic speed "
             "1 m/s"},
        };
        return configurations;
    }

    const DirtConfiguration *findConfiguration(const std::string &name)
    {
        return findNamed(dirtConfigurations(), name);
    }

    std::vector<std::string> dirtConfigurationNames()
    {
        std::vector<std::string> names;
        for (const DirtConfiguration &configuration : dirtConfigurations())
            names.push_back(configuration.name);
        return names;
    }

    const std::vector<cli::ReservedParameter> &reservedParameters()
    {
        static const std::vector<cli::ReservedParameter> reserved = {{"dirt", "maneuver_sampler", "--sampler"},
                                                                     {"dirt", "max_iterations", "--iterations"}};
        return reserved;
    }

    std::vector<PlannerInstance> plannerInstances(const BenchmarkOptions &options)
    {
        if (!options.instances.empty())
            return options.instances;
        std::vector<PlannerInstance> instances;
        for (const std::string &kind : options.planners)
        {
            PlannerInstance instance;
            instance.kind = kind;
            if (kind != "dirt")
            {
                instances.push_back(instance);
                continue;
            }
            for (const std::string &configuration : options.configurations)
                for (const std::string &sampler : options.samplers)
                {
                    instance.configuration = configuration;
                    instance.sampler = sampler;
                    instances.push_back(instance);
                }
        }
        return instances;
    }

    namespace
    {
        /// `planner` with `instance`'s own parameters and then --param set; the values it reports back. An error
        /// about one of the planner's own parameters names its place in the configuration file.
        std::vector<cli::PlannerParameter> applyInstanceParameters(ob::Planner &planner,
                                                                   const PlannerInstance &instance,
                                                                   const BenchmarkOptions &options)
        {
            std::vector<cli::PlannerParameter> applied;
            for (std::size_t i = 0; i < instance.parameters.size(); ++i)
            {
                std::vector<cli::PlannerParameter> one;
                try
                {
                    one = cli::applyPlannerParameters(planner, instance.kind, {instance.parameters[i]},
                                                      reservedParameters());
                }
                catch (const cli::UsageError &e)
                {
                    const std::string origin =
                        i < instance.parameterOrigins.size() ? instance.parameterOrigins[i] + ": " : "";
                    throw cli::UsageError(origin + instance.kind + "." + instance.parameters[i].name + ": " +
                                          cli::withoutFlag(e.what(), "param"));
                }
                applied.insert(applied.end(), one.begin(), one.end());
            }
            const std::vector<cli::PlannerParameter> flags =
                cli::applyPlannerParameters(planner, instance.kind, options.parameters, reservedParameters());
            applied.insert(applied.end(), flags.begin(), flags.end());
            return applied;
        }

        /// Adds `planner`, named `name` (the instance's own name when it has one), to `set`, with the parameters
        /// `applied` it was given; a cli::UsageError when `set` has a planner of that name.
        void addPlanner(PlannerSet &set, const ob::PlannerPtr &planner, const PlannerInstance &instance,
                        const std::string &name, const std::vector<cli::PlannerParameter> &applied)
        {
            planner->setName(instance.name.empty() ? name : instance.name);
            if (std::find(set.names.begin(), set.names.end(), planner->getName()) != set.names.end())
            {
                if (instance.origin.empty())
                    throw cli::UsageError("--dirt-config and --param make two DIRT configurations the same planner, " +
                                          planner->getName());
                if (!instance.name.empty())
                    throw cli::UsageError(instance.nameOrigin + ": " + instance.kind + ".name: the planner name " +
                                          planner->getName() + " is taken by an earlier planner");
                throw cli::UsageError(instance.origin + ": " + instance.kind + ": the planner name " +
                                      planner->getName() + " is taken by an earlier planner; give this one another "
                                      "with " + instance.kind + ".name=NAME or other parameters");
            }
            for (const cli::PlannerParameter &parameter : lastPerName(applied))
                if (std::none_of(set.parameters.begin(), set.parameters.end(), [&](const cli::PlannerParameter &p) {
                        return p.text() == parameter.text();
                    }))
                    set.parameters.push_back(parameter);
            set.planners.push_back(planner);
            set.names.push_back(planner->getName());
        }
    }  // namespace

    void addDirtPlanners(const BenchmarkOptions &options, const TreadedVehicleProblem &problem,
                         const ManeuverSamplerRegistry &samplers, double budget, PlannerSet &set)
    {
        for (const PlannerInstance &instance : plannerInstances(options))
        {
            if (instance.kind != "dirt")
                continue;
            const DirtConfiguration &configuration = *findConfiguration(instance.configuration);
            auto dirt = std::make_shared<Budgeted<DIRT>>(problem.spaceInformation(), budget);
            configureDirt(*dirt, problem, {}, configuration.options);
            dirt->setManeuverSamplerRegistry(samplers);
            std::vector<cli::PlannerParameter> settings =
                cli::applyPlannerParameters(*dirt, "dirt", configuration.parameters, reservedParameters());
            const std::vector<cli::PlannerParameter> applied = applyInstanceParameters(*dirt, instance, options);
            settings.insert(settings.end(), applied.begin(), applied.end());
            // Selected by name, so the log's "maneuver_sampler" parameter names it.
            try
            {
                cli::selectSampler(*dirt, instance.sampler);
            }
            catch (const cli::UsageError &e)
            {
                const std::string message = cli::withoutFlag(e.what(), "models");
                if (options.modelsOrigin.empty() || message == e.what())
                    throw;  // not about the models the configuration file named
                throw cli::UsageError(options.modelsOrigin + ": " + message);
            }
            dirt->setMaxIterations(options.timeBudget ? 0 : options.iterations);
            addPlanner(set, dirt, instance,
                       "DIRT-" + samplers.label(instance.sampler) +
                           configurationLabel(lastPerName(settings), configuration.options),
                       applied);
        }
    }

    void addTimedPlanners(const BenchmarkOptions &options, const TreadedVehicleProblem &problem, double budget,
                          PlannerSet &set)
    {
        for (const PlannerInstance &instance : plannerInstances(options))
        {
            const TimedPlannerChoice *choice = findTimedPlanner(instance.kind);
            if (choice == nullptr)
                continue;
            const ob::PlannerPtr planner = choice->make(problem, budget);
            const std::vector<cli::PlannerParameter> applied = applyInstanceParameters(*planner, instance, options);
            if (choice->stopsAtFirstSolution)
                set.stopsAtFirstSolution.insert(planner.get());
            addPlanner(set, planner, instance, planner->getName() + configurationLabel(lastPerName(applied)), applied);
        }
    }
}  // namespace ompl_dirt::benchmark
