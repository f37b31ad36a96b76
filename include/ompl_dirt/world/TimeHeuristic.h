#pragma once

#include "ompl_dirt/world/Geometry.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ompl_dirt
{
    /// Planar distance (m) from p to the disc (centre, radius): 0 inside, +infinity when p has a NaN coordinate.
    inline double distanceToDisc(const Point2 &p, const Point2 &centre, double radius)
    {
        const double d = distance(p, centre) - radius;
        return std::isnan(d) ? std::numeric_limits<double>::infinity() : std::max(0.0, d);
    }

    /// @anchor timeHeuristic
    /// The time heuristic of the minimum-duration problem (s): the planar distance to the goal (m, negative
    /// counts as 0) over `speed` (m/s). With `speed` the vehicle's top planar speed (maxPlanarSpeed()) no motion
    /// reaches the goal sooner, so the heuristic is admissible. The planner's heuristic, the optimisation
    /// objective's cost-to-go and the local maps of the learned samplers all use it.
    inline double timeHeuristic(double planarDistanceToGoal, double speed)
    {
        return std::max(0.0, planarDistanceToGoal) / speed;
    }

    /// timeHeuristic() of the goal disc (centre, radius) from p.
    inline double timeToGoalDisc(const Point2 &p, const Point2 &centre, double radius, double speed)
    {
        return timeHeuristic(distanceToDisc(p, centre, radius), speed);
    }
}  // namespace ompl_dirt
