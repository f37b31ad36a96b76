#pragma once

// The planners of this project for treaded-vehicle problems, in one table that the tools, the benchmark and Python
// build them from: each kind with how to make it, DIRT's named configurations, and the parameters that a plan sets
// from options of its own.

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/session/PlannerParameters.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// A named configuration of DIRT: parameters set before any of the caller's, and the problem options of its
    /// heuristic. A benchmark runs each as its own planner, named with what it changes.
    struct DirtConfiguration
    {
        std::string name;
        std::vector<PlannerParameter> parameters;
        DirtProblemOptions options;
        std::string description;
    };

    /// default (this project's defaults), classic (the published algorithm) and parity (the research
    /// implementation's settings).
    const std::vector<DirtConfiguration> &dirtConfigurations();
    /// The configuration named `name`; nullptr when there is none.
    const DirtConfiguration *findDirtConfiguration(const std::string &name);
    std::vector<std::string> dirtConfigurationNames();

    /// A control planner for treaded-vehicle problems.
    struct PlannerKind
    {
        std::string name;                   ///< "dirt", "sst", "sst-ompl", "rrt"
        std::string summary;                ///< one line for a listing
        bool stopsAtFirstSolution = false;  ///< its first solution is its last (RRT)
        /// A new planner for the problem, which outlives it. DIRT gets the problem's samplers with `models` and
        /// `configuration`; the other kinds ignore both.
        std::function<ompl::base::PlannerPtr(const TreadedVehicleProblem &, const LearnedModels &,
                                             const DirtConfiguration &)>
            make;
    };

    /// dirt (configureDirt(), named "DIRT"), sst (DurationSST, configureDurationSst(), named "SST"), sst-ompl
    /// (OMPL 1.5.2's SST with progress properties, named "SST-OMPL") and rrt (OMPL's control RRT).
    const std::vector<PlannerKind> &plannerKinds();
    /// The entry named `name`; nullptr when there is none.
    const PlannerKind *findPlannerKind(const std::string &name);
    /// The entry named `name`; PlanError "planner" naming the kinds when there is none.
    const PlannerKind &plannerKind(const std::string &name);
    /// The names of plannerKinds(), in order.
    std::vector<std::string> plannerKindNames();

    /// What no parameter list may set, because a plan sets it from an option of its own: DIRT's maneuver_sampler
    /// (the sampler) and max_iterations (the iteration budget).
    const std::vector<ReservedParameter> &reservedParameters();

    /// Stops a planner after `iterations` loop iterations. OMPL's RRT and SST keep no iteration counter one could
    /// bound, but their loop, `while (ptc == false)`, evaluates the condition exactly once per iteration: the
    /// condition counts its own evaluations and reports true on evaluation iterations + 1. Copies share the
    /// counter. Only meaningful for planners that check the condition once per iteration.
    ompl::base::PlannerTerminationCondition iterationTerminationCondition(unsigned long long iterations);
}  // namespace ompl_dirt
