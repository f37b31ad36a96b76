#include "ompl_dirt/collision/WorldValidityChecker.h"

#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <cmath>

namespace ompl_dirt
{
    WorldValidityChecker::WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, const World &world,
                                               const Footprint &footprint, const ValidityCheckOptions &options)
      : ompl::base::StateValidityChecker(si)
      , world_(world)
      , footprint_(footprint)
      , innerRadius_(0.5 * std::min(footprint.length, footprint.width))
      , outerRadius_(0.5 * std::hypot(footprint.length, footprint.width))
      , fcl_(world, footprint)
    {
        // Without the grid FCL decides every state: the same answers, only slower (a pre-check must not cost
        // gigabytes for a huge world).
        const double cap = outerRadius_ + 2.0 * options.gridResolution + 0.1;
        if (options.useDistanceGrid &&
            ObstacleDistanceGrid::construction(world, options.gridResolution, cap).affordable())
            grid_.emplace(world, options.gridResolution, cap);
    }

    ValidityCheckCounters WorldValidityChecker::counters() const
    {
        return {counters_.calls.value(), counters_.outOfBounds.value(), counters_.gridFree.value(),
                counters_.gridCollision.value(), counters_.fclCalls.value()};
    }

    bool WorldValidityChecker::inBounds(double x, double y) const
    {
        return x >= world_.xMin && x <= world_.xMax && y >= world_.yMin && y <= world_.yMax;
    }

    bool WorldValidityChecker::isValid(const ompl::base::State *state) const
    {
        const TreadedState s = TreadedStateSpace::read(state);
        if (!std::isfinite(s.vLeft) || !std::isfinite(s.vRight) || !si_->satisfiesBounds(state))
        {
            counters_.calls.increment();
            counters_.outOfBounds.increment();
            return false;
        }
        return isPoseValid(s.x, s.y, s.theta);
    }

    bool WorldValidityChecker::isPoseValid(double x, double y, double theta) const
    {
        counters_.calls.increment();
        // NaN fails every comparison, so inBounds() rejects it.
        if (!std::isfinite(theta) || !inBounds(x, y))
        {
            counters_.outOfBounds.increment();
            return false;
        }
        if (grid_)
        {
            switch (grid_->classify(x, y, innerRadius_, outerRadius_))
            {
                case ObstacleDistanceGrid::Verdict::Free:
                    counters_.gridFree.increment();
                    return true;
                case ObstacleDistanceGrid::Verdict::Collision:
                    counters_.gridCollision.increment();
                    return false;
                case ObstacleDistanceGrid::Verdict::Unknown:
                    break;
            }
        }
        counters_.fclCalls.increment();
        return !fcl_.bodyCollides(x, y, theta);
    }

    bool WorldValidityChecker::isPoseValidFclOnly(double x, double y, double theta) const
    {
        if (!std::isfinite(theta) || !inBounds(x, y))
            return false;
        return !fcl_.bodyCollides(x, y, theta);
    }
}  // namespace ompl_dirt
