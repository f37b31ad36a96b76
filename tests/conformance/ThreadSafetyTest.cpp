// Several DIRT instances planning at once on one SpaceInformation: two std::threads, OMPL's ParallelPlan, and the
// treaded vehicle's shared validity checker; and one DIRT growing several trees itself (its threads parameter).
// Run under ThreadSanitizer by scripts/run-tests.sh (label threads).

#include <gtest/gtest.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/tools/multiplan/ParallelPlan.h>
#include <ompl/util/Console.h>

#include <map>
#include <string>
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

namespace
{
    struct TeamRun
    {
        ob::PlannerStatus status;
        double cost = 0;
        std::size_t treeSize = 0;
        bool pathValid = false;
        unsigned int startVertices = 0;
        std::map<std::string, std::string> properties;
    };

    /// DIRT with `threads` trees on the treaded vehicle in Greedy, seeded, for an iteration budget.
    TeamRun planTreadedWithThreads(unsigned int threads, std::uint32_t seed, unsigned int iterations)
    {
        ompl_dirt::reseedOmpl(seed);
        ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Greedy"));
        auto dirt = ompl_dirt::makeDirt(problem);
        dirt->params().setParam("threads", std::to_string(threads));
        dirt->setMaxIterations(iterations);
        problem.setup().setPlanner(dirt);
        problem.setup().setup();
        TeamRun run;
        run.status = problem.setup().solve(ob::plannerNonTerminatingCondition());
        if (problem.setup().haveExactSolutionPath())
        {
            run.cost = dirt->statistics().bestSolutionCost;
            run.pathValid = problem.setup().getSolutionPath().check();
        }
        run.treeSize = dirt->treeSize();
        ob::PlannerData data(problem.setup().getSpaceInformation());
        dirt->getPlannerData(data);
        run.startVertices = data.numStartVertices();
        run.properties = data.properties;
        EXPECT_EQ(dirt->statistics().iterations, iterations);
        EXPECT_TRUE(dirt->bestPathIntact());
        return run;
    }
}  // namespace

TEST(DirtThreads, TwoTreesShareTheBudgetSolveAndRepeatForTheSameSeed)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const TeamRun first = planTreadedWithThreads(2, 11, 6000);
    ASSERT_EQ(first.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(first.pathValid);
    EXPECT_EQ(first.startVertices, 2u);  // one tree per thread, each from the start
    EXPECT_EQ(first.properties.at("iterations INTEGER"), "6000");
    const TeamRun again = planTreadedWithThreads(2, 11, 6000);
    EXPECT_EQ(again.cost, first.cost);
    EXPECT_EQ(again.treeSize, first.treeSize);
}

TEST(DirtThreads, OneThreadIsOneTree)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    const TeamRun run = planTreadedWithThreads(1, 11, 3000);
    EXPECT_EQ(run.startVertices, 1u);
}

TEST(DirtThreads, ThreeTreesOnAnOmplStyleProblemWithGoalBias)
{
    // The generic metric index (GNAT), OMPL's goal region, and the goal bias that shares the goal's sampler.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::reseedOmpl(5);
    const auto problem = ompl_dirt::ompl_style::unicycleGoalRegion();
    auto dirt = std::make_shared<ompl_dirt::DIRT>(problem.setup->getSpaceInformation());
    dirt->setThreads(3);
    dirt->setGoalBias(0.2);
    dirt->setMaxIterations(3000);
    problem.setup->setPlanner(dirt);
    problem.setup->setup();
    const ob::PlannerStatus status = problem.setup->solve(ob::plannerNonTerminatingCondition());
    EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(problem.setup->haveSolutionPath() && problem.setup->getSolutionPath().check());
    EXPECT_EQ(dirt->statistics().iterations, 3000u);
}

TEST(DirtThreads, StopWhenTheCallersConditionFires)
{
    // No iteration budget: only the caller's condition (evaluated by the calling thread alone) ends the run.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::reseedOmpl(6);
    ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Explore"));
    auto dirt = ompl_dirt::makeDirt(problem);
    dirt->setThreads(2);
    problem.setup().setPlanner(dirt);
    problem.setup().setup();
    problem.setup().solve(ob::IterationTerminationCondition(2000));
    const unsigned long long iterations = dirt->statistics().iterations;
    // The calling thread's tree ran about 2000 iterations, the other one at most a round more than it.
    EXPECT_GE(iterations, 2000u);
    EXPECT_LE(iterations, 2u * (2000u + ompl_dirt::DIRT::kTeamRoundIterations));
}

TEST(DirtThreads, AManeuverSetObserverNeedsOneThread)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Greedy"));
    auto dirt = ompl_dirt::makeDirt(problem);
    dirt->setThreads(2);
    dirt->setManeuverSetObserver([](const ob::State *, const std::vector<ompl_dirt::Maneuver> &) {});
    problem.setup().setPlanner(dirt);
    try
    {
        problem.setup().setup();
        FAIL() << "setup() accepted an observer with two threads";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("observer needs threads = 1"), std::string::npos) << e.what();
    }
    EXPECT_THROW(dirt->setThreads(0), ompl::Exception);
}

TEST(DirtThreads, ANewProblemDefinitionReachesEveryTree)
{
    // The trees plan the problem the planner has now: after a new problem definition, the solutions go there.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl_dirt::reseedOmpl(8);
    ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Greedy"));
    problem.setup().setup();
    auto dirt = ompl_dirt::makeDirt(problem);
    dirt->setThreads(2);
    auto first = plannerFor(problem.setup(), dirt);
    ASSERT_EQ(dirt->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    auto second = plannerFor(problem.setup(), dirt);
    ASSERT_EQ(dirt->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(second.pdef->hasExactSolution());
    EXPECT_TRUE(second.pdef->getSolutionPath()->as<oc::PathControl>()->check());
    EXPECT_EQ(dirt->statistics().iterations, kIterations);  // a fresh run: the trees were cleared with the problem
}
