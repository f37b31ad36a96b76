#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/TimeHeuristic.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <cmath>
#include <random>
#include <set>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace ompl_dirt;

namespace
{
    constexpr double kTopSpeed = 0.7;
    constexpr double kRaster = 0.05;  // LocalMapExtractor's default raster resolution
    /// A point and the centre of the raster cell containing it are at most this far apart.
    const double kRasterHalfDiagonal = kRaster * std::sqrt(0.5);

    World emptyWorld()
    {
        World world;  // bounds [-10, 30]^2, goal (20, 20) radius 0.5
        world.name = "empty";
        return world;
    }

    /// Both maps of one extraction, plus the cell-centre geometry of the header, computed independently.
    struct Maps
    {
        std::vector<float> occupancy, heuristic;
    };

    Maps extract(const LocalMapExtractor &extractor, const TreadedState &state)
    {
        const std::size_t cells = static_cast<std::size_t>(extractor.parameters().size) * extractor.parameters().size;
        Maps maps{std::vector<float>(cells, -1.0f), std::vector<float>(cells, -1e9f)};
        extractor.extract(state, maps.occupancy.data(), maps.heuristic.data());
        return maps;
    }

    /// World position of cell (i, j) as LocalMaps.h defines it.
    Point2 cellCentre(const LocalMapParameters &p, const TreadedState &s, std::uint32_t i, std::uint32_t j)
    {
        const double forward = (i + 0.5 - p.size / 2.0) * p.resolution, left = (j + 0.5 - p.size / 2.0) * p.resolution;
        const double theta = p.robotFrame ? s.theta : 0.0;
        return {s.x + std::cos(theta) * forward - std::sin(theta) * left,
                s.y + std::sin(theta) * forward + std::cos(theta) * left};
    }

    /// The slow reference: bounds, then OrientedBox::contains for every box.
    bool referenceOccupied(const World &world, const Point2 &p)
    {
        if (!world.inBounds(p))
            return true;
        return std::any_of(world.obstacles.begin(), world.obstacles.end(),
                           [&p](const OrientedBox &box) { return box.contains(p); });
    }

    double referenceHeuristic(const World &world, const Point2 &p)
    {
        return std::max(0.0, distance(p, world.goalCentre) - world.goalRadius) / kTopSpeed;
    }

    /// Distance from p to the nearest box edge (inside or outside the box).
    double distanceToBoxEdge(const OrientedBox &box, const Point2 &p)
    {
        if (!box.contains(p))
            return box.distanceTo(p);
        const double c = std::cos(box.yaw), s = std::sin(box.yaw);
        const double dx = p.x - box.centre.x, dy = p.y - box.centre.y;
        const double lx = c * dx + s * dy, ly = -s * dx + c * dy;
        return std::min(0.5 * box.sizeX - std::abs(lx), 0.5 * box.sizeY - std::abs(ly));
    }

    std::set<std::pair<std::uint32_t, std::uint32_t>> occupiedCells(const Maps &maps, std::uint32_t n)
    {
        std::set<std::pair<std::uint32_t, std::uint32_t>> cells;
        for (std::uint32_t i = 0; i < n; ++i)
            for (std::uint32_t j = 0; j < n; ++j)
                if (maps.occupancy[i * n + j] != 0.0f)
                    cells.insert({i, j});
        return cells;
    }
}  // namespace

TEST(LocalMaps, ParametersAreValidated)
{
    EXPECT_NO_THROW(LocalMapParameters{}.validate());
    EXPECT_THROW((LocalMapParameters{0, 0.25, true}.validate()), std::invalid_argument);
    EXPECT_THROW((LocalMapParameters{257, 0.25, true}.validate()), std::invalid_argument);
    EXPECT_NO_THROW((LocalMapParameters{256, 0.25, true}.validate()));
    EXPECT_THROW((LocalMapParameters{16, 0.0, true}.validate()), std::invalid_argument);
    EXPECT_THROW((LocalMapParameters{16, -0.25, true}.validate()), std::invalid_argument);
    EXPECT_THROW((LocalMapParameters{16, std::nan(""), true}.validate()), std::invalid_argument);
    EXPECT_THROW(LocalMapExtractor(emptyWorld(), LocalMapParameters{0, 0.25, true}, kTopSpeed),
                 std::invalid_argument);
    EXPECT_THROW(LocalMapExtractor(emptyWorld(), LocalMapParameters{}, 0.0), std::invalid_argument);
    EXPECT_THROW(LocalMapExtractor(emptyWorld(), LocalMapParameters{}, kTopSpeed, 0.0), std::invalid_argument);
    EXPECT_TRUE((LocalMapParameters{16, 0.25, true} != LocalMapParameters{16, 0.25, false}));
    // The robot stays in the window: an offset of at most half its side (2 m here), and a cap > 0.
    EXPECT_NO_THROW((LocalMapParameters{16, 0.25, true, 2.0, 20}.validate()));
    EXPECT_THROW((LocalMapParameters{16, 0.25, true, 2.01, 20}.validate()), std::invalid_argument);
    EXPECT_THROW((LocalMapParameters{16, 0.25, true, -0.5, 20}.validate()), std::invalid_argument);  // ahead only
    EXPECT_THROW((LocalMapParameters{16, 0.25, true, std::nan(""), 20}.validate()), std::invalid_argument);
    EXPECT_THROW((LocalMapParameters{16, 0.25, true, 0, 0}.validate()), std::invalid_argument);
    EXPECT_THROW((LocalMapParameters{16, 0.25, true, 0, std::nan("")}.validate()), std::invalid_argument);
    EXPECT_TRUE((LocalMapParameters{16, 0.25, true, 1, 20} != LocalMapParameters{16, 0.25, true}));
    EXPECT_TRUE((LocalMapParameters{16, 0.25, true, 0, 60} != LocalMapParameters{16, 0.25, true}));
    EXPECT_EQ(describeLocalMaps(LocalMapParameters{}), "16x16 cells of 0.25 m, robot frame");
    EXPECT_EQ(describeLocalMaps(LocalMapParameters{16, 0.25, true, 1.5, 60}),
              "16x16 cells of 0.25 m, robot frame, centred 1.5 m ahead, heuristic feature capped at 60 s");
}

TEST(LocalMaps, AForwardOffsetShiftsTheWindowAlongTheHeading)
{
    // The occupancy of the window centred 1 m ahead is that of the centred window of the robot moved 1 m ahead,
    // at any heading and in both frames (a world-aligned window moves along the heading too, not along x).
    const World world = generateRandomWorld(1, 0);
    const std::vector<std::pair<bool, double>> cases = {{true, 0.0}, {true, 0.6}, {true, -2.2}, {false, 0.0},
                                                        {false, 0.6}, {false, -2.2}};
    for (const auto &[robotFrame, theta] : cases)
    {
        const LocalMapExtractor shifted(world, {16, 0.25, robotFrame, 1.0, 20}, kTopSpeed);
        const LocalMapExtractor centred(world, {16, 0.25, robotFrame}, kTopSpeed);
        const TreadedState s{4.0, 6.0, theta, 0, 0};
        const TreadedState moved{s.x + std::cos(theta), s.y + std::sin(theta), theta, 0, 0};
        std::vector<float> o1(256), h1(256), o2(256), h2(256);
        shifted.extract(s, o1.data(), h1.data());
        centred.extract(moved, o2.data(), h2.data());
        EXPECT_EQ(o1, o2) << "robot frame " << robotFrame << ", theta " << theta;
        // h_local stays relative to the robot, not to the window's centre: the two differ by h(moved) - h(robot).
        const auto h = [&world](const TreadedState &p) {
            return timeToGoalDisc({p.x, p.y}, world.goalCentre, world.goalRadius, kTopSpeed);
        };
        for (std::size_t k = 0; k < h1.size(); ++k)
            ASSERT_NEAR(h1[k] - h2[k], h(moved) - h(s), 1e-4) << "cell " << k;
        EXPECT_GT(std::count(o1.begin(), o1.end(), 1.0f), 0) << "a window with obstacles in it";
        float f1[kStateFeatureCount], f2[kStateFeatureCount];
        shifted.stateFeatures(s, f1);
        centred.stateFeatures(s, f2);
        EXPECT_EQ(std::vector<float>(f1, f1 + kStateFeatureCount), std::vector<float>(f2, f2 + kStateFeatureCount))
            << "the state features do not depend on the window";
    }
}

TEST(LocalMaps, TheHeuristicCapScalesTheLastStateFeature)
{
    LocalMapParameters capped;
    capped.heuristicCap = 60;
    const LocalMapExtractor extractor(emptyWorld(), capped, kTopSpeed);
    float f[kStateFeatureCount];
    // From (0, 0) the goal disc (20, 20), radius 0.5, is (28.28 - 0.5) / 0.7 = 39.7 s away: below 60 s, no longer
    // saturated as at 20 s.
    extractor.stateFeatures({0, 0, 0, 0, 0}, f);
    EXPECT_NEAR(f[4], (std::hypot(20.0, 20.0) - 0.5) / 0.7 / 60.0, 1e-6);
    EXPECT_LT(f[4], 1.0f);
}

TEST(LocalMaps, EmptyWorldIsFreeInsideBounds)
{
    const LocalMapExtractor extractor(emptyWorld(), LocalMapParameters{}, kTopSpeed);
    for (const double theta : {0.0, 0.4, -2.0, 3.1})
    {
        const Maps maps = extract(extractor, {0, 0, theta, 0, 0});
        for (const float o : maps.occupancy)
            ASSERT_EQ(o, 0.0f) << "theta " << theta;
    }
}

TEST(LocalMaps, OutOfBoundsCellsAreOccupied)
{
    const World world = emptyWorld();
    for (const bool robotFrame : {true, false})
    {
        const LocalMapParameters p{16, 0.25, robotFrame};
        const LocalMapExtractor extractor(world, p, kTopSpeed);
        // Near the corner (30, 30), facing it: the forward-left quarter of the window lies outside.
        const TreadedState s{29.4, 29.3, 0.0, 0, 0};
        const Maps maps = extract(extractor, s);
        int outside = 0;
        for (std::uint32_t i = 0; i < p.size; ++i)
            for (std::uint32_t j = 0; j < p.size; ++j)
            {
                const Point2 c = cellCentre(p, s, i, j);
                const bool out = c.x > world.xMax || c.y > world.yMax;
                outside += out;
                EXPECT_EQ(maps.occupancy[i * p.size + j], out ? 1.0f : 0.0f) << "cell " << i << ", " << j;
            }
        // Heading 0, so forward = x and left = y: x > 30 for forward > 0.6 m, rows 10..15; y > 30 for
        // left > 0.7 m, columns 11..15. Inside: 10 rows x 11 columns.
        EXPECT_EQ(outside, 16 * 16 - 10 * 11);
    }
}

TEST(LocalMaps, BoxAheadAppearsInForwardRowsAndTurnsWithTheHeading)
{
    // A 0.5 m box centred 1 m ahead, turned with the robot: forward 0.75..1.25 m, left -0.25..0.25 m, i.e. the
    // cells of rows 11, 12 (centres 0.875, 1.125 m) and columns 7, 8 (centres -0.125, 0.125 m) for N = 16, 0.25 m.
    // Every cell centre is 0.125 m from the box edges, farther than the raster's half diagonal: exact.
    const std::set<std::pair<std::uint32_t, std::uint32_t>> expected = {{11, 7}, {11, 8}, {12, 7}, {12, 8}};
    for (const double theta : {0.0, 0.7, 2.0, -2.5, M_PI})
    {
        const TreadedState s{5.0, -3.0, theta, 0.1, 0.2};
        World world = emptyWorld();
        world.obstacles.push_back({{s.x + std::cos(theta), s.y + std::sin(theta)}, 0.5, 0.5, theta});
        const LocalMapExtractor extractor(world, LocalMapParameters{}, kTopSpeed);
        EXPECT_EQ(occupiedCells(extract(extractor, s), 16), expected) << "theta " << theta;

        // Turning the robot by a quarter to the right puts the box on its left: columns 11, 12 (left 0.875,
        // 1.125 m), rows 7, 8.
        TreadedState turned = s;
        turned.theta = theta - M_PI_2;
        const std::set<std::pair<std::uint32_t, std::uint32_t>> left = {{7, 11}, {7, 12}, {8, 11}, {8, 12}};
        EXPECT_EQ(occupiedCells(extract(extractor, turned), 16), left) << "theta " << theta;
    }
}

TEST(LocalMaps, WorldAlignedFrameIgnoresTheHeading)
{
    World world = emptyWorld();
    world.obstacles.push_back({{6.0, -3.0}, 0.5, 0.5, 0.0});  // 1 m along +x from the robot
    const LocalMapExtractor extractor(world, LocalMapParameters{16, 0.25, false}, kTopSpeed);
    const std::set<std::pair<std::uint32_t, std::uint32_t>> expected = {{11, 7}, {11, 8}, {12, 7}, {12, 8}};
    const Maps reference = extract(extractor, {5.0, -3.0, 0.0, 0, 0});
    EXPECT_EQ(occupiedCells(reference, 16), expected);
    for (const double theta : {0.7, 2.0, -2.5})
    {
        const Maps maps = extract(extractor, {5.0, -3.0, theta, 0, 0});
        EXPECT_EQ(maps.occupancy, reference.occupancy) << "theta " << theta;
        EXPECT_EQ(maps.heuristic, reference.heuristic) << "theta " << theta;
    }
}

TEST(LocalMaps, HeuristicMapFallsTowardTheGoal)
{
    const World world = emptyWorld();  // goal (20, 20)
    const LocalMapParameters p{};
    const LocalMapExtractor extractor(world, p, kTopSpeed);
    const std::uint32_t n = p.size;
    const double towardGoal = std::atan2(20.0, 20.0);
    for (const double theta : {towardGoal, towardGoal + M_PI})
    {
        const TreadedState s{0, 0, theta, 0, 0};
        const Maps maps = extract(extractor, s);
        const double sign = theta == towardGoal ? -1.0 : 1.0;  // ahead is closer to the goal, or farther
        for (std::uint32_t i = 0; i < n; ++i)
            for (std::uint32_t j = 0; j < n; ++j)
            {
                const float h = maps.heuristic[i * n + j];
                const double forward = (i + 0.5 - n / 2.0) * p.resolution;
                // Along the central columns the change is about forward / v (to first order).
                if (j == n / 2 - 1 || j == n / 2)
                {
                    EXPECT_GT(sign * h * forward, 0.0) << "cell " << i << ", " << j;
                }
                const double expected =
                    referenceHeuristic(world, cellCentre(p, s, i, j)) - referenceHeuristic(world, {s.x, s.y});
                EXPECT_NEAR(h, expected, 1e-5) << "cell " << i << ", " << j;
            }
        // The last row (ahead) against the first (behind).
        EXPECT_GT(sign * (maps.heuristic[(n - 1) * n + n / 2] - maps.heuristic[0 * n + n / 2]), 0.0);
    }
}

TEST(LocalMaps, StateFeatures)
{
    const LocalMapExtractor extractor(emptyWorld(), LocalMapParameters{}, kTopSpeed);
    float f[kStateFeatureCount];

    // Far from the goal (20, 20), facing +x: the goal is 45 degrees to the left; h is capped at 20 s.
    extractor.stateFeatures({0, 0, 0, 0.35, -0.7}, f);
    EXPECT_FLOAT_EQ(f[0], 0.5f);
    EXPECT_FLOAT_EQ(f[1], -1.0f);
    EXPECT_NEAR(f[2], std::sqrt(0.5), 1e-6);
    EXPECT_NEAR(f[3], std::sqrt(0.5), 1e-6);
    EXPECT_FLOAT_EQ(f[4], 1.0f);

    // 1 m left of the goal centre, facing +y: the goal is to the right; h = (1 - 0.5) / 0.7 s.
    extractor.stateFeatures({19, 20, M_PI_2, 0.0, 0.7}, f);
    EXPECT_FLOAT_EQ(f[0], 0.0f);
    EXPECT_FLOAT_EQ(f[1], 1.0f);
    EXPECT_NEAR(f[2], 0.0, 1e-6);
    EXPECT_NEAR(f[3], -1.0, 1e-6);
    EXPECT_NEAR(f[4], 0.5 / 0.7 / 20.0, 1e-6);

    // Inside the goal disc: h = 0; at the centre itself the bearing is defined as straight ahead.
    extractor.stateFeatures({20, 20, 1.0, 0, 0}, f);
    EXPECT_FLOAT_EQ(f[2], 1.0f);
    EXPECT_FLOAT_EQ(f[3], 0.0f);
    EXPECT_FLOAT_EQ(f[4], 0.0f);
}

// The fast path (raster lookups) against the definition (OrientedBox::contains at every cell centre) on random
// training worlds, in both frames and at a map resolution finer than usual so that many cells sit near edges.
// They must agree exactly except for cells whose centre lies within one raster cell of a box edge, where the
// nearest raster centre may fall on the other side: precisely, within the raster cell's half diagonal (a raster
// misplaced by one cell fails this).
TEST(LocalMaps, ExtractAgreesWithTheContainsReference)
{
    std::mt19937 rng(11);
    std::size_t cellsChecked = 0, nearEdge = 0, disagreements = 0;
    for (std::uint64_t index = 0; index < 3; ++index)
    {
        const World world = generateRandomWorld(5, index);
        for (const LocalMapParameters &p :
             {LocalMapParameters{16, 0.25, true}, LocalMapParameters{32, 0.07, true}, LocalMapParameters{24, 0.3, false}})
        {
            const LocalMapExtractor extractor(world, p, kTopSpeed);
            std::uniform_real_distribution<double> ux(world.xMin - 1, world.xMax + 1), uy(world.yMin - 1, world.yMax + 1),
                ut(-M_PI, M_PI), uv(-0.7, 0.7);
            for (int trial = 0; trial < 25; ++trial)
            {
                const TreadedState s{ux(rng), uy(rng), ut(rng), uv(rng), uv(rng)};
                const Maps maps = extract(extractor, s);
                for (std::uint32_t i = 0; i < p.size; ++i)
                    for (std::uint32_t j = 0; j < p.size; ++j)
                    {
                        const Point2 c = cellCentre(p, s, i, j);
                        const bool expected = referenceOccupied(world, c);
                        const float got = maps.occupancy[i * p.size + j];
                        ASSERT_TRUE(got == 0.0f || got == 1.0f);
                        ASSERT_NEAR(maps.heuristic[i * p.size + j],
                                    referenceHeuristic(world, c) - referenceHeuristic(world, {s.x, s.y}), 1e-4);
                        ++cellsChecked;
                        double edge = std::numeric_limits<double>::infinity();
                        for (const OrientedBox &box : world.obstacles)
                            edge = std::min(edge, distanceToBoxEdge(box, c));
                        const bool close = world.inBounds(c) && edge <= kRasterHalfDiagonal + 1e-12;
                        nearEdge += close;
                        if ((got != 0.0f) != expected)
                        {
                            ++disagreements;
                            ASSERT_TRUE(close) << "cell " << i << ", " << j << " at (" << c.x << ", " << c.y
                                               << ") is " << edge << " m from the nearest box edge";
                        }
                    }
            }
        }
    }
    // The comparison saw real obstacles and edges; disagreements are rare even among the edge cells.
    EXPECT_GT(cellsChecked, 50000u);
    EXPECT_GT(nearEdge, 100u);
    EXPECT_LT(disagreements, nearEdge);
}
