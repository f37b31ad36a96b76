#pragma once

#include <ompl/base/State.h>

#include <functional>

namespace ompl_dirt
{
    /// Estimated remaining cost (s) from a state; must be admissible for DIRT's branch and bound.
    using HeuristicFn = std::function<double(const ompl::base::State *)>;
}  // namespace ompl_dirt
