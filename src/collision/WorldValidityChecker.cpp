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
      , coverRadius_(std::hypot(0.5 * std::max(footprint.length, footprint.width) / kCoveringDiscs, innerRadius_))
      , innerOffset_(0.5 * std::abs(footprint.length - footprint.width))
      , axisTurn_(footprint.length >= footprint.width ? 0.0 : 0.5 * M_PI)
      , fcl_(world, footprint)
    {
        // Disc k covers the k-th of kCoveringDiscs equal pieces of the body along its long axis.
        const double piece = std::max(footprint.length, footprint.width) / kCoveringDiscs;
        for (int k = 0; k < kCoveringDiscs; ++k)
            coverOffsets_[k] = (k + 0.5) * piece - 0.5 * std::max(footprint.length, footprint.width);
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
            switch (screen(x, y, theta))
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
        return !bodyCollides(x, y, theta);
    }

    ObstacleDistanceGrid::Verdict WorldValidityChecker::screen(double x, double y, double theta) const
    {
        using Verdict = ObstacleDistanceGrid::Verdict;
        const Verdict centre = grid_->classify(x, y, innerRadius_, outerRadius_);
        if (centre != Verdict::Unknown)
            return centre;
        const double ux = std::cos(theta + axisTurn_), uy = std::sin(theta + axisTurn_);
        // kCoveringDiscs discs of coverRadius_ along the long axis cover the body; the discs of innerRadius_ at
        // +-innerOffset_ lie inside it.
        bool covered = true;
        for (int k = 0; k < kCoveringDiscs && covered; ++k)
        {
            const double along = coverOffsets_[k];
            covered = grid_->classify(x + along * ux, y + along * uy, 0.0, coverRadius_) == Verdict::Free;
        }
        if (covered)
            return Verdict::Free;
        const double ix = innerOffset_ * ux, iy = innerOffset_ * uy;
        if (grid_->classify(x + ix, y + iy, innerRadius_, innerRadius_) == Verdict::Collision ||
            grid_->classify(x - ix, y - iy, innerRadius_, innerRadius_) == Verdict::Collision)
            return Verdict::Collision;
        return Verdict::Unknown;
    }

    bool WorldValidityChecker::bodyCollides(double x, double y, double theta) const
    {
        if (world_.grid && world_.grid->touchesBlocked({{x, y}, footprint_.length, footprint_.width, theta}))
            return true;
        return fcl_.bodyCollides(x, y, theta);
    }

    bool WorldValidityChecker::isPoseValidFclOnly(double x, double y, double theta) const
    {
        if (!std::isfinite(theta) || !inBounds(x, y))
            return false;
        return !bodyCollides(x, y, theta);
    }
}  // namespace ompl_dirt
