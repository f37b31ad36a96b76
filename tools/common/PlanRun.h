#pragma once

// One plan of a treaded-vehicle problem as ompl_dirt_plan runs it: the world of --world, the planner of --planner with
// its --param values and --sampler, solved to an iteration or time budget.

#include "common/PlannerParameters.h"
#include "ompl_dirt/samplers/ManeuverSampler.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt::cli
{
    struct PlanRequest
    {
        std::string world;                             ///< a world file, or the name of an embedded world
        ProblemOptions problem;                        ///< integrator and maneuver step range
        std::string planner;                           ///< a treadedPlannerKinds() name
        std::string sampler;                           ///< DIRT's maneuver sampler, or RRT's directed sampler
        std::string models;                            ///< model directory; empty: the shipped models
        std::optional<unsigned long long> iterations;  ///< planner loop iteration budget, else `seconds`
        double seconds = 10.0;
        std::vector<PlannerParameter> parameters;     ///< --param
        std::vector<ReservedParameter> reserved;      ///< what --param may not set
        /// A sampler of the caller's instead of `sampler` (e.g. the Python module's): DIRT's maneuver sampler,
        /// named "DIRT-<customSamplerLabel>", or the other planners' directed control sampler.
        ManeuverSamplerAllocator customSampler;
        std::string customSamplerLabel = "Custom";
    };

    /// What the plan gave. The problem owns the solution path and outlives `planner`.
    struct PlanRun
    {
        World world;
        std::unique_ptr<TreadedVehicleProblem> problem;
        ompl::base::PlannerPtr planner;
        std::vector<PlannerParameter> parameters;  ///< the --param values as the planner reports them
        ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
        std::unique_ptr<ompl::control::PlannerData> tree;
        ompl::control::PathControl *path = nullptr;  ///< the solution (exact or approximate); nullptr without one
        bool pathValid = false;                      ///< PathControl::check()
    };

    /// Loads the world, builds the problem and the planner (DIRT named after its sampler, "DIRT-Curated"), sets the
    /// parameters and the sampler, and solves. Seed OMPL before calling for a reproducible run. Throws UsageError for
    /// an unknown planner, a bad world, parameter or model, WorldFileError for a world file that does not parse.
    PlanRun runPlan(const PlanRequest &request);
    /// The same on `world` (request.world unused), e.g. a world built in memory.
    PlanRun runPlan(World world, const PlanRequest &request);
}  // namespace ompl_dirt::cli
