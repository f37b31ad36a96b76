#include "ompl_dirt/collision/ObstacleDistanceGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_dirt
{
    namespace
    {
        // Rounding in the distances and the offsets: keep verdicts strictly inside the exact decision boundary.
        constexpr double kMargin = 1e-4;

        /// Grid points along a side of `extent` metres (one more than the cells: points lie on cell corners).
        double pointsAlong(double extent, double resolution)
        {
            return std::ceil(extent / resolution) + 1;
        }

        /// The index of the grid point nearest to v, clamped to [0, count - 1] in double (NaN gives 0); a product by
        /// 1 / spacing and a truncation, no libm call. Which point it picks does not matter for the verdicts, which
        /// add the offset to it.
        int nearestIndex(double v, double origin, double perPoint, int count)
        {
            const double index = (v - origin) * perPoint + 0.5;
            if (!(index >= 1.0))
                return 0;
            return static_cast<int>(std::min(index, static_cast<double>(count - 1)));
        }

        /// Where the points lie: on the corners of `resolution` cells from the world's lower-left corner, or, in a
        /// world with an occupancy grid, on the centres of its cells.
        struct Layout
        {
            double x0, y0, resolution, nx, ny;

            static Layout of(const World &world, double resolution)
            {
                if (world.grid)
                {
                    const OccupancyGrid &grid = *world.grid;
                    const double r = grid.resolution();
                    return {grid.origin().x + 0.5 * r, grid.origin().y + 0.5 * r, r, double(grid.width()),
                            double(grid.height())};
                }
                return {world.xMin, world.yMin, resolution, pointsAlong(world.width(), resolution),
                        pointsAlong(world.height(), resolution)};
            }
        };

        /// `box` in the frame of the points: the map's, turned from the world's when the map is.
        OrientedBox inLayoutFrame(const World &world, const OrientedBox &box)
        {
            if (!world.grid || !world.grid->turned())
                return box;
            return {world.grid->toMapFrame(box.centre), box.sizeX, box.sizeY, box.yaw - world.grid->yaw()};
        }

        /// Grid points from `low` to `high` (m), clipped to the `count` points from `origin`, as the constructor
        /// loops over them.
        double pointsBetween(double low, double high, double origin, double resolution, int count)
        {
            const int first = clampedCellIndex(low, origin, resolution, count);
            return clampedCellIndex(high, origin, resolution, count) - first + 1.0;
        }
    }  // namespace

    ObstacleDistanceGrid::Cost ObstacleDistanceGrid::construction(const World &world, double resolution, double cap)
    {
        Cost cost;
        const Layout layout = Layout::of(world, resolution);
        cost.cells = layout.nx * layout.ny;
        // NaN (an empty or non-finite world) is not affordable either.
        if (!(cost.cells <= kMaxCells))
        {
            cost.cells = std::numeric_limits<double>::infinity();
            return cost;
        }
        const double r = layout.resolution;
        for (const OrientedBox &box : world.obstacles)
        {
            const AxisAlignedBounds b = inLayoutFrame(world, box).boundingBox();
            cost.obstacleCellVisits +=
                pointsBetween(b.xMin - cap, b.xMax + cap + r, layout.x0, r, static_cast<int>(layout.nx)) *
                pointsBetween(b.yMin - cap, b.yMax + cap + r, layout.y0, r, static_cast<int>(layout.ny));
        }
        if (world.grid)
            cost.obstacleCellVisits += cost.cells;  // the distance transform, a few passes over the cells
        return cost;
    }

    ObstacleDistanceGrid::ObstacleDistanceGrid(const World &world, double resolution, double cap) : cap_(cap)
    {
        if (!(resolution > 0) || !(cap > 0))
            throw std::invalid_argument("ObstacleDistanceGrid: resolution and cap must be positive");
        if (!construction(world, resolution, cap).affordable())
            throw std::invalid_argument("ObstacleDistanceGrid: the grid of this world would be too large");
        const Layout layout = Layout::of(world, resolution);
        quantum_ = cap / kCapLevel;
        xMin_ = layout.x0;
        yMin_ = layout.y0;
        resolution_ = layout.resolution;
        perPoint_ = 1.0 / resolution_;
        nx_ = static_cast<int>(layout.nx);
        ny_ = static_cast<int>(layout.ny);
        std::vector<double> distances(static_cast<std::size_t>(nx_) * ny_, cap);
        if (world.grid)
        {
            // The points are the cell centres, so the transform's values are the distances at the points.
            slack_ = resolution_ * std::sqrt(0.5);
            const std::vector<float> centres = world.grid->blockedCentreDistances();
            for (std::size_t c = 0; c < distances.size(); ++c)
                distances[c] = std::clamp(centres[c] - slack_, 0.0, cap);
        }
        if (world.grid && world.grid->turned())
            turnedMap_ = world.grid;
        for (const OrientedBox &worldBox : world.obstacles)
        {
            // Grid points lie on cell corners here, so the upper indices round up.
            const OrientedBox box = inLayoutFrame(world, worldBox);
            const AxisAlignedBounds b = box.boundingBox();
            const int i0 = clampedCellIndex(b.xMin - cap, xMin_, resolution_, nx_);
            const int i1 = clampedCellIndex(b.xMax + cap + resolution_, xMin_, resolution_, nx_);
            const int j0 = clampedCellIndex(b.yMin - cap, yMin_, resolution_, ny_);
            const int j1 = clampedCellIndex(b.yMax + cap + resolution_, yMin_, resolution_, ny_);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                {
                    double &d = distances[static_cast<std::size_t>(j) * nx_ + i];
                    d = std::min(d, box.distanceTo({xMin_ + i * resolution_, yMin_ + j * resolution_}));
                }
        }
        levels_.resize(distances.size());
        for (std::size_t c = 0; c < distances.size(); ++c)
            levels_[c] = static_cast<std::uint8_t>(
                std::clamp(std::floor(distances[c] / quantum_), 0.0, static_cast<double>(kCapLevel)));
    }

    double ObstacleDistanceGrid::distanceNear(double x, double y) const
    {
        toLayoutFrame(x, y);
        const int i = nearestIndex(x, xMin_, perPoint_, nx_), j = nearestIndex(y, yMin_, perPoint_, ny_);
        return levels_[static_cast<std::size_t>(j) * nx_ + i] * quantum_;
    }

    ObstacleDistanceGrid::Verdict ObstacleDistanceGrid::classify(double x, double y, double innerRadius,
                                                                 double outerRadius) const
    {
        toLayoutFrame(x, y);
        const int i = nearestIndex(x, xMin_, perPoint_, nx_), j = nearestIndex(y, yMin_, perPoint_, ny_);
        const int level = levels_[static_cast<std::size_t>(j) * nx_ + i];
        const double dx = x - (xMin_ + i * resolution_), dy = y - (yMin_ + j * resolution_);
        const double squaredOffset = dx * dx + dy * dy;
        // The distance at (x, y) lies within the offset of the point's, which lies in
        // [level quantum, (level + 1) quantum + slack]. Each verdict compares the offset with the room it leaves,
        // squared (no square root); a level at the cap only bounds the distance from below.
        const double roomToFree = level * quantum_ - outerRadius - kMargin;
        if (roomToFree > 0 && squaredOffset < roomToFree * roomToFree)
            return Verdict::Free;
        const double roomToCollide = innerRadius - kMargin - (level + 1) * quantum_ - slack_;
        if (level < kCapLevel && roomToCollide > 0 && squaredOffset < roomToCollide * roomToCollide)
            return Verdict::Collision;
        return Verdict::Unknown;
    }
}  // namespace ompl_dirt
