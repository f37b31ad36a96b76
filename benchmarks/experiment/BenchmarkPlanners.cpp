#include "experiment/BenchmarkPlanners.h"

#include "common/CommandLineSupport.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/session/PlanError.h"
#include "ompl_dirt/session/PlanSession.h"

#include <ompl/control/SpaceInformation.h>

#include <algorithm>
#include <chrono>
#include <memory>

namespace ompl_dirt::benchmark
{
    namespace
    {
        /// "" for no change from the defaults, else "[name=value,...]": appended to a planner's name in the log.
        std::string configurationLabel(const std::vector<PlannerParameter> &parameters,
                                       const DirtProblemOptions &options = {})
        {
            std::vector<std::string> changes;
            for (const PlannerParameter &parameter : parameters)
                changes.push_back(parameter.name + "=" + parameter.value);
            if (options.heuristicSpeed != 0.0)
                changes.push_back("heuristic_speed=" + cli::formatNumber(options.heuristicSpeed));
            return changes.empty() ? "" : "[" + cli::join(changes, ",") + "]";
        }

        /// The parameters in `applied` with one entry per name, the last one set.
        std::vector<PlannerParameter> lastPerName(const std::vector<PlannerParameter> &applied)
        {
            std::vector<PlannerParameter> result;
            for (const PlannerParameter &parameter : applied)
            {
                const auto same = std::find_if(result.begin(), result.end(), [&](const PlannerParameter &p) {
                    return p.name == parameter.name;
                });
                if (same != result.end())
                    result.erase(same);
                result.push_back(parameter);
            }
            return result;
        }

    }  // namespace

    BudgetedPlanner::BudgetedPlanner(ob::PlannerPtr planner, double budgetSeconds)
      : ob::Planner(planner->getSpaceInformation(), planner->getName()), planner_(std::move(planner)),
        budget_(budgetSeconds)
    {
        specs_ = planner_->getSpecs();
        params_ = planner_->params();  // the same parameters: a ParamSet shares them
        plannerProgressProperties_ = planner_->getPlannerProgressProperties();
    }

    ob::PlannerStatus BudgetedPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(budget_);
        const ob::PlannerTerminationCondition bounded([this, &ptc, deadline] {
            if (ptc || std::chrono::steady_clock::now() >= deadline || (stop_ && stop_()))
                return true;
            ++iterations_;
            return false;
        });
        const ob::PlannerStatus status = planner_->solve(bounded);
        const auto *si = dynamic_cast<const ompl::control::SpaceInformation *>(si_.get());
        const auto *counter =
            si == nullptr ? nullptr : dynamic_cast<const CountingStatePropagator *>(si->getStatePropagator().get());
        propagations_ = counter == nullptr ? 0 : counter->count();
        return status;
    }

    void BudgetedPlanner::clear()
    {
        planner_->clear();
        ob::Planner::clear();
        iterations_ = 0;
        propagations_ = 0;
    }

    void BudgetedPlanner::clearQuery()
    {
        planner_->clearQuery();
        ob::Planner::clearQuery();
    }

    void BudgetedPlanner::setProblemDefinition(const ob::ProblemDefinitionPtr &pdef)
    {
        planner_->setProblemDefinition(pdef);
        ob::Planner::setProblemDefinition(pdef);
    }

    void BudgetedPlanner::setup()
    {
        if (!planner_->isSetup())
            planner_->setup();
        ob::Planner::setup();
    }

    void BudgetedPlanner::checkValidity()
    {
        planner_->checkValidity();
    }

    void BudgetedPlanner::getPlannerData(ob::PlannerData &data) const
    {
        planner_->getPlannerData(data);
    }

    void BudgetedPlanner::printProperties(std::ostream &out) const
    {
        planner_->printProperties(out);
    }

    void BudgetedPlanner::printSettings(std::ostream &out) const
    {
        planner_->printSettings(out);
    }

    std::vector<const PlannerKind *> timedPlanners(const BenchmarkOptions &options)
    {
        std::vector<const PlannerKind *> timed;
        for (const std::string &name : options.planners)
            if (const PlannerKind *kind = findPlannerKind(name); kind != nullptr && kind->name != "dirt")
                timed.push_back(kind);
        return timed;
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
        std::vector<PlannerParameter> applyInstanceParameters(ob::Planner &planner,
                                                                   const PlannerInstance &instance,
                                                                   const BenchmarkOptions &options)
        {
            std::vector<PlannerParameter> applied;
            for (std::size_t i = 0; i < instance.parameters.size(); ++i)
            {
                std::vector<PlannerParameter> one;
                try
                {
                    one = applyPlannerParameters(planner, instance.kind, {instance.parameters[i]},
                                                 reservedParameters());
                }
                catch (const PlanError &e)
                {
                    const std::string origin =
                        i < instance.parameterOrigins.size() ? instance.parameterOrigins[i] + ": " : "";
                    throw cli::UsageError(origin + instance.kind + "." + instance.parameters[i].name + ": " +
                                          e.detail());
                }
                applied.insert(applied.end(), one.begin(), one.end());
            }
            const std::vector<PlannerParameter> flags =
                applyPlannerParameters(planner, instance.kind, options.parameters, reservedParameters());
            applied.insert(applied.end(), flags.begin(), flags.end());
            return applied;
        }

        /// Adds `planner`, named `name` (the instance's own name when it has one) and with `budget` s per run, to
        /// `set`, with the parameters `applied` it was given; a cli::UsageError when `set` has a planner of that name.
        void addPlanner(PlannerSet &set, const ob::PlannerPtr &planner, double budget, const PlannerInstance &instance,
                        const std::string &name, const std::vector<PlannerParameter> &applied)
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
            for (const PlannerParameter &parameter : lastPerName(applied))
                if (std::none_of(set.parameters.begin(), set.parameters.end(), [&](const PlannerParameter &p) {
                        return p.text() == parameter.text();
                    }))
                    set.parameters.push_back(parameter);
            const auto budgeted = std::make_shared<BudgetedPlanner>(planner, budget);
            if (plannerKind(instance.kind).stopsAtFirstSolution)
                set.stopsAtFirstSolution.insert(budgeted.get());
            set.planners.push_back(budgeted);
            set.names.push_back(budgeted->getName());
        }
    }  // namespace

    void addDirtPlanners(const BenchmarkOptions &options, const TreadedVehicleProblem &problem,
                         const ManeuverSamplerRegistry &samplers, double budget, PlannerSet &set)
    {
        for (const PlannerInstance &instance : plannerInstances(options))
        {
            if (instance.kind != "dirt")
                continue;
            const DirtConfiguration &configuration = *findDirtConfiguration(instance.configuration);
            const auto dirt =
                std::static_pointer_cast<DIRT>(plannerKind("dirt").make(problem, LearnedModels{}, configuration));
            dirt->setManeuverSamplerRegistry(samplers);
            std::vector<PlannerParameter> settings = configuration.parameters;
            const std::vector<PlannerParameter> applied = applyInstanceParameters(*dirt, instance, options);
            settings.insert(settings.end(), applied.begin(), applied.end());
            // Selected by name, so the log's "maneuver_sampler" parameter names it.
            try
            {
                selectSampler(*dirt, instance.sampler);
            }
            catch (const PlanError &e)
            {
                if (options.modelsOrigin.empty() || e.option() != "models")
                    throw;  // not about the models the configuration file named
                throw cli::UsageError(options.modelsOrigin + ": " + e.detail());
            }
            dirt->setMaxIterations(options.timeBudget ? 0 : options.iterations);
            addPlanner(set, dirt, budget, instance,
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
            if (instance.kind == "dirt")
                continue;
            const ob::PlannerPtr planner =
                plannerKind(instance.kind).make(problem, LearnedModels{}, *findDirtConfiguration("default"));
            const std::vector<PlannerParameter> applied = applyInstanceParameters(*planner, instance, options);
            addPlanner(set, planner, budget, instance, planner->getName() + configurationLabel(lastPerName(applied)),
                       applied);
        }
    }
}  // namespace ompl_dirt::benchmark
