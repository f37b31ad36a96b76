#include "IterationBudget.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <array>
#include <cmath>
#include <thread>
#include <limits>
#include <memory>

#include "ompl_dirt/planner/sst/DurationSST.h"
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;
using ompl_dirt::test::iterationBudget;

namespace
{
    struct Fixture
    {
        explicit Fixture(const char *world, bool planar = true) : problem(defaultWorld(world))
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            sst = std::make_shared<DurationSST>(problem.spaceInformation());
            if (planar)
                configureDurationSst(*sst);
            problem.setup().setPlanner(sst);
        }
        TreadedVehicleProblem problem;
        std::shared_ptr<DurationSST> sst;
    };

    /// Vertex counts of the planner's tree by tag: 0 active, 1 inactive.
    std::pair<unsigned int, unsigned int> activeAndInactive(const ob::PlannerData &data)
    {
        unsigned int active = 0, inactive = 0;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            (data.getVertex(i).getTag() == 0 ? active : inactive) += 1;
        return {active, inactive};
    }
}  // namespace

TEST(DurationSstTest, ReportsTheExactDurationOfItsPath)
{
    reseedOmpl(3);
    Fixture f("Greedy");
    const auto &progress = f.sst->getPlannerProgressProperties();
    ASSERT_TRUE(progress.count("best cost REAL"));
    EXPECT_EQ(std::stod(progress.at("best cost REAL")()), std::numeric_limits<double>::infinity());

    ASSERT_EQ(f.problem.setup().solve(iterationBudget(20000)), ob::PlannerStatus::EXACT_SOLUTION);
    const oc::PathControl &path = f.problem.setup().getSolutionPath();
    EXPECT_TRUE(path.check());  // re-propagates every edge: the stored states are the propagated ones
    const double duration = path.length();
    const double dt = f.problem.spaceInformation()->getPropagationStepSize();
    for (std::size_t i = 0; i < path.getControlCount(); ++i)
        EXPECT_NEAR(std::remainder(path.getControlDuration(i), dt), 0.0, 1e-9);
    EXPECT_NEAR(f.sst->statistics().bestSolutionCost, duration, 1e-9);
    EXPECT_NEAR(std::stod(progress.at("best cost REAL")()), duration, 1e-5);
    const std::vector<ob::PlannerSolution> solutions = f.problem.setup().getProblemDefinition()->getSolutions();
    ASSERT_FALSE(solutions.empty());
    EXPECT_NEAR(solutions.front().cost_.value(), duration, 1e-9);
    EXPECT_GE(f.sst->statistics().firstSolutionIteration, 1u);
    EXPECT_LE(f.sst->statistics().firstSolutionIteration, f.sst->statistics().bestSolutionIteration);
    EXPECT_LE(f.sst->statistics().bestSolutionCost, f.sst->statistics().firstSolutionCost);
}

TEST(DurationSstTest, ReplacedNodesAreDeactivatedAndInactiveLeavesFreed)
{
    reseedOmpl(5);
    Fixture f("Explore");
    f.problem.setup().solve(iterationBudget(20000));
    const DurationSstStatistics &s = f.sst->statistics();
    EXPECT_GT(s.freedNodes, 0u);
    EXPECT_GT(s.dominatedRejected, 0u);

    ob::PlannerData data(f.problem.spaceInformation());
    f.sst->getPlannerData(data);
    const auto [active, inactive] = activeAndInactive(data);
    EXPECT_EQ(active, std::stoull(data.properties.at("active nodes INTEGER")));
    EXPECT_EQ(inactive, std::stoull(data.properties.at("inactive nodes INTEGER")));
    // Every active node but the root represents one witness of its own.
    EXPECT_LE(active, std::stoull(data.properties.at("witnesses INTEGER")) + 1);
    EXPECT_GT(inactive, 0u);
    // An inactive node stays only while it has children or lies on the best path; no other inactive leaf.
    for (unsigned int i = 0; i < data.numVertices(); ++i)
    {
        std::vector<unsigned int> children;
        data.getEdges(i, children);
        if (data.getVertex(i).getTag() == 1 && children.empty())
        {
            EXPECT_TRUE(data.isGoalVertex(i)) << "inactive leaf " << i << " was not freed";
        }
    }
}

TEST(DurationSstTest, KeepsImprovingWhenSolveResumes)
{
    reseedOmpl(7);
    Fixture f("Greedy");
    ASSERT_EQ(f.problem.setup().solve(iterationBudget(10000)), ob::PlannerStatus::EXACT_SOLUTION);
    const double early = f.sst->statistics().bestSolutionCost;
    ASSERT_EQ(f.problem.setup().solve(iterationBudget(150000)), ob::PlannerStatus::EXACT_SOLUTION);
    const double late = f.sst->statistics().bestSolutionCost;
    EXPECT_LT(late, early);
    // The best known duration on Greedy is about 43 s; SST's paths converge towards it.
    EXPECT_LT(late, 52.0);
    EXPECT_GT(f.sst->statistics().branchAndBoundRejected, 0u);
    EXPECT_TRUE(f.problem.setup().getSolutionPath().check());
}

TEST(DurationSstTest, ARunDependsOnlyOnTheSeed)
{
    double costs[2];
    for (double &cost : costs)
    {
        reseedOmpl(11);
        Fixture f("Explore");
        f.problem.setup().solve(iterationBudget(20000));
        cost = f.sst->statistics().bestSolutionCost;
        f.problem.setup().clear();
        EXPECT_FALSE(f.sst->statistics().solved());
    }
    EXPECT_EQ(costs[0], costs[1]);
}

TEST(DurationSstTest, PlansWithTheStateSpaceDistanceWhenGivenNoProjection)
{
    reseedOmpl(13);
    Fixture f("Greedy", false);
    f.sst->setSelectionRadius(1.5);
    f.sst->setPruningRadius(0.4);
    EXPECT_EQ(f.problem.setup().solve(iterationBudget(20000)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(f.problem.setup().getSolutionPath().check());
}

TEST(DurationSstTest, GivesAnApproximateSolutionWhenTheBudgetIsTooSmall)
{
    reseedOmpl(17);
    Fixture f("Explore");
    EXPECT_EQ(f.problem.setup().solve(iterationBudget(20)), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_TRUE(f.problem.setup().haveSolutionPath());
    EXPECT_FALSE(f.problem.setup().haveExactSolutionPath());
}

TEST(DurationSstTest, RejectsBadParameters)
{
    Fixture f("Greedy");
    EXPECT_THROW(f.sst->setSelectionRadius(-1.0), ompl::Exception);
    EXPECT_THROW(f.sst->setPruningRadius(std::numeric_limits<double>::quiet_NaN()), ompl::Exception);
    EXPECT_THROW(f.sst->setPruningRadius(0.0), ompl::Exception);  // witnesses would grow without bound
    EXPECT_THROW(f.sst->setGoalBias(1.5), ompl::Exception);
    EXPECT_TRUE(f.sst->params().setParam("pruning_radius", "0.5"));
    EXPECT_EQ(f.sst->getPruningRadius(), 0.5);
}

TEST(CountingStatePropagatorTest, CountsEveryPropagationStep)
{
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const oc::SpaceInformationPtr &si = problem.spaceInformation();
    const auto counter = CountingStatePropagator::install(si);
    EXPECT_EQ(si->getStatePropagator().get(), counter.get());
    ob::State *start = si->cloneState(problem.setup().getProblemDefinition()->getStartState(0));
    ob::State *through = si->allocState(), *direct = si->allocState();
    oc::Control *control = si->allocControl();
    si->allocControlSampler()->sample(control);
    si->propagate(start, control, 7, through);
    EXPECT_EQ(counter->count(), 7u);
    // The counter changes nothing: the wrapped propagator gives the same state.
    si->copyState(direct, start);
    for (int i = 0; i < 7; ++i)
        counter->wrapped()->propagate(direct, control, si->getPropagationStepSize(), direct);
    EXPECT_TRUE(si->equalStates(through, direct));
    counter->reset();
    EXPECT_EQ(counter->count(), 0u);
    si->freeControl(control);
    si->freeState(start);
    si->freeState(through);
    si->freeState(direct);
}

TEST(CountingStatePropagatorTest, CountsTheStepsOfThreadsPropagatingAtOnce)
{
    // Two threads, each in a slot of its own: every step counted.
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const oc::SpaceInformationPtr &si = problem.spaceInformation();
    const auto counter = CountingStatePropagator::install(si);
    const ob::State *start = problem.setup().getProblemDefinition()->getStartState(0);
    const auto steps = [&si, start] {
        ob::State *state = si->cloneState(start), *next = si->allocState();
        oc::Control *control = si->allocControl();
        si->nullControl(control);
        for (int i = 0; i < 5000; ++i)
            si->getStatePropagator()->propagate(state, control, si->getPropagationStepSize(), next);
        si->freeControl(control);
        si->freeState(state);
        si->freeState(next);
    };
    std::thread other(steps);
    steps();
    other.join();
    EXPECT_EQ(counter->count(), 10000u);
}

TEST(DurationSstTest, ANewProblemDefinitionStartsANewTree)
{
    reseedOmpl(19);
    Fixture f("Greedy");
    ASSERT_EQ(f.problem.setup().solve(iterationBudget(10000)), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(f.sst->statistics().solved());
    TreadedVehicleProblem other(defaultWorld("Explore"));
    auto sst = std::make_shared<DurationSST>(other.spaceInformation());
    configureDurationSst(*sst);
    sst->setProblemDefinition(other.setup().getProblemDefinition());
    EXPECT_EQ(sst->solve(iterationBudget(50)), ob::PlannerStatus::APPROXIMATE_SOLUTION);
    // The same planner given another problem definition of its space forgets its tree and statistics.
    auto pdef = std::make_shared<ob::ProblemDefinition>(f.problem.spaceInformation());
    pdef->addStartState(f.problem.setup().getProblemDefinition()->getStartState(0));
    pdef->setGoal(f.problem.setup().getProblemDefinition()->getGoal());
    f.sst->setProblemDefinition(pdef);
    EXPECT_FALSE(f.sst->statistics().solved());
    ob::PlannerData data(f.problem.spaceInformation());
    f.sst->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), 0u);
}

TEST(DurationSstTest, AProjectionThatGivesNaNDoesNotCrash)
{
    reseedOmpl(23);
    Fixture f("Greedy");
    // Every distance to a NaN point is NaN: no node is ever selected, and the run ends without a solution.
    f.sst->setPlanarProjection([](const ob::State *) { return std::array<double, 2>{NAN, NAN}; });
    const ob::PlannerStatus status = f.problem.setup().solve(iterationBudget(200));
    EXPECT_NE(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(f.sst->statistics().iterations, 200u);
}
