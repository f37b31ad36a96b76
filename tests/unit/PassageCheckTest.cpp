// The passage check (world/PassageCheck.h) on worlds built by hand: open, walled off, with gaps wider and narrower
// than the vehicle needs; and the generator's worlds with a way through (world/RandomWorldGenerator.h).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_dirt/world/PassageCheck.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    namespace
    {
        /// Start (0, 0), goal (20, 0), bounds [-10, 30] x [-10, 10]; no boxes.
        World openWorld()
        {
            World world;
            world.name = "open";
            world.xMin = -10;
            world.yMin = -10;
            world.xMax = 30;
            world.yMax = 10;
            world.goalCentre = {20, 0};
            return world;
        }

        /// A wall at x = 10 across the whole height, with a gap of `gap` m centred at y = 3 (none for gap 0).
        World walledWorld(double gap)
        {
            World world = openWorld();
            const double low = 3 - gap / 2, high = 3 + gap / 2;
            world.obstacles.push_back({{10, (-10 + low) / 2}, 0.5, low + 10, 0});
            world.obstacles.push_back({{10, (high + 10) / 2}, 0.5, 10 - high, 0});
            return world;
        }

        std::string asText(const World &world)
        {
            std::ostringstream out;
            writeWorld(out, world);
            return out.str();
        }
    }  // namespace

    TEST(PassageCheckTest, AnOpenWorldIsPassableAlongTheStraightLine)
    {
        const PassageCheck check = checkPassage(openWorld());
        EXPECT_TRUE(check.passable);
        // 20 m to the goal's centre, less the 0.5 m radius; the grid's 8 directions add at most a few percent.
        EXPECT_GT(check.wayLength, 19.0);
        EXPECT_LT(check.wayLength, 20.5);
        EXPECT_EQ(check.reachedCells, check.freeCells);
        EXPECT_NEAR(check.margin, std::hypot(0.45, 0.3) + 0.1 * std::sqrt(0.5), 1e-12);
        EXPECT_NE(check.describe().find("passable: a way of"), std::string::npos) << check.describe();
    }

    TEST(PassageCheckTest, AWallAcrossTheWorkspaceBlocksIt)
    {
        const PassageCheck check = checkPassage(walledWorld(0));
        EXPECT_FALSE(check.passable);
        EXPECT_EQ(check.wayLength, 0);
        EXPECT_LT(check.reachedCells, check.freeCells);
        EXPECT_NE(check.describe().find("blocked"), std::string::npos) << check.describe();
    }

    TEST(PassageCheckTest, AGapPassesWhenTheInflatedFootprintFitsThroughIt)
    {
        // The margin is 0.61 m each side: a gap of 1.5 m leaves room, one of 1.1 m does not.
        const PassageCheck wide = checkPassage(walledWorld(1.5));
        EXPECT_TRUE(wide.passable);
        EXPECT_GT(wide.wayLength, 20.0);  // the detour through y = 3
        EXPECT_FALSE(checkPassage(walledWorld(1.1)).passable);
        // A smaller vehicle fits through the narrower gap.
        EXPECT_TRUE(checkPassage(walledWorld(1.1), Footprint{0.4, 0.3}).passable);
    }

    TEST(PassageCheckTest, AStartWithoutRoomIsBlocked)
    {
        World world = openWorld();
        world.obstacles.push_back({{0.9, 0}, 0.5, 0.5, 0});  // 0.65 m ahead of the start: within the margin
        EXPECT_FALSE(checkPassage(world).passable);
    }

    TEST(PassageCheckTest, RejectsABadResolution)
    {
        EXPECT_THROW(checkPassage(openWorld(), {}, 0), std::invalid_argument);
        EXPECT_THROW(checkPassage(openWorld(), {}, std::nan("")), std::invalid_argument);
        EXPECT_THROW(checkPassage(openWorld(), {}, 1e-4), std::invalid_argument);  // 4e5 x 2e5 cells
        EXPECT_THROW(checkPassage(openWorld(), {}, 1e-300), std::invalid_argument);  // more cells than an int holds
        World flat = openWorld();
        flat.yMax = flat.yMin;
        EXPECT_THROW(checkPassage(flat), std::invalid_argument);
    }

    TEST(PassableWorldsTest, EveryWorldHasAWayAndTheFirstAttemptIsTheTrainingWorld)
    {
        RandomWorldOptions options;
        options.requirePassage = true;
        int firstAttempts = 0;
        for (std::uint64_t k = 0; k < 8; ++k)
        {
            const GeneratedWorld made = generateWorld(2, k, options);
            ASSERT_TRUE(made.passage.has_value());
            EXPECT_TRUE(made.passage->passable) << made.world.name;
            EXPECT_TRUE(checkPassage(made.world).passable) << made.world.name;
            EXPECT_GE(made.coverage, 1.0 / 3.0);
            EXPECT_EQ(made.world.name, "solvable_2_" + std::to_string(k));
            if (made.attempt == 0)
            {
                ++firstAttempts;
                World plain = generateRandomWorld(2, k);
                plain.name = made.world.name;
                EXPECT_EQ(asText(plain), asText(made.world)) << "attempt 0 is the training world " << k;
            }
        }
        EXPECT_GT(firstAttempts, 0);
        // Deterministic, attempts included.
        EXPECT_EQ(asText(generateWorld(2, 5, options).world), asText(generateWorld(2, 5, options).world));
    }

    /// FNV-1a of a world file's text.
    std::uint64_t fingerprint(const World &world)
    {
        std::uint64_t hash = 1469598103934665603ull;
        for (const unsigned char c : asText(world))
        {
            hash ^= c;
            hash *= 1099511628211ull;
        }
        return hash;
    }

    TEST(PassableWorldsTest, TheTrainingWorldsAreThoseOfEarlierReleases)
    {
        // Fingerprints of the world files of the generator before the passage check and the hard family came:
        // the data and the shipped models were made from these worlds. (A change of the world file format changes
        // them too; check the worlds themselves before updating them.)
        EXPECT_EQ(fingerprint(generateRandomWorld(1, 0)), 0x39d6956782abc84full);
        EXPECT_EQ(fingerprint(generateRandomWorld(2, 3)), 0x5fe36184d3f52cd0ull);
        EXPECT_EQ(fingerprint(generateRandomWorld(7, 41)), 0x876485d793236a31ull);
    }

    TEST(PassableWorldsTest, RedrawsAreNotShiftedCopiesOfTheFirstAttempt)
    {
        // splitmix64 seeds one increment apart give the same stream shifted by one draw: were attempt 1 seeded so,
        // its start x would be attempt 0's start y (both are drawn from the same range).
        RandomWorldOptions options;
        options.requirePassage = true;
        int redrawn = 0;
        for (std::uint64_t k = 0; k < 40 && redrawn < 3; ++k)
        {
            const GeneratedWorld made = generateWorld(2, k, options);
            if (made.attempt == 0) continue;
            ++redrawn;
            const World first = generateRandomWorld(2, k);
            EXPECT_NE(made.world.startX, first.startY) << made.world.name << ", attempt " << made.attempt;
            EXPECT_NE(made.world.startX, first.startX) << made.world.name << ", attempt " << made.attempt;
        }
        EXPECT_EQ(redrawn, 3) << "seed 2 has redrawn worlds among its first 40";
    }

    TEST(PassableWorldsTest, TheHardFamilyHasATrapAGapAndAWay)
    {
        RandomWorldOptions options;
        options.family = WorldFamily::Hard;
        for (std::uint64_t k = 0; k < 4; ++k)
        {
            const GeneratedWorld made = generateWorld(3, k, options);
            EXPECT_EQ(made.world.name, "hard_3_" + std::to_string(k));
            EXPECT_EQ(made.family, "hard");
            ASSERT_TRUE(made.passage.has_value());
            EXPECT_TRUE(made.passage->passable);
            // The trap's three walls and the gap wall's two pieces come first.
            ASSERT_GE(made.world.obstacles.size(), 5u);
            const Point2 start{made.world.startX, made.world.startY}, goal = made.world.goalCentre;
            EXPECT_GE(distance(start, goal), 20.0);
            // Driving straight at the goal ends at the trap's back wall: the straight line crosses it.
            const Point2 middle{(start.x + goal.x) / 2, (start.y + goal.y) / 2};
            const OrientedBox line{middle, distance(start, goal), 0.01, std::atan2(goal.y - start.y, goal.x - start.x)};
            EXPECT_TRUE(made.world.obstacles[0].intersects(line)) << made.world.name;
            // Both sides of the trap's mouth are open towards the start: the side walls end before the start.
            for (int side : {1, 2}) EXPECT_GT(made.world.obstacles[side].distanceTo(start), 1.5);
            EXPECT_GE(made.coverage, 1.0 / 3.0);
            EXPECT_NO_THROW(validateWorld(made.world, made.world.name));
            // The wall's two pieces leave a gap of 1.5-2 m between them, inside the bounds.
            const OrientedBox &lower = made.world.obstacles[3], &upper = made.world.obstacles[4];
            const double gap = distance(lower.centre, upper.centre) - (lower.sizeX + upper.sizeX) / 2;
            EXPECT_GE(gap, 1.5 - 1e-9) << made.world.name;
            EXPECT_LE(gap, 2.0 + 1e-9) << made.world.name;
            const double towardsUpper = (lower.sizeX / 2 + gap / 2) / distance(lower.centre, upper.centre);
            const Point2 gapCentre{lower.centre.x + (upper.centre.x - lower.centre.x) * towardsUpper,
                                   lower.centre.y + (upper.centre.y - lower.centre.y) * towardsUpper};
            EXPECT_TRUE(made.world.inBounds(gapCentre)) << made.world.name;
            // Each piece reaches past the bounds: closing the gap leaves no way.
            World closed = made.world;
            closed.obstacles.push_back({gapCentre, 0.5, gap + 0.2, lower.yaw + M_PI_2});
            EXPECT_FALSE(checkPassage(closed).passable) << made.world.name << " with its gap closed";
            // The way is longer than the straight line: the wall makes the vehicle go round to its gap.
            EXPECT_GT(made.passage->wayLength,
                      distance(Point2{made.world.startX, made.world.startY}, made.world.goalCentre) - 0.5);
        }
        EXPECT_EQ(asText(generateWorld(3, 2, options).world), asText(generateWorld(3, 2, options).world));
    }

    TEST(PassableWorldsTest, CommentsRecordHowTheWorldWasMadeAndTheFileReadsBack)
    {
        RandomWorldOptions options;
        options.requirePassage = true;
        const GeneratedWorld made = generateWorld(2, 3, options);
        const std::vector<std::string> comments = made.comments(2, 3);
        ASSERT_EQ(comments.size(), 3u);
        EXPECT_EQ(comments[0].rfind("generated: family scattered, seed 2, index 3, attempt ", 0), 0u) << comments[0];
        EXPECT_EQ(comments[1].rfind("coverage 0.3", 0), 0u) << comments[1];
        EXPECT_EQ(comments[2].rfind("passage check: passable: a way of ", 0), 0u) << comments[2];
        std::ostringstream out;
        writeWorld(out, made.world, comments);
        const std::string text = out.str();
        EXPECT_NE(text.find("\n# passage check: passable"), std::string::npos);
        EXPECT_EQ(asText(parseWorldText(text, "made")), asText(made.world));
        // A comment with a line break stays one comment line.
        std::ostringstream broken;
        writeWorld(broken, made.world, {"two\nlines"});
        EXPECT_NE(broken.str().find("# two lines\n"), std::string::npos);
        EXPECT_NO_THROW(parseWorldText(broken.str(), "broken"));
    }

    TEST(PassableWorldsTest, GivesUpWithAMessageWhenNoWorldHasAWay)
    {
        RandomWorldOptions options;
        options.requirePassage = true;
        options.footprint = {6.0, 6.0};  // too big for any gap between the boxes
        options.maxWorldAttempts = 3;
        try
        {
            generateWorld(2, 0, options);
            FAIL() << "a world with a way for a 6 m vehicle";
        }
        catch (const std::runtime_error &e)
        {
            EXPECT_NE(std::string(e.what()).find("no world with a way through for the footprint in 3 attempts"),
                      std::string::npos)
                << e.what();
        }
    }
}  // namespace ompl_dirt
