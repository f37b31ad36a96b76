// Several DIRT instances planning at once on one SpaceInformation: two std::threads, OMPL's ParallelPlan, and the
// treaded vehicle's shared validity checker. Run under ThreadSanitizer by scripts/run-tests.sh (label threads).

#include <gtest/gtest.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>

#include <thread>

#include "OmplStyleProblems.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace
{
    constexpr unsigned int kIterations = 3000;

    /// A planner of its own (own problem definition, same start and goal) on the shared space information.
    struct PlannerOnSharedSpace
    {
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<ompl_dirt::DIRT> planner;
        ob::PlannerStatus status;
    };

    PlannerOnSharedSpace plannerFor(const oc::SimpleSetup &ss, const std::shared_ptr<ompl_dirt::DIRT> &configured)
    {
        PlannerOnSharedSpace p;
        p.pdef = std::make_shared<ob::ProblemDefinition>(ss.getSpaceInformation());
        p.pdef->addStartState(ss.getProblemDefinition()->getStartState(0));
        p.pdef->setGoal(ss.getProblemDefinition()->getGoal());
        p.planner = configured;
        p.planner->setProblemDefinition(p.pdef);
        p.planner->setMaxIterations(kIterations);
        p.planner->setup();
        return p;
    }

    /// Plans with both at once, each in a thread of its own, and checks that each ran its whole budget.
    void planBothInThreads(PlannerOnSharedSpace &a, PlannerOnSharedSpace &b)
    {
        std::thread first([&a] { a.status = a.planner->solve(ob::plannerNonTerminatingCondition()); });
        std::thread second([&b] { b.status = b.planner->solve(ob::plannerNonTerminatingCondition()); });
        first.join();
        second.join();
        EXPECT_EQ(a.planner->statistics().iterations, kIterations);
        EXPECT_EQ(b.planner->statistics().iterations, kIterations);
    }
}  // namespace

TEST(ThreadSafety, TwoDirtsOnOneSpaceInformationInTwoThreads)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::reseedOmpl(1);
    const auto problem = ompl_dirt::ompl_style::unicycleGoalRegion();
    problem.setup->setup();
    const oc::SpaceInformationPtr si = problem.setup->getSpaceInformation();
    auto a = plannerFor(*problem.setup, std::make_shared<ompl_dirt::DIRT>(si));
    auto b = plannerFor(*problem.setup, std::make_shared<ompl_dirt::DIRT>(si));
    planBothInThreads(a, b);
    for (const auto *p : {&a, &b})
        EXPECT_TRUE(p->status != ob::PlannerStatus::EXACT_SOLUTION ||
                    p->pdef->getSolutionPath()->as<oc::PathControl>()->check());
}

TEST(ThreadSafety, TwoTreadedVehicleDirtsShareTheWorldChecker)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::reseedOmpl(2);
    ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Greedy"));
    problem.setup().setup();
    auto a = plannerFor(problem.setup(), ompl_dirt::makeDirt(problem));
    auto b = plannerFor(problem.setup(), ompl_dirt::makeDirt(problem));
    b.planner->setManeuverSamplerName("curated");
    planBothInThreads(a, b);
}

TEST(ThreadSafety, ParallelPlanWithTwoDirts)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::reseedOmpl(3);
    const auto problem = ompl_dirt::ompl_style::doubleIntegrator2D();
    problem.setup->setup();
    const oc::SpaceInformationPtr si = problem.setup->getSpaceInformation();
    ompl::tools::ParallelPlan portfolio(problem.setup->getProblemDefinition());
    for (int i = 0; i < 2; ++i)
    {
        auto dirt = std::make_shared<ompl_dirt::DIRT>(si);
        dirt->setMaxIterations(kIterations * 4);
        portfolio.addPlanner(dirt);
    }
    const ob::PlannerStatus status = portfolio.solve(ob::plannerNonTerminatingCondition(), false);
    EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(status != ob::PlannerStatus::EXACT_SOLUTION ||
                problem.setup->getProblemDefinition()->getSolutionPath()->as<oc::PathControl>()->check());
}
