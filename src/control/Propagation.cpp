#include "ompl_dirt/control/Propagation.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    unsigned int propagateWhileValid(const oc::SpaceInformation &si, const ob::State *from, const oc::Control *control,
                                     unsigned int steps, ob::State *result, ob::State *scratch)
    {
        const oc::StatePropagatorPtr &propagator = si.getStatePropagator();
        const double dt = si.getPropagationStepSize();
        unsigned int valid = 0;
        if (steps > 0)
            propagator->propagate(from, control, dt, scratch);
        while (valid < steps && si.isValid(scratch))
        {
            si.copyState(result, scratch);
            if (++valid < steps)
                propagator->propagate(result, control, dt, scratch);
        }
        if (valid == 0)
            si.copyState(result, from);
        return valid;
    }

    unsigned int rollOutWhileValid(const oc::SpaceInformation &si, const ob::State *from, const oc::Control *control,
                                   unsigned int steps, ob::State *const *states)
    {
        const oc::StatePropagatorPtr &propagator = si.getStatePropagator();
        const double dt = si.getPropagationStepSize();
        const ob::State *previous = from;
        for (unsigned int k = 0; k < steps; ++k)
        {
            propagator->propagate(previous, control, dt, states[k]);
            if (!si.isValid(states[k]))
                return k;
            previous = states[k];
        }
        return steps;
    }
}  // namespace ompl_dirt
