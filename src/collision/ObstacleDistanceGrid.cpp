#include "ompl_dirt/collision/ObstacleDistanceGrid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ompl_dirt
{
    namespace
    {
        // Float storage and rounding: keep verdicts strictly inside the exact decision boundary.
        constexpr double kMargin = 1e-4;
    }

    ObstacleDistanceGrid::ObstacleDistanceGrid(const World &world, double resolution, double cap)
      : xMin_(world.xMin), yMin_(world.yMin), resolution_(resolution), cap_(cap)
    {
        if (!(resolution > 0) || !(cap > 0))
            throw std::invalid_argument("ObstacleDistanceGrid: resolution and cap must be positive");
        nx_ = static_cast<int>(std::ceil(world.width() / resolution)) + 1;
        ny_ = static_cast<int>(std::ceil(world.height() / resolution)) + 1;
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
