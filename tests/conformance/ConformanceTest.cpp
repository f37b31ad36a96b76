// DIRT as a drop-in OMPL control planner on problems written like OMPL's demos (demos/ompl_style): every run is
// seeded and bounded by iterations, and every check is about what OMPL promises a planner's user.

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalLazySamples.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/CostConvergenceTerminationCondition.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <memory>
#include <thread>

#include "OmplStyleProblems.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/Seeding.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt::ompl_style;

namespace
{
    /// Iterations per run and seeds per problem of the comparison with OMPL's planners.
    constexpr unsigned long long kBudget = 20000;
    constexpr std::uint32_t kSeeds = 5;
    /// Iterations of the other tests' solve() calls (the problems are solved in a few hundred).
    constexpr unsigned int kSolveBudget = 5000;

    ob::PlannerPtr makeDirt(const oc::SpaceInformationPtr &si)
    {
        return std::make_shared<ompl_dirt::DIRT>(si);  // nothing else: a drop-in
    }
    ob::PlannerPtr makeRrt(const oc::SpaceInformationPtr &si)
    {
        return std::make_shared<oc::RRT>(si);
    }

    class Quiet : public ::testing::Environment
    {
    public:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };
    const auto *const quiet = ::testing::AddGlobalTestEnvironment(new Quiet);

    std::shared_ptr<ompl_dirt::DIRT> dirtOn(oc::SimpleSetup &ss)
    {
        auto dirt = std::make_shared<ompl_dirt::DIRT>(ss.getSpaceInformation());
        ss.setPlanner(dirt);
        ss.setup();
        return dirt;
    }

    /// Every solution DIRT reported carries its cost, and the best is the path SimpleSetup returns.
    void expectSolutionsCarryCosts(const oc::SimpleSetup &ss)
    {
        for (const ob::PlannerSolution &s : ss.getProblemDefinition()->getSolutions())
        {
            ASSERT_NE(s.opt_, nullptr);  // setOptimized() was called (OMPL 1.5 stores meetsObjective in optimized_)
            if (!s.approximate_)
            {
                EXPECT_NEAR(s.cost_.value(), s.path_->as<oc::PathControl>()->length(), 1e-9);
            }
        }
    }
}  // namespace

// ---- The six problems, each against an OMPL planner in the same budget ---------------------------------------

class ConformanceProblem : public ::testing::TestWithParam<int>
{
protected:
    std::function<OmplStyleProblem()> problem() const
    {
        return conformanceProblems().at(static_cast<std::size_t>(GetParam()));
    }
};

TEST_P(ConformanceProblem, UninformedDirtSolvesAtLeastAsOftenAsRrt)
{
    unsigned int dirtExact = 0, rrtExact = 0;
    for (std::uint32_t seed = 1; seed <= kSeeds; ++seed)
    {
        const RunOutcome dirt = runToFirstSolution(problem(), makeDirt, kBudget, seed);
        const RunOutcome rrt = runToFirstSolution(problem(), makeRrt, kBudget, seed);
        dirtExact += dirt.exact;
        rrtExact += rrt.exact;
        EXPECT_TRUE(!dirt.exact || dirt.pathValid) << "seed " << seed;
        EXPECT_TRUE(!rrt.exact || rrt.pathValid) << "seed " << seed;
    }
    EXPECT_GE(rrtExact, 1u) << problem()().name << ": the problem is well posed, OMPL's RRT solves it";
    EXPECT_GE(dirtExact, rrtExact) << problem()().name;
    EXPECT_GE(dirtExact, kSeeds - 1) << problem()().name;
}

TEST_P(ConformanceProblem, SolutionsCarryTheirCostsAndImprove)
{
    ompl_dirt::reseedOmpl(7);
    const OmplStyleProblem p = problem()();
    auto dirt = dirtOn(*p.setup);
    std::vector<double> reported;
    p.setup->getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner *planner, const std::vector<const ob::State *> &states, const ob::Cost cost)
        {
            EXPECT_EQ(planner, dirt.get());
            ASSERT_GE(states.size(), 1u);
            EXPECT_TRUE(p.setup->getGoal()->isSatisfied(states.back()));
            reported.push_back(cost.value());
        });
    dirt->setMaxIterations(kSolveBudget);
    const ob::PlannerStatus status = p.setup->solve(ob::plannerNonTerminatingCondition());
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.setup->getSolutionPath().check());
    ASSERT_FALSE(reported.empty());
    for (std::size_t i = 1; i < reported.size(); ++i) EXPECT_LT(reported[i], reported[i - 1]);
    EXPECT_NEAR(reported.back(), p.setup->getSolutionPath().length(), 1e-9);
    EXPECT_EQ(dirt->statistics().solutionsFound, reported.size());
    expectSolutionsCarryCosts(*p.setup);
}

INSTANTIATE_TEST_SUITE_P(OmplStyle, ConformanceProblem, ::testing::Range(0, 6),
                         [](const auto &info)
                         { return conformanceProblems().at(static_cast<std::size_t>(info.param))().name; });

// ---- Termination conditions -----------------------------------------------------------------------------------

TEST(ConformanceTermination, IterationConditionStopsAtItsCount)
{
    ompl_dirt::reseedOmpl(1);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto dirt = dirtOn(*p.setup);
    p.setup->solve(ob::IterationTerminationCondition(250));
    EXPECT_EQ(dirt->statistics().iterations, 250u);
}

TEST(ConformanceTermination, ExactSolutionConditionStopsAtTheFirstSolution)
{
    ompl_dirt::reseedOmpl(1);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto dirt = dirtOn(*p.setup);
    const auto status = p.setup->solve(
        ob::plannerOrTerminationCondition(ob::IterationTerminationCondition(kSolveBudget),
                                          ob::exactSolnPlannerTerminationCondition(p.setup->getProblemDefinition())));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(dirt->statistics().solutionsFound, 1u);
    EXPECT_EQ(dirt->statistics().iterations, dirt->statistics().firstSolutionIteration);
}

TEST(ConformanceTermination, CostConvergenceStopsDirt)
{
    ompl_dirt::reseedOmpl(3);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto dirt = dirtOn(*p.setup);
    ob::ProblemDefinitionPtr pdef = p.setup->getProblemDefinition();
    const ob::CostConvergenceTerminationCondition converged(pdef, 3, 0.1);
    const unsigned int cap = 200000;
    const auto status =
        p.setup->solve(ob::plannerOrTerminationCondition(converged, ob::IterationTerminationCondition(cap)));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GE(dirt->statistics().solutionsFound, 3u);
    EXPECT_LT(dirt->statistics().iterations, cap) << "stopped by the cap, not by convergence";
}

TEST(ConformanceTermination, TimedConditionEnds)
{
    // DIRT keeps improving until the condition says stop, so it plans for at least the time given (an upper bound
    // would depend on the machine's load).
    ompl_dirt::reseedOmpl(1);
    const OmplStyleProblem p = odeKinematicCar();
    auto dirt = dirtOn(*p.setup);
    const auto status = p.setup->solve(0.05);
    // How far it gets in 0.05 s depends on the machine; that it ends, and not before its time, does not.
    EXPECT_TRUE(status == ob::PlannerStatus::EXACT_SOLUTION || status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_GE(dirt->statistics().planningTime, 0.04);  // the condition's clock starts a little before DIRT's
    EXPECT_GT(dirt->statistics().iterations, 0u);
}

TEST(ConformanceTermination, ZeroBudgetIsATimeoutWithoutSolution)
{
    ompl_dirt::reseedOmpl(1);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto dirt = dirtOn(*p.setup);
    const auto status = p.setup->solve(ob::IterationTerminationCondition(0));
    EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(p.setup->haveSolutionPath());
    EXPECT_EQ(dirt->statistics().iterations, 0u);
}

// ---- Starts and goals -----------------------------------------------------------------------------------------

TEST(ConformanceStartsAndGoals, StartOutsideTheBoundsIsInvalidStart)
{
    const OmplStyleProblem p = se2VelocityBody();
    ob::ScopedState<ob::SE2StateSpace> start(p.setup->getStateSpace());
    start->setXY(5.0, 0.0);  // bounds are [-1, 1]
    start->setYaw(0.0);
    p.setup->setStartState(start);
    dirtOn(*p.setup);
    EXPECT_EQ(p.setup->solve(ob::IterationTerminationCondition(100)), ob::PlannerStatus::INVALID_START);
}

TEST(ConformanceStartsAndGoals, UnreachableGoalEndsCleanly)
{
    ompl_dirt::reseedOmpl(2);
    const OmplStyleProblem p = unicycleGoalRegion();
    // A goal disc inside an obstacle.
    p.setup->setGoal(nullptr);
    ob::ScopedState<ob::SE2StateSpace> goal(p.setup->getStateSpace());
    goal->setXY(2.5, 3.0);
    goal->setYaw(0.0);
    p.setup->setGoalState(goal, 0.1);
    auto dirt = dirtOn(*p.setup);
    const auto status = p.setup->solve(ob::IterationTerminationCondition(3000));
    EXPECT_TRUE(status == ob::PlannerStatus::APPROXIMATE_SOLUTION || status == ob::PlannerStatus::TIMEOUT);
    if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION)
    {
        EXPECT_TRUE(p.setup->getSolutionPath().check());
        EXPECT_GT(p.setup->getProblemDefinition()->getSolutionDifference(), 0.0);
    }
}

TEST(ConformanceStartsAndGoals, SeveralStartsAllBecomeRoots)
{
    ompl_dirt::reseedOmpl(4);
    const OmplStyleProblem p = unicycleGoalRegion();
    ob::ScopedState<ob::SE2StateSpace> second(p.setup->getStateSpace());
    second->setXY(8.0, 8.0);
    second->setYaw(0.0);
    p.setup->getProblemDefinition()->addStartState(second);
    auto dirt = dirtOn(*p.setup);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.setup->getSolutionPath().check());
    ob::PlannerData data(p.setup->getSpaceInformation());
    dirt->getPlannerData(data);
    EXPECT_EQ(data.numStartVertices(), 2u);
}

TEST(ConformanceStartsAndGoals, GoalStatesAndGoalBias)
{
    ompl_dirt::reseedOmpl(5);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto goals = std::make_shared<ob::GoalStates>(p.setup->getSpaceInformation());
    ob::ScopedState<ob::SE2StateSpace> g(p.setup->getStateSpace());
    for (const double yaw : {0.0, M_PI / 2})
    {
        g->setXY(9.0, 1.0);
        g->setYaw(yaw);
        goals->addState(g);
    }
    goals->setThreshold(0.6);
    p.setup->setGoal(goals);
    auto dirt = dirtOn(*p.setup);
    dirt->setGoalBias(0.05);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.setup->getSolutionPath().check());
}

TEST(ConformanceStartsAndGoals, GoalLazySamples)
{
    ompl_dirt::reseedOmpl(6);
    const OmplStyleProblem p = unicycleGoalRegion();
    const ob::SpaceInformationPtr si = p.setup->getSpaceInformation();
    auto lazy = std::make_shared<ob::GoalLazySamples>(
        si,
        [](const ob::GoalLazySamples *goal, ob::State *state)
        {
            // The goals of GoalStatesAndGoalBias, produced one by one by the sampling thread.
            auto *se2 = state->as<ob::SE2StateSpace::StateType>();
            se2->setXY(9.0, 1.0);
            se2->setYaw(goal->getStateCount() == 0 ? 0.0 : M_PI / 2);
            return goal->getStateCount() < 2;
        },
        true);
    lazy->setThreshold(0.6);
    // Both goal states before planning, so that the run does not depend on when the sampling thread adds them. The
    // thread starts sampling once the space information is set up.
    si->setup();
    for (int waited = 0; lazy->isSampling() && waited < 10000; ++waited)
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    ASSERT_FALSE(lazy->isSampling());
    p.setup->setGoal(lazy);
    dirtOn(*p.setup)->setGoalBias(0.05);
    const auto status = p.setup->solve(ob::IterationTerminationCondition(kSolveBudget));
    lazy->stopSampling();
    EXPECT_EQ(lazy->getStateCount(), 2u);
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.setup->getSolutionPath().check());
}

// ---- Planner contract -----------------------------------------------------------------------------------------

TEST(ConformanceContract, SolveClearSolve)
{
    ompl_dirt::reseedOmpl(8);
    const OmplStyleProblem p = doubleIntegrator2D();
    auto dirt = dirtOn(*p.setup);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    const double first = p.setup->getSolutionPath().length();
    // Resuming without clear() may only improve the solution.
    p.setup->solve(ob::IterationTerminationCondition(2000));
    EXPECT_LE(p.setup->getSolutionPath().length(), first);
    p.setup->clear();
    ob::PlannerData empty(p.setup->getSpaceInformation());
    dirt->getPlannerData(empty);
    EXPECT_EQ(empty.numVertices(), 0u);
    EXPECT_EQ(dirt->statistics().iterations, 0u);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.setup->getSolutionPath().check());
}

TEST(ConformanceContract, PlannerDataMidRunFromTheSolutionCallback)
{
    ompl_dirt::reseedOmpl(9);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto dirt = dirtOn(*p.setup);
    std::size_t verticesAtFirst = 0;
    p.setup->getProblemDefinition()->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost)
        {
            if (verticesAtFirst != 0) return;
            oc::PlannerData data(p.setup->getSpaceInformation());
            dirt->getPlannerData(data);
            verticesAtFirst = data.numVertices();
            EXPECT_EQ(data.numGoalVertices(), 1u);
        });
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GT(verticesAtFirst, 1u);
}

TEST(ConformanceContract, MisconfigurationThrowsFromSetupEveryTime)
{
    // An objective DIRT cannot optimise: the error comes from setup(), again on a retry, and from solve().
    const OmplStyleProblem p = doubleIntegrator2D();
    p.setup->setOptimizationObjective(
        std::make_shared<ob::MaximizeMinClearanceObjective>(p.setup->getSpaceInformation()));
    p.setup->getSpaceInformation()->setup();
    auto dirt = std::make_shared<ompl_dirt::DIRT>(p.setup->getSpaceInformation());
    dirt->setOptimizeObjective(true);
    dirt->setProblemDefinition(p.setup->getProblemDefinition());
    EXPECT_THROW(dirt->setup(), ompl::Exception);
    EXPECT_FALSE(dirt->isSetup());
    EXPECT_THROW(dirt->setup(), ompl::Exception);
    EXPECT_THROW(dirt->solve(ob::IterationTerminationCondition(10)), ompl::Exception);
}

TEST(ConformanceContract, StartAddedBetweenSolvesStartsClean)
{
    ompl_dirt::reseedOmpl(12);
    const OmplStyleProblem p = unicycleGoalRegion();
    auto dirt = dirtOn(*p.setup);
    p.setup->solve(ob::IterationTerminationCondition(kSolveBudget));
    ASSERT_GT(dirt->statistics().freedNodes, 0u);  // the pool has recycled nodes to hand out
    ob::ScopedState<ob::SE2StateSpace> start(p.setup->getStateSpace());
    start->setXY(8.5, 1.0);  // next to the goal disc
    start->setYaw(0.0);
    p.setup->getProblemDefinition()->addStartState(start);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    // The new root begins at cost 0, so the best solution now comes from it and is short.
    const oc::PathControl &best = p.setup->getSolutionPath();
    EXPECT_TRUE(best.check());
    EXPECT_LT(best.length(), 3.0);
    EXPECT_NEAR(dirt->statistics().bestSolutionCost, best.length(), 1e-9);
}

// ---- Costs in the problem's terms -----------------------------------------------------------------------------

TEST(ConformanceObjective, DurationWithoutAnObjectiveOrWhenAskedFor)
{
    ompl_dirt::reseedOmpl(10);
    const OmplStyleProblem p = doubleIntegrator2D();
    auto dirt = dirtOn(*p.setup);
    EXPECT_TRUE(dirt->getOptimizeObjective());
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(dirt->costDescription(), "duration") << "no objective: control duration, the paper's cost";
    EXPECT_NEAR(dirt->statistics().bestSolutionCost, p.setup->getSolutionPath().length(), 1e-9);
    expectSolutionsCarryCosts(*p.setup);

    ompl_dirt::reseedOmpl(10);
    const OmplStyleProblem q = doubleIntegrator2D();
    q.setup->setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(q.setup->getSpaceInformation()));
    auto durationDirt = dirtOn(*q.setup);
    durationDirt->setOptimizeObjective(false);
    ASSERT_EQ(q.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(durationDirt->costDescription(), "duration");
    EXPECT_NEAR(durationDirt->statistics().bestSolutionCost, q.setup->getSolutionPath().length(), 1e-9);
}

TEST(ConformanceObjective, TheProblemsObjectiveByDefaultEndingAtItsThreshold)
{
    // As OMPL's SST: the objective of the problem definition, and solve() returns once its threshold is met.
    ompl_dirt::reseedOmpl(15);
    const OmplStyleProblem p = doubleIntegrator2D();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(p.setup->getSpaceInformation());
    objective->setCostThreshold(ob::Cost(1e6));  // any solution meets it
    p.setup->setOptimizationObjective(objective);
    auto dirt = dirtOn(*p.setup);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(dirt->costDescription(), objective->getDescription());
    EXPECT_EQ(dirt->statistics().solutionsFound, 1u);
    EXPECT_EQ(dirt->statistics().iterations, dirt->statistics().firstSolutionIteration)
        << "the first solution met the threshold: solve() returned at once";
    EXPECT_TRUE(p.setup->getProblemDefinition()->hasOptimizedSolution());

    // An objective DIRT cannot optimise, left at the default: duration with a warning, not an error.
    const OmplStyleProblem q = doubleIntegrator2D();
    q.setup->setOptimizationObjective(
        std::make_shared<ob::MaximizeMinClearanceObjective>(q.setup->getSpaceInformation()));
    auto fallback = dirtOn(*q.setup);
    ASSERT_EQ(q.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(fallback->costDescription(), "duration");
}

TEST(ConformanceObjective, OptimisesTheProblemsPathLength)
{
    ompl_dirt::reseedOmpl(11);
    const OmplStyleProblem p = doubleIntegrator2D();
    auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(p.setup->getSpaceInformation());
    p.setup->setOptimizationObjective(objective);
    auto dirt = dirtOn(*p.setup);
    dirt->setOptimizeObjective(true);
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(dirt->costDescription(), objective->getDescription());
    // The cost DIRT reports is the objective summed over every propagation step of the path.
    oc::PathControl stepwise = p.setup->getSolutionPath();
    EXPECT_TRUE(stepwise.check());
    stepwise.interpolate();
    const double length = stepwise.asGeometric().cost(objective).value();
    const std::vector<ob::PlannerSolution> solutions = p.setup->getProblemDefinition()->getSolutions();  // a copy
    ASSERT_FALSE(solutions.empty());
    const ob::PlannerSolution &best = solutions.front();
    EXPECT_EQ(best.opt_, objective);
    EXPECT_NEAR(best.cost_.value(), length, 1e-6 * std::max(1.0, length));
}

TEST(ConformanceObjective, ObjectiveNeverSeesAnUnwrappedHeading)
{
    // The SE(2) body's propagator leaves headings outside [-pi, pi]; PathLength's motionCost uses the SE(2)
    // distance, which asserts on them. Every step is checked before the objective sees it.
    ompl_dirt::reseedOmpl(13);
    const OmplStyleProblem p = se2VelocityBody();
    ob::ScopedState<ob::SE2StateSpace> start(p.setup->getStateSpace());
    start->setXY(-0.5, 0.0);
    start->setYaw(3.1);  // half of all turns leave [-pi, pi] at once
    p.setup->getProblemDefinition()->clearStartStates();
    p.setup->addStartState(start);
    p.setup->setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(p.setup->getSpaceInformation()));
    auto dirt = dirtOn(*p.setup);
    dirt->setOptimizeObjective(true);
    p.setup->setup();
    const auto status = p.setup->solve(ob::IterationTerminationCondition(3000));
    EXPECT_NE(status, ob::PlannerStatus::CRASH);
    EXPECT_GT(dirt->statistics().randomEdges.collision, 0u);
}

TEST(ConformanceObjective, PlainGoalGetsAZeroBound)
{
    // A goal that is not a GoalRegion: OMPL's path-length cost-to-go would cast it to one; DIRT bounds with 0.
    class CornerGoal : public ob::Goal
    {
    public:
        using ob::Goal::Goal;
        bool isSatisfied(const ob::State *st) const override
        {
            const double *q = st->as<ob::RealVectorStateSpace::StateType>()->values;
            return q[0] > 8.5 && q[1] < 2.0;
        }
    };
    ompl_dirt::reseedOmpl(14);
    const OmplStyleProblem p = doubleIntegrator2D();
    p.setup->setGoal(std::make_shared<CornerGoal>(p.setup->getSpaceInformation()));
    p.setup->setOptimizationObjective(
        std::make_shared<ob::PathLengthOptimizationObjective>(p.setup->getSpaceInformation()));
    auto dirt = dirtOn(*p.setup);
    dirt->setOptimizeObjective(true);
    p.setup->setup();
    ASSERT_EQ(p.setup->solve(ob::IterationTerminationCondition(kSolveBudget)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(p.setup->getSolutionPath().check());
}

TEST(ConformanceObjective, ObjectivesThatAreNotSumsAreRefused)
{
    const OmplStyleProblem p = doubleIntegrator2D();
    p.setup->setOptimizationObjective(
        std::make_shared<ob::MaximizeMinClearanceObjective>(p.setup->getSpaceInformation()));
    auto dirt = std::make_shared<ompl_dirt::DIRT>(p.setup->getSpaceInformation());
    dirt->setOptimizeObjective(true);
    p.setup->setPlanner(dirt);
    EXPECT_THROW(p.setup->setup(), ompl::Exception);
}
