#pragma once

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// A control planner for treaded-vehicle problems, as the tools offer it.
    struct TreadedPlannerKind
    {
        std::string name;     ///< what --planner takes: "dirt", "rrt", "sst", "sst-ompl"
        std::string summary;  ///< one line for --help
        /// A new planner for the problem, which outlives it; DIRT gets the problem's samplers with `models`.
        std::function<ompl::base::PlannerPtr(const TreadedVehicleProblem &, const LearnedModels &)> make;
    };

    /// dirt (configureDirt), rrt (OMPL's control RRT), sst (DurationSST, configureDurationSst, named "SST") and
    /// sst-ompl (OMPL 1.5.2's SST with progress properties, named "SST-OMPL").
    const std::vector<TreadedPlannerKind> &treadedPlannerKinds();
    /// The entry named `name`; nullptr when there is none.
    const TreadedPlannerKind *findTreadedPlannerKind(const std::string &name);

    /// Stops a planner after `iterations` loop iterations. OMPL's RRT and SST keep no iteration counter one could
    /// bound, but their loop, `while (ptc == false)`, evaluates the condition exactly once per iteration: the
    /// condition counts its own evaluations and reports true on evaluation iterations + 1. Copies share the
    /// counter. Only meaningful for planners that check the condition once per iteration.
    ompl::base::PlannerTerminationCondition iterationTerminationCondition(unsigned long long iterations);
}  // namespace ompl_dirt
