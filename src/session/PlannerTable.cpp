#include "ompl_dirt/session/PlannerTable.h"

#include "JoinedNames.h"

#include "ompl_dirt/planner/sst/DurationSST.h"
#include "ompl_dirt/planner/sst/SSTWithProgress.h"
#include "ompl_dirt/session/PlanError.h"

#include <ompl/control/planners/rrt/RRT.h>

#include <memory>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        /// The entry of `entries` (a table of structs with a `name`) named `name`; nullptr when none is.
        template <class Entry>
        const Entry *findNamed(const std::vector<Entry> &entries, const std::string &name)
        {
            for (const Entry &entry : entries)
                if (entry.name == name)
                    return &entry;
            return nullptr;
        }

        template <class Entry>
        std::vector<std::string> namesOf(const std::vector<Entry> &entries)
        {
            std::vector<std::string> names;
            for (const Entry &entry : entries)
                names.push_back(entry.name);
            return names;
        }
    }  // namespace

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

    const DirtConfiguration *findDirtConfiguration(const std::string &name)
    {
        return findNamed(dirtConfigurations(), name);
    }

    std::vector<std::string> dirtConfigurationNames()
    {
        return namesOf(dirtConfigurations());
    }

    const std::vector<PlannerKind> &plannerKinds()
    {
        static const std::vector<PlannerKind> kinds = {
            {"dirt", "DIRT with random maneuvers, keeps improving until the budget is spent", false,
             [](const TreadedVehicleProblem &problem, const LearnedModels &models,
                const DirtConfiguration &configuration) -> ob::PlannerPtr {
                 auto dirt = makeDirt(problem, models, configuration.options);
                 applyPlannerParameters(*dirt, "dirt", configuration.parameters, reservedParameters());
                 return dirt;
             }},
            // SST as its authors run it: exact control durations, radii on the planar distance.
            {"sst",
             "SST minimising the duration (radii on the planar distance), keeps improving until the budget is "
             "spent",
             false,
             [](const TreadedVehicleProblem &problem, const LearnedModels &,
                const DirtConfiguration &) -> ob::PlannerPtr {
                 auto sst = std::make_shared<DurationSST>(problem.spaceInformation());
                 configureDurationSst(*sst);
                 sst->setName("SST");
                 return sst;
             }},
            // OMPL 1.5.2's SST with its defaults: it ranks by the objective's motionCost, a lower bound of the
            // duration here, and so optimises that bound rather than the duration it reports.
            {"sst-ompl",
             "OMPL's control SST (optimises a lower bound of the duration), keeps improving until the "
             "budget is spent",
             false,
             [](const TreadedVehicleProblem &problem, const LearnedModels &,
                const DirtConfiguration &) -> ob::PlannerPtr {
                 auto sst = std::make_shared<SSTWithProgress>(problem.spaceInformation());
                 sst->setName("SST-OMPL");
                 return sst;
             }},
            {"rrt", "OMPL control RRT, stops at its first solution", true,
             [](const TreadedVehicleProblem &problem, const LearnedModels &,
                const DirtConfiguration &) -> ob::PlannerPtr {
                 return std::make_shared<oc::RRT>(problem.spaceInformation());
             }},
        };
        return kinds;
    }

    const PlannerKind *findPlannerKind(const std::string &name)
    {
        return findNamed(plannerKinds(), name);
    }

    const PlannerKind &plannerKind(const std::string &name)
    {
        if (const PlannerKind *kind = findPlannerKind(name))
            return *kind;
        throw PlanError("planner", "unknown planner '" + name +
                                       "' (expected one of: " + joinedNames(plannerKindNames()) + ")");
    }

    std::vector<std::string> plannerKindNames()
    {
        return namesOf(plannerKinds());
    }

    const std::vector<ReservedParameter> &reservedParameters()
    {
        static const std::vector<ReservedParameter> reserved = {{"dirt", "maneuver_sampler", "sampler"},
                                                                {"dirt", "max_iterations", "iterations"}};
        return reserved;
    }

    ob::PlannerTerminationCondition iterationTerminationCondition(unsigned long long iterations)
    {
        auto evaluations = std::make_shared<unsigned long long>(0);
        return ob::PlannerTerminationCondition([evaluations, iterations] { return ++*evaluations > iterations; });
    }
}  // namespace ompl_dirt
