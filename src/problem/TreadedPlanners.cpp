#include "ompl_dirt/problem/TreadedPlanners.h"

#include "ompl_dirt/planner/sst/DurationSST.h"
#include "ompl_dirt/planner/sst/SSTWithProgress.h"

#include <ompl/control/planners/rrt/RRT.h>

#include <memory>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    const std::vector<TreadedPlannerKind> &treadedPlannerKinds()
    {
        static const std::vector<TreadedPlannerKind> kinds = {
            {"dirt", "DIRT with random maneuvers, keeps improving until the budget is spent",
             [](const TreadedVehicleProblem &problem, const LearnedModels &models) -> ob::PlannerPtr {
                 return makeDirt(problem, models);
             }},
            {"rrt", "OMPL control RRT, stops at its first solution",
             [](const TreadedVehicleProblem &problem, const LearnedModels &) -> ob::PlannerPtr {
                 return std::make_shared<oc::RRT>(problem.spaceInformation());
             }},
            {"sst",
             "SST minimising the duration (radii on the planar distance), keeps improving until the budget is "
             "spent",
             [](const TreadedVehicleProblem &problem, const LearnedModels &) -> ob::PlannerPtr {
                 auto sst = std::make_shared<DurationSST>(problem.spaceInformation());
                 configureDurationSst(*sst);
                 sst->setName("SST");
                 return sst;
             }},
            {"sst-ompl",
             "OMPL's control SST (optimises a lower bound of the duration), keeps improving until the "
             "budget is spent",
             [](const TreadedVehicleProblem &problem, const LearnedModels &) -> ob::PlannerPtr {
                 auto sst = std::make_shared<SSTWithProgress>(problem.spaceInformation());
                 sst->setName("SST-OMPL");
                 return sst;
             }},
        };
        return kinds;
    }

    const TreadedPlannerKind *findTreadedPlannerKind(const std::string &name)
    {
        for (const TreadedPlannerKind &kind : treadedPlannerKinds())
            if (kind.name == name)
                return &kind;
        return nullptr;
    }

    ob::PlannerTerminationCondition iterationTerminationCondition(unsigned long long iterations)
    {
        auto evaluations = std::make_shared<unsigned long long>(0);
        return ob::PlannerTerminationCondition([evaluations, iterations] { return ++*evaluations > iterations; });
    }
}  // namespace ompl_dirt
