// Tests of the random training worlds (shared/spec/worlds.md): determinism per (seed, index), coverage of
// one third, start and goal placement, and option checking.

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    namespace
    {
        std::string asText(const World &world)
        {
            std::ostringstream out;
            writeWorld(out, world);
            return out.str();
        }

        struct SeedIndex
        {
            std::uint64_t seed, index;
        };

        const std::vector<SeedIndex> kSample = {{1, 0},  {1, 1},      {1, 2}, {2, 0},
                                                {42, 7}, {12345, 99}, {0, 0}, {~0ull, ~0ull}};
    }  // namespace

    TEST(RandomWorldGeneratorTest, SameSeedAndIndexGiveTheIdenticalWorld)
    {
        for (const SeedIndex &k : kSample)
        {
            const World a = generateRandomWorld(k.seed, k.index), b = generateRandomWorld(k.seed, k.index);
            // The text form holds every number with 17 significant digits: equal text means equal doubles.
            EXPECT_EQ(asText(a), asText(b)) << "seed " << k.seed << " index " << k.index;
        }
        // Generating other worlds in between does not change the result (no hidden global state).
        const World first = generateRandomWorld(5, 5);
        generateRandomWorld(6, 0);
        generateRandomWorld(5, 4);
        EXPECT_EQ(asText(generateRandomWorld(5, 5)), asText(first));
    }

    TEST(RandomWorldGeneratorTest, DifferentIndexOrSeedGivesADifferentWorld)
    {
        std::vector<std::string> texts;
        for (const SeedIndex &k : kSample)
        {
            World w = generateRandomWorld(k.seed, k.index);
            w.name = "same";  // compare the content, not the name (which holds seed and index)
            texts.push_back(asText(w));
        }
        for (std::size_t i = 0; i < texts.size(); ++i)
            for (std::size_t j = i + 1; j < texts.size(); ++j)
                EXPECT_NE(texts[i], texts[j]) << "worlds " << i << " and " << j << " are identical";

        const World a = generateRandomWorld(3, 0), b = generateRandomWorld(3, 1);
        EXPECT_NE(a.startX, b.startX);
        EXPECT_NE(a.goalCentre.x, b.goalCentre.x);
        EXPECT_NE(a.name, b.name);
    }

    TEST(RandomWorldGeneratorTest, WorldsMeetTheSpec)
    {
        const RandomWorldOptions options;
        for (std::uint64_t seed : {1u, 2u, 3u})
            for (std::uint64_t index = 0; index < 4; ++index)
            {
                SCOPED_TRACE("seed " + std::to_string(seed) + " index " + std::to_string(index));
                const World w = generateRandomWorld(seed, index);
                EXPECT_EQ(w.xMin, -10.0);
                EXPECT_EQ(w.yMin, -10.0);
                EXPECT_EQ(w.xMax, 30.0);
                EXPECT_EQ(w.yMax, 30.0);
                EXPECT_EQ(w.goalRadius, 0.5);
                EXPECT_EQ(w.startVLeft, 0.0);
                EXPECT_EQ(w.startVRight, 0.0);
                EXPECT_GE(w.startTheta, -M_PI);
                EXPECT_LT(w.startTheta, M_PI);

                // One third of the workspace, and not far above it.
                const double coverage = measureCoverage(w);
                EXPECT_GE(coverage, 1.0 / 3.0);
                EXPECT_LT(coverage, 0.40);
                // The raster measure is not an artefact of its resolution.
                EXPECT_NEAR(measureCoverage(w, 0.05), coverage, 0.01);

                const Point2 start{w.startX, w.startY};
                EXPECT_GE(distance(start, w.goalCentre), 10.0);
                EXPECT_TRUE(w.inBounds(start));
                EXPECT_TRUE(w.inBounds(w.goalCentre));
                ASSERT_FALSE(w.obstacles.empty());
                for (std::size_t i = 0; i < w.obstacles.size(); ++i)
                {
                    const OrientedBox &box = w.obstacles[i];
                    EXPECT_GE(box.distanceTo(start), 1.5) << "box " << i;
                    EXPECT_GE(box.distanceTo(w.goalCentre), 1.5) << "box " << i;
                    EXPECT_GE(box.sizeX, options.minSide) << "box " << i;
                    EXPECT_LE(box.sizeX, options.maxSide) << "box " << i;
                    EXPECT_GE(box.sizeY, options.minSide) << "box " << i;
                    EXPECT_LE(box.sizeY, options.maxSide) << "box " << i;
                    EXPECT_TRUE(std::isfinite(box.yaw)) << "box " << i;
                }
                EXPECT_NO_THROW(validateWorld(w, w.name));
            }
    }

    TEST(RandomWorldGeneratorTest, BoxesHaveRandomYaw)
    {
        const World w = generateRandomWorld(8, 0);
        int rotated = 0;
        for (const OrientedBox &box : w.obstacles) rotated += std::abs(std::remainder(box.yaw, M_PI_2)) > 0.05;
        EXPECT_GT(rotated, static_cast<int>(w.obstacles.size()) / 2);
    }

    TEST(RandomWorldGeneratorTest, CustomOptionsAreHonoured)
    {
        RandomWorldOptions o;
        o.xMin = 0;
        o.yMin = 0;
        o.xMax = 20;
        o.yMax = 15;
        o.coverage = 0.2;
        o.minSide = 1.0;
        o.maxSide = 1.5;
        o.minStartGoalDistance = 12.0;
        o.clearance = 2.0;
        o.goalRadius = 0.75;
        const World w = generateRandomWorld(9, 1, o);
        EXPECT_EQ(w.xMax, 20.0);
        EXPECT_EQ(w.yMax, 15.0);
        EXPECT_EQ(w.goalRadius, 0.75);
        const double coverage = measureCoverage(w);
        EXPECT_GE(coverage, 0.2);
        EXPECT_LT(coverage, 0.25);
        const Point2 start{w.startX, w.startY};
        EXPECT_GE(distance(start, w.goalCentre), 12.0);
        for (const OrientedBox &box : w.obstacles)
        {
            EXPECT_GE(box.distanceTo(start), 2.0);
            EXPECT_GE(box.distanceTo(w.goalCentre), 2.0);
            EXPECT_GE(std::min(box.sizeX, box.sizeY), 1.0);
            EXPECT_LE(std::max(box.sizeX, box.sizeY), 1.5);
        }
        EXPECT_NO_THROW(validateWorld(w, w.name));

        o.coverage = 0.0;
        const World empty = generateRandomWorld(9, 1, o);
        EXPECT_TRUE(empty.obstacles.empty());
        EXPECT_EQ(measureCoverage(empty), 0.0);
    }

    TEST(RandomWorldGeneratorTest, MeasureCoverageOfKnownWorlds)
    {
        // Greedy: one 3 x 3 box in a 40 x 40 workspace.
        EXPECT_NEAR(measureCoverage(defaultWorld("Greedy")), 9.0 / 1600.0, 1e-4);
        // Explore: 0.5 x 12.5 + 2 x 10.5 x 0.5, less the two 0.5 x 0.5 corners where the walls overlap. The raster
        // counts cells whose centre is covered, so each edge can be off by up to one cell row; its wall edges
        // (multiples of 0.25) fall exactly on centres of the 0.1 m raster, which counts them in: high, not low.
        const World exploreWorld = defaultWorld("Explore");
        const double explore = (0.5 * 12.5 + 2 * 10.5 * 0.5 - 2 * 0.5 * 0.5) / 1600.0;
        const double perimeter = 2 * (0.5 + 12.5) + 2 * 2 * (10.5 + 0.5);
        EXPECT_GE(measureCoverage(exploreWorld, 0.1), explore);
        EXPECT_LE(measureCoverage(exploreWorld, 0.1), explore + perimeter * 0.1 / 1600.0);
        EXPECT_NEAR(measureCoverage(exploreWorld, 0.03), explore, perimeter * 0.03 / 1600.0);
        World full;
        full.obstacles.push_back({{10, 10}, 50, 50, 0});
        EXPECT_EQ(measureCoverage(full), 1.0);
    }

    TEST(RandomWorldGeneratorTest, MeasureCoverageCountsBoxesFarLargerThanTheWorkspace)
    {
        // Cell indices of a box's bounding box must be clamped before the conversion to int.
        World huge;
        huge.obstacles.push_back({{0, 0}, 1e10, 1e10, 0});
        EXPECT_EQ(measureCoverage(huge), 1.0);
    }

    TEST(RandomWorldGeneratorTest, InconsistentOptionsThrowInvalidArgument)
    {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        const std::vector<std::pair<const char *, std::function<void(RandomWorldOptions &)>>> cases = {
            {"xMax == xMin", [](auto &o) { o.xMax = o.xMin; }},
            {"yMax < yMin", [](auto &o) { o.yMax = o.yMin - 1; }},
            {"xMin NaN", [&](auto &o) { o.xMin = nan; }},
            {"coverage < 0", [](auto &o) { o.coverage = -0.1; }},
            {"coverage 0.95", [](auto &o) { o.coverage = 0.95; }},
            {"coverage NaN", [&](auto &o) { o.coverage = nan; }},
            {"minSide 0", [](auto &o) { o.minSide = 0; }},
            {"maxSide < minSide", [](auto &o) { o.maxSide = o.minSide / 2; }},
            {"clearance < 0", [](auto &o) { o.clearance = -1; }},
            {"goalRadius 0", [](auto &o) { o.goalRadius = 0; }},
            {"rasterResolution 0", [](auto &o) { o.rasterResolution = 0; }},
            {"start-goal distance longer than the diagonal", [](auto &o) { o.minStartGoalDistance = 60; }},
            {"clearance larger than half the workspace", [](auto &o) { o.clearance = 25; }},
        };
        for (const auto &[what, breakIt] : cases)
        {
            RandomWorldOptions o;
            breakIt(o);
            EXPECT_THROW(generateRandomWorld(1, 0, o), std::invalid_argument) << what;
        }
    }

    TEST(RandomWorldGeneratorTest, UnreachableCoverageThrowsRuntimeError)
    {
        RandomWorldOptions o;
        o.maxBoxAttempts = 5;  // one third needs far more boxes
        EXPECT_THROW(generateRandomWorld(1, 0, o), std::runtime_error);
    }
}  // namespace ompl_dirt
