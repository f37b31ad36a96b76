#include "ompl_dirt/problem/TreadedTimeBounds.h"

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/TimeHeuristic.h"

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

namespace ompl_dirt
{
    TreadedTimeBounds::TreadedTimeBounds(const TreadedVehicleProblem &problem, const TimeBoundOptions &options)
      : problem_(problem),
        wavefront_(options.wavefront ? problem.goalWavefront() : nullptr),
        acceleration_(options.acceleration && problem.options().vehicle.icrLongitudinal == 0.0),
        topSpeed_(maxPlanarSpeed(problem.options().vehicle)),
        maxAcceleration_(problem.options().vehicle.maxTreadAcceleration),
        margin_(0.5 * topSpeed_ * problem.spaceInformation()->getPropagationStepSize())
    {
    }

    double TreadedTimeBounds::forwardSpeed(const ob::State *state) const
    {
        // v_x = (v_r y_l - v_l y_r) / (y_l - y_r): a convex combination of the tread speeds (y_l > 0 > y_r), so it
        // changes at most as fast as the treads do.
        const TreadedState t = TreadedStateSpace::read(state);
        return bodyVelocity(problem_.options().vehicle, t.vLeft, t.vRight).forward;
    }

    double TreadedTimeBounds::timeFor(double distance, double speed) const
    {
        if (!acceleration_)
            return timeHeuristic(distance, topSpeed_);
        return timeToCover(distance - margin_, speed, topSpeed_, maxAcceleration_);
    }

    double TreadedTimeBounds::goalDistance(const ob::State *state) const
    {
        const TreadedState t = TreadedStateSpace::read(state);
        const GoalDisc &goal = *problem_.goal();
        return wavefront_ ? wavefront_->distance(t.x, t.y) : distanceToDisc({t.x, t.y}, goal.centre(), goal.radius());
    }

    double TreadedTimeBounds::costToGo(const ob::State *state) const
    {
        const double distance = goalDistance(state);
        if (std::isnan(distance))
            return distance;
        return timeFor(distance, acceleration_ ? forwardSpeed(state) : 0.0);
    }

    double TreadedTimeBounds::costToCome(const ob::State *state, const ob::State *start) const
    {
        const TreadedState a = TreadedStateSpace::read(start), b = TreadedStateSpace::read(state);
        const double distance = std::hypot(b.x - a.x, b.y - a.y);
        if (std::isnan(distance))
            return 0.0;
        // Forward from the start's speed and backward from the state's: the slower of the two bounds the time.
        const double speed = acceleration_ ? std::min(std::fabs(forwardSpeed(start)), std::fabs(forwardSpeed(state))) : 0.0;
        return timeFor(distance, speed);
    }
}  // namespace ompl_dirt
