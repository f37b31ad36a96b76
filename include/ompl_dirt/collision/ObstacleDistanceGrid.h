#pragma once

#include "ompl_dirt/world/World.h"

#include <vector>

namespace ompl_dirt
{
    /// Distances from a regular grid of points to the nearest obstacle, clipped at a cap.
    /// Immutable after construction; safe to share between threads.
    ///
    /// It answers "is a body that contains a disc of radius r_in and fits in a disc of radius r_out,
    /// centred at p, certainly free or certainly in collision?" using the 1-Lipschitz bound
    /// |d(p) - d(c)| <= |p - c| for the nearest grid point c.
    class ObstacleDistanceGrid
    {
    public:
        enum class Verdict
        {
            Free,
            Collision,
            Unknown
        };

        /// @param resolution grid spacing (m)
        /// @param cap distances beyond cap are stored as cap (m); must exceed the outer radius + resolution
        ObstacleDistanceGrid(const World &world, double resolution, double cap);

        /// Distance (m) from grid point nearest to p to the nearest obstacle, clipped at cap.
        double distanceNear(double x, double y) const;

        Verdict classify(double x, double y, double innerRadius, double outerRadius) const;

        double resolution() const
        {
            return resolution_;
        }

    private:
        double xMin_, yMin_, resolution_, cap_;
        int nx_, ny_;
        std::vector<float> distances_;
    };
}  // namespace ompl_dirt
