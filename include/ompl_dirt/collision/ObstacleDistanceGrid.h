#pragma once

#include "ompl_dirt/world/World.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_dirt
{
    /// Distances from a regular grid of points to the nearest obstacle, clipped at a cap.
    /// Immutable after construction; safe to share between threads.
    ///
    /// It answers "is a body that contains a disc of radius r_in and fits in a disc of radius r_out,
    /// centred at p, certainly free or certainly in collision?" using the 1-Lipschitz bound
    /// |d(p) - d(c)| <= |p - c| for the nearest grid point c.
    ///
    /// In a world with an occupancy grid the points are the map's cell centres, spaced by the map's resolution
    /// (the `resolution` argument is not used) in the map's frame (turned with it), and the blocked cells count as
    /// obstacles: their distance comes from
    /// the grid's distance transform between cell centres, which bounds the distance to the blocked squares within
    /// r / sqrt(2) (slack()). The stored value is the lower bound, and slack() is added for the upper one.
    class ObstacleDistanceGrid
    {
    public:
        enum class Verdict
        {
            Free,
            Collision,
            Unknown
        };

        /// A grid that construction() finds larger than this is not built: its memory (4 bytes a cell) and time
        /// would be out of all proportion to a pre-check (a 1000 m world at 0.1 m has 10^8 cells).
        static constexpr double kMaxCells = 1 << 24;
        /// The same for the cells the obstacles' bounding boxes visit, summed over the boxes (about 1 s).
        static constexpr double kMaxObstacleCellVisits = 1 << 26;

        /// What building the grid of `world` would take, counted without building it (in doubles: no overflow).
        struct Cost
        {
            double cells = 0;                ///< grid points
            double obstacleCellVisits = 0;   ///< distance evaluations, one per box and grid point near it
            bool affordable() const
            {
                return cells <= kMaxCells && obstacleCellVisits <= kMaxObstacleCellVisits;
            }
        };
        static Cost construction(const World &world, double resolution, double cap);

        /// @param resolution grid spacing (m)
        /// @param cap distances beyond cap are stored as cap (m); must exceed the outer radius + resolution
        /// Throws std::invalid_argument for a non-positive resolution or cap, and for a grid that is not
        /// construction().affordable().
        ObstacleDistanceGrid(const World &world, double resolution, double cap);

        /// A lower bound of the distance (m) from the grid point nearest to p to the nearest obstacle, clipped at
        /// cap: within quantum() below the distance the point's lower bound gives (and for a grid, within slack()
        /// more).
        double distanceNear(double x, double y) const;

        Verdict classify(double x, double y, double innerRadius, double outerRadius) const;

        double resolution() const
        {
            return resolution_;
        }
        /// How far the true distance may exceed the stored one (m): 0 for boxes alone, half a cell's diagonal with
        /// a grid.
        double slack() const
        {
            return slack_;
        }
        /// The step of the stored distances (m): cap / kCapLevel.
        double quantum() const
        {
            return quantum_;
        }

    private:
        /// The stored level of a point at the cap or beyond: one byte a point, so that a map's points stay within
        /// a core's cache (185 kB for the depot's, four times less than as floats).
        static constexpr int kCapLevel = 255;

        /// World coordinates in the frame of the points (a turned map's).
        void toLayoutFrame(double &x, double &y) const
        {
            if (!turnedMap_)
                return;
            const Point2 q = turnedMap_->toMapFrame({x, y});
            x = q.x;
            y = q.y;
        }

        /// The world's map when it is turned: the points lie in its frame. Null otherwise.
        std::shared_ptr<const OccupancyGrid> turnedMap_;
        double xMin_, yMin_, resolution_, perPoint_, cap_, quantum_, slack_ = 0.0;
        int nx_, ny_;
        /// Per point, the largest level k with k quantum() <= the lower bound of its distance, at most kCapLevel.
        std::vector<std::uint8_t> levels_;
    };
}  // namespace ompl_dirt
