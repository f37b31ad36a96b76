#pragma once

// One plan of a treaded-vehicle problem, as ompl_dirt_plan and Python run it: a world, a planner of the planner
// table with its parameters and maneuver sampler, solved to an iteration or time budget; the result holds the path,
// the planner's statistics and its tree. Input that cannot be used is a PlanError naming the request's field.

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/ManeuverSampler.h"
#include "ompl_dirt/session/PlannerParameters.h"
#include "ompl_dirt/world/OccupancyMap.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerStatus.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// The status as the tools print it and Python reports it: EXACT_SOLUTION, APPROXIMATE_SOLUTION, TIMEOUT, ...
    const char *statusName(ompl::base::PlannerStatus::StatusType status);

    /// The world `spec` names: a world file or a map (.yaml, read with `maps`) when one exists at `spec`, else the
    /// embedded world of that name (case-insensitive). Throws WorldFileError for a file that does not parse,
    /// PlanError "world" when `spec` is neither.
    World loadWorldByPathOrName(const std::string &spec, const Footprint &footprint,
                                const OccupancyMapOptions &maps = {});
    /// The learned samplers' models in `directory`, the shipped ones when it is empty; each is read when a learned
    /// sampler first needs it (samplerAllocator(), selectSampler()).
    LearnedModels learnedModels(const std::string &directory);
    /// PlanError "sampler" unless `name` is in samplerCatalog().
    void requireCatalogSampler(const std::string &name);
    /// The allocator of the sampler `name` of `registry`, made now; a model file that does not load is a PlanError
    /// "models".
    ManeuverSamplerAllocator samplerAllocator(const ManeuverSamplerRegistry &registry, const std::string &name);
    /// Selects the sampler `name` in `dirt` (its "maneuver_sampler"), with samplerAllocator()'s errors.
    void selectSampler(DIRT &dirt, const std::string &name);

    struct PlanRequest
    {
        std::string world;                             ///< a world file, or the name of an embedded world
        StartAndGoal poses;                            ///< changes of the world's start and goal
        OccupancyMapOptions maps;                      ///< how a map's unknown cells count
        ProblemOptions problem;                        ///< the vehicle, integrator and maneuver step range
        std::string planner = "dirt";                  ///< a plannerKinds() name
        std::string sampler = ManeuverSamplerRegistry::randomSamplerName();  ///< DIRT's or RRT's sampler
        std::string models;                            ///< model directory; empty: the shipped models
        std::optional<unsigned long long> iterations;  ///< planner loop iteration budget, else `seconds`
        double seconds = 10.0;
        std::vector<PlannerParameter> parameters;  ///< set after the planner's own; not reservedParameters()
        /// A sampler of the caller's instead of `sampler` (e.g. one written in Python): DIRT's maneuver sampler,
        /// named "DIRT-<customSamplerLabel>", or RRT's directed control sampler.
        ManeuverSamplerAllocator customSampler;
        std::string customSamplerLabel = "Custom";
        /// Called in the planning thread about every progressInterval s of planning with the time since the start
        /// (s) and the best exact solution's duration so far (+inf before one); planning stops when it returns
        /// false. Empty: no calls.
        std::function<bool(double seconds, double bestCost)> progress;
        double progressInterval = 0.1;  ///< s
    };

    /// What the plan gave. The problem owns the solution path and outlives `planner`.
    struct PlanResult
    {
        World world;
        std::unique_ptr<TreadedVehicleProblem> problem;
        ompl::base::PlannerPtr planner;
        std::vector<PlannerParameter> parameters;  ///< request.parameters as the planner reports them
        ompl::base::PlannerStatus::StatusType status = ompl::base::PlannerStatus::UNKNOWN;
        /// The planner's tree; its properties are the planner's statistics (DIRT: dirtStatisticsSchema()).
        std::unique_ptr<ompl::control::PlannerData> tree;
        ompl::control::PathControl *path = nullptr;  ///< the solution (exact or approximate); nullptr without one
        bool pathValid = false;                      ///< PathControl::check()
    };

    /// Loads the world, makes request.poses' changes (withStartAndGoal()), builds the problem and the planner (DIRT
    /// named after its sampler, "DIRT-Curated"), sets the parameters and the sampler, and solves. Seed OMPL before
    /// calling for a reproducible run. Throws PlanError for an unknown planner, a bad world, parameter, sampler or
    /// model, WorldFileError for a world file that does not parse or a start or goal it cannot take.
    PlanResult runPlan(const PlanRequest &request);
    /// The same on `world` (request.world unused), e.g. a world built in memory.
    PlanResult runPlan(World world, const PlanRequest &request);
}  // namespace ompl_dirt
