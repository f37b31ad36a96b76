#include "ompl_dirt/world/Geometry.h"

#include <algorithm>
#include <cmath>

namespace ompl_dirt
{
    double distance(const Point2 &a, const Point2 &b)
    {
        return std::hypot(a.x - b.x, a.y - b.y);
    }

    namespace
    {
        /// p expressed in the box frame.
        Point2 toLocal(const OrientedBox &box, const Point2 &p)
        {
            const double c = std::cos(box.yaw), s = std::sin(box.yaw);
            const double dx = p.x - box.centre.x, dy = p.y - box.centre.y;
            return {c * dx + s * dy, -s * dx + c * dy};
        }

        /// Projection interval of the box on a unit axis.
        void project(const std::array<Point2, 4> &corners, double ax, double ay, double &lo, double &hi)
        {
            lo = hi = corners[0].x * ax + corners[0].y * ay;
            for (int i = 1; i < 4; ++i)
            {
                const double v = corners[i].x * ax + corners[i].y * ay;
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
    }  // namespace

    std::array<Point2, 4> OrientedBox::corners() const
    {
        const double c = std::cos(yaw), s = std::sin(yaw);
        const double hx = 0.5 * sizeX, hy = 0.5 * sizeY;
        std::array<Point2, 4> out;
        const double signs[4][2] = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
        for (int i = 0; i < 4; ++i)
        {
            const double lx = signs[i][0] * hx, ly = signs[i][1] * hy;
            out[i] = {centre.x + c * lx - s * ly, centre.y + s * lx + c * ly};
        }
        return out;
    }

    AxisAlignedBounds OrientedBox::boundingBox() const
    {
        AxisAlignedBounds b{centre.x, centre.y, centre.x, centre.y};
        for (const Point2 &c : corners())
        {
            b.xMin = std::min(b.xMin, c.x);
            b.xMax = std::max(b.xMax, c.x);
            b.yMin = std::min(b.yMin, c.y);
            b.yMax = std::max(b.yMax, c.y);
        }
        return b;
    }

    double OrientedBox::distanceTo(const Point2 &p) const
    {
        const Point2 local = toLocal(*this, p);
        const double dx = std::max(std::abs(local.x) - 0.5 * sizeX, 0.0);
        const double dy = std::max(std::abs(local.y) - 0.5 * sizeY, 0.0);
        return std::hypot(dx, dy);
    }

    bool OrientedBox::contains(const Point2 &p) const
    {
        const Point2 local = toLocal(*this, p);
        return std::abs(local.x) <= 0.5 * sizeX && std::abs(local.y) <= 0.5 * sizeY;
    }

    bool OrientedBox::intersects(const OrientedBox &other) const
    {
        const auto a = corners(), b = other.corners();
        for (const double angle : {yaw, yaw + M_PI_2, other.yaw, other.yaw + M_PI_2})
        {
            const double ax = std::cos(angle), ay = std::sin(angle);
            double aLo, aHi, bLo, bHi;
            project(a, ax, ay, aLo, aHi);
            project(b, ax, ay, bLo, bHi);
            if (aHi < bLo || bHi < aLo)
                return false;
        }
        return true;
    }
}  // namespace ompl_dirt
