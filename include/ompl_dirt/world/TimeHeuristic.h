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
        // sqrt, not std::hypot (distance()): the local maps evaluate this for every cell of every maneuver set, and
        // hypot's care for overflow costs as much as the rest of the map; coordinates here are far from overflowing.
        const double dx = p.x - centre.x, dy = p.y - centre.y;
        const double d = std::sqrt(dx * dx + dy * dy) - radius;
        return std::isnan(d) ? std::numeric_limits<double>::infinity() : std::max(0.0, d);
    }

    /// @anchor timeHeuristic
    /// The time heuristic of the minimum-duration problem (s): the planar distance to the goal (m, negative
    /// counts as 0) over `speed` (m/s). With `speed` the vehicle's top planar speed (maxPlanarSpeed()) no motion
    /// reaches the goal sooner, so the heuristic is admissible. The planner's heuristic, the optimisation
    /// objective's cost-to-go and the local maps of the learned samplers all use it.
    inline double timeHeuristic(double planarDistanceToGoal, double speed)
    {
        // A product: where speed is fixed over a loop (the local maps), 1 / speed is computed once.
        return std::max(0.0, planarDistanceToGoal) * (1.0 / speed);
    }

    /// The least time (s) to cover `distance` (m) starting at planar speed `speed` (m/s, its magnitude counts) when the
    /// speed never exceeds `topSpeed` (m/s) and changes at most `acceleration` (m/s^2): accelerate to the top speed,
    /// then hold it. Not more than the time of any motion under those limits, so admissible; with a start at rest it
    /// exceeds distance / topSpeed by topSpeed / (2 acceleration) once the distance allows the top speed.
    inline double timeToCover(double distance, double speed, double topSpeed, double acceleration)
    {
        distance = std::max(0.0, distance);
        speed = std::min(std::fabs(speed), topSpeed);
        const double rampTime = (topSpeed - speed) / acceleration;
        const double rampDistance = 0.5 * (speed + topSpeed) * rampTime;
        if (distance >= rampDistance)
            return rampTime + (distance - rampDistance) / topSpeed;
        return (std::sqrt(speed * speed + 2.0 * acceleration * distance) - speed) / acceleration;
    }

    /// timeHeuristic() of the goal disc (centre, radius) from p.
    inline double timeToGoalDisc(const Point2 &p, const Point2 &centre, double radius, double speed)
    {
        return timeHeuristic(distanceToDisc(p, centre, radius), speed);
    }
}  // namespace ompl_dirt
