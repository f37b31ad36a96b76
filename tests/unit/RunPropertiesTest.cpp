#include "ompl_dirt/planner/RunProperties.h"

#include <gtest/gtest.h>

#include <string>

namespace P = ompl_dirt::properties;

// The log names are what ompl::tools::Benchmark writes, the columns what OMPL 1.5.2's ompl_benchmark_statistics
// makes of them: run and progress properties '_'.join(words).
TEST(RunPropertiesTest, RunPropertiesBecomeWordsJoinedByUnderscores)
{
    EXPECT_EQ(P::kFirstSolutionIterations.logName(), "first solution iterations INTEGER");
    EXPECT_EQ(P::kFirstSolutionIterations.column(), "first_solution_iterations");
    EXPECT_EQ(P::kBestCost.logName(), "best cost REAL");
    EXPECT_EQ(P::kBestCost.column(), "best_cost");
    EXPECT_EQ(P::kSolved.logName(), "solved BOOLEAN");
    EXPECT_EQ(P::kSolved.column(), "solved");
    EXPECT_EQ(P::kInformedEdges.branchAndBound.logName(), "informed edges branch and bound INTEGER");
    EXPECT_EQ(P::kRandomEdges.accepted.column(), "random_edges_accepted");
    EXPECT_EQ(P::kRandomEdges.kind, "random");
}
