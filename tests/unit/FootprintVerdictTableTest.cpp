// The validity checker's verdicts per cell part and heading sector (FootprintVerdictTable) on occupancy-grid maps:
// every verdict equals the brute-force reference (the separating-axis test of the body against every blocked square
// near it) on seeded random poses of both real maps, as they are and turned (origin yaw other than 0), and so do the
// checker's decisions with the table, from one thread and from two sharing it; the table decides most poses near
// walls; its layout is coarser, then absent, for maps whose covered cells would take too much memory.

#include "MapTestSupport.h"

#include "ompl_dirt/collision/FootprintVerdictTable.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <thread>

using namespace ompl_dirt;
using namespace ompl_dirt::test;

namespace
{
    const Footprint kFootprint;

    struct Pose
    {
        double x, y, theta;
    };

    /// The map of `world` turned by `yaw` (rad) about its origin, its start and goal turned with it.
    World turnedMapWorld(const World &world, double yaw)
    {
        const OccupancyGrid &map = *world.grid;
        std::vector<CellState> cells;
        cells.reserve(static_cast<std::size_t>(map.width()) * map.height());
        for (int j = 0; j < map.height(); ++j)
            for (int i = 0; i < map.width(); ++i)
                cells.push_back(map.state(i, j));
        World turned = gridWorld(OccupancyGrid(map.width(), map.height(), map.resolution(), map.origin(),
                                               std::move(cells), map.unknownIsFree(), yaw),
                                 world.name + "_turned");
        const Point2 start = turned.grid->toWorld({world.startX, world.startY});
        setStart(turned, start.x, start.y, world.startTheta + yaw);
        setGoal(turned, turned.grid->toWorld(world.goalCentre), world.goalRadius);
        return turned;
    }

    /// Half of `count` poses uniform in the world's bounds enlarged by 1 m, half centred in the free cells within
    /// 0.6 m of a blocked one (where the distance screen leaves the body to the table), headings uniform; seeded.
    std::vector<Pose> mixedPoses(const World &world, std::size_t count, unsigned seed)
    {
        const OccupancyGrid &map = *world.grid;
        const std::vector<float> distances = map.blockedCentreDistances();
        std::vector<std::size_t> near;
        for (std::size_t c = 0; c < distances.size(); ++c)
            if (distances[c] > 0.0f && distances[c] <= 0.6f)
                near.push_back(c);
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> ux(world.xMin - 1, world.xMax + 1), uy(world.yMin - 1, world.yMax + 1);
        std::uniform_real_distribution<double> within(0.0, 1.0), ut(-M_PI, M_PI);
        std::uniform_int_distribution<std::size_t> pick(0, near.size() - 1);
        std::vector<Pose> poses(count);
        for (std::size_t k = 0; k < count; ++k)
        {
            if (k % 2 == 0)
            {
                poses[k] = {ux(rng), uy(rng), ut(rng)};
                continue;
            }
            const std::size_t c = near[pick(rng)];
            const double i = static_cast<double>(c % static_cast<std::size_t>(map.width()));
            const double j = static_cast<double>(c / static_cast<std::size_t>(map.width()));
            const Point2 p = map.toWorld({map.origin().x + (i + within(rng)) * map.resolution(),
                                          map.origin().y + (j + within(rng)) * map.resolution()});
            poses[k] = {p.x, p.y, ut(rng)};
        }
        return poses;
    }

    /// Which poses touch a blocked cell, by brute force.
    std::vector<bool> referenceTouching(const OccupancyGrid &map, const std::vector<Pose> &poses)
    {
        std::vector<bool> touching(poses.size());
        for (std::size_t k = 0; k < poses.size(); ++k)
            touching[k] = bruteForceTouches(map, {{poses[k].x, poses[k].y}, kFootprint.length, kFootprint.width,
                                                  poses[k].theta});
        return touching;
    }

    /// The table's verdicts and the checker's decisions on 40,000 poses of `world` equal the reference; the table
    /// decides at least `minDecided` of the poses near walls that reach it.
    void expectVerdictsEqualTheReference(const World &world, unsigned seed, double minDecided)
    {
        const TreadedVehicleProblem problem(world);
        const WorldValidityChecker &checker = problem.validityChecker();
        const FootprintVerdictTable *table = checker.verdictTable();
        ASSERT_NE(table, nullptr) << world.name;
        EXPECT_EQ(table->subdivisions(), 2) << world.name;
        const std::vector<Pose> poses = mixedPoses(world, 40000, seed);
        const std::vector<bool> touching = referenceTouching(*world.grid, poses);
        std::size_t nearWalls = 0, decided = 0, touches = 0;
        for (std::size_t k = 0; k < poses.size(); ++k)
        {
            const Pose &p = poses[k];
            const auto verdict = table->verdict(p.x, p.y, p.theta);
            if (verdict != FootprintVerdictTable::Verdict::Exact)
            {
                ASSERT_EQ(verdict == FootprintVerdictTable::Verdict::Blocked, touching[k])
                    << world.name << " at " << p.x << ", " << p.y << ", " << p.theta;
            }
            const bool valid = world.inBounds({p.x, p.y}) && !touching[k];
            ASSERT_EQ(checker.isPoseValid(p.x, p.y, p.theta), valid)
                << world.name << " at " << p.x << ", " << p.y << ", " << p.theta;
            if (k % 2 == 1)
            {
                ++nearWalls;
                decided += verdict != FootprintVerdictTable::Verdict::Exact;
                touches += touching[k];
            }
        }
        // Near walls both answers are common, and the table settles most of them.
        EXPECT_GT(touches, nearWalls / 10) << world.name;
        EXPECT_LT(touches, nearWalls * 9 / 10) << world.name;
        EXPECT_GE(decided, minDecided * nearWalls) << world.name;
    }
}  // namespace

TEST(FootprintVerdictTable, DepotVerdictsEqualTheBruteForceReference)
{
    expectVerdictsEqualTheReference(depotProblemWorld(), 11, 0.8);
}

TEST(FootprintVerdictTable, SandboxVerdictsEqualTheBruteForceReference)
{
    expectVerdictsEqualTheReference(sandboxProblemWorld(), 12, 0.7);
}

TEST(FootprintVerdictTable, TurnedMapsVerdictsEqualTheBruteForceReference)
{
    expectVerdictsEqualTheReference(turnedMapWorld(depotProblemWorld(), 0.5), 13, 0.8);
    expectVerdictsEqualTheReference(turnedMapWorld(sandboxProblemWorld(), -2.2), 14, 0.7);
}

TEST(FootprintVerdictTable, TwoThreadsSharingTheTableDecideAsTheReference)
{
    // Both threads start on an empty table and ask for the same sets at once: each verdict is decided alike by
    // whichever thread gets there first.
    const World world = turnedMapWorld(depotProblemWorld(), 1.1);
    const TreadedVehicleProblem problem(world);
    const WorldValidityChecker &checker = problem.validityChecker();
    const std::vector<Pose> poses = mixedPoses(world, 20000, 15);
    const std::vector<bool> touching = referenceTouching(*world.grid, poses);
    std::size_t mismatches[2] = {0, 0};
    const auto check = [&](std::size_t thread) {
        for (std::size_t k = 0; k < poses.size(); ++k)
        {
            const Pose &p = poses[k];
            const bool valid = world.inBounds({p.x, p.y}) && !touching[k];
            mismatches[thread] += checker.isPoseValid(p.x, p.y, p.theta) != valid;
        }
    };
    std::thread other(check, 1);
    check(0);
    other.join();
    EXPECT_EQ(mismatches[0], 0u);
    EXPECT_EQ(mismatches[1], 0u);
}

TEST(FootprintVerdictTable, HugeMapsGetACoarserLayoutOrNone)
{
    // Every cell left to the table: a million cells take 16 MiB at one part a cell (64 MiB at four), four million
    // would take 64 MiB even so, and get no table: every pose is then left to the screens and the exact test.
    const auto mapOf = [](int side) {
        std::vector<CellState> cells(static_cast<std::size_t>(side) * side, CellState::Free);
        cells[0] = CellState::Occupied;
        return std::make_shared<const OccupancyGrid>(side, side, 0.05, Point2{0.0, 0.0}, std::move(cells));
    };
    const auto everyCell = [](int, int) { return FootprintVerdictTable::Verdict::Exact; };
    const FootprintVerdictTable million(mapOf(1024), kFootprint, everyCell);
    EXPECT_EQ(million.subdivisions(), 1);
    EXPECT_EQ(million.coveredCells(), 1024u * 1024u);
    EXPECT_EQ(million.verdictBytes(), (1024u * 1024u + 2u) * 16u);  // and the blocks of whole Free and Blocked cells
    EXPECT_EQ(million.verdict(0.2, 0.2, 0.0), FootprintVerdictTable::Verdict::Blocked);
    EXPECT_EQ(million.verdict(20.0, 20.0, 0.0), FootprintVerdictTable::Verdict::Free);
    const FootprintVerdictTable fourMillion(mapOf(2048), kFootprint, everyCell);
    EXPECT_EQ(fourMillion.subdivisions(), 0);
    EXPECT_EQ(fourMillion.verdictBytes(), 0u);
    EXPECT_EQ(fourMillion.verdict(20.0, 20.0, 0.0), FootprintVerdictTable::Verdict::Exact);
    // On the depot the table decides by set the cells near walls only, four parts each.
    const TreadedVehicleProblem depot(depotProblemWorld());
    const FootprintVerdictTable &table = *depot.validityChecker().verdictTable();
    const OccupancyGrid &map = *depot.world().grid;
    EXPECT_EQ(table.subdivisions(), 2);
    EXPECT_LT(table.coveredCells(), static_cast<std::size_t>(map.width()) * static_cast<std::size_t>(map.height()) / 4);
    EXPECT_EQ(table.verdictBytes(), (table.coveredCells() + 2u) * 64u);
}

TEST(FootprintVerdictTable, OffTheCoveredCellsAndForHugeHeadingsEveryPoseIsExact)
{
    const TreadedVehicleProblem depot(depotProblemWorld());
    const FootprintVerdictTable &table = *depot.validityChecker().verdictTable();
    const World &world = depot.world();
    EXPECT_EQ(table.verdict(world.xMin - 1.0, 5.0, 0.0), FootprintVerdictTable::Verdict::Exact);
    EXPECT_EQ(table.verdict(world.xMax, world.yMax, 0.0), FootprintVerdictTable::Verdict::Exact);
    EXPECT_EQ(table.verdict(std::nan(""), 5.0, 0.0), FootprintVerdictTable::Verdict::Exact);
    // A pose near a wall whose verdict at heading 0 is Free or Blocked.
    Point2 nearWall{kUnsetCoordinate, kUnsetCoordinate};
    for (const Pose &p : mixedPoses(world, 200, 16))
        if (table.verdict(p.x, p.y, 0.0) != FootprintVerdictTable::Verdict::Exact)
            nearWall = {p.x, p.y};
    ASSERT_FALSE(std::isnan(nearWall.x));
    EXPECT_EQ(table.verdict(nearWall.x, nearWall.y, 1e4), FootprintVerdictTable::Verdict::Exact);
    // A heading and the same heading a whole number of turns away share their sector.
    for (const double theta : {0.3, -2.0, 3.1})
        EXPECT_EQ(table.verdict(nearWall.x, nearWall.y, theta),
                  table.verdict(nearWall.x, nearWall.y, theta + 8.0 * M_PI));
}
