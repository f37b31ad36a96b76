#pragma once

#include "ompl_dirt/world/World.h"

#include <cstddef>
#include <vector>

namespace ompl_dirt
{
    /**
       An obstacle-aware lower bound of the planar distance from a point to a target disc: the length of the
       shortest 8-connected path between grid cells that avoids the cells whose centres lie inside an obstacle
       (the obstacles as they are, the footprint not inflated; in a world with an occupancy grid, the blocked map
       cells, on the map's own cells unless the map has more than kMaxCells), computed once by Dijkstra's algorithm
       from the cells in the disc, then scaled and shifted so that it never exceeds the length of any path of the
       vehicle's centre that keeps the body out of the obstacles (see docs/dirt.md, "Heuristics"):

           lower(p) = max(euclidean(p), D(cell of p) / kOctileStretch - kCellSlack * resolution)

       where euclidean(p) is the straight-line distance to the disc. Immutable after construction; safe to share
       between threads. Copyable (a value type holding the grid).
    */
    class WavefrontDistance
    {
    public:
        /// The largest stretch of the 8-connected grid distance over the Euclidean one, 1 / cos(22.5 deg).
        static constexpr double kOctileStretch = 1.0823922002923940;
        /// Cells of slack for the offsets of the two ends from their cell centres and the path's corners.
        static constexpr double kCellSlack = 3.0;
        /// The finest cell size (m), and the most cells the grid may have: a larger world gets coarser cells.
        static constexpr double kFinestResolution = 0.1;
        static constexpr std::size_t kMaxCells = std::size_t{1} << 20;

        /// @param world bounds and obstacles (the goal fields are not used)
        /// @param centre, radius the target disc (m)
        /// @param resolution cell size (m); 0 picks the finest of kFinestResolution and the size that keeps the grid
        ///        within kMaxCells, and in a world with a grid the map's resolution (times the smallest whole number
        ///        that keeps the grid within kMaxCells). Throws std::invalid_argument for a negative or non-finite
        ///        resolution, a radius below 0, a negative or non-finite clearance, or a centre that is not finite.
        /// @param clearance (m) the least distance every point of the paths bounded keeps from the obstacles (0:
        ///        none). The cells whose centre is nearer than that less half a cell's diagonal to an obstacle are
        ///        blocked too, so that no such path visits them: this closes gaps the vehicle cannot pass. On a map
        ///        the distance used is an upper bound, through the centre of the nearest blocked map cell.
        WavefrontDistance(const World &world, const Point2 &centre, double radius, double resolution = 0.0,
                          double clearance = 0.0);

        /// Lower bound (m) of the length of any collision-free path of the centre from (x, y) to the disc: at least
        /// the Euclidean distance; +infinity is never returned (a cell the wavefront did not reach, or a point off
        /// the grid, gets the Euclidean distance).
        double distance(double x, double y) const;

        double resolution() const
        {
            return resolution_;
        }
        std::size_t cells() const
        {
            return distances_.size();
        }
        double clearance() const
        {
            return clearance_;
        }
        /// Cells with a centre inside an obstacle (or nearer to it than the clearance), and cells the wavefront
        /// reached.
        std::size_t blockedCells() const
        {
            return blocked_;
        }
        std::size_t reachedCells() const
        {
            return reached_;
        }
        /// Wall time of the construction (s).
        double buildSeconds() const
        {
            return buildSeconds_;
        }

    private:
        /// Blocks the cells whose centre is nearer than `reach` to a box or to a blocked map cell.
        void blockNearObstacles(const World &world, double reach, std::vector<char> &blocked) const;

        double xMin_, yMin_, resolution_;
        int nx_ = 0, ny_ = 0;
        Point2 centre_;
        double radius_;
        double clearance_;
        std::vector<float> distances_;  ///< grid distance (m) per cell, row-major; +inf unreached or blocked
        std::size_t blocked_ = 0, reached_ = 0;
        double buildSeconds_ = 0.0;
    };
}  // namespace ompl_dirt
