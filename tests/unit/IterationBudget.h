#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <memory>

namespace ompl_dirt::test
{
    /// Stops after n evaluations of the condition: an iteration budget for planners that evaluate it once per
    /// iteration (SST, DurationSST, DIRT), so tests do not depend on the machine's speed.
    inline ompl::base::PlannerTerminationCondition iterationBudget(unsigned int n)
    {
        auto count = std::make_shared<unsigned int>(0);
        return ompl::base::PlannerTerminationCondition([count, n] { return ++*count > n; });
    }
}  // namespace ompl_dirt::test
