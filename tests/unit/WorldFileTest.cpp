// Tests of the text world format: the shipped worlds, exact round trips, and one test per way a
// file can be broken, each checking that the message names the source, the line and the problem.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    namespace
    {
        const std::string kSourceDir = OMPL_DIRT_SOURCE_DIR;
        const std::string kSource = "test.world";

        /// Exact (bitwise for finite numbers) equality of two worlds, with a readable failure.
        void expectSameWorld(const World &a, const World &b)
        {
            EXPECT_EQ(a.name, b.name);
            EXPECT_EQ(a.xMin, b.xMin);
            EXPECT_EQ(a.yMin, b.yMin);
            EXPECT_EQ(a.xMax, b.xMax);
            EXPECT_EQ(a.yMax, b.yMax);
            EXPECT_EQ(a.startX, b.startX);
            EXPECT_EQ(a.startY, b.startY);
            EXPECT_EQ(a.startTheta, b.startTheta);
            EXPECT_EQ(a.startVLeft, b.startVLeft);
            EXPECT_EQ(a.startVRight, b.startVRight);
            EXPECT_EQ(a.goalCentre.x, b.goalCentre.x);
            EXPECT_EQ(a.goalCentre.y, b.goalCentre.y);
            EXPECT_EQ(a.goalRadius, b.goalRadius);
            ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
            for (std::size_t i = 0; i < a.obstacles.size(); ++i)
            {
                const OrientedBox &p = a.obstacles[i], &q = b.obstacles[i];
                EXPECT_EQ(p.centre.x, q.centre.x) << "box " << i;
                EXPECT_EQ(p.centre.y, q.centre.y) << "box " << i;
                EXPECT_EQ(p.sizeX, q.sizeX) << "box " << i;
                EXPECT_EQ(p.sizeY, q.sizeY) << "box " << i;
                EXPECT_EQ(p.yaw, q.yaw) << "box " << i;
            }
        }

        void expectBox(const OrientedBox &box, double cx, double cy, double sx, double sy, double yaw = 0.0)
        {
            EXPECT_EQ(box.centre.x, cx);
            EXPECT_EQ(box.centre.y, cy);
            EXPECT_EQ(box.sizeX, sx);
            EXPECT_EQ(box.sizeY, sy);
            EXPECT_EQ(box.yaw, yaw);
        }

        void expectSpecCommon(const World &w)
        {
            EXPECT_EQ(w.xMin, -10.0);
            EXPECT_EQ(w.yMin, -10.0);
            EXPECT_EQ(w.xMax, 30.0);
            EXPECT_EQ(w.yMax, 30.0);
            EXPECT_EQ(w.startX, 0.0);
            EXPECT_EQ(w.startY, 0.0);
            EXPECT_EQ(w.startTheta, 0.0);
            EXPECT_EQ(w.startVLeft, 0.0);
            EXPECT_EQ(w.startVRight, 0.0);
            EXPECT_EQ(w.goalCentre.x, 20.0);
            EXPECT_EQ(w.goalCentre.y, 20.0);
            EXPECT_EQ(w.goalRadius, 0.5);
        }

        std::string writeToString(const World &world)
        {
            std::ostringstream out;
            writeWorld(out, world);
            return out.str();
        }

        /// A valid file, one line per entry, so tests can replace or drop line n (1-based).
        std::vector<std::string> validLines()
        {
            return {
                "format ompl_dirt_world 1",  // 1
                "name Test",                 // 2
                "bounds -10 -10 30 30",      // 3
                "start 0 0 0 0 0",           // 4
                "goal 20 20 0.5",            // 5
                "box 10 10 3 3",             // 6
            };
        }

        std::string join(const std::vector<std::string> &lines)
        {
            std::string text;
            for (const std::string &l : lines) text += l + "\n";
            return text;
        }

        std::string withLine(int n, const std::string &replacement)
        {
            auto lines = validLines();
            lines.at(n - 1) = replacement;
            return join(lines);
        }

        std::string withoutLine(int n)
        {
            auto lines = validLines();
            lines.erase(lines.begin() + (n - 1));
            return join(lines);
        }

        std::string withExtraLine(const std::string &extra)
        {
            auto lines = validLines();
            lines.push_back(extra);
            return join(lines);
        }

        /// The message of the WorldFileError that parsing `text` throws ("" and a test failure if none).
        std::string parseError(const std::string &text, const std::string &source = kSource)
        {
            try
            {
                parseWorldText(text, source);
            }
            catch (const WorldFileError &e)
            {
                return e.what();
            }
            catch (const std::exception &e)
            {
                ADD_FAILURE() << "threw something other than WorldFileError: " << e.what();
                return "";
            }
            ADD_FAILURE() << "accepted:\n" << text;
            return "";
        }

        bool contains(const std::string &haystack, const std::string &needle)
        {
            return haystack.find(needle) != std::string::npos;
        }

        /// The message starts with "<source>:<line>: " and contains each of `parts`.
        void expectErrorAtLine(const std::string &text, int line, const std::vector<std::string> &parts)
        {
            const std::string message = parseError(text);
            const std::string prefix = kSource + ":" + std::to_string(line) + ": ";
            EXPECT_EQ(message.rfind(prefix, 0), 0u) << "'" << message << "' does not start with '" << prefix << "'";
            for (const std::string &part : parts)
                EXPECT_TRUE(contains(message, part)) << "'" << message << "' does not mention '" << part << "'";
            EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
        }

        /// A whole-file problem: "<source>: " and no line number.
        void expectErrorWithoutLine(const std::string &text, const std::vector<std::string> &parts)
        {
            const std::string message = parseError(text);
            const std::string prefix = kSource + ": ";
            EXPECT_EQ(message.rfind(prefix, 0), 0u) << "'" << message << "' does not start with '" << prefix << "'";
            for (const std::string &part : parts)
                EXPECT_TRUE(contains(message, part)) << "'" << message << "' does not mention '" << part << "'";
            EXPECT_EQ(message.find('\n'), std::string::npos) << "message is not one line: " << message;
        }

        /// A scratch file that removes itself.
        class TempFile
        {
        public:
            explicit TempFile(const std::string &stem)
                : path_(testing::TempDir() + "ompl_dirt_" + stem + "_" + std::to_string(::getpid()) + ".world")
            {
            }
            ~TempFile()
            {
                std::remove(path_.c_str());
            }
            const std::string &path() const
            {
                return path_;
            }

        private:
            std::string path_;
        };
    }  // namespace

    // ---------------------------------------------------------------- the shipped worlds

    TEST(WorldFileTest, GreedyFileMatchesTheSpec)
    {
        const World w = loadWorld(kSourceDir + "/worlds/greedy.world");
        EXPECT_EQ(w.name, "Greedy");
        expectSpecCommon(w);
        ASSERT_EQ(w.obstacles.size(), 1u);
        expectBox(w.obstacles[0], 10, 10, 3, 3);
    }

    TEST(WorldFileTest, ExploreFileMatchesTheSpec)
    {
        const World w = loadWorld(kSourceDir + "/worlds/explore.world");
        EXPECT_EQ(w.name, "Explore");
        expectSpecCommon(w);
        ASSERT_EQ(w.obstacles.size(), 3u);
        expectBox(w.obstacles[0], 4, 0, 0.5, 12.5);    // right wall
        expectBox(w.obstacles[1], -1, 6, 10.5, 0.5);   // top wall
        expectBox(w.obstacles[2], -1, -6, 10.5, 0.5);  // bottom wall
        // The trap: walls span x from -6.25 to 4.25 and y from -6.25 to 6.25; the mouth is open at x = -6.25.
        EXPECT_DOUBLE_EQ(w.obstacles[1].centre.x - 0.5 * w.obstacles[1].sizeX, -6.25);
        EXPECT_DOUBLE_EQ(w.obstacles[0].centre.y + 0.5 * w.obstacles[0].sizeY, 6.25);
        EXPECT_DOUBLE_EQ(w.obstacles[0].centre.x + 0.5 * w.obstacles[0].sizeX, 4.25);
    }

    TEST(WorldFileTest, DefaultWorldsEqualTheShippedFiles)
    {
        const auto names = defaultWorldNames();
        ASSERT_EQ(names.size(), 2u);
        EXPECT_EQ(names[0], "Greedy");
        EXPECT_EQ(names[1], "Explore");

        const World greedyFile = loadWorld(kSourceDir + "/worlds/greedy.world");
        const World exploreFile = loadWorld(kSourceDir + "/worlds/explore.world");
        for (const char *name : {"Greedy", "greedy", "GREEDY"})
        {
            SCOPED_TRACE(name);
            expectSameWorld(defaultWorld(name), greedyFile);
        }
        for (const char *name : {"Explore", "explore", "eXpLoRe"})
        {
            SCOPED_TRACE(name);
            expectSameWorld(defaultWorld(name), exploreFile);
        }
    }

    TEST(WorldFileTest, UnknownDefaultWorldThrowsNamingIt)
    {
        try
        {
            defaultWorld("Maze");
            FAIL() << "accepted an unknown world name";
        }
        catch (const WorldFileError &e)
        {
            EXPECT_TRUE(contains(e.what(), "Maze")) << e.what();
        }
    }

    // ---------------------------------------------------------------- accepted variants

    TEST(WorldFileTest, AcceptsCommentsBlankLinesTabsCrlfAndOptionalFields)
    {
        const std::string text =
            "# leading comment\r\n"
            "\r\n"
            "format ompl_dirt_world 1   # trailing comment\r\n"
            "bounds\t-5 -5\t5 5\r\n"
            "start 1 2 0.5\r\n"  // 3 values: speeds default to 0
            "goal -3 -3 0.25\r\n"
            "box 3 -3 1 2 0.7853981633974483\r\n"
            "box 3 3 1 1\r\n";
        const World w = parseWorldText(text, kSource);
        EXPECT_EQ(w.name, World{}.name);  // no name line: the default
        EXPECT_EQ(w.xMin, -5.0);
        EXPECT_EQ(w.yMax, 5.0);
        EXPECT_EQ(w.startX, 1.0);
        EXPECT_EQ(w.startY, 2.0);
        EXPECT_EQ(w.startTheta, 0.5);
        EXPECT_EQ(w.startVLeft, 0.0);
        EXPECT_EQ(w.startVRight, 0.0);
        EXPECT_EQ(w.goalRadius, 0.25);
        ASSERT_EQ(w.obstacles.size(), 2u);
        expectBox(w.obstacles[0], 3, -3, 1, 2, 0.7853981633974483);
        expectBox(w.obstacles[1], 3, 3, 1, 1);
    }

    TEST(WorldFileTest, StartTreadSpeedsAreRead)
    {
        const World w = parseWorldText(withLine(4, "start 1 -1 -0.5 0.25 -0.125"), kSource);
        EXPECT_EQ(w.startVLeft, 0.25);
        EXPECT_EQ(w.startVRight, -0.125);
    }

    // ---------------------------------------------------------------- round trips

    TEST(WorldFileTest, RoundTripOfDefaultWorldsIsExact)
    {
        for (const std::string &name : defaultWorldNames())
        {
            SCOPED_TRACE(name);
            const World w = defaultWorld(name);
            expectSameWorld(parseWorldText(writeToString(w), "roundtrip"), w);
        }
    }

    TEST(WorldFileTest, RoundTripOfRandomWorldsIsExact)
    {
        for (std::uint64_t index = 0; index < 5; ++index)
        {
            SCOPED_TRACE(index);
            const World w = generateRandomWorld(42, index);
            ASSERT_GT(w.obstacles.size(), 10u);
            const World back = parseWorldText(writeToString(w), "roundtrip");
            expectSameWorld(back, w);
            // And a second trip writes the very same text.
            EXPECT_EQ(writeToString(back), writeToString(w));
        }
    }

    TEST(WorldFileTest, RoundTripKeepsAwkwardDoublesExactly)
    {
        World w;
        w.name = "awkward";
        w.xMin = -10.000000000000002;
        w.yMin = -1.0 / 3.0 * 30.0;
        w.xMax = 0.1 + 0.2 + 29.7;
        w.yMax = std::nextafter(30.0, 40.0);
        w.startX = 1e-17;
        w.startY = -std::nextafter(0.0, 1.0) * 1e300;  // a small normal number
        w.startTheta = -M_PI;
        w.startVLeft = 0.1 + 0.2;
        w.startVRight = -0.0;
        w.goalCentre = {20.123456789012345, 19.999999999999996};
        w.goalRadius = 0.49999999999999994;
        w.obstacles.push_back({{10.0 / 3.0, 12.0 / 7.0}, std::sqrt(2.0), M_E, M_PI / 7.0});
        w.obstacles.push_back(
            {{-7.000000000000001, 25.5}, 0.5000000000000001, 3.9999999999999996, -1.5707963267948966});
        ASSERT_NO_THROW(validateWorld(w, "awkward"));
        expectSameWorld(parseWorldText(writeToString(w), "roundtrip"), w);
    }

    TEST(WorldFileTest, RoundTripKeepsSubnormalNumbers)
    {
        // writeWorld prints subnormals with 17 digits ("4.9406564584124654e-324"); reading must accept them.
        World w = defaultWorld("Greedy");
        w.startTheta = std::numeric_limits<double>::denorm_min();
        w.obstacles[0].yaw = -1e-310;
        World back;
        ASSERT_NO_THROW(back = parseWorldText(writeToString(w), "roundtrip")) << writeToString(w);
        expectSameWorld(back, w);
    }

    TEST(WorldFileTest, WriteNeverProducesAFileThatCannotBeReadBack)
    {
        // The format's name is one word. A World whose name is not must either be refused by writeWorld or come
        // back unchanged; writing a file that parseWorld then rejects (or reads differently) is a bug.
        for (const std::string name : {"two words", "", "tab\there", "hash#tag", "line\nbox 0 0 1 1"})
        {
            SCOPED_TRACE("name '" + name + "'");
            World w = defaultWorld("Greedy");
            w.name = name;
            std::string text;
            try
            {
                text = writeToString(w);
            }
            catch (const std::exception &)
            {
                continue;  // refusing to write is fine
            }
            try
            {
                expectSameWorld(parseWorldText(text, "roundtrip"), w);
            }
            catch (const WorldFileError &e)
            {
                ADD_FAILURE() << "writeWorld wrote a file parseWorld rejects: " << e.what();
            }
        }
    }

    TEST(WorldFileTest, WriteRestoresTheStreamFormatting)
    {
        std::ostringstream out;
        out.precision(3);
        out.setf(std::ios::fixed);
        writeWorld(out, defaultWorld("Greedy"));
        EXPECT_EQ(out.precision(), 3);
        EXPECT_TRUE(out.flags() & std::ios::fixed);
    }

    TEST(WorldFileTest, SaveAndLoadThroughAFile)
    {
        const TempFile file("roundtrip");
        const World w = generateRandomWorld(7, 3);
        saveWorld(file.path(), w);
        expectSameWorld(loadWorld(file.path()), w);
    }

    // ---------------------------------------------------------------- malformed files

    TEST(WorldFileTest, UnknownKeyNamesLineAndKey)
    {
        expectErrorAtLine(withExtraLine("colour red"), 7, {"unknown key 'colour'"});
        expectErrorAtLine(withLine(5, "Goal 20 20 0.5"), 5, {"unknown key 'Goal'"});  // keys are case-sensitive
    }

    TEST(WorldFileTest, MissingRequiredLinesAreNamed)
    {
        expectErrorWithoutLine(withoutLine(5), {"missing 'goal'"});
        expectErrorWithoutLine(withoutLine(4), {"missing 'start'"});
        expectErrorWithoutLine(withoutLine(3), {"missing 'bounds'"});
    }

    TEST(WorldFileTest, WrongNumberOfValuesIsReportedWithTheCount)
    {
        expectErrorAtLine(withLine(3, "bounds -10 -10 30"), 3, {"'bounds'", "4 values", "got 3"});
        expectErrorAtLine(withLine(3, "bounds -10 -10 30 30 40"), 3, {"'bounds'", "got 5"});
        expectErrorAtLine(withLine(4, "start 0 0"), 4, {"'start'", "3 or 5", "got 2"});
        expectErrorAtLine(withLine(4, "start 0 0 0 0"), 4, {"'start'", "3 or 5", "got 4"});
        expectErrorAtLine(withLine(4, "start 0 0 0 0 0 0"), 4, {"'start'", "got 6"});
        expectErrorAtLine(withLine(5, "goal 20 20"), 5, {"'goal'", "3 to 5 values", "got 2"});
        expectErrorAtLine(withLine(5, "goal"), 5, {"'goal'", "got 0"});
        expectErrorAtLine(withLine(6, "box 10 10 3"), 6, {"'box'", "4 or 5", "got 3"});
        expectErrorAtLine(withLine(6, "box 10 10 3 3 0 1"), 6, {"'box'", "got 6"});
        expectErrorAtLine(withLine(2, "name Two Words"), 2, {"'name'"});
        expectErrorAtLine(withLine(2, "name"), 2, {"'name'"});
    }

    TEST(WorldFileTest, NonNumericValueIsQuoted)
    {
        expectErrorAtLine(withLine(5, "goal 20 abc 0.5"), 5, {"'goal'", "'abc'", "not a number"});
        expectErrorAtLine(withLine(3, "bounds -10 -10 30 3O"), 3, {"'3O'", "not a number"});  // letter O
        expectErrorAtLine(withLine(6, "box 10 10 3 3 1,5"), 6, {"'1,5'", "not a number"});
        expectErrorAtLine(withLine(6, "box 10 10 3 3.0.0"), 6, {"'3.0.0'", "not a number"});
        expectErrorAtLine(withLine(4, "start 0 0 0 0 -"), 4, {"'-'", "not a number"});
        expectErrorAtLine(withLine(6, "box 10 10 3 3e"), 6, {"'3e'", "not a number"});
    }

    TEST(WorldFileTest, NanAndInfinityAreRejected)
    {
        for (const char *bad : {"nan", "NaN", "-nan", "inf", "-inf", "Infinity", "1e999", "-1e999"})
        {
            SCOPED_TRACE(bad);
            const std::string message = parseError(withLine(5, std::string("goal 20 ") + bad + " 0.5"));
            EXPECT_EQ(message.rfind(kSource + ":5: ", 0), 0u) << message;
            EXPECT_TRUE(contains(message, std::string("'") + bad + "'")) << message;
            EXPECT_TRUE(contains(message, "not a")) << message;  // "not a number" or "not a finite number"
        }
        expectErrorAtLine(withLine(6, "box 10 10 3 3 nan"), 6, {"'nan'", "not a finite number"});
        expectErrorAtLine(withLine(4, "start 0 0 inf"), 4, {"'inf'", "not a finite number"});
    }

    TEST(WorldFileTest, NonPositiveBoxSizeIsRejected)
    {
        expectErrorAtLine(withLine(6, "box 10 10 -3 3"), 6, {"'box'", "sizes must be positive"});
        expectErrorAtLine(withLine(6, "box 10 10 3 0"), 6, {"'box'", "sizes must be positive"});
        expectErrorAtLine(withLine(6, "box 10 10 0 0 0.5"), 6, {"'box'", "sizes must be positive"});
    }

    TEST(WorldFileTest, NonPositiveGoalRadiusIsRejected)
    {
        expectErrorAtLine(withLine(5, "goal 20 20 -0.5"), 5, {"'goal'", "radius must be positive"});
        expectErrorAtLine(withLine(5, "goal 20 20 0"), 5, {"'goal'", "radius must be positive"});
    }

    TEST(WorldFileTest, EmptyOrInvertedBoundsAreRejected)
    {
        expectErrorAtLine(withLine(3, "bounds 30 -10 -10 30"), 3, {"'bounds'", "x_max must exceed x_min"});
        expectErrorAtLine(withLine(3, "bounds -10 -10 30 -10"), 3, {"'bounds'"});
    }

    TEST(WorldFileTest, StartInCollisionIsRejected)
    {
        // The 0.9 x 0.6 body at the origin reaches x = 0.45: a box from x = 0.4 overlaps it.
        expectErrorWithoutLine(withLine(6, "box 1.4 0 2 2"), {"start pose collides with box 1"});
        // The second box collides: it is named by its position in the file.
        expectErrorWithoutLine(withExtraLine("box 0 0.35 0.2 0.2"), {"start pose collides with box 2"});
        // The footprint passed by the caller is used: a 2 m long body reaches a box the default one misses.
        const std::string nearBox = withLine(6, "box 1.2 0 1 1");  // from x = 0.7
        EXPECT_NO_THROW(parseWorldText(nearBox, kSource));
        EXPECT_THROW(parseWorldText(nearBox, kSource, Footprint{2.0, 0.6}), WorldFileError);
    }

    TEST(WorldFileTest, StartOutOfBoundsIsRejected)
    {
        expectErrorWithoutLine(withLine(4, "start 40 0 0"), {"start", "outside the bounds"});
        expectErrorWithoutLine(withLine(4, "start 0 -10.5 0"), {"start", "outside the bounds"});
    }

    TEST(WorldFileTest, GoalInsideABoxIsRejected)
    {
        expectErrorWithoutLine(withLine(6, "box 20 20 2 2"), {"goal centre lies inside box 1"});
        expectErrorWithoutLine(withLine(6, "box 21 20 2 2"), {"goal centre lies inside box 1"});  // on its edge
    }

    TEST(WorldFileTest, GoalOutOfBoundsIsRejected)
    {
        expectErrorWithoutLine(withLine(5, "goal 35 20 0.5"), {"goal centre is outside the bounds"});
        expectErrorWithoutLine(withLine(5, "goal 20 -11 0.5"), {"goal centre is outside the bounds"});
    }

    TEST(WorldFileTest, EmptyAndCommentOnlyFilesAreRejected)
    {
        expectErrorWithoutLine("", {"empty world file"});
        expectErrorWithoutLine("\n\n   \n\t\n", {"empty world file"});
        expectErrorWithoutLine("# nothing\n   # but comments\n\n#format ompl_dirt_world 1\n", {"empty world file"});
    }

    TEST(WorldFileTest, BinaryGarbageIsRejectedAsNotText)
    {
        std::string withNul = join(validLines());
        withNul[10] = '\0';  // inside line 1
        expectErrorAtLine(withNul, 1, {"not a text world file", "0x00", "offset 10"});

        std::string nulOnLine5 = join(validLines());
        nulOnLine5.insert(nulOnLine5.find("goal") + 4, 1, '\0');
        expectErrorAtLine(nulOnLine5, 5, {"not a text world file", "0x00"});

        expectErrorAtLine(std::string("\x7f"
                                      "ELF\x02\x01\x01",
                                      7),
                          1, {"not a text world file", "0x7f"});

        // Random byte strings, seeded: every one is rejected with a WorldFileError naming the source, no crash.
        std::mt19937 rng(12345);
        std::uniform_int_distribution<int> byte(0, 255), length(1, 2000);
        for (int i = 0; i < 200; ++i)
        {
            std::string bytes(static_cast<std::size_t>(length(rng)), '\0');
            for (char &c : bytes) c = static_cast<char>(byte(rng));
            const std::string message = parseError(bytes);
            EXPECT_EQ(message.rfind(kSource, 0), 0u) << message;
        }
        // Random printable text (no control bytes): rejected too, by the format check.
        std::uniform_int_distribution<int> printable(0x20, 0x7e);
        for (int i = 0; i < 200; ++i)
        {
            std::string text(static_cast<std::size_t>(length(rng)), ' ');
            for (char &c : text) c = static_cast<char>(printable(rng));
            const std::string message = parseError(text);
            EXPECT_EQ(message.rfind(kSource, 0), 0u) << message;
        }
    }

    TEST(WorldFileTest, MissingOrUnsupportedFormatLineIsRejected)
    {
        expectErrorAtLine(withoutLine(1), 1, {"first line must be 'format ompl_dirt_world 1'", "'name'"});
        expectErrorAtLine("# comment\n\nbounds 0 0 1 1\n", 3, {"first line must be 'format", "'bounds'"});
        expectErrorAtLine(withLine(1, "format ompl_dirt_world 2"), 1, {"unsupported format version '2'"});
        expectErrorAtLine(withLine(1, "format ompl_dirt_world 1.0"), 1, {"unsupported format version '1.0'"});
        expectErrorAtLine(withLine(1, "format some_other_world 1"), 1, {"expected 'format ompl_dirt_world 1'"});
        expectErrorAtLine(withLine(1, "format ompl_dirt_world"), 1, {"expected 'format ompl_dirt_world 1'"});
        expectErrorAtLine(withLine(1, "format"), 1, {"expected 'format ompl_dirt_world 1'"});
    }

    TEST(WorldFileTest, DuplicatedSingletonKeyNamesBothLines)
    {
        expectErrorAtLine(withExtraLine("goal 21 21 0.5"), 7, {"'goal' given twice", "first at line 5"});
        expectErrorAtLine(withExtraLine("start 1 1 0"), 7, {"'start' given twice", "first at line 4"});
        expectErrorAtLine(withExtraLine("bounds -10 -10 30 30"), 7, {"'bounds' given twice", "first at line 3"});
        expectErrorAtLine(withExtraLine("name Other"), 7, {"'name' given twice", "first at line 2"});
        expectErrorAtLine(withExtraLine("format ompl_dirt_world 1"), 7, {"'format' given twice", "first at line 1"});
        // Boxes are not singletons.
        EXPECT_EQ(parseWorldText(withExtraLine("box 10 10 3 3"), kSource).obstacles.size(), 2u);
    }

    TEST(WorldFileTest, MissingFileIsNamed)
    {
        const std::string path = kSourceDir + "/worlds/does-not-exist.world";
        try
        {
            loadWorld(path);
            FAIL() << "loaded a missing file";
        }
        catch (const WorldFileError &e)
        {
            EXPECT_EQ(std::string(e.what()).rfind(path + ": ", 0), 0u) << e.what();
            EXPECT_TRUE(contains(e.what(), "cannot open")) << e.what();
        }
    }

    TEST(WorldFileTest, ErrorsFromAFileNameThePath)
    {
        const TempFile file("broken");
        {
            std::ofstream out(file.path());
            out << withLine(5, "goal 20 20 -1");
        }
        try
        {
            loadWorld(file.path());
            FAIL() << "loaded a broken file";
        }
        catch (const WorldFileError &e)
        {
            EXPECT_EQ(std::string(e.what()).rfind(file.path() + ":5: ", 0), 0u) << e.what();
        }
    }

    TEST(WorldFileTest, ParseFromStreamEqualsParseFromText)
    {
        std::istringstream in(join(validLines()));
        expectSameWorld(parseWorld(in, kSource), parseWorldText(join(validLines()), kSource));
    }

    TEST(WorldFileTest, BoundsLongerThanTheLimitAreRejected)
    {
        // Overflowing to an infinite width or asking for a distance grid of gigabytes, such bounds are an error.
        expectErrorWithoutLine(withLine(3, "bounds -1e308 -10 1e308 30"), {"bounds are inf m by 40 m", "1000 m"});
        expectErrorWithoutLine(withLine(3, "bounds -10 -10 30 1000000"), {"at most 1000 m a side"});
        EXPECT_NO_THROW(parseWorldText(withLine(3, "bounds -10 -10 990 30"), kSource));
    }

    TEST(WorldFileTest, ValidateWorldChecksHandBuiltWorlds)
    {
        World w;  // defaults: the spec's bounds, start and goal, no obstacles
        EXPECT_NO_THROW(validateWorld(w, "mine"));

        World noArea = w;
        noArea.xMax = noArea.xMin;
        EXPECT_THROW(validateWorld(noArea, "mine"), WorldFileError);

        World nanStart = w;
        nanStart.startY = std::numeric_limits<double>::quiet_NaN();
        EXPECT_THROW(validateWorld(nanStart, "mine"), WorldFileError);

        // A NaN start x (kUnsetCoordinate) says "no start", as in a world read from a map: valid, but no problem.
        World noStart = w;
        noStart.startX = kUnsetCoordinate;
        EXPECT_FALSE(noStart.hasStart());
        EXPECT_NO_THROW(validateWorld(noStart, "mine"));

        World nanSpeed = w;
        nanSpeed.startVRight = std::numeric_limits<double>::infinity();
        EXPECT_THROW(validateWorld(nanSpeed, "mine"), WorldFileError);

        World flatBox = w;
        flatBox.obstacles.push_back({{10, 10}, 0.0, 1.0, 0.0});
        try
        {
            validateWorld(flatBox, "mine");
            FAIL() << "accepted a box of zero size";
        }
        catch (const WorldFileError &e)
        {
            EXPECT_EQ(std::string(e.what()).rfind("mine: ", 0), 0u) << e.what();
            EXPECT_TRUE(contains(e.what(), "box 1")) << e.what();
        }

        // A rotated box that reaches the start body only through its rotation.
        World rotated = w;
        rotated.obstacles.push_back({{1.5, 0.0}, 2.0, 0.2, M_PI / 2 - 0.2});  // nearly vertical, clear of the body
        EXPECT_NO_THROW(validateWorld(rotated, "mine"));
        rotated.obstacles.back() = {{1.3, 0.0}, 2.0, 0.2, 0.0};  // horizontal: reaches x = 0.3
        EXPECT_THROW(validateWorld(rotated, "mine"), WorldFileError);
    }
}  // namespace ompl_dirt
