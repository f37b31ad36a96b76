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

        /// floor(v) clamped to [lo, hi], computed in double so that huge or infinite v cannot overflow an int.
        int clampedFloor(double v, int lo, int hi)
        {
            return static_cast<int>(std::clamp(std::floor(v), static_cast<double>(lo), static_cast<double>(hi)));
        }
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
            double lx = box.centre.x, hx = lx, ly = box.centre.y, hy = ly;
            for (const Point2 &c : box.corners())
            {
                lx = std::min(lx, c.x);
                hx = std::max(hx, c.x);
                ly = std::min(ly, c.y);
                hy = std::max(hy, c.y);
            }
            const int i0 = clampedFloor((lx - cap - xMin_) / resolution, 0, nx_ - 1);
            const int i1 = clampedFloor((hx + cap - xMin_) / resolution + 1.0, 0, nx_ - 1);
            const int j0 = clampedFloor((ly - cap - yMin_) / resolution, 0, ny_ - 1);
            const int j1 = clampedFloor((hy + cap - yMin_) / resolution + 1.0, 0, ny_ - 1);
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
