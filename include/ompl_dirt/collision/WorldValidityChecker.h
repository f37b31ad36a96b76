#pragma once

#include "ompl_dirt/collision/FclWorldCollision.h"
#include "ompl_dirt/collision/FootprintVerdictTable.h"
#include "ompl_dirt/collision/ObstacleDistanceGrid.h"

#include <ompl/base/StateValidityChecker.h>

#include <atomic>
#include <memory>
#include <optional>

namespace ompl_dirt
{
    /// Options of the treaded vehicle's validity check.
    struct ValidityCheckOptions
    {
        /// Answer clear-cut states from the grid; FCL decides the rest. A grid that would not be
        /// ObstacleDistanceGrid::Cost::affordable() is not built, and FCL decides all.
        bool useDistanceGrid = true;
        double gridResolution = 0.1;  ///< spacing of the distance grid (m)
    };

    /// Counts of how each isValid() call was decided, for benchmarks. fclCalls counts the exact tests: FCL on the
    /// boxes and OccupancyGrid::touchesBlocked() on a map.
    struct ValidityCheckCounters
    {
        unsigned long long calls = 0, outOfBounds = 0, gridFree = 0, gridCollision = 0, fclCalls = 0;
    };

    /// One counter of ValidityCheckCounters as the checker keeps it: a relaxed atomic that is read and written but
    /// never locked, so counting costs a plain load and store. Exact when one thread checks; when several threads
    /// share the checker, increments may be lost (never torn), and there is no data race.
    class RelaxedCounter
    {
    public:
        void increment()
        {
            add(1);
        }
        void add(unsigned long long n)
        {
            value_.store(value_.load(std::memory_order_relaxed) + n, std::memory_order_relaxed);
        }
        unsigned long long value() const
        {
            return value_.load(std::memory_order_relaxed);
        }

    private:
        std::atomic<unsigned long long> value_{0};
    };

    /// A state of the treaded vehicle is valid when its numbers are finite, (x, y) lies within the world's
    /// bounds and the body does not touch an obstacle: a box (FCL decides) or a blocked cell of the world's
    /// occupancy grid (OccupancyGrid::touchesBlocked(), exact). The distance-grid pre-check only ever answers where
    /// the exact tests would give the same answer (tests compare them on random states). Thread-safe: planners in
    /// several threads may share one checker (the counters are then approximate, see RelaxedCounter).
    class WorldValidityChecker : public ompl::base::StateValidityChecker
    {
    public:
        WorldValidityChecker(const ompl::base::SpaceInformationPtr &si, const World &world,
                             const Footprint &footprint = {}, const ValidityCheckOptions &options = {});

        bool isValid(const ompl::base::State *state) const override;

        /// The same decision on a raw pose, without an OMPL state.
        bool isPoseValid(double x, double y, double theta) const;
        /// The exact answer alone (bounds included; FCL on the boxes and the grid's exact test, no distance grid), for
        /// tests and benchmarks.
        bool isPoseValidFclOnly(double x, double y, double theta) const;

        /// A snapshot of the counters.
        ValidityCheckCounters counters() const;
        const World &world() const
        {
            return world_;
        }
        /// Whether the distance grid was built (asked for, and affordable for this world).
        bool usesDistanceGrid() const
        {
            return grid_.has_value();
        }
        /// The verdicts per cell part and heading sector on a map, asked first (null: none, in a world without a
        /// map or without the distance grid, or with boxes beside the map).
        const FootprintVerdictTable *verdictTable() const
        {
            return verdicts_.get();
        }

    private:
        /// The body's centre (m) and the unit vector along its long axis.
        struct BodyFrame
        {
            double x, y, ux, uy;
        };

        bool inBounds(double x, double y) const;
        bool bodyCollides(double x, double y, double theta) const;
        /// The distance grid's verdict on the body at (x, y, theta) from the discs around and inside its centre
        /// alone: most states of a roomy world end here, before any trigonometry.
        ObstacleDistanceGrid::Verdict screenCentre(double x, double y) const;
        /// The halves of the body's pieces that the distance grid cannot clear: the body is cut into kPieces equal
        /// pieces along its long axis, each covered by a disc of coverRadius_ and, where that disc is not clear,
        /// halved across the axis, each half covered by a disc of halfRadius_. Bit 2 k + s stands for half s of
        /// piece k (s = 0 on the right of the long axis); 0 means the whole body is clear.
        unsigned unclearedHalves(const BodyFrame &body) const;
        /// Whether one of the two inscribed discs at the ends of the long axis certainly meets an obstacle.
        bool inscribedDiscCollides(const BodyFrame &body) const;
        /// The exact test of the halves in `halves` (bits as unclearedHalves()) against the grid's blocked cells.
        bool halvesTouchBlocked(const BodyFrame &body, unsigned halves) const;

        World world_;
        Footprint footprint_;
        double innerRadius_, outerRadius_;
        /// Along the body's long axis (the heading when length >= width): piece k's centre lies pieceCentres_[k]
        /// from the body's centre, its halves' centres halfWidth_ / 2 to either side; the inscribed discs of
        /// innerRadius_ lie +-innerOffset_ from the centre.
        static constexpr int kPieces = 4;
        double pieceCentres_[kPieces];
        double pieceLength_, halfWidth_, coverRadius_, halfRadius_, innerOffset_;
        double axisTurn_;  ///< angle from the heading to the long axis (0 or pi / 2)
        FclWorldCollision fcl_;
        std::optional<ObstacleDistanceGrid> grid_;
        /// On a map, the verdict of nearly every pose; the rest (Exact) go through the screens to the exact test.
        std::unique_ptr<const FootprintVerdictTable> verdicts_;
        struct Counters
        {
            RelaxedCounter calls, outOfBounds, gridFree, gridCollision, fclCalls;
        };
        mutable Counters counters_;
    };
}  // namespace ompl_dirt
