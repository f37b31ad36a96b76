#pragma once

#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <vector>

namespace ompl_dirt
{
    /// True when every real of `state` (at `locations`, the space's getValueLocations()) is finite and the state is
    /// within the space's bounds: what a planner checks before a metric, a heuristic or a goal test sees a
    /// propagated state (a space's distance may assert on it, SO(2)'s does).
    inline bool finiteAndInBounds(const ompl::base::SpaceInformation &si,
                                  const std::vector<ompl::base::StateSpace::ValueLocation> &locations,
                                  const ompl::base::State *state)
    {
        const ompl::base::StateSpace &space = *si.getStateSpace();
        for (const ompl::base::StateSpace::ValueLocation &location : locations)
            if (!std::isfinite(*space.getValueAddressAtLocation(state, location)))
                return false;
        return si.satisfiesBounds(state);
    }
}  // namespace ompl_dirt
