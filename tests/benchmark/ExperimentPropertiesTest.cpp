#include "experiment/ExperimentProperties.h"

#include <gtest/gtest.h>

namespace P = ompl_dirt::properties;

// What OMPL 1.5.2's ompl_benchmark_statistics makes of an experiment property: ''.join(words) with '-' as '_'.
TEST(ExperimentPropertiesTest, BecomeWordsRunTogether)
{
    EXPECT_EQ(P::kIterationBudget.name(), "iteration budget");
    EXPECT_STREQ(P::kIterationBudget.typeName(), "INTEGER");
    EXPECT_EQ(P::kIterationBudget.logName(), "iteration budget INTEGER");
    EXPECT_EQ(P::kIterationBudget.column(), "iterationbudget");
    EXPECT_EQ(P::kWallTimeBudget.column(), "walltimebudget");
    EXPECT_EQ(P::kPlannerParameters.logName(), "planner parameters TEXT");
    EXPECT_EQ(ompl_dirt::ExperimentProperty("a-b c", ompl_dirt::PropertyType::Real).column(), "a_bc");
}
