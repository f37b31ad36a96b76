#pragma once

#include "ompl_dirt/world/Geometry.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace ompl_dirt
{
    /// What a map says of one cell. The numbers are the values of the cell arrays that gridWorld() takes.
    enum class CellState : std::uint8_t
    {
        Free = 0,
        Occupied = 1,
        Unknown = 2
    };

    /// How a map's cells become obstacles (loadOccupancyMap(), loadWorld()).
    struct OccupancyMapOptions
    {
        /// Unknown cells (between the thresholds, or transparent in scale mode) are free; by default they are
        /// blocked, since nobody has seen that the vehicle fits there.
        bool unknownIsFree = false;
    };

    /**
       A map of square cells, as a mapping run gives it. Cell (i, j), column i = 0 .. width - 1 along the map's x
       axis and row j = 0 .. height - 1 along its y axis, is the closed square [x0 + i r, x0 + (i + 1) r] x
       [y0 + j r, y0 + (j + 1) r] of the map's frame, where (x0, y0) is the origin (the lower-left corner of cell
       (0, 0)) and r the resolution. Row 0 is the lowest (the order of a ROS OccupancyGrid message; an image's row 0
       is its top, and the map loader flips it). The map's frame is the world's turned by yaw() about the origin,
       as a ROS map's origin pose places it: a world point p lies at origin + R(-yaw) (p - origin) in the map's
       frame (toMapFrame()). Every method taking world points makes that turn itself.

       A cell is blocked, an obstacle to planning, when it is occupied, or unknown and unknownIsFree() is false.
       Space outside the grid is no obstacle: the world's bounds keep the vehicle's centre on the grid (for a turned
       map, World::inBounds() asks onGrid() too).

       A plain value: copies share the immutable cells, so a copy costs a reference count. Thread-safe to read.
    */
    class OccupancyGrid
    {
    public:
        /// The most cells a grid may have (16.8 million, 4096 x 4096): what is built over a grid (distance grid,
        /// wavefront, raster) stays within a few hundred megabytes.
        static constexpr std::size_t kMaxCells = std::size_t{1} << 24;

        /// @param width, height cells along x and y, each >= 1, width x height <= kMaxCells
        /// @param resolution side of a cell (m), finite and > 0
        /// @param origin the lower-left corner of cell (0, 0) (m), finite
        /// @param cells width x height states, row-major from the lowest row: index j * width + i is cell (i, j)
        /// @param unknownIsFree whether unknown cells are free (else they are blocked)
        /// @param yaw the turn of the map's frame from the world's about the origin (rad), finite
        /// Throws std::invalid_argument for any other argument.
        OccupancyGrid(int width, int height, double resolution, const Point2 &origin, std::vector<CellState> cells,
                      bool unknownIsFree = false, double yaw = 0.0);

        int width() const
        {
            return width_;
        }
        int height() const
        {
            return height_;
        }
        double resolution() const
        {
            return resolution_;
        }
        const Point2 &origin() const
        {
            return origin_;
        }
        bool unknownIsFree() const
        {
            return unknownIsFree_;
        }
        /// The turn of the map's frame from the world's (rad), and whether it is other than 0.
        double yaw() const
        {
            return yaw_;
        }
        bool turned() const
        {
            return yaw_ != 0.0;
        }
        /// The rectangle the cells cover in the map's frame (m).
        AxisAlignedBounds frameExtent() const
        {
            return {origin_.x, origin_.y, origin_.x + width_ * resolution_, origin_.y + height_ * resolution_};
        }
        /// The smallest world rectangle holding the cells (m): frameExtent() unless the map is turned.
        AxisAlignedBounds extent() const;
        /// The world point p in the map's frame, and back.
        Point2 toMapFrame(const Point2 &p) const
        {
            if (!turned())
                return p;
            const double dx = p.x - origin_.x, dy = p.y - origin_.y;
            return {origin_.x + cos_ * dx + sin_ * dy, origin_.y - sin_ * dx + cos_ * dy};
        }
        Point2 toWorld(const Point2 &q) const
        {
            if (!turned())
                return q;
            const double dx = q.x - origin_.x, dy = q.y - origin_.y;
            return {origin_.x + cos_ * dx - sin_ * dy, origin_.y + sin_ * dx + cos_ * dy};
        }
        /// The world position of cell (i, j)'s centre.
        Point2 cellCentre(int i, int j) const
        {
            return toWorld({origin_.x + (i + 0.5) * resolution_, origin_.y + (j + 0.5) * resolution_});
        }
        /// Whether the world point p lies on the closed rectangle of the cells.
        bool onGrid(const Point2 &p) const;

        /// The state of cell (i, j), which must be on the grid.
        CellState state(int i, int j) const
        {
            return data_->states[index(i, j)];
        }
        bool blocked(int i, int j) const
        {
            return isBlocked(state(i, j));
        }
        /// Cells in `state`, and blocked cells.
        std::size_t count(CellState state) const;
        std::size_t blockedCount() const
        {
            return data_->blockedCount;
        }

        /// Whether the world point p lies in a blocked cell (a point on the edge between two cells counts in the upper or
        /// right one). False off the grid and for NaN.
        bool blockedAt(const Point2 &p) const;

        /// Whether the closed rectangle `box` touches or overlaps a blocked cell's closed square: exact, by the
        /// x-interval the rectangle covers in each row of cells it spans, looked up in a bit per cell (a 600 x 300
        /// map's bits take 24 kB, so they stay in cache). `box` must be finite.
        bool touchesBlocked(const OrientedBox &box) const;
        /// The same for the rectangle whose corners go round it in `corners` (either way round), for a caller that
        /// has them without the trigonometry of OrientedBox::corners().
        bool rectangleTouchesBlocked(const std::array<Point2, 4> &corners) const;

        /// The Euclidean distance (m) from each cell's centre to the centre of the nearest blocked cell, row-major
        /// like the cells (0 in a blocked cell, +infinity everywhere when no cell is blocked): an exact distance
        /// transform, linear in the cells. The distance from a point to the blocked squares lies between this
        /// value at the point's cell less r / sqrt(2) less the point's offset from the centre, and this value
        /// plus the offset.
        std::vector<float> blockedCentreDistances() const;

    private:
        struct Data
        {
            std::vector<CellState> states;
            /// A bit per cell, set when blocked: row j's columns from bit 0 of word j * wordsPerRow on.
            std::vector<std::uint64_t> blockedBits;
            std::size_t wordsPerRow = 0;
            std::size_t blockedCount = 0;
        };

        std::size_t index(int i, int j) const
        {
            return static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i);
        }
        bool isBlocked(CellState s) const
        {
            return s == CellState::Occupied || (s == CellState::Unknown && !unknownIsFree_);
        }
        bool anyBlockedInRow(int j, int i0, int i1) const;

        /// touchesBlocked() on corners in the map's frame.
        bool frameRectangleTouchesBlocked(const std::array<Point2, 4> &corners) const;

        int width_, height_;
        double resolution_;
        Point2 origin_;
        bool unknownIsFree_;
        double yaw_, cos_, sin_;
        std::shared_ptr<const Data> data_;
    };
}  // namespace ompl_dirt
