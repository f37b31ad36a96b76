// The treaded vehicle's admissible time bounds: the obstacle-aware wavefront distance, the acceleration-limited
// time to cover a distance, and their admissibility along paths DIRT found on worlds they were not tuned for (random
// box worlds and occupancy-grid maps).

#include "MapTestSupport.h"

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedTimeBounds.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/TimeHeuristic.h"
#include "ompl_dirt/world/WavefrontDistance.h"

#include <gtest/gtest.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;
using ompl_dirt::test::depotProblemWorld;

namespace
{
    World openWorld()
    {
        World w;
        w.name = "open";
        w.xMin = 0;
        w.yMin = 0;
        w.xMax = 20;
        w.yMax = 10;
        w.startX = 2;
        w.startY = 5;
        w.goalCentre = {18, 5};
        w.goalRadius = 0.5;
        return w;
    }

    /// The open world with a wall between start and goal, open at the top and bottom ends 1 m wide.
    World walledWorld()
    {
        World w = openWorld();
        w.name = "walled";
        w.obstacles.push_back({{10, 5}, 0.5, 8.0, 0.0});
        return w;
    }
}  // namespace

TEST(TimeToCover, AcceleratesToTheTopSpeedThenHoldsIt)
{
    // From rest: 3.5 s to reach 0.7 m/s over 1.225 m, then the rest at 0.7 m/s.
    EXPECT_NEAR(timeToCover(10.0, 0.0, 0.7, 0.2), 3.5 + (10.0 - 1.225) / 0.7, 1e-12);
    EXPECT_NEAR(timeToCover(10.0, 0.0, 0.7, 0.2) - 10.0 / 0.7, 0.7 / (2 * 0.2), 1e-12);
    // Shorter than the ramp: d = a t^2 / 2.
    EXPECT_NEAR(timeToCover(0.4, 0.0, 0.7, 0.2), 2.0, 1e-12);
    // At the top speed, or reversing at it, the plain bound.
    EXPECT_NEAR(timeToCover(7.0, 0.7, 0.7, 0.2), 10.0, 1e-12);
    EXPECT_NEAR(timeToCover(7.0, -0.7, 0.7, 0.2), 10.0, 1e-12);
    EXPECT_EQ(timeToCover(-1.0, 0.3, 0.7, 0.2), 0.0);
    // Faster now, sooner there; never below distance / top speed.
    double previous = std::numeric_limits<double>::infinity();
    for (double v = 0.0; v <= 0.7; v += 0.05)
    {
        const double t = timeToCover(5.0, v, 0.7, 0.2);
        EXPECT_LE(t, previous);
        EXPECT_GE(t, 5.0 / 0.7 - 1e-12);
        previous = t;
    }
}

TEST(WavefrontDistance, EqualsTheStraightLineInOpenSpace)
{
    const World w = openWorld();
    const WavefrontDistance wave(w, w.goalCentre, w.goalRadius);
    EXPECT_EQ(wave.blockedCells(), 0u);
    EXPECT_EQ(wave.reachedCells(), wave.cells());
    for (double x = 0.5; x < 20; x += 1.7)
        for (double y = 0.5; y < 10; y += 1.3)
            EXPECT_DOUBLE_EQ(wave.distance(x, y), distanceToDisc({x, y}, w.goalCentre, w.goalRadius));
}

TEST(WavefrontDistance, GoesAroundAWallAndStaysBelowTheWayAround)
{
    const World w = walledWorld();
    const WavefrontDistance wave(w, w.goalCentre, w.goalRadius);
    EXPECT_GT(wave.blockedCells(), 0u);
    const double straight = distanceToDisc({2, 5}, w.goalCentre, w.goalRadius);
    // The way around the wall's end: start to the end (10, 9.0), then to the goal disc.
    const double around = std::hypot(8.0, 4.0) + std::hypot(8.0, 4.0) - w.goalRadius;
    const double d = wave.distance(2, 5);
    EXPECT_GT(d, straight + 1.0) << "the wall should lengthen the bound";
    EXPECT_LE(d, around);
    // Off the grid, and NaN, fall back to the straight line; nothing is infinite.
    EXPECT_DOUBLE_EQ(wave.distance(-5, 5), distanceToDisc({-5, 5}, w.goalCentre, w.goalRadius));
    EXPECT_TRUE(std::isinf(wave.distance(std::nan(""), 5)));
    EXPECT_TRUE(std::isfinite(wave.distance(10, 5))) << "a point inside the wall gets the straight-line bound";
}

TEST(WavefrontDistance, WithAClearanceGoesAroundAGapNarrowerThanTheBody)
{
    // A wall across the world with a 0.3 m gap at y = 5, and a 1 m way over its top: the vehicle's clearance
    // (0.264 m for the 0.6 m wide body) closes the gap, not the way over the top.
    World w = openWorld();
    w.obstacles.push_back({{10, 2.425}, 0.5, 4.85, 0.0});  // y in [0, 4.85]
    w.obstacles.push_back({{10, 7.075}, 0.5, 3.85, 0.0});  // y in [5.15, 9]
    const WavefrontDistance through(w, w.goalCentre, w.goalRadius);
    const WavefrontDistance cleared(w, w.goalCentre, w.goalRadius, 0.0, 0.264);
    EXPECT_DOUBLE_EQ(cleared.clearance(), 0.264);
    EXPECT_GT(cleared.blockedCells(), through.blockedCells());
    const double straight = distanceToDisc({2, 5}, w.goalCentre, w.goalRadius);
    const double around = 2 * std::hypot(8.0, 4.5) - w.goalRadius;  // over (10, 9.5)
    EXPECT_LT(through.distance(2, 5), straight + 0.5) << "without a clearance the bound goes through the gap";
    EXPECT_GT(cleared.distance(2, 5), straight + 1.0) << "with it, around the wall";
    EXPECT_LE(cleared.distance(2, 5), around);
    // The goal disc's own cells stay seeds next to a wall: a goal against the wall is still reached.
    const WavefrontDistance nearWall(w, {10.6, 2.0}, 0.3, 0.0, 0.264);
    EXPECT_LT(nearWall.distance(12, 2), distanceToDisc({12, 2}, {10.6, 2.0}, 0.3) + 0.5);
    EXPECT_THROW(WavefrontDistance(w, {1, 1}, 0.5, 0.0, -0.1), std::invalid_argument);
    EXPECT_THROW(WavefrontDistance(w, {1, 1}, 0.5, 0.0, std::nan("")), std::invalid_argument);
}

TEST(WavefrontDistance, RefusesBadTargetsAndResolutions)
{
    const World w = openWorld();
    EXPECT_THROW(WavefrontDistance(w, {std::nan(""), 1}, 0.5), std::invalid_argument);
    EXPECT_THROW(WavefrontDistance(w, {1, 1}, -0.5), std::invalid_argument);
    EXPECT_THROW(WavefrontDistance(w, {1, 1}, 0.5, -0.1), std::invalid_argument);
    EXPECT_THROW(WavefrontDistance(w, {1, 1}, 0.5, std::numeric_limits<double>::infinity()), std::invalid_argument);
    // A world far larger than the finest grid allows gets coarser cells, within the cell limit.
    World big = openWorld();
    big.xMax = 300;
    big.yMax = 300;
    const WavefrontDistance coarse(big, {150, 150}, 0.5);
    EXPECT_GT(coarse.resolution(), WavefrontDistance::kFinestResolution);
    EXPECT_LE(coarse.cells(), WavefrontDistance::kMaxCells);
}

namespace
{
    /// Solves `world` with DIRT and the paper's heuristic (so the bounds under test do not shape the paths they are
    /// checked on), then checks along the path found, at every state, that the cost-to-go bound is at most the time
    /// left and the cost-to-come bound at most the time elapsed, for every combination of the options.
    void expectAdmissibleAlongFoundPath(const World &world, const ProblemOptions &problemOptions, std::uint32_t seed)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        TreadedVehicleProblem problem(world, problemOptions);
        DirtProblemOptions paper;
        paper.timeBounds = {false, false};
        reseedOmpl(seed);
        auto dirt = makeDirt(problem, {}, paper);
        dirt->setMaxIterations(20000);
        problem.setup().setPlanner(dirt);
        problem.setup().setup();
        problem.setup().solve(ob::plannerNonTerminatingCondition());
        ASSERT_TRUE(problem.setup().haveExactSolutionPath()) << world.name << " obstacles " << world.obstacles.size() << " iterations " << dirt->statistics().iterations << " nodes " << dirt->statistics().activeNodes;
        oc::PathControl path = problem.setup().getSolutionPath();
        ASSERT_TRUE(path.check());
        path.interpolate();  // every propagation step
        const double dt = problem.spaceInformation()->getPropagationStepSize();
        const std::size_t n = path.getStateCount();
        for (const TimeBoundOptions options :
             {TimeBoundOptions{false, false, false}, TimeBoundOptions{true, false, false},
              TimeBoundOptions{false, true, false}, TimeBoundOptions{true, true, false},
              TimeBoundOptions{true, false, true}, TimeBoundOptions{true, true, true}})
        {
            const TreadedTimeBounds bounds(problem, options);
            for (std::size_t i = 0; i < n; ++i)
            {
                const double elapsed = static_cast<double>(i) * dt, left = static_cast<double>(n - 1 - i) * dt;
                ASSERT_LE(bounds.costToGo(path.getState(i)), left + 1e-9)
                    << world.name << " state " << i << " wavefront " << options.wavefront << " acceleration "
                    << options.acceleration << " clearance " << options.wavefrontClearance;
                ASSERT_LE(bounds.costToCome(path.getState(i), path.getState(0)), elapsed + 1e-9)
                    << world.name << " state " << i << " wavefront " << options.wavefront << " acceleration "
                    << options.acceleration << " clearance " << options.wavefrontClearance;
            }
        }
    }

    /// The walled world as an occupancy grid of 0.1 m cells: a wall of blocked cells from the bottom to y = 7 m,
    /// so that the way goes over its top.
    World walledGridWorld()
    {
        const int width = 200, height = 100;
        std::vector<std::uint8_t> cells(static_cast<std::size_t>(width) * height, 0);
        for (int j = 0; j < 70; ++j)
            for (int i = 98; i < 102; ++i)
                cells[static_cast<std::size_t>(j) * width + i] = 1;
        World world = gridWorld(cells, width, height, 0.1, {0.0, 0.0}, "walled_grid");
        setStart(world, 2.0, 5.0, 0.0);
        setGoal(world, {18.0, 5.0}, 0.5);
        return world;
    }
}  // namespace

class TimeBoundsAdmissibility : public ::testing::TestWithParam<int>
{
};

TEST_P(TimeBoundsAdmissibility, NeverExceedTheRemainingOrElapsedTimeAlongFoundPaths)
{
    // Random worlds of the training family with a way through.
    RandomWorldOptions solvable;
    solvable.requirePassage = true;
    const World world = generateRandomWorld(77, static_cast<std::uint64_t>(GetParam()), solvable);
    ProblemOptions problemOptions;  // both integrators: odd worlds explicit Euler, even ones RK4
    if (GetParam() % 2 == 1)
        problemOptions.vehicle.integrator = Integrator::Euler;
    expectAdmissibleAlongFoundPath(world, problemOptions, 100 + static_cast<std::uint32_t>(GetParam()));
}

INSTANTIATE_TEST_SUITE_P(RandomWorlds, TimeBoundsAdmissibility, ::testing::Range(0, 8));

TEST(TimeBoundsAdmissibility, HoldOnMaps)
{
    // The wavefront runs over the map's own cells: a wall of cells it must go round, and the shipped depot map.
    expectAdmissibleAlongFoundPath(walledGridWorld(), {}, 200);
    expectAdmissibleAlongFoundPath(depotProblemWorld(), {}, 201);
}

TEST(WavefrontDistance, RunsOverTheMapsOwnCells)
{
    const World walled = walledGridWorld();
    const WavefrontDistance wave(walled, walled.goalCentre, walled.goalRadius);
    EXPECT_DOUBLE_EQ(wave.resolution(), 0.1);
    EXPECT_EQ(wave.cells(), 200u * 100u);
    EXPECT_EQ(wave.blockedCells(), walled.grid->blockedCount());
    // Behind the wall the way goes over its top: well above the straight line.
    const double straight = distanceToDisc({9.0, 1.0}, walled.goalCentre, walled.goalRadius);
    EXPECT_GT(wave.distance(9.0, 1.0), straight + 2.0);
    const World depot = depotProblemWorld();
    const WavefrontDistance depotWave(depot, depot.goalCentre, depot.goalRadius);
    EXPECT_DOUBLE_EQ(depotWave.resolution(), 0.05);
    EXPECT_EQ(depotWave.blockedCells(), depot.grid->blockedCount());
}

TEST(TimeBounds, AreDirtParametersOfTheTreadedProblem)
{
    TreadedVehicleProblem problem(walledWorld());
    auto dirt = makeDirt(problem);
    ASSERT_TRUE(dirt->params().hasParam("wavefront_heuristic"));
    ASSERT_TRUE(dirt->params().hasParam("acceleration_heuristic"));
    EXPECT_EQ(dirt->params()["wavefront_heuristic"].getValue(), "1");
    EXPECT_TRUE(dirt->params().setParam("wavefront_heuristic", "0"));
    EXPECT_EQ(dirt->params()["wavefront_heuristic"].getValue(), "0");
    EXPECT_TRUE(dirt->params().setParam("acceleration_heuristic", "false"));
    EXPECT_EQ(dirt->params()["acceleration_heuristic"].getValue(), "0");
    // Dominance by the direction of motion, in sectors (0: off).
    EXPECT_EQ(dirt->params()["motion_sectors"].getValue(), "0");
    EXPECT_TRUE(dirt->params().setParam("motion_sectors", "8"));
    EXPECT_EQ(dirt->params()["motion_sectors"].getValue(), "8");
    EXPECT_THROW(dirt->params().setParam("motion_sectors", "100"), ompl::Exception);
    // The research implementation's heuristic speed replaces the bounds: no switches then.
    DirtProblemOptions parity;
    parity.heuristicSpeed = 1.0;
    EXPECT_FALSE(makeDirt(problem, {}, parity)->params().hasParam("wavefront_heuristic"));
}

TEST(TimeBounds, InformedSamplesCoverTheInformedSetAndStayInTheEllipseAndTheWorld)
{
    // Direct informed sampling draws from an ellipse that must hold every state of the informed set
    // {costToCome + costToGo <= bound}: uniform states of the world that are in the set are all inside it, and
    // every drawn state is inside the ellipse, the world and the space's bounds, for each option.
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (const World &world : {walledWorld(), depotProblemWorld()})
    {
        TreadedVehicleProblem problem(world);
        problem.setup().setup();
        const auto &si = problem.spaceInformation();
        ob::ScopedState<> start(si->getStateSpace());
        start = problem.setup().getProblemDefinition()->getStartState(0);
        const TreadedState s = TreadedStateSpace::read(start.get());
        const double vTop = maxPlanarSpeed(problem.options().vehicle);
        const double straight = std::hypot(world.goalCentre.x - s.x, world.goalCentre.y - s.y);
        ompl::RNG rng(7);
        const ob::StateSamplerPtr uniform = si->allocStateSampler();
        ob::ScopedState<> state(si->getStateSpace());
        for (const TimeBoundOptions options : {TimeBoundOptions{false, false}, TimeBoundOptions{true, true}})
        {
            const TreadedTimeBounds bounds(problem, options);
            const double margin = options.acceleration ? 0.5 * vTop * si->getPropagationStepSize() : 0.0;
            for (const double stretch : {1.05, 1.3, 2.0})
            {
                const double bound = stretch * straight / vTop;
                const double sum = vTop * bound + 2 * margin + world.goalRadius;
                const auto focalSum = [&](const TreadedState &t) {
                    return std::hypot(t.x - s.x, t.y - s.y) +
                           std::hypot(t.x - world.goalCentre.x, t.y - world.goalCentre.y);
                };
                unsigned int informed = 0, drawn = 0;
                for (int i = 0; i < 4000; ++i)
                {
                    uniform->sampleUniform(state.get());
                    if (bounds.costToCome(state.get(), start.get()) + bounds.costToGo(state.get()) <= bound)
                    {
                        ++informed;
                        ASSERT_LE(focalSum(TreadedStateSpace::read(state.get())), sum + 1e-9) << world.name;
                    }
                    if (!bounds.sampleInformed(state.get(), start.get(), bound, *uniform, rng))
                        continue;
                    ++drawn;
                    const TreadedState t = TreadedStateSpace::read(state.get());
                    ASSERT_LE(focalSum(t), sum + 1e-9) << world.name;
                    ASSERT_TRUE(world.inBounds({t.x, t.y})) << world.name;
                    ASSERT_TRUE(si->satisfiesBounds(state.get())) << world.name;
                }
                EXPECT_GT(informed, 0u) << world.name << " stretch " << stretch;
                if (stretch == 1.05)  // larger ellipses may cover more than the world: not drawn from then
                {
                    EXPECT_GT(drawn, 0u) << world.name << " stretch " << stretch;
                }
            }
            // Below the straight-line time the ellipse is empty.
            EXPECT_FALSE(bounds.sampleInformed(state.get(), start.get(), 0.5 * straight / vTop, *uniform, rng));
        }
    }
}
