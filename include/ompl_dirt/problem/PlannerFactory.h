#pragma once

#include "ompl_dirt/planner/DIRT.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/CuratedManeuverSampler.h"

#include <memory>

namespace ompl_dirt
{
    /// DIRT configured for a treaded-vehicle problem: the time heuristic, the planar (x, y) region metric, and
    /// the samplers "random" (default) and "curated" selectable by the "maneuver_sampler" parameter.
    /// The problem must outlive the planner.
    std::shared_ptr<DIRT> makeDirt(const TreadedVehicleProblem &problem);

    /// The planar (x, y) position of a treaded-vehicle state.
    std::array<double, 2> treadedPosition(const ompl::base::State *state);

    /// The curated sampler for a treaded-vehicle problem: the problem's time heuristic, (x, y) trajectories.
    ManeuverSamplerAllocator curatedSamplerAllocator(const TreadedVehicleProblem &problem,
                                                     const CuratedSamplerOptions &options = {});
}  // namespace ompl_dirt
