#include "ompl_dirt/planner/sst/SSTWithProgress.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include "IterationBudget.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
using namespace ompl_dirt;
using ompl_dirt::test::iterationBudget;

TEST(SstWithProgressTest, ReportsTheDurationOfItsSolutionAsBestCost)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    reseedOmpl(3);
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    auto sst = std::make_shared<SSTWithProgress>(problem.spaceInformation());
    problem.setup().setPlanner(sst);
    const auto &progress = sst->getPlannerProgressProperties();
    ASSERT_TRUE(progress.count("best cost REAL"));
    EXPECT_EQ(std::stod(progress.at("best cost REAL")()), std::numeric_limits<double>::infinity());

    ASSERT_EQ(problem.setup().solve(iterationBudget(20000)), ob::PlannerStatus::EXACT_SOLUTION);
    const double duration = problem.setup().getSolutionPath().length();
    EXPECT_TRUE(problem.setup().getSolutionPath().check());
    EXPECT_NEAR(std::stod(progress.at("best cost REAL")()), duration, 1e-6);
    EXPECT_NEAR(sst->statistics().bestSolutionCost, duration, 1e-9);
    EXPECT_GE(sst->statistics().firstSolutionIteration, 1u);
    EXPECT_LE(sst->statistics().firstSolutionIteration, sst->statistics().bestSolutionIteration);

    ob::PlannerData data(problem.spaceInformation());
    sst->getPlannerData(data);
    EXPECT_TRUE(data.properties.count("first solution iterations INTEGER"));

    // clear() frees the witnesses (the sanitizer build's leak check covers it) and resets the statistics.
    problem.setup().clear();
    EXPECT_FALSE(sst->statistics().solved());
    EXPECT_EQ(std::stod(progress.at("best cost REAL")()), std::numeric_limits<double>::infinity());
}
