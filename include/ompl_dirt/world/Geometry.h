#pragma once

#include <array>

namespace ompl_dirt
{
    struct Point2
    {
        double x = 0, y = 0;
    };

    /// A rectangle in the plane: centre, full extents along its own axes, and yaw (rad).
    struct OrientedBox
    {
        Point2 centre;
        double sizeX = 0, sizeY = 0;
        double yaw = 0;

        std::array<Point2, 4> corners() const;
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
}  // namespace ompl_dirt
