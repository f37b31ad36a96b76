// Exact footprint collision on occupancy grids: OccupancyGrid::touchesBlocked() equals a brute-force reference (the
// separating-axis test of the body against every blocked square near it) on random poses of both real maps, agrees
// with dense samples of the body, and the validity checker's distance-grid pre-check never changes an answer.

#include "MapTestSupport.h"

#include "ompl_dirt/collision/ObstacleDistanceGrid.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ompl_dirt;
using namespace ompl_dirt::test;

namespace
{
    const Footprint kFootprint;

    /// Whether one of 31 x 21 points spread over the body (its edges included) lies in a blocked cell: it may miss
    /// a sliver of a cell, never invent one.
    bool sampledTouches(const OccupancyGrid &grid, const OrientedBox &body)
    {
        const double c = std::cos(body.yaw), s = std::sin(body.yaw);
        for (int a = 0; a <= 30; ++a)
            for (int b = 0; b <= 20; ++b)
            {
                const double u = (a / 30.0 - 0.5) * body.sizeX, v = (b / 20.0 - 0.5) * body.sizeY;
                if (grid.blockedAt({body.centre.x + c * u - s * v, body.centre.y + s * u + c * v}))
                    return true;
            }
        return false;
    }

    struct Pose
    {
        double x, y, theta;
    };

    /// Poses uniform in `area`, seeded.
    std::vector<Pose> randomPoses(const AxisAlignedBounds &area, std::size_t count, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> ux(area.xMin, area.xMax), uy(area.yMin, area.yMax), ut(-M_PI, M_PI);
        std::vector<Pose> poses(count);
        for (Pose &p : poses)
            p = {ux(rng), uy(rng), ut(rng)};
        return poses;
    }

    /// Compares on 20000 poses in `area`; at least `minShare` of them must be touching and as many clear.
    void expectExactDecisions(const World &world, const AxisAlignedBounds &area, unsigned seed, double minShare)
    {
        const OccupancyGrid &grid = *world.grid;
        ProblemOptions exactOnly;
        exactOnly.validity.useDistanceGrid = false;
        const TreadedVehicleProblem screened(world), exact(world, exactOnly);
        ASSERT_TRUE(screened.validityChecker().usesDistanceGrid());
        std::size_t touching = 0, sampledMisses = 0;
        for (const Pose &p : randomPoses(area, 20000, seed))
        {
            const OrientedBox body{{p.x, p.y}, kFootprint.length, kFootprint.width, p.theta};
            const bool reference = bruteForceTouches(grid, body);
            ASSERT_EQ(grid.touchesBlocked(body), reference) << world.name << " at " << p.x << ", " << p.y << ", "
                                                            << p.theta;
            const bool sampled = sampledTouches(grid, body);
            ASSERT_FALSE(sampled && !reference) << world.name << " at " << p.x << ", " << p.y;
            sampledMisses += reference && !sampled;
            touching += reference;
            const bool valid = world.inBounds({p.x, p.y}) && !reference;
            ASSERT_EQ(screened.validityChecker().isPoseValid(p.x, p.y, p.theta), valid)
                << world.name << " at " << p.x << ", " << p.y << ", " << p.theta;
            ASSERT_EQ(exact.validityChecker().isPoseValid(p.x, p.y, p.theta), valid);
        }
        // Both answers occur often, and the dense samples see nearly every touch.
        EXPECT_GE(touching, minShare * 20000) << world.name;
        EXPECT_LE(touching, (1.0 - minShare) * 20000) << world.name;
        EXPECT_LT(sampledMisses, touching / 20) << world.name;
        const ValidityCheckCounters counters = screened.validityChecker().counters();
        EXPECT_GT(counters.gridFree + counters.gridCollision, counters.calls / 2) << world.name;
    }
}  // namespace

TEST(GridCollision, DepotDecisionsEqualTheBruteForceReference)
{
    const World world = depotProblemWorld();
    expectExactDecisions(world, {world.xMin - 1, world.yMin - 1, world.xMax + 1, world.yMax + 1}, 1, 0.1);
}

TEST(GridCollision, SandboxDecisionsEqualTheBruteForceReference)
{
    // The arena, its unknown surroundings blocked; and the whole map with unknown cells free.
    const World world = sandboxProblemWorld();
    expectExactDecisions(world, {-3.5, -3.5, 3.5, 3.5}, 2, 0.05);
    World open = gridWorld(loadOccupancyMap(sandboxYaml(), OccupancyMapOptions{true}), "tb3_sandbox_open");
    setStart(open, -1.7, 0.55, 0.0);
    setGoal(open, {1.9, 0.55}, 0.4);
    expectExactDecisions(open, {-3.5, -3.5, 3.5, 3.5}, 3, 0.05);
}

namespace
{
    /// Poses whose centre lies within `reach` (m) of a blocked cell's centre, seeded: the states the distance
    /// grid's centre test leaves to the pieces of the body and to the exact test of their halves.
    std::vector<Pose> posesNearBlockedCells(const OccupancyGrid &grid, double reach, std::size_t count, unsigned seed)
    {
        const std::vector<float> distances = grid.blockedCentreDistances();
        std::vector<std::size_t> near;
        for (std::size_t c = 0; c < distances.size(); ++c)
            if (distances[c] > 0.0f && distances[c] <= reach)
                near.push_back(c);
        std::mt19937 rng(seed);
        std::uniform_int_distribution<std::size_t> pick(0, near.size() - 1);
        std::uniform_real_distribution<double> within(0.0, 1.0), ut(-M_PI, M_PI);
        std::vector<Pose> poses(count);
        const double r = grid.resolution();
        for (Pose &p : poses)
        {
            const std::size_t c = near[pick(rng)];
            const double i = static_cast<double>(c % static_cast<std::size_t>(grid.width()));
            const double j = static_cast<double>(c / static_cast<std::size_t>(grid.width()));
            p = {grid.origin().x + (i + within(rng)) * r, grid.origin().y + (j + within(rng)) * r, ut(rng)};
        }
        return poses;
    }
}  // namespace

TEST(GridCollision, NearWallsTheScreenedCheckEqualsTheReference)
{
    for (const World &world : {depotProblemWorld(), sandboxProblemWorld()})
    {
        const TreadedVehicleProblem screened(world);
        std::size_t touching = 0;
        for (const Pose &p : posesNearBlockedCells(*world.grid, 0.6, 20000, 7))
        {
            const OrientedBox body{{p.x, p.y}, kFootprint.length, kFootprint.width, p.theta};
            const bool reference = bruteForceTouches(*world.grid, body);
            touching += reference;
            const bool valid = world.inBounds({p.x, p.y}) && !reference;
            ASSERT_EQ(screened.validityChecker().isPoseValid(p.x, p.y, p.theta), valid)
                << world.name << " at " << p.x << ", " << p.y << ", " << p.theta;
        }
        // Both answers are common there, and the pieces and the halves decide a share of them.
        EXPECT_GT(touching, 20000u / 10) << world.name;
        EXPECT_LT(touching, 20000u * 9 / 10) << world.name;
        const ValidityCheckCounters counters = screened.validityChecker().counters();
        EXPECT_GT(counters.fclCalls, 0u) << world.name;
        EXPECT_GT(counters.gridFree + counters.gridCollision, counters.calls / 4) << world.name;
    }
}

TEST(GridCollision, TouchingCountsAndSpaceOffTheGridIsFree)
{
    // One occupied cell, [0, 0.5] x [0, 0.5], in a 4 x 4 map from (-1, -1).
    std::vector<std::uint8_t> cells(16, 0);
    cells[2 * 4 + 2] = 1;
    const World world = gridWorld(cells, 4, 4, 0.5, {-1.0, -1.0});
    const OccupancyGrid &grid = *world.grid;
    // A 0.9 x 0.6 body whose front edge lies on x = 0 or just short of it; and one whose corner is on the cell's.
    EXPECT_TRUE(grid.touchesBlocked({{-0.45, 0.25}, 0.9, 0.6, 0.0}));
    EXPECT_FALSE(grid.touchesBlocked({{-0.45 - 1e-9, 0.25}, 0.9, 0.6, 0.0}));
    EXPECT_TRUE(grid.touchesBlocked({{0.95, 0.8}, 0.9, 0.6, 0.0}));
    EXPECT_FALSE(grid.touchesBlocked({{0.95 + 1e-9, 0.8 + 1e-9}, 0.9, 0.6, 0.0}));
    // A body rotated by 45 degrees whose corner points at the cell's corner (0.5, 0.5) from the upper right.
    const double half = std::hypot(0.45, 0.3);
    const double toCorner = std::atan2(0.3, 0.45);
    const double yaw = M_PI / 4 + M_PI - toCorner;
    const Point2 centre{0.5 + half * std::cos(M_PI / 4), 0.5 + half * std::sin(M_PI / 4)};
    EXPECT_TRUE(grid.touchesBlocked({centre, 0.9, 0.6, yaw}));
    EXPECT_FALSE(grid.touchesBlocked({{centre.x + 1e-6, centre.y + 1e-6}, 0.9, 0.6, yaw}));
    // Beyond the map's edge nothing is blocked, and a body reaching out of it is valid.
    EXPECT_FALSE(grid.touchesBlocked({{-1.2, -1.2}, 0.9, 0.6, 0.3}));
}

TEST(GridCollision, BoxesBesideTheGridStillCount)
{
    World world = depotProblemWorld();
    world.obstacles.push_back({{10.0, 7.5}, 1.0, 1.0, 0.3});
    const TreadedVehicleProblem problem(world);
    EXPECT_FALSE(problem.validityChecker().isPoseValid(10.0, 7.5, 0.0));
    EXPECT_FALSE(problem.validityChecker().isPoseValidFclOnly(10.0, 8.3, 0.0));
    EXPECT_TRUE(problem.validityChecker().isPoseValid(12.0, 7.5, 0.0));
    EXPECT_THROW(setStart(world, 10.0, 7.5, 0.0), WorldFileError);
}

TEST(GridCollision, DistanceGridBoundsTheDistanceToBlockedSquares)
{
    const World world = loadWorld(depotYaml());
    const ObstacleDistanceGrid distances(world, 0.1, 1.0);
    EXPECT_DOUBLE_EQ(distances.resolution(), 0.05);
    EXPECT_NEAR(distances.slack(), 0.05 * std::sqrt(0.5), 1e-12);
    const OccupancyGrid &grid = *world.grid;
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> ui(0, grid.width() - 1), uj(0, grid.height() - 1);
    for (int k = 0; k < 300; ++k)
    {
        const int i = ui(rng), j = uj(rng);
        const Point2 p{(i + 0.5) * 0.05, (j + 0.5) * 0.05};
        // The true distance to the blocked squares, by brute force within 1.2 m.
        double truth = 1.2;
        for (int b = std::max(0, j - 24); b <= std::min(grid.height() - 1, j + 24); ++b)
            for (int a = std::max(0, i - 24); a <= std::min(grid.width() - 1, i + 24); ++a)
                if (grid.blocked(a, b))
                    truth = std::min(truth, OrientedBox{{(a + 0.5) * 0.05, (b + 0.5) * 0.05}, 0.05, 0.05, 0.0}
                                                .distanceTo(p));
        const double stored = distances.distanceNear(p.x, p.y);
        EXPECT_LE(stored, truth + 1e-5) << i << ", " << j;
        if (truth < 0.9)
        {
            EXPECT_GE(stored + distances.slack() + distances.quantum(), truth - 1e-5) << i << ", " << j;
        }
    }
}
