#include "ompl_dirt/collision/ObstacleDistanceGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ompl_dirt
{
    namespace
    {
        // Float storage and rounding: keep verdicts strictly inside the exact decision boundary.
        constexpr double kMargin = 1e-4;

        /// Grid points along a side of `extent` metres (one more than the cells: points lie on cell corners).
        double pointsAlong(double extent, double resolution)
        {
            return std::ceil(extent / resolution) + 1;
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
        const double nx = pointsAlong(world.width(), resolution), ny = pointsAlong(world.height(), resolution);
        cost.cells = nx * ny;
        // NaN (an empty or non-finite world) is not affordable either.
        if (!(cost.cells <= kMaxCells))
        {
            cost.cells = std::numeric_limits<double>::infinity();
            return cost;
        }
        for (const OrientedBox &box : world.obstacles)
        {
            const AxisAlignedBounds b = box.boundingBox();
            cost.obstacleCellVisits +=
                pointsBetween(b.xMin - cap, b.xMax + cap + resolution, world.xMin, resolution, static_cast<int>(nx)) *
                pointsBetween(b.yMin - cap, b.yMax + cap + resolution, world.yMin, resolution, static_cast<int>(ny));
        }
        return cost;
    }

    ObstacleDistanceGrid::ObstacleDistanceGrid(const World &world, double resolution, double cap)
      : xMin_(world.xMin), yMin_(world.yMin), resolution_(resolution), cap_(cap)
    {
        if (!(resolution > 0) || !(cap > 0))
            throw std::invalid_argument("ObstacleDistanceGrid: resolution and cap must be positive");
        if (!construction(world, resolution, cap).affordable())
            throw std::invalid_argument("ObstacleDistanceGrid: the grid of this world would be too large");
        nx_ = static_cast<int>(pointsAlong(world.width(), resolution));
        ny_ = static_cast<int>(pointsAlong(world.height(), resolution));
        distances_.assign(static_cast<std::size_t>(nx_) * ny_, static_cast<float>(cap));
        for (const OrientedBox &box : world.obstacles)
        {
            // Grid points lie on cell corners here, so the upper indices round up.
            const AxisAlignedBounds b = box.boundingBox();
            const int i0 = clampedCellIndex(b.xMin - cap, xMin_, resolution, nx_);
            const int i1 = clampedCellIndex(b.xMax + cap + resolution, xMin_, resolution, nx_);
            const int j0 = clampedCellIndex(b.yMin - cap, yMin_, resolution, ny_);
            const int j1 = clampedCellIndex(b.yMax + cap + resolution, yMin_, resolution, ny_);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                {
                    float &cell = distances_[static_cast<std::size_t>(j) * nx_ + i];
                    const double d = box.distanceTo({xMin_ + i * resolution, yMin_ + j * resolution});
                    cell = std::min(cell, static_cast<float>(std::min(d, cap)));
                }
        }
    }

    double ObstacleDistanceGrid::distanceNear(double x, double y) const
    {
        const int i = std::clamp(static_cast<int>(std::lround((x - xMin_) / resolution_)), 0, nx_ - 1);
        const int j = std::clamp(static_cast<int>(std::lround((y - yMin_) / resolution_)), 0, ny_ - 1);
        return distances_[static_cast<std::size_t>(j) * nx_ + i];
    }

    ObstacleDistanceGrid::Verdict ObstacleDistanceGrid::classify(double x, double y, double innerRadius,
                                                                 double outerRadius) const
    {
        const int i = std::clamp(static_cast<int>(std::lround((x - xMin_) / resolution_)), 0, nx_ - 1);
        const int j = std::clamp(static_cast<int>(std::lround((y - yMin_) / resolution_)), 0, ny_ - 1);
        const double d = distances_[static_cast<std::size_t>(j) * nx_ + i];
        const double offset = std::hypot(x - (xMin_ + i * resolution_), y - (yMin_ + j * resolution_));
        // A value at the cap only bounds the distance from below.
        if (d - offset > outerRadius + kMargin)
            return Verdict::Free;
        if (d < cap_ && d + offset < innerRadius - kMargin)
            return Verdict::Collision;
        return Verdict::Unknown;
    }
}  // namespace ompl_dirt
