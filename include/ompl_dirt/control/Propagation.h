#pragma once

#include <ompl/base/State.h>
#include <ompl/control/Control.h>
#include <ompl/control/SpaceInformation.h>

namespace ompl_dirt
{
    /// SpaceInformation::propagateWhileValid without its per-call state allocation: propagates `steps` steps of
    /// the propagation step from `from`, stopping at the first invalid state, and leaves the last valid state in
    /// `result` (`from` itself when the first step is invalid). `scratch` is caller-owned work space. The states
    /// are exactly those SpaceInformation::propagate computes. Returns the number of valid steps.
    unsigned int propagateWhileValid(const ompl::control::SpaceInformation &si, const ompl::base::State *from,
                                     const ompl::control::Control *control, unsigned int steps,
                                     ompl::base::State *result, ompl::base::State *scratch);

    /// propagateWhileValid() that keeps every state: states[k] becomes the state after k + 1 steps from `from`
    /// (`states` holds at least `steps` caller-owned states), up to and including the first invalid one. The states
    /// and the validity checks are those of propagateWhileValid(). Returns the number of valid steps.
    unsigned int rollOutWhileValid(const ompl::control::SpaceInformation &si, const ompl::base::State *from,
                                   const ompl::control::Control *control, unsigned int steps,
                                   ompl::base::State *const *states);
}  // namespace ompl_dirt
