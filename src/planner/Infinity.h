#pragma once

// Private to src/planner: what DIRT and DurationSST start their bests and closest distances with.

#include <limits>

namespace ompl_dirt
{
    /// The cost, and the goal distance, of what no path reaches yet.
    inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace ompl_dirt
