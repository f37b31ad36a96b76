// Occupancy-grid maps: the shipped depot and the tb3_sandbox test map read as map_server reads them (cells counted
// here from the image bytes with other code), every mode and image kind on small generated maps, malformed maps
// refused with a message naming the file and the key or the problem, and worlds made from maps.

#include "MapTestSupport.h"

#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <png.h>

#define STB_IMAGE_IMPLEMENTATION
#define STBI_ONLY_PNG
#include <stb/stb_image.h>

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <optional>
#include <sstream>
#include <vector>

using namespace ompl_dirt;
using namespace ompl_dirt::test;

namespace
{
    std::string readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    /// The cell a trinary map without negate makes of an 8-bit pixel, computed as nav2's map_io does.
    CellState trinary(unsigned value, double occupiedThreshold, double freeThreshold)
    {
        const double occupancy = (255.0 - value) / 255.0;
        return occupancy > occupiedThreshold ? CellState::Occupied
               : occupancy < freeThreshold   ? CellState::Free
                                             : CellState::Unknown;
    }

    /// Expects `grid` to hold the trinary cells of the 8-bit image `pixels` (row 0 the top).
    void expectCells(const OccupancyGrid &grid, const unsigned char *pixels, int width, int height,
                     double occupiedThreshold, double freeThreshold)
    {
        ASSERT_EQ(grid.width(), width);
        ASSERT_EQ(grid.height(), height);
        std::size_t counts[3] = {0, 0, 0}, mismatches = 0;
        for (int row = 0; row < height; ++row)
            for (int i = 0; i < width; ++i)
            {
                const CellState expected = trinary(pixels[row * width + i], occupiedThreshold, freeThreshold);
                ++counts[static_cast<int>(expected)];
                mismatches += grid.state(i, height - 1 - row) != expected;
            }
        EXPECT_EQ(mismatches, 0u);
        EXPECT_EQ(grid.count(CellState::Free), counts[0]);
        EXPECT_EQ(grid.count(CellState::Occupied), counts[1]);
        EXPECT_EQ(grid.count(CellState::Unknown), counts[2]);
    }

    /// `pixels` (row-major from the top, `format` a libpng simplified format) as a PNG file's bytes.
    template <typename Channel>
    std::string pngBytes(const std::vector<Channel> &pixels, int width, int height, png_uint_32 format)
    {
        png_image image;
        std::memset(&image, 0, sizeof image);
        image.version = PNG_IMAGE_VERSION;
        image.width = static_cast<png_uint_32>(width);
        image.height = static_cast<png_uint_32>(height);
        image.format = format;
        png_alloc_size_t size = 0;
        EXPECT_TRUE(png_image_write_get_memory_size(image, size, 0, pixels.data(), 0, nullptr));
        std::string png(size, '\0');
        EXPECT_TRUE(png_image_write_to_memory(&image, png.data(), &size, 0, pixels.data(), 0, nullptr));
        png.resize(size);
        return png;
    }

    std::string mapYaml(const std::string &image, const std::string &extra = "mode: trinary\n")
    {
        return "image: " + image + "\nresolution: 0.5\norigin: [1.0, -2.0, 0.0]\nnegate: 0\n"
               "occupied_thresh: 0.65\nfree_thresh: 0.25\n" + extra;
    }

    /// Cells of a 3 x 2 map as a string, the top row first: '#' occupied, '.' free, '?' unknown.
    std::string picture(const OccupancyGrid &grid)
    {
        std::string out;
        for (int j = grid.height() - 1; j >= 0; --j)
            for (int i = 0; i < grid.width(); ++i)
                out += grid.state(i, j) == CellState::Occupied ? '#' : grid.state(i, j) == CellState::Free ? '.' : '?';
        return out;
    }

    /// The six shades of the generated maps: black, white, light grey, nearly white, mid grey, light mid grey.
    const unsigned kShades[6] = {0, 255, 205, 254, 100, 180};
}  // namespace

TEST(OccupancyMap, DepotLoadsAsMapServerReadsIt)
{
    const OccupancyGrid grid = loadOccupancyMap(depotYaml());
    EXPECT_EQ(grid.width(), 604);
    EXPECT_EQ(grid.height(), 307);
    EXPECT_DOUBLE_EQ(grid.resolution(), 0.05);
    EXPECT_DOUBLE_EQ(grid.origin().x, 0.0);
    EXPECT_DOUBLE_EQ(grid.origin().y, 0.0);
    // The PGM's header is "P5\n604 307\n255\n", then one byte a pixel.
    const std::string pgm = readBytes(std::string(OMPL_DIRT_SOURCE_DIR) + "/maps/depot.pgm");
    const std::string header = "P5\n604 307\n255\n";
    ASSERT_EQ(pgm.compare(0, header.size(), header), 0);
    ASSERT_EQ(pgm.size(), header.size() + 604 * 307);
    const auto *pixels = reinterpret_cast<const unsigned char *>(pgm.data() + header.size());
    expectCells(grid, pixels, 604, 307, 0.65, 0.25);
    EXPECT_EQ(grid.count(CellState::Occupied), 5947u);
    EXPECT_EQ(grid.blockedCount(), grid.count(CellState::Occupied) + grid.count(CellState::Unknown));
}

TEST(OccupancyMap, SandboxPngLoadsAsMapServerReadsIt)
{
    const OccupancyGrid grid = loadOccupancyMap(sandboxYaml());
    EXPECT_DOUBLE_EQ(grid.resolution(), 0.05);
    EXPECT_DOUBLE_EQ(grid.origin().x, -10.0);
    EXPECT_DOUBLE_EQ(grid.origin().y, -10.0);
    const std::string png = readBytes(std::string(OMPL_DIRT_SOURCE_DIR) + "/tests/data/maps/tb3_sandbox.png");
    int width = 0, height = 0, channels = 0;
    unsigned char *pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc *>(png.data()),
                                                  static_cast<int>(png.size()), &width, &height, &channels, 1);
    ASSERT_NE(pixels, nullptr);
    EXPECT_EQ(width, 384);
    EXPECT_EQ(height, 384);
    expectCells(grid, pixels, width, height, 0.65, 0.196);
    stbi_image_free(pixels);
    EXPECT_EQ(grid.count(CellState::Occupied), 870u);
    EXPECT_EQ(grid.count(CellState::Unknown), 138683u);
}

TEST(OccupancyMap, ReadsEveryImageKindTheSame)
{
    const ScratchFolder folder;
    std::ostringstream p2, p5, p5wide;
    p2 << "P2\n# a comment\n3 2\n255\n";
    p5 << "P5 3 2 255\n";
    p5wide << "P5\n3 2\n65535\n";
    std::vector<std::uint8_t> grey, rgb, greyAlpha;
    std::vector<std::uint16_t> grey16;
    for (const unsigned shade : kShades)
    {
        p2 << shade << (shade == kShades[2] ? "\n" : " ");
        p5 << static_cast<char>(shade);
        p5wide << static_cast<char>(shade) << static_cast<char>(shade);  // 257 x shade, the same fraction
        grey.push_back(static_cast<std::uint8_t>(shade));
        grey16.push_back(static_cast<std::uint16_t>(257 * shade));
        rgb.insert(rgb.end(), 3, static_cast<std::uint8_t>(shade));
        greyAlpha.insert(greyAlpha.end(), {static_cast<std::uint8_t>(shade), 255});
    }
    const std::vector<std::pair<std::string, std::string>> images = {
        {"p2.pgm", p2.str()},
        {"p5.pgm", p5.str()},
        {"p5wide.pgm", p5wide.str()},
        {"grey.png", pngBytes(grey, 3, 2, PNG_FORMAT_GRAY)},
        {"grey16.png", pngBytes(grey16, 3, 2, PNG_FORMAT_LINEAR_Y)},
        {"rgb.png", pngBytes(rgb, 3, 2, PNG_FORMAT_RGB)},
        {"alpha.png", pngBytes(greyAlpha, 3, 2, PNG_FORMAT_GA)}};
    for (const auto &[name, bytes] : images)
    {
        folder.write(name, bytes);
        const OccupancyGrid grid = loadOccupancyMap(folder.write(name + ".yaml", mapYaml(name)));
        // 0 -> occupied; 255, 205 (occupancy 0.196) and 254 -> free; 100 (0.61) and 180 (0.29) -> unknown.
        EXPECT_EQ(picture(grid), "#...??") << name;
        EXPECT_DOUBLE_EQ(grid.resolution(), 0.5);
        EXPECT_DOUBLE_EQ(grid.extent().xMin, 1.0);
        EXPECT_DOUBLE_EQ(grid.extent().yMax, -1.0);
    }
}

TEST(OccupancyMap, ModesNegateAndUnknownCells)
{
    const ScratchFolder folder;
    std::vector<std::uint8_t> ga;
    for (const unsigned shade : kShades)
        ga.insert(ga.end(), {static_cast<std::uint8_t>(shade), static_cast<std::uint8_t>(shade == 254 ? 128 : 255)});
    folder.write("ga.png", pngBytes(ga, 3, 2, PNG_FORMAT_GA));
    // Trinary reads no alpha; scale makes the transparent pixel unknown.
    EXPECT_EQ(picture(loadOccupancyMap(folder.write("t.yaml", mapYaml("ga.png")))), "#...??");
    EXPECT_EQ(picture(loadOccupancyMap(folder.write("s.yaml", mapYaml("ga.png", "mode: scale\n")))), "#..???");
    // Negate: the occupancy is the shade, so white is occupied and black free; 100 (0.39) stays unknown.
    const std::string negated = "image: ga.png\nresolution: 0.5\norigin: [0, 0, 0]\nnegate: 1\n"
                                "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
    EXPECT_EQ(picture(loadOccupancyMap(folder.write("n.yaml", negated))), ".###?#");
    // Raw: the value is the occupancy in percent; above 100 unknown.
    std::string raw = "P5\n3 2\n255\n";
    for (const unsigned value : {0u, 100u, 50u, 20u, 255u, 66u})
        raw += static_cast<char>(value);
    folder.write("raw.pgm", raw);
    EXPECT_EQ(picture(loadOccupancyMap(folder.write("r.yaml", mapYaml("raw.pgm", "mode: raw\n")))), ".#?.?#");
    // Unknown cells are blocked unless the options say otherwise.
    const std::string sandbox = sandboxYaml();
    const OccupancyGrid blocked = loadOccupancyMap(sandbox);
    const OccupancyGrid free = loadOccupancyMap(sandbox, OccupancyMapOptions{true});
    EXPECT_EQ(blocked.blockedCount(), blocked.count(CellState::Occupied) + blocked.count(CellState::Unknown));
    EXPECT_EQ(free.blockedCount(), free.count(CellState::Occupied));
    EXPECT_TRUE(blocked.blockedAt({-9.9, -9.9}));
    EXPECT_FALSE(free.blockedAt({-9.9, -9.9}));
}

namespace
{
    const std::string kGoodYaml = "image: m.pgm\nresolution: 0.05\norigin: [0.0, 0.0, 0]\nnegate: 0\n"
                                  "occupied_thresh: 0.65\nfree_thresh: 0.25\n";
    const std::string kGoodPgm = std::string("P5\n3 2\n255\n") + std::string(6, '\xfe');

    /// Expects parseOccupancyMap to throw a WorldFileError whose message starts with the YAML's or the image's
    /// source and contains `expected`.
    void expectRefused(const std::string &yaml, const std::string &image, const std::string &expected)
    {
        try
        {
            parseOccupancyMap(yaml, image, "bad.yaml", {}, "bad.pgm");
            ADD_FAILURE() << "accepted; expected: " << expected << "\nYAML:\n" << yaml;
        }
        catch (const WorldFileError &e)
        {
            const std::string message = e.what();
            EXPECT_TRUE(message.rfind("bad.yaml: ", 0) == 0 || message.rfind("bad.pgm: ", 0) == 0) << message;
            EXPECT_NE(message.find(expected), std::string::npos) << message << "\nexpected: " << expected;
        }
    }

    /// A literal's bytes, NULs included.
    template <std::size_t N>
    std::string bytes(const char (&literal)[N])
    {
        return std::string(literal, N - 1);
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const auto at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        return text.replace(at, from.size(), to);
    }
}  // namespace

TEST(OccupancyMap, RefusesMalformedYamlNamingTheKey)
{
    ASSERT_NO_THROW(parseOccupancyMap(kGoodYaml, kGoodPgm, "good.yaml"));
    expectRefused("", kGoodPgm, "not a map file");
    expectRefused("- a\n- b\n", kGoodPgm, "not a map file");
    expectRefused("image: [\n", kGoodPgm, "not valid YAML");
    expectRefused(replaced(kGoodYaml, "free_thresh: 0.25\n", ""), kGoodPgm, "missing key 'free_thresh'");
    expectRefused(replaced(kGoodYaml, "image: m.pgm\n", ""), kGoodPgm, "missing key 'image'");
    expectRefused(replaced(kGoodYaml, "0.05", "-0.05"), kGoodPgm, "'resolution': '-0.05' is not > 0");
    expectRefused(replaced(kGoodYaml, "0.05", "0"), kGoodPgm, "'resolution'");
    expectRefused(replaced(kGoodYaml, "0.05", "fine"), kGoodPgm, "'resolution': 'fine' is not a number");
    expectRefused(replaced(kGoodYaml, "0.05", ".nan"), kGoodPgm, "'resolution': '.nan' is not a finite number");
    expectRefused(replaced(kGoodYaml, "0.05", ""), kGoodPgm, "'resolution': an empty value is not a number");
    expectRefused(replaced(kGoodYaml, "0.05", "[1, 2]"), kGoodPgm, "'resolution'");
    expectRefused(replaced(kGoodYaml, "0.05", "1000"), kGoodPgm, "'resolution': the map would be 3000");
    expectRefused(replaced(kGoodYaml, "[0.0, 0.0, 0]", "[0.0, 0.0]"), kGoodPgm, "'origin': expected [x, y, yaw]");
    expectRefused(replaced(kGoodYaml, "[0.0, 0.0, 0]", "{x: 0}"), kGoodPgm, "'origin': expected [x, y, yaw]");
    expectRefused(replaced(kGoodYaml, "[0.0, 0.0, 0]", "[0.0, .inf, 0]"), kGoodPgm, "'origin'");
    expectRefused(replaced(kGoodYaml, "[0.0, 0.0, 0]", "[0.0, 0.0, .nan]"), kGoodPgm,
                  "'origin': '.nan' is not a finite number");
    expectRefused(replaced(kGoodYaml, "[0.0, 0.0, 0]", "[0.0, 0.0, east]"), kGoodPgm,
                  "'origin': 'east' is not a number");
    expectRefused(replaced(kGoodYaml, "negate: 0", "negate: 2"), kGoodPgm, "'negate': '2' is not 0 or 1");
    expectRefused(replaced(kGoodYaml, "0.65", "1.5"), kGoodPgm, "'occupied_thresh': '1.5' is not from 0 to 1");
    expectRefused(replaced(kGoodYaml, "0.65", "nan"), kGoodPgm, "'occupied_thresh'");
    expectRefused(replaced(kGoodYaml, "0.25", "-0.1"), kGoodPgm, "'free_thresh'");
    expectRefused(replaced(kGoodYaml, "0.25", "0.9"), kGoodPgm, "'free_thresh' 0.900000 exceeds 'occupied_thresh'");
    expectRefused(kGoodYaml + "mode: bilevel\n", kGoodPgm, "'mode': 'bilevel' is not trinary, scale or raw");
    expectRefused(replaced(kGoodYaml, "m.pgm", "[a, b]"), kGoodPgm, "'image': expected the image file's name");
    expectRefused(kGoodYaml + "negate: 1\n", kGoodPgm, "'negate' given twice");
    expectRefused(std::string(kMaxMapYamlBytes + 1, '#'), kGoodPgm, "at most");
    expectRefused(std::string(3000, '['), kGoodPgm, "not valid YAML");
}

TEST(OccupancyMap, AnUnknownKeyIsIgnoredWithOneWarning)
{
    // As map_server ignores them (slam_toolbox and other tools write extra keys); one warning names file and key.
    const OccupancyGrid plain = parseOccupancyMap(kGoodYaml, kGoodPgm, "plain.yaml");
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);  // another test of this process may have raised it
    testing::internal::CaptureStderr();
    const OccupancyGrid extra = parseOccupancyMap(kGoodYaml + "colour: red\nsaved_by: {tool: slam}\n", kGoodPgm,
                                                  "extra.yaml");
    const std::string warnings = testing::internal::GetCapturedStderr();
    EXPECT_EQ(extra.width(), plain.width());
    EXPECT_EQ(extra.blockedCount(), plain.blockedCount());
    EXPECT_NE(warnings.find("extra.yaml: unknown key 'colour' ignored"), std::string::npos) << warnings;
    EXPECT_NE(warnings.find("extra.yaml: unknown key 'saved_by' ignored"), std::string::npos) << warnings;
    // A required key is still required, and a known key's value still checked, beside an unknown one.
    expectRefused(replaced(kGoodYaml, "free_thresh: 0.25\n", "") + "colour: red\n", kGoodPgm,
                  "missing key 'free_thresh'");
    expectRefused(replaced(kGoodYaml, "negate: 0", "negate: 2") + "colour: red\n", kGoodPgm, "'negate'");
    expectRefused(kGoodYaml + "colour: red\ncolour: blue\n", kGoodPgm, "'colour' given twice");
}

TEST(OccupancyMap, TheOriginsYawTurnsTheMap)
{
    // Two occupied pixels of six, so that the cells' look-up is seen to follow the turn.
    const std::string pgm = std::string("P5\n3 2\n255\n") + std::string("\xfe\x00\xfe\xfe\xfe\x00", 6);
    const OccupancyGrid grid =
        parseOccupancyMap(replaced(kGoodYaml, "[0.0, 0.0, 0]", "[1.0, 2.0, 0.5]"), pgm, "turned.yaml");
    EXPECT_EQ(grid.blockedCount(), 2u);
    EXPECT_TRUE(grid.turned());
    EXPECT_DOUBLE_EQ(grid.yaw(), 0.5);
    // Cell (0, 0)'s centre lies half a cell along the turned axes from the origin.
    const Point2 centre = grid.cellCentre(0, 0);
    const double half = 0.5 * grid.resolution();
    EXPECT_NEAR(centre.x, 1.0 + half * (std::cos(0.5) - std::sin(0.5)), 1e-12);
    EXPECT_NEAR(centre.y, 2.0 + half * (std::sin(0.5) + std::cos(0.5)), 1e-12);
    for (int j = 0; j < grid.height(); ++j)
        for (int i = 0; i < grid.width(); ++i)
            EXPECT_EQ(grid.blockedAt(grid.cellCentre(i, j)), grid.blocked(i, j)) << i << ", " << j;
    EXPECT_FALSE(parseOccupancyMap(kGoodYaml, kGoodPgm, "plain.yaml").turned());
}

TEST(OccupancyMap, RefusesBadImagesNamingTheProblem)
{
    expectRefused(kGoodYaml, "", "not a PGM (P2, P5) or PNG image");
    expectRefused(kGoodYaml, "GIF89a....", "not a PGM (P2, P5) or PNG image");
    expectRefused(kGoodYaml, "P5\n3 2\n", "bad PGM header: no maxval");
    expectRefused(kGoodYaml, "P5\n3\n", "bad PGM header: no height");
    expectRefused(kGoodYaml, "P5\n3 2\n0\n", "maxval 0 is not from 1 to 65535");
    expectRefused(kGoodYaml, "P5\n3 2\n70000\n", "maxval 70000");
    expectRefused(kGoodYaml, "P5\n3 2\n255", "no whitespace after maxval");
    expectRefused(kGoodYaml, "P5\n0 2\n255\n", "no pixels");
    expectRefused(kGoodYaml, "P5\n1234567890 1\n255\n", "more than 9 digits");
    expectRefused(kGoodYaml, "P5\n100000 100000\n255\n", "a map has at most 16777216 cells");
    expectRefused(kGoodYaml, "P5\n3 2\n255\n\xfe\xfe", "truncated PGM data: 2 of 6 bytes");
    expectRefused(kGoodYaml, bytes("P5\n3 2\n300\n\x01\x00"), "truncated PGM data: 2 of 12 bytes");
    expectRefused(kGoodYaml, bytes("P5\n3 2\n100\n\x00\x00\x00\x00\x00\xff"),
                  "PGM sample 5 is 255, above maxval 100");
    expectRefused(kGoodYaml, "P2\n3 2\n255\n0 0 0 0 0 300\n", "PGM sample 5 is 300, above maxval 255");
    expectRefused(kGoodYaml, "P2\n3 2\n255\n0 0 0 0 0  \n", "truncated PGM data: 5 of 6 samples");
    expectRefused(kGoodYaml, "P2\n3 2\n255\n0 0 0 0 x 0\n", "no sample");
    const std::string png = pngBytes(std::vector<std::uint8_t>(6, 254), 3, 2, PNG_FORMAT_GRAY);
    ASSERT_NO_THROW(parseOccupancyMap(kGoodYaml, png, "good.yaml"));
    expectRefused(kGoodYaml, png.substr(0, png.size() / 2), "bad PNG");
    expectRefused(kGoodYaml, png.substr(0, 20), "bad PNG");
    std::string corrupt = png;
    corrupt[corrupt.size() - 20] ^= 0x55;  // in the image data: a CRC or inflate error
    expectRefused(kGoodYaml, corrupt, "bad PNG");
}

TEST(OccupancyMap, RefusesMissingFiles)
{
    const ScratchFolder folder;
    const std::string yaml = folder.write("m.yaml", kGoodYaml);
    try
    {
        loadOccupancyMap(yaml);
        ADD_FAILURE() << "a map without its image loaded";
    }
    catch (const WorldFileError &e)
    {
        EXPECT_NE(std::string(e.what()).find(yaml + ": 'image': cannot open image file"), std::string::npos)
            << e.what();
    }
    folder.write("m.pgm", "P5\n3 2\n255\n\xfe");
    try
    {
        loadOccupancyMap(yaml);
        ADD_FAILURE() << "a truncated image loaded";
    }
    catch (const WorldFileError &e)
    {
        EXPECT_NE(std::string(e.what()).find("m.pgm: truncated PGM data"), std::string::npos) << e.what();
    }
    EXPECT_THROW(loadOccupancyMap(folder.write("none.yaml", "") + ".absent"), WorldFileError);
    EXPECT_THROW(loadWorld(yaml), WorldFileError);
}

TEST(MapWorld, HasTheMapsExtentAndNoStartOrGoal)
{
    World world = loadWorld(depotYaml());
    EXPECT_EQ(world.name, "depot");
    ASSERT_TRUE(world.grid);
    EXPECT_DOUBLE_EQ(world.xMin, 0.0);
    EXPECT_DOUBLE_EQ(world.yMin, 0.0);
    EXPECT_DOUBLE_EQ(world.xMax, 604 * 0.05);
    EXPECT_DOUBLE_EQ(world.yMax, 307 * 0.05);
    EXPECT_FALSE(world.hasStart());
    EXPECT_FALSE(world.hasGoal());
    EXPECT_NO_THROW(validateWorld(world, "depot"));

    try
    {
        TreadedVehicleProblem problem(world);
        ADD_FAILURE() << "a problem without a start";
    }
    catch (const WorldFileError &e)
    {
        EXPECT_STREQ(e.what(), "depot: the world has no start pose; give one");
    }
    setStart(world, 2.5, 7.5, 0.0);
    try
    {
        TreadedVehicleProblem problem(world);
        ADD_FAILURE() << "a problem without a goal";
    }
    catch (const WorldFileError &e)
    {
        EXPECT_STREQ(e.what(), "depot: the world has no goal; give one");
    }
    setGoal(world, {27.5, 7.5}, 0.5);
    TreadedVehicleProblem problem(world);
    EXPECT_TRUE(problem.spaceInformation()->isValid(problem.setup().getProblemDefinition()->getStartState(0)));
    std::ostringstream text;
    EXPECT_THROW(writeWorld(text, world), WorldFileError);
}

TEST(MapWorld, SetStartAndGoalRefuseBadPlacesAndKeepTheWorld)
{
    World world = loadWorld(depotYaml());
    const auto expectRefusal = [&](const std::function<void()> &set, const std::string &expected) {
        try
        {
            set();
            ADD_FAILURE() << "accepted: " << expected;
        }
        catch (const WorldFileError &e)
        {
            EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
            EXPECT_EQ(std::string(e.what()).rfind("depot: ", 0), 0u) << e.what();
        }
        EXPECT_FALSE(world.hasStart());
        EXPECT_FALSE(world.hasGoal());
    };
    // The outer wall runs along the image's left edge, about x = 0.1 m.
    expectRefusal([&] { setStart(world, 0.2, 7.5, 0.0); }, "collides with a blocked cell of the map");
    expectRefusal([&] { setStart(world, -1.0, 7.5, 0.0); }, "outside the bounds");
    expectRefusal([&] { setStart(world, std::nan(""), 7.5, 0.0); }, "start x must be a finite number");
    expectRefusal([&] { setStart(world, 2.5, 7.5, std::nan("")); }, "start pose must be finite");
    expectRefusal([&] { setGoal(world, {40.0, 7.5}, 0.5); }, "goal centre is outside the bounds");
    expectRefusal([&] { setGoal(world, {27.5, 7.5}, 0.0); }, "goal radius must be positive");
    std::optional<Point2> wall;
    for (int i = 0; i < world.grid->width() && !wall; ++i)
        if (world.grid->blocked(i, 150))
            wall = Point2{(i + 0.5) * 0.05, 150.5 * 0.05};
    ASSERT_TRUE(wall);
    expectRefusal([&] { setGoal(world, *wall, 0.5); }, "lies in a blocked cell of the map");
}

TEST(MapWorld, GridWorldFromAnArray)
{
    // 4 x 3 cells of 0.5 m from (-1, 2): the lowest row first; one occupied cell and one unknown one.
    const std::vector<std::uint8_t> cells = {0, 0, 0, 0,  //
                                             0, 1, 0, 2,  //
                                             0, 0, 0, 0};
    World world = gridWorld(cells, 4, 3, 0.5, {-1.0, 2.0}, "array");
    EXPECT_DOUBLE_EQ(world.xMin, -1.0);
    EXPECT_DOUBLE_EQ(world.xMax, 1.0);
    EXPECT_DOUBLE_EQ(world.yMin, 2.0);
    EXPECT_DOUBLE_EQ(world.yMax, 3.5);
    EXPECT_EQ(world.grid->state(1, 1), CellState::Occupied);
    EXPECT_TRUE(world.grid->blockedAt({-0.25, 2.75}));
    EXPECT_TRUE(world.grid->blockedAt({0.75, 2.75}));
    EXPECT_FALSE(gridWorld(cells, 4, 3, 0.5, {-1.0, 2.0}, "array", true).grid->blockedAt({0.75, 2.75}));
    EXPECT_FALSE(world.grid->blockedAt({0.25, 2.75}));
    EXPECT_THROW(gridWorld(cells, 4, 2, 0.5, {0, 0}), WorldFileError);
    EXPECT_THROW(gridWorld({0, 3}, 2, 1, 0.5, {0, 0}), WorldFileError);
    EXPECT_THROW(gridWorld(cells, 4, 3, 0.0, {0, 0}), WorldFileError);
    EXPECT_THROW(gridWorld(cells, 4, 3, std::nan(""), {0, 0}), WorldFileError);
    EXPECT_THROW(gridWorld(cells, 4, 3, 0.5, {std::nan(""), 0}), WorldFileError);
    EXPECT_THROW(gridWorld(cells, 4, 3, 400.0, {0, 0}), WorldFileError);  // 1600 m a side
}
