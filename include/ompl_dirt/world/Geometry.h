#pragma once

#include <algorithm>
#include <array>
#include <cmath>

namespace ompl_dirt
{
    struct Point2
    {
        double x = 0, y = 0;
    };

    /// An axis-aligned rectangle [xMin, xMax] x [yMin, yMax].
    struct AxisAlignedBounds
    {
        double xMin, yMin, xMax, yMax;
    };

    /// A rectangle in the plane: centre, full extents along its own axes, and yaw (rad).
    struct OrientedBox
    {
        Point2 centre;
        double sizeX = 0, sizeY = 0;
        double yaw = 0;

        std::array<Point2, 4> corners() const;
        /// The smallest axis-aligned rectangle holding the box.
        AxisAlignedBounds boundingBox() const;
        double area() const
        {
            return sizeX * sizeY;
        }
        /// Euclidean distance from p to the box (0 inside).
        double distanceTo(const Point2 &p) const;
        bool contains(const Point2 &p) const;
        /// Closed-set intersection test (separating axis theorem); touching counts.
        bool intersects(const OrientedBox &other) const;
    };

    double distance(const Point2 &a, const Point2 &b);

    /// Cell index of coordinate v on a grid starting at `origin` with cells of `cell`, clamped to [0, count - 1]
    /// in double first, so that huge or infinite v cannot overflow the int conversion.
    inline int clampedCellIndex(double v, double origin, double cell, int count)
    {
        const double index = std::floor((v - origin) / cell);
        return static_cast<int>(std::clamp(index, 0.0, static_cast<double>(count - 1)));
    }

    /// Calls visit(i, j) for every cell (i, j) of the grid with corner (x0, y0), cells of `cell` and nx x ny
    /// cells whose centre (x0 + (i + 0.5) cell, y0 + (j + 0.5) cell) lies inside `box`.
    template <typename Visit>
    void forEachCellCentreInside(const OrientedBox &box, double x0, double y0, double cell, int nx, int ny,
                                 Visit &&visit)
    {
        const AxisAlignedBounds b = box.boundingBox();
        const int i0 = clampedCellIndex(b.xMin, x0, cell, nx), i1 = clampedCellIndex(b.xMax, x0, cell, nx);
        const int j0 = clampedCellIndex(b.yMin, y0, cell, ny), j1 = clampedCellIndex(b.yMax, y0, cell, ny);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                if (box.contains({x0 + (i + 0.5) * cell, y0 + (j + 0.5) * cell}))
                    visit(i, j);
    }
}  // namespace ompl_dirt
