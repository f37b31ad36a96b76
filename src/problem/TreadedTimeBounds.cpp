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
        wavefront_(options.wavefront ? problem.goalWavefront(options.wavefrontClearance) : nullptr),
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

    bool TreadedTimeBounds::sampleInformed(ob::State *state, const ob::State *start, double costBound,
                                           ob::StateSampler &uniform, ompl::RNG &rng) const
    {
        // The ellipse with foci s and c whose points have distance sum at most 2a.
        const TreadedState from = TreadedStateSpace::read(start);
        const GoalDisc &goal = *problem_.goal();
        const double slack = acceleration_ ? margin_ : 0.0;
        const double a = 0.5 * (topSpeed_ * costBound + 2.0 * slack + goal.radius());
        const double fx = 0.5 * (goal.centre().x - from.x), fy = 0.5 * (goal.centre().y - from.y);
        const double f = std::hypot(fx, fy);
        if (!(std::isfinite(a) && a > f))
            return false;
        const double b = std::sqrt(a * a - f * f);
        const World &world = problem_.world();
        if (!(M_PI * a * b < world.width() * world.height()))
            return false;
        const double cosine = f > 0.0 ? fx / f : 1.0, sine = f > 0.0 ? fy / f : 0.0;
        const double mx = from.x + fx, my = from.y + fy;
        constexpr int kAttempts = 100;  // the ellipse is no larger than the world, so most draws fall inside it
        for (int attempt = 0; attempt < kAttempts; ++attempt)
        {
            // Uniform in the unit disc, stretched to the ellipse and turned onto the foci's axis.
            const double radius = std::sqrt(rng.uniform01()), angle = rng.uniformReal(-M_PI, M_PI);
            const double u = a * radius * std::cos(angle), w = b * radius * std::sin(angle);
            const Point2 p{mx + cosine * u - sine * w, my + sine * u + cosine * w};
            if (!world.inBounds(p))
                continue;
            uniform.sampleUniform(state);
            TreadedState t = TreadedStateSpace::read(state);
            t.x = p.x;
            t.y = p.y;
            TreadedStateSpace::write(t, state);
            return true;
        }
        return false;
    }
}  // namespace ompl_dirt
