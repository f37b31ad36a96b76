#pragma once

#include <ompl/base/OptimizationObjective.h>

namespace ompl_dirt
{
    /// The objective in which duration-optimising planners (DIRT, DurationSST) report their solutions
    /// (PlannerSolution::setOptimized): lower is better, costs add up. A duration belongs to the controls, not the
    /// states, so the state and motion costs are 0 here; the planners compute durations themselves.
    class ControlDurationObjective : public ompl::base::OptimizationObjective
    {
    public:
        explicit ControlDurationObjective(const ompl::base::SpaceInformationPtr &si)
            : ompl::base::OptimizationObjective(si)
        {
            description_ = "Control duration";
        }
        ompl::base::Cost stateCost(const ompl::base::State *) const override
        {
            return identityCost();
        }
        ompl::base::Cost motionCost(const ompl::base::State *, const ompl::base::State *) const override
        {
            return identityCost();
        }
    };
}  // namespace ompl_dirt
