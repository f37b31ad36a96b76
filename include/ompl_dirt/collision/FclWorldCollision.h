#pragma once

#include "ompl_dirt/world/World.h"

#include <memory>

namespace ompl_dirt
{
    /// Exact body-versus-obstacles test with FCL: the world's boxes in a dynamic AABB tree broad phase,
    /// the vehicle body as an FCL box. Immutable after construction: threads may share it.
    /// Move-only.
    class FclWorldCollision
    {
    public:
        FclWorldCollision(const World &world, const Footprint &footprint);
        ~FclWorldCollision();
        FclWorldCollision(FclWorldCollision &&) noexcept;
        FclWorldCollision &operator=(FclWorldCollision &&) noexcept;

        /// True if the body at pose (x, y, theta) touches or overlaps an obstacle.
        bool bodyCollides(double x, double y, double theta) const;

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };
}  // namespace ompl_dirt
