#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/planner/ProcessMemory.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <random>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    class DirtTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        }
    };

    /// A treaded problem with DIRT installed, seeded.
    struct DirtRun
    {
        DirtRun(const World &world, std::uint32_t seed, unsigned int maxIterations, bool pruning = true)
        {
            reseedOmpl(seed);
            problem = std::make_unique<TreadedVehicleProblem>(world);
            dirt = makeDirt(*problem);
            dirt->setMaxIterations(maxIterations);
            dirt->setPruning(pruning);
            problem->setup().setPlanner(dirt);
            problem->setup().setup();
        }
        ob::PlannerStatus solve()
        {
            return problem->setup().solve(ob::plannerNonTerminatingCondition());
        }
        ob::PlannerStatus solveUntilFirstSolution()
        {
            return problem->setup().solve(
                ob::exactSolnPlannerTerminationCondition(problem->setup().getProblemDefinition()));
        }
        std::unique_ptr<TreadedVehicleProblem> problem;
        std::shared_ptr<DIRT> dirt;
    };

    void expectValidSolution(TreadedVehicleProblem &problem, double expectedDuration)
    {
        oc::PathControl path = problem.setup().getSolutionPath();
        EXPECT_TRUE(path.check()) << "re-propagation does not reproduce the stored states";
        for (const ob::State *s : path.getStates())
            EXPECT_TRUE(problem.validityChecker().isValid(s));
        EXPECT_TRUE(problem.goal()->isSatisfied(path.getStates().back()));
        EXPECT_NEAR(path.length(), expectedDuration, 1e-9);
        const double dt = problem.spaceInformation()->getPropagationStepSize();
        for (double d : path.getControlDurations())
            EXPECT_NEAR(std::round(d / dt) * dt, d, 1e-12) << "durations must be whole steps";
    }
}  // namespace

TEST_F(DirtTest, SolvesGreedyAndExploreInAtLeast29Of30SeedsWithin50kIterations)
{
    for (const std::string name : {"Greedy", "Explore"})
    {
        int solved = 0;
        for (std::uint32_t seed = 1; seed <= 30; ++seed)
        {
            DirtRun run(defaultWorld(name), seed, 50000);
            if (run.solveUntilFirstSolution() == ob::PlannerStatus::EXACT_SOLUTION)
            {
                ++solved;
                expectValidSolution(*run.problem, run.dirt->statistics().bestSolutionCost);
            }
        }
        EXPECT_GE(solved, 29) << name;
    }
}

TEST_F(DirtTest, BestCostNeverIncreasesAcrossRepeatedSolves)
{
    DirtRun run(defaultWorld("Greedy"), 7, 3000);
    double previous = std::numeric_limits<double>::infinity();
    unsigned long long iterations = 0;
    for (int call = 0; call < 6; ++call)
    {
        run.solve();
        const DirtStatistics &s = run.dirt->statistics();
        iterations += 3000;
        EXPECT_EQ(s.iterations, iterations) << "solve() resumes the same tree";
        EXPECT_LE(s.bestSolutionCost, previous);
        previous = s.bestSolutionCost;
        EXPECT_TRUE(run.dirt->bestPathIntact());
    }
    ASSERT_TRUE(std::isfinite(previous));
    expectValidSolution(*run.problem, previous);
}

TEST_F(DirtTest, SolveClearSolveAndZeroTimeSolvesAreSafe)
{
    DirtRun run(defaultWorld("Explore"), 3, 500);
    EXPECT_NO_THROW(run.problem->setup().solve(0.0));
    run.solve();
    run.problem->setup().clear();
    EXPECT_EQ(run.dirt->statistics().iterations, 0u);
    EXPECT_EQ(run.dirt->treeSize(), 0u);
    run.solve();
    EXPECT_EQ(run.dirt->statistics().iterations, 500u);
    EXPECT_GT(run.dirt->treeSize(), 1u);
    EXPECT_NO_THROW(run.problem->setup().solve(0.0));
    run.dirt->clear();
    run.dirt->clear();
    EXPECT_NO_THROW(run.problem->setup().solve(0.0));
}

TEST_F(DirtTest, SameSeedGivesTheSameTree)
{
    auto fingerprint = [](std::uint32_t seed) {
        DirtRun run(defaultWorld("Explore"), seed, 4000);
        run.solve();
        ob::PlannerData data(run.problem->spaceInformation());
        run.dirt->getPlannerData(data);
        double sum = 0;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
        {
            const TreadedState s = TreadedStateSpace::read(data.getVertex(i).getState());
            sum += s.x * (i + 1) + s.y + s.theta + s.vLeft - s.vRight;
        }
        return std::make_tuple(data.numVertices(), data.numEdges(), sum, run.dirt->statistics().bestSolutionCost);
    };
    EXPECT_EQ(fingerprint(11), fingerprint(11));
    EXPECT_NE(fingerprint(11), fingerprint(12));
}

TEST_F(DirtTest, PruningDeactivatesAndFreesNodes)
{
    DirtRun pruned(defaultWorld("Greedy"), 5, 20000, true);
    pruned.solve();
    const DirtStatistics &p = pruned.dirt->statistics();
    EXPECT_GT(p.inactiveNodes + p.freedNodes, 0u);
    EXPECT_GT(p.randomEdges.pruned, 0u);
    EXPECT_EQ(pruned.dirt->treeSize(), p.activeNodes + p.inactiveNodes) << "inactive nodes stay in the tree";
    EXPECT_EQ(p.activeNodes + p.inactiveNodes + p.freedNodes,
              p.randomEdges.accepted + p.informedEdges.accepted + p.refinementEdges + 1)
        << "every accepted or spliced edge made exactly one node, plus the root";

    ob::PlannerData data(pruned.problem->spaceInformation());
    pruned.dirt->getPlannerData(data);
    unsigned int tagged = 0;
    for (unsigned int i = 0; i < data.numVertices(); ++i)
        tagged += data.getVertex(i).getTag() == 1;
    EXPECT_EQ(tagged, p.inactiveNodes) << "inactive nodes are tagged 1 in PlannerData";

    DirtRun unpruned(defaultWorld("Greedy"), 5, 20000, false);
    unpruned.solve();
    const DirtStatistics &u = unpruned.dirt->statistics();
    EXPECT_EQ(u.inactiveNodes, 0u);
    EXPECT_EQ(u.randomEdges.pruned, 0u);
    EXPECT_GT(u.activeNodes, p.activeNodes) << "pruning keeps the tree smaller";
}

TEST_F(DirtTest, BranchAndBoundNeverRemovesTheBestPath)
{
    for (std::uint32_t seed = 20; seed < 26; ++seed)
    {
        DirtRun run(defaultWorld("Greedy"), seed, 2500);
        for (int call = 0; call < 8; ++call)
        {
            run.solve();
            ASSERT_TRUE(run.dirt->bestPathIntact()) << "seed " << seed << " call " << call;
        }
        const DirtStatistics &s = run.dirt->statistics();
        ASSERT_TRUE(s.solved());
        EXPECT_GT(s.randomEdges.branchAndBound, 0u);
        expectValidSolution(*run.problem, s.bestSolutionCost);
        EXPECT_LE(s.bestSolutionCost, s.firstSolutionCost);
    }
}

TEST_F(DirtTest, PlannerDataHasControlsDurationsAndStatistics)
{
    DirtRun run(defaultWorld("Greedy"), 2, 3000);
    run.solve();
    oc::PlannerData data(run.problem->spaceInformation());
    run.dirt->getPlannerData(data);
    ASSERT_GT(data.numEdges(), 0u);
    std::vector<unsigned int> out;
    const double dt = run.problem->spaceInformation()->getPropagationStepSize();
    for (unsigned int v = 0; v < data.numVertices(); ++v)
    {
        data.getEdges(v, out);
        for (unsigned int w : out)
        {
            const auto &edge = static_cast<const oc::PlannerDataEdgeControl &>(data.getEdge(v, w));
            ASSERT_NE(edge.getControl(), nullptr);
            EXPECT_GE(edge.getDuration(), dt - 1e-12);
            EXPECT_LE(edge.getDuration(), 50 * dt + 1e-12);
        }
    }
    EXPECT_EQ(data.numStartVertices(), 1u);
    EXPECT_EQ(data.properties.at("iterations INTEGER"), "3000");
    EXPECT_TRUE(data.properties.count("first solution cost REAL"));
    EXPECT_TRUE(data.properties.count("random edges pruned INTEGER"));
    EXPECT_TRUE(run.dirt->getPlannerProgressProperties().count("best cost REAL"));
    EXPECT_TRUE(run.dirt->getPlannerProgressProperties().count("iterations INTEGER"));
    // The process's peak resident memory (MiB) at the end of the solve, as Linux reports it.
    const double peak = std::stod(data.properties.at("peak resident memory REAL"));
    EXPECT_DOUBLE_EQ(peak, run.dirt->statistics().peakResidentMemory);
    EXPECT_GT(peak, 1.0);
    EXPECT_LE(peak, peakResidentMemoryMiB().value());
}

TEST_F(DirtTest, ParametersAreDeclaredForBenchmarks)
{
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    auto dirt = makeDirt(problem);
    auto &params = dirt->params();
    for (const char *name : {"blossom_number", "pruning", "goal_bias", "max_iterations"})
        EXPECT_TRUE(params.hasParam(name)) << name;
    EXPECT_TRUE(params.setParam("blossom_number", "7"));
    EXPECT_EQ(dirt->getBlossomNumber(), 7u);
    EXPECT_TRUE(params.setParam("pruning", "0"));
    EXPECT_FALSE(dirt->getPruning());
    EXPECT_THROW(dirt->setBlossomNumber(0), ompl::Exception);
    EXPECT_THROW(dirt->setGoalBias(1.5), ompl::Exception);
    EXPECT_TRUE(dirt->getSpecs().optimizingPaths);
    EXPECT_TRUE(dirt->getSpecs().approximateSolutions);
}

TEST_F(DirtTest, InvalidStartGivesInvalidStart)
{
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    ob::ScopedState<> start(problem.spaceInformation());
    TreadedStateSpace::write({10, 10, 0, 0, 0}, start.get());  // inside the box
    problem.setup().setStartState(start);
    auto dirt = makeDirt(problem);
    dirt->setMaxIterations(100);
    problem.setup().setPlanner(dirt);
    EXPECT_EQ(problem.setup().solve(1.0), ob::PlannerStatus::INVALID_START);
}

TEST_F(DirtTest, UnreachableGoalEndsWithApproximateSolutionNotAHang)
{
    World world = defaultWorld("Greedy");
    // Walls around the goal: no way in.
    world.obstacles = {{{20, 22.5}, 6, 1, 0}, {{20, 17.5}, 6, 1, 0}, {{17.5, 20}, 1, 6, 0}, {{22.5, 20}, 1, 6, 0}};
    DirtRun run(world, 4, 5000);
    const ob::PlannerStatus status = run.solve();
    EXPECT_EQ(status, ob::PlannerStatus::APPROXIMATE_SOLUTION);
    EXPECT_EQ(run.dirt->statistics().iterations, 5000u);
    EXPECT_TRUE(run.problem->setup().getProblemDefinition()->hasApproximateSolution());
}

TEST_F(DirtTest, SolvesARigidBodyWithVelocityControlsWithDefaultSettings)
{
    // OMPL's RigidBodyPlanningWithControls demo problem shape: SE(2), controls (speed, turn rate).
    reseedOmpl(9);
    auto space = std::make_shared<ob::SE2StateSpace>();
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setBounds(bounds);
    auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, 2);
    ob::RealVectorBounds cbounds(2);
    cbounds.setLow(-0.3);
    cbounds.setHigh(0.3);
    cspace->setBounds(cbounds);
    oc::SimpleSetup ss(cspace);
    ss.setStateValidityChecker([&ss](const ob::State *s) {
        const auto *se2 = s->as<ob::SE2StateSpace::StateType>();
        return ss.getSpaceInformation()->satisfiesBounds(s) && !(std::abs(se2->getX()) < 0.2 && se2->getY() > -0.6);
    });
    ss.setStatePropagator([](const ob::State *start, const oc::Control *control, double duration, ob::State *result) {
        const auto *se2 = start->as<ob::SE2StateSpace::StateType>();
        const double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
        auto *out = result->as<ob::SE2StateSpace::StateType>();
        out->setXY(se2->getX() + u[0] * duration * std::cos(se2->getYaw()),
                   se2->getY() + u[0] * duration * std::sin(se2->getYaw()));
        out->setYaw(se2->getYaw() + u[1] * duration);
        ob::SO2StateSpace().enforceBounds(out->as<ob::SO2StateSpace::StateType>(1));
    });
    ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
    start->setXY(-0.5, 0.0);
    start->setYaw(0.0);
    goal->setXY(0.5, 0.0);
    goal->setYaw(0.0);
    ss.setStartAndGoalStates(start, goal, 0.1);
    ss.getSpaceInformation()->setPropagationStepSize(0.1);
    ss.getSpaceInformation()->setMinMaxControlDuration(1, 20);
    auto dirt = std::make_shared<DIRT>(ss.getSpaceInformation());
    dirt->setMaxIterations(100000);
    ss.setPlanner(dirt);
    const ob::PlannerStatus status = ss.solve(ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition()));
    ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(ss.getSolutionPath().check());
    EXPECT_NEAR(ss.getSolutionPath().length(), dirt->statistics().bestSolutionCost, 1e-9);
}

TEST_F(DirtTest, MaxIterationsBoundsEachSolveCall)
{
    DirtRun run(defaultWorld("Explore"), 8, 777);
    run.solve();
    EXPECT_EQ(run.dirt->statistics().iterations, 777u);
    run.dirt->setMaxIterations(223);
    run.solve();
    EXPECT_EQ(run.dirt->statistics().iterations, 1000u);
}

TEST_F(DirtTest, ChangingTheSamplerBetweenSolvesStartsANewTree)
{
    DirtRun run(defaultWorld("Greedy"), 12, 200);
    run.solve();
    ASSERT_EQ(run.dirt->statistics().iterations, 200u);
    run.dirt->setManeuverSamplerName("curated");
    EXPECT_EQ(run.dirt->statistics().iterations, 0u) << "a new sampler clears the tree";
    EXPECT_NO_THROW(run.solve());
    EXPECT_EQ(run.dirt->maneuverSampler()->name(), "Curated");
    EXPECT_EQ(run.dirt->statistics().iterations, 200u);
    run.dirt->setPlanarRegionMetric(treadedPosition, 1.0);
    EXPECT_EQ(run.dirt->treeSize(), 0u);
    EXPECT_NO_THROW(run.solve());
    EXPECT_GT(run.dirt->treeSize(), 1u);
}

TEST_F(DirtTest, HeuristicStaysAdmissibleWithSideSlip)
{
    ProblemOptions options;
    options.vehicle.icrLongitudinal = 0.5;
    const double top = maxPlanarSpeed(options.vehicle);
    EXPECT_GT(top, options.vehicle.maxTreadSpeed) << "spinning with side slip is faster than driving straight";
    const BodyVelocity spin = bodyVelocity(options.vehicle, -0.7, 0.7);
    EXPECT_NEAR(top, std::hypot(spin.forward, spin.lateral), 1e-12);
    EXPECT_EQ(maxPlanarSpeed(TreadedVehicleParameters{}), 0.7);
    TreadedVehicleProblem problem(defaultWorld("Greedy"), options);
    ob::ScopedState<> s(problem.spaceInformation());
    TreadedStateSpace::write({0, 0, 0, 0, 0}, s.get());
    EXPECT_NEAR(problem.heuristic(s.get()), (std::hypot(20.0, 20.0) - 0.5) / top, 1e-12);
}

TEST_F(DirtTest, StepwisePropagateWhileValidMatchesOmpl)
{
    TreadedVehicleProblem problem(defaultWorld("Explore"));
    const auto &si = problem.spaceInformation();
    ob::State *from = si->allocState(), *a = si->allocState(), *b = si->allocState(), *scratch = si->allocState();
    oc::Control *u = si->allocControl();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(-8, 8), ut(-M_PI, M_PI), uv(-0.7, 0.7), ua(-0.2, 0.2);
    int partial = 0;
    for (int i = 0; i < 2000; ++i)
    {
        do
            TreadedStateSpace::write({ux(rng), ux(rng), ut(rng), uv(rng), uv(rng)}, from);
        while (!si->isValid(from));
        double *values = u->as<oc::RealVectorControlSpace::ControlType>()->values;
        values[0] = ua(rng);
        values[1] = ua(rng);
        const unsigned int steps = 1 + i % 50;
        const unsigned int ours = propagateWhileValid(*si, from, u, steps, a, scratch);
        const unsigned int theirs = si->propagateWhileValid(from, u, static_cast<int>(steps), b);
        ASSERT_EQ(ours, theirs);
        partial += ours > 0 && ours < steps;
        if (ours > 0)
            ASSERT_TRUE(si->equalStates(a, b));
        else
            ASSERT_TRUE(si->equalStates(a, from));
    }
    EXPECT_GT(partial, 10) << "the cases include trajectories cut short by a wall";
    for (ob::State *s : {from, a, b, scratch})
        si->freeState(s);
    si->freeControl(u);
}

TEST_F(DirtTest, InformedSamplingStartsAtTheFirstSolutionAndKeepsTheBestPath)
{
    const auto runWith = [](bool informed) {
        auto run = std::make_unique<DirtRun>(defaultWorld("Greedy"), 5, 4000);
        run->dirt->setInformedSampling(informed);
        return run;
    };
    // One run after the other: each draws its random streams from the seed set when it was made.
    auto informed = runWith(true);
    for (int call = 0; call < 5; ++call)
    {
        informed->solve();
        ASSERT_TRUE(informed->dirt->bestPathIntact()) << "call " << call;
    }
    auto uniform = runWith(false);
    for (int call = 0; call < 5; ++call)
        uniform->solve();
    const DirtStatistics &i = informed->dirt->statistics(), &u = uniform->dirt->statistics();
    ASSERT_TRUE(i.solved());
    // Before a solution exists the informed set is the whole space: the same tree, so the same first solution.
    EXPECT_EQ(i.firstSolutionIteration, u.firstSolutionIteration);
    EXPECT_EQ(i.firstSolutionCost, u.firstSolutionCost);
    EXPECT_GT(i.informedRejections, 0u) << "targets outside the informed set are drawn again";
    EXPECT_EQ(u.informedRejections, 0u);
    expectValidSolution(*informed->problem, i.bestSolutionCost);

    // Every state of the best path is in the informed set (admissible bounds), a far corner is not.
    oc::PathControl path = informed->problem->setup().getSolutionPath();
    for (const ob::State *s : path.getStates())
        EXPECT_TRUE(informed->dirt->inInformedSet(s));
    ob::ScopedState<> corner(informed->problem->spaceInformation());
    TreadedStateSpace::write({-9.5, 29.5, 0, 0, 0}, corner.get());
    EXPECT_FALSE(informed->dirt->inInformedSet(corner.get()));

    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    auto fresh = makeDirt(problem);
    EXPECT_TRUE(fresh->inInformedSet(corner.get())) << "without a solution every state is informed";
    EXPECT_TRUE(fresh->params().hasParam("informed_sampling"));
    EXPECT_TRUE(fresh->params().setParam("informed_sampling", "0"));
    EXPECT_FALSE(fresh->getInformedSampling());
}

TEST_F(DirtTest, CheapestSelectionStartsAtTheFirstSolutionAndKeepsTheBestPath)
{
    const auto runWith = [](double probability) {
        auto run = std::make_unique<DirtRun>(defaultWorld("Explore"), 7, 4000);
        run->dirt->setCheapestSelection(probability);
        return run;
    };
    auto cheapest = runWith(0.5);
    for (int call = 0; call < 5; ++call)
    {
        cheapest->solve();
        ASSERT_TRUE(cheapest->dirt->bestPathIntact()) << "call " << call;
    }
    auto uniform = runWith(0.0);
    for (int call = 0; call < 5; ++call)
        uniform->solve();
    const DirtStatistics &c = cheapest->dirt->statistics(), &u = uniform->dirt->statistics();
    ASSERT_TRUE(c.solved());
    // The rule applies only once a solution exists: the same first solution, then different trees.
    EXPECT_EQ(c.firstSolutionIteration, u.firstSolutionIteration);
    EXPECT_EQ(c.firstSolutionCost, u.firstSolutionCost);
    EXPECT_NE(c.randomEdges.accepted + c.informedEdges.accepted, u.randomEdges.accepted + u.informedEdges.accepted);
    expectValidSolution(*cheapest->problem, c.bestSolutionCost);
    EXPECT_THROW(cheapest->dirt->setCheapestSelection(1.5), ompl::Exception);
    EXPECT_TRUE(cheapest->dirt->params().setParam("cheapest_selection", "0.25"));
    EXPECT_DOUBLE_EQ(cheapest->dirt->getCheapestSelection(), 0.25);
}

TEST_F(DirtTest, GoalReachTimeNeverExceedsThePropagatedTimeToTheGoal)
{
    // The treaded vehicle's hook against the propagator itself: from random states, with random controls held for
    // many steps, every step that lands in a goal disc comes no sooner than the hook allows. Discs are put along
    // the way (at the state reached after a random number of steps), so that many steps land in them.
    reseedOmpl(5);
    TreadedVehicleProblem problem(defaultWorld("Explore"));
    auto dirt = makeDirt(problem);
    const auto si = problem.spaceInformation();
    const double dt = si->getPropagationStepSize();
    ompl::RNG rng(3);
    ob::StateSamplerPtr states = si->allocStateSampler();
    oc::ControlSamplerPtr controls = si->allocControlSampler();
    ob::State *start = si->allocState();
    ob::State *state = si->allocState();
    oc::Control *control = si->allocControl();
    unsigned int hits = 0;
    for (int trial = 0; trial < 400; ++trial)
    {
        states->sampleUniform(start);
        controls->sample(control);
        si->propagate(start, control, rng.uniformInt(1, 60), state);
        const TreadedState centre = TreadedStateSpace::read(state);
        const GoalDisc goal(si, {centre.x, centre.y}, rng.uniformReal(0.05, 1.0));
        const double reachTime = dirt->goalReachTime()(goal, start);
        si->copyState(state, start);
        for (unsigned int step = 1; step <= 80; ++step)
        {
            si->getStatePropagator()->propagate(state, control, dt, state);
            if (goal.isSatisfied(state))
            {
                ++hits;
                EXPECT_GE(step * dt, reachTime) << "trial " << trial << ", step " << step;
            }
        }
    }
    EXPECT_GT(hits, 1000u);  // the draws test the bound where it is tight
    si->freeState(start);
    si->freeState(state);
    si->freeControl(control);
}

TEST_F(DirtTest, GoalReachTimeLeavesTheTreeAsItIs)
{
    // The hook only skips goal tests that cannot succeed: with and without it, the same seed gives the same tree,
    // solution and edge outcomes, on both worlds and with a goal small enough that truncation decides.
    for (const char *world : {"Greedy", "Explore"})
    {
        auto outcome = [world](bool hook) {
            DirtRun run(defaultWorld(world), 21, 6000);
            if (!hook)
                run.dirt->setGoalReachTime(nullptr);
            run.solve();
            const DirtStatistics &s = run.dirt->statistics();
            return std::make_tuple(s.activeNodes, s.inactiveNodes, s.freedNodes, s.bestSolutionCost,
                                   s.firstSolutionIteration, s.randomEdges.accepted, s.randomEdges.collision,
                                   s.randomEdges.pruned, s.randomEdges.branchAndBound);
        };
        EXPECT_EQ(outcome(true), outcome(false)) << world;
    }
}

TEST_F(DirtTest, InformedSetIsAboutTheStartOfTheProblemDirtPlans)
{
    // DIRT given a problem definition of its own: its informed set (cost-to-come and the direct sampler) is about
    // that problem's start, not the setup's, which is moved far away here.
    DirtRun run(defaultWorld("Greedy"), 8, 8000);
    oc::SimpleSetup &ss = run.problem->setup();
    const ob::ProblemDefinitionPtr &setupProblem = ss.getProblemDefinition();
    auto own = std::make_shared<ob::ProblemDefinition>(run.problem->spaceInformation());
    own->addStartState(setupProblem->getStartState(0));
    own->setGoal(setupProblem->getGoal());
    ob::ScopedState<> elsewhere(run.problem->spaceInformation());
    const TreadedState start = TreadedStateSpace::read(setupProblem->getStartState(0));
    ob::StateSamplerPtr sampler = run.problem->spaceInformation()->allocStateSampler();
    do
        sampler->sampleUniform(elsewhere.get());
    while (!run.problem->spaceInformation()->isValid(elsewhere.get()) ||
           std::hypot(TreadedStateSpace::read(elsewhere.get()).x - start.x,
                      TreadedStateSpace::read(elsewhere.get()).y - start.y) < 10.0);
    setupProblem->clearStartStates();
    setupProblem->addStartState(elsewhere);
    run.dirt->setProblemDefinition(own);
    ASSERT_EQ(run.dirt->solve(ob::plannerNonTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_GT(run.dirt->statistics().solutionsFound, 1u);  // informed sampling ran after the first solution
    auto *path = own->getSolutionPath()->as<oc::PathControl>();
    for (const ob::State *s : path->getStates())
        EXPECT_TRUE(run.dirt->inInformedSet(s));
}
