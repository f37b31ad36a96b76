#pragma once

#include "ompl_dirt/planner/DIRT.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <memory>

namespace ompl_dirt
{
    /// DIRT configured for a treaded-vehicle problem: the time heuristic and the planar (x, y) region metric.
    /// The problem must outlive the planner.
    std::shared_ptr<DIRT> makeDirt(const TreadedVehicleProblem &problem);
}  // namespace ompl_dirt
