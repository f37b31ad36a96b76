#include "ompl_dirt/world/World.h"

#include "ompl_dirt/world/OccupancyMap.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <sstream>

namespace ompl_dirt
{
    namespace embedded
    {
        extern const char *const greedyWorld;
        extern const char *const exploreWorld;
    }  // namespace embedded

    namespace
    {
        constexpr int kFormatVersion = 1;

        [[noreturn]] void fail(const std::string &source, int line, const std::string &problem)
        {
            std::ostringstream message;
            message << source;
            if (line > 0)
                message << ':' << line;
            message << ": " << problem;
            throw WorldFileError(message.str());
        }

        std::vector<std::string> split(const std::string &line)
        {
            std::istringstream in(line);
            std::vector<std::string> words;
            for (std::string w; in >> w;)
                words.push_back(w);
            return words;
        }

        double toNumber(const std::string &word, const std::string &key, const std::string &source, int line)
        {
            // strtod, not stod: stod throws on subnormal numbers, which writeWorld can produce.
            char *end = nullptr;
            const double value = std::strtod(word.c_str(), &end);
            const std::size_t used = static_cast<std::size_t>(end - word.c_str());
            if (used != word.size() || used == 0)
                fail(source, line, "'" + key + "': '" + word + "' is not a number");
            if (!std::isfinite(value))
                fail(source, line, "'" + key + "': '" + word + "' is not a finite number");
            return value;
        }

        std::vector<double> numbers(const std::vector<std::string> &words, std::size_t minCount, std::size_t maxCount,
                                    const std::string &usage, const std::string &source, int line)
        {
            const std::size_t count = words.size() - 1;
            if (count < minCount || count > maxCount)
            {
                std::ostringstream message;
                message << "'" << words[0] << "' takes " << usage << ", got " << count << " value"
                        << (count == 1 ? "" : "s");
                fail(source, line, message.str());
            }
            std::vector<double> values;
            for (std::size_t i = 1; i < words.size(); ++i)
                values.push_back(toNumber(words[i], words[0], source, line));
            return values;
        }

        bool isMapPath(const std::string &path)
        {
            std::string lower = path;
            std::transform(lower.begin(), lower.end(), lower.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            const auto endsWith = [&](const std::string &tail) {
                return lower.size() >= tail.size() && lower.compare(lower.size() - tail.size(), tail.size(), tail) == 0;
            };
            return endsWith(".yaml") || endsWith(".yml");
        }

        void validateStart(const World &world, const std::string &source, const Footprint &footprint)
        {
            if (!std::isfinite(world.startX) || !std::isfinite(world.startY) || !std::isfinite(world.startTheta))
                fail(source, 0, "start pose must be finite");
            if (!std::isfinite(world.startVLeft) || !std::isfinite(world.startVRight))
                fail(source, 0, "start tread speeds must be finite");
            if (!world.inBounds({world.startX, world.startY}))
                fail(source, 0, "start (" + std::to_string(world.startX) + ", " + std::to_string(world.startY) +
                                    ") is outside the bounds");
            const OrientedBox body = world.startBody(footprint);
            for (std::size_t i = 0; i < world.obstacles.size(); ++i)
                if (world.obstacles[i].intersects(body))
                    fail(source, 0, "start pose collides with box " + std::to_string(i + 1));
            if (world.grid && world.grid->touchesBlocked(body))
                fail(source, 0, "start pose (" + std::to_string(world.startX) + ", " + std::to_string(world.startY) +
                                    ") collides with a blocked cell of the map");
        }

        void validateGoal(const World &world, const std::string &source)
        {
            if (!std::isfinite(world.goalCentre.x) || !std::isfinite(world.goalCentre.y))
                fail(source, 0, "goal centre must be finite");
            if (!(world.goalRadius > 0) || !std::isfinite(world.goalRadius))
                fail(source, 0, "goal radius must be positive");
            if (world.goalTheta && !std::isfinite(*world.goalTheta))
                fail(source, 0, "goal heading must be finite");
            if (!(world.goalHeadingTolerance > 0 && world.goalHeadingTolerance <= M_PI))
                fail(source, 0, "goal heading tolerance must be in (0, pi]");
            if (!world.inBounds(world.goalCentre))
                fail(source, 0, "goal centre is outside the bounds");
            for (std::size_t i = 0; i < world.obstacles.size(); ++i)
                if (world.obstacles[i].contains(world.goalCentre))
                    fail(source, 0, "goal centre lies inside box " + std::to_string(i + 1));
            if (world.grid && world.grid->blockedAt(world.goalCentre))
                fail(source, 0, "goal centre (" + std::to_string(world.goalCentre.x) + ", " +
                                    std::to_string(world.goalCentre.y) + ") lies in a blocked cell of the map");
        }

        void requireText(const std::string &text, const std::string &source)
        {
            int line = 1;
            for (std::size_t i = 0; i < text.size(); ++i)
            {
                const auto c = static_cast<unsigned char>(text[i]);
                if (c == '\n')
                    ++line;
                else if ((c < 0x20 && c != '\t' && c != '\r') || c == 0x7f)
                {
                    std::ostringstream message;
                    message << "not a text world file (byte 0x" << std::hex << std::setw(2) << std::setfill('0')
                            << static_cast<int>(c) << " at offset " << std::dec << i << ")";
                    fail(source, line, message.str());
                }
            }
        }
    }  // namespace

    World parseWorldText(const std::string &textWithBom, const std::string &source, const Footprint &footprint)
    {
        // Editors on some systems start UTF-8 files with a byte-order mark; it is not content.
        const std::string text = textWithBom.rfind("\xEF\xBB\xBF", 0) == 0 ? textWithBom.substr(3) : textWithBom;
        requireText(text, source);
        World world;
        std::map<std::string, int> seenAt;  // singleton key -> line
        std::istringstream in(text);
        std::string raw;
        int line = 0;
        bool anyContent = false;
        while (std::getline(in, raw))
        {
            ++line;
            const auto hash = raw.find('#');
            const std::vector<std::string> words = split(hash == std::string::npos ? raw : raw.substr(0, hash));
            if (words.empty())
                continue;
            const std::string &key = words[0];
            if (!anyContent && key != "format")
                fail(source, line, "the first line must be 'format ompl_dirt_world " + std::to_string(kFormatVersion) +
                                       "', got '" + key + "'");
            anyContent = true;
            if (key != "box")
            {
                const auto previous = seenAt.find(key);
                if (previous != seenAt.end())
                    fail(source, line, "'" + key + "' given twice (first at line " +
                                           std::to_string(previous->second) + ")");
                seenAt[key] = line;
            }

            if (key == "format")
            {
                if (words.size() != 3 || words[1] != "ompl_dirt_world")
                    fail(source, line, "expected 'format ompl_dirt_world " + std::to_string(kFormatVersion) + "'");
                if (words[2] != std::to_string(kFormatVersion))
                    fail(source, line, "unsupported format version '" + words[2] + "' (this library reads " +
                                           std::to_string(kFormatVersion) + ")");
            }
            else if (key == "name")
            {
                if (words.size() != 2)
                    fail(source, line, "'name' takes one word");
                world.name = words[1];
            }
            else if (key == "bounds")
            {
                const auto v = numbers(words, 4, 4, "4 values: x_min y_min x_max y_max", source, line);
                world.xMin = v[0];
                world.yMin = v[1];
                world.xMax = v[2];
                world.yMax = v[3];
                if (!(world.xMax > world.xMin) || !(world.yMax > world.yMin))
                    fail(source, line, "'bounds': x_max must exceed x_min and y_max must exceed y_min");
            }
            else if (key == "start")
            {
                const auto v = numbers(words, 3, 5, "3 or 5 values: x y theta [v_left v_right]", source, line);
                if (v.size() == 4)
                    fail(source, line, "'start' takes 3 or 5 values, got 4");
                world.startX = v[0];
                world.startY = v[1];
                world.startTheta = v[2];
                if (v.size() == 5)
                {
                    world.startVLeft = v[3];
                    world.startVRight = v[4];
                }
            }
            else if (key == "goal")
            {
                const auto v = numbers(words, 3, 5, "3 to 5 values: x y radius [theta [heading_tolerance]]", source,
                                       line);
                world.goalCentre = {v[0], v[1]};
                world.goalRadius = v[2];
                if (!(world.goalRadius > 0))
                    fail(source, line, "'goal': radius must be positive");
                if (v.size() >= 4)
                    world.goalTheta = v[3];
                if (v.size() == 5)
                    world.goalHeadingTolerance = v[4];
            }
            else if (key == "box")
            {
                const auto v = numbers(words, 4, 5, "4 or 5 values: centre_x centre_y size_x size_y [yaw]", source,
                                       line);
                if (!(v[2] > 0) || !(v[3] > 0))
                    fail(source, line, "'box': sizes must be positive");
                world.obstacles.push_back({{v[0], v[1]}, v[2], v[3], v.size() == 5 ? v[4] : 0.0});
            }
            else
                fail(source, line, "unknown key '" + key + "' (expected format, name, bounds, start, goal or box)");
        }
        if (!anyContent)
            fail(source, 0, "empty world file");
        for (const char *required : {"bounds", "start", "goal"})
            if (!seenAt.count(required))
                fail(source, 0, std::string("missing '") + required + "' line");
        validateWorld(world, source, footprint);
        return world;
    }

    World parseWorld(std::istream &input, const std::string &source, const Footprint &footprint)
    {
        std::ostringstream buffer;
        buffer << input.rdbuf();
        return parseWorldText(buffer.str(), source, footprint);
    }

    World loadWorld(const std::string &path, const Footprint &footprint, const OccupancyMapOptions &maps)
    {
        if (isMapPath(path))
        {
            World world = loadMapWorld(path, maps);
            validateWorld(world, path, footprint);
            return world;
        }
        std::ifstream file(path, std::ios::binary);
        if (!file)
            fail(path, 0, "cannot open world file");
        return parseWorld(file, path, footprint);
    }

    void validateWorld(const World &world, const std::string &source, const Footprint &footprint)
    {
        if (!(world.xMax > world.xMin) || !(world.yMax > world.yMin))
            fail(source, 0, "bounds are empty");
        if (!(world.width() <= kMaxWorldSide) || !(world.height() <= kMaxWorldSide))
        {
            std::ostringstream message;
            message << "bounds are " << world.width() << " m by " << world.height() << " m; at most "
                    << kMaxWorldSide << " m a side";
            fail(source, 0, message.str());
        }
        for (std::size_t i = 0; i < world.obstacles.size(); ++i)
        {
            const OrientedBox &box = world.obstacles[i];
            if (!(box.sizeX > 0) || !(box.sizeY > 0))
                fail(source, 0, "box " + std::to_string(i + 1) + " has a non-positive size");
        }
        if (world.hasStart())
            validateStart(world, source, footprint);
        if (world.hasGoal())
            validateGoal(world, source);
    }

    void setStart(World &world, double x, double y, double theta, double vLeft, double vRight,
                  const Footprint &footprint)
    {
        World changed = world;
        changed.startX = x;
        changed.startY = y;
        changed.startTheta = theta;
        changed.startVLeft = vLeft;
        changed.startVRight = vRight;
        // NaN would read as "no start" and pass unseen.
        if (std::isnan(x))
            fail(world.name, 0, "start x must be a finite number");
        validateStart(changed, world.name, footprint);
        world = std::move(changed);
    }

    void setGoal(World &world, const Point2 &centre, double radius)
    {
        World changed = world;
        changed.goalCentre = centre;
        changed.goalRadius = radius;
        if (std::isnan(centre.x))
            fail(world.name, 0, "goal x must be a finite number");
        validateGoal(changed, world.name);
        world = std::move(changed);
    }

    World gridWorld(const OccupancyGrid &grid, const std::string &name)
    {
        World world;
        world.name = name;
        const AxisAlignedBounds extent = grid.extent();
        world.xMin = extent.xMin;
        world.yMin = extent.yMin;
        world.xMax = extent.xMax;
        world.yMax = extent.yMax;
        world.grid = std::make_shared<const OccupancyGrid>(grid);
        world.startX = world.startY = world.startTheta = kUnsetCoordinate;
        world.goalCentre = {kUnsetCoordinate, kUnsetCoordinate};
        world.goalRadius = kUnsetCoordinate;
        validateWorld(world, name);
        return world;
    }

    World gridWorld(const std::vector<std::uint8_t> &cells, int width, int height, double resolution,
                    const Point2 &origin, const std::string &name, bool unknownIsFree, double yaw)
    {
        std::vector<CellState> states(cells.size());
        for (std::size_t c = 0; c < cells.size(); ++c)
        {
            if (cells[c] > static_cast<std::uint8_t>(CellState::Unknown))
                fail(name, 0, "cell " + std::to_string(c) + " has the value " + std::to_string(cells[c]) +
                                  " (expected 0 free, 1 occupied or 2 unknown)");
            states[c] = static_cast<CellState>(cells[c]);
        }
        try
        {
            return gridWorld(OccupancyGrid(width, height, resolution, origin, std::move(states), unknownIsFree, yaw),
                             name);
        }
        catch (const std::invalid_argument &e)
        {
            fail(name, 0, e.what());
        }
    }

    bool StartAndGoal::any() const
    {
        return startX || startY || startTheta || goalX || goalY || goalRadius || goalTheta || goalHeadingTolerance;
    }

    World withStartAndGoal(World world, const StartAndGoal &changes, const std::string &source,
                           const Footprint &footprint)
    {
        world.startX = changes.startX.value_or(world.startX);
        world.startY = changes.startY.value_or(world.startY);
        world.startTheta = changes.startTheta.value_or(world.startTheta);
        world.goalCentre.x = changes.goalX.value_or(world.goalCentre.x);
        world.goalCentre.y = changes.goalY.value_or(world.goalCentre.y);
        // A world without a goal of its own (a map) gets a goal disc of the default radius.
        world.goalRadius = changes.goalRadius.value_or(std::isfinite(world.goalRadius) ? world.goalRadius
                                                                                       : World{}.goalRadius);
        if (changes.goalTheta)
            world.goalTheta = changes.goalTheta;
        world.goalHeadingTolerance = changes.goalHeadingTolerance.value_or(world.goalHeadingTolerance);
        if (changes.goalHeadingTolerance && !world.goalTheta)
            fail(source, 0, "a goal heading tolerance needs a goal heading");
        validateWorld(world, source, footprint);
        return world;
    }

    void writeWorld(std::ostream &output, const World &world, const std::vector<std::string> &comments)
    {
        if (world.grid)
            throw WorldFileError("writeWorld: world '" + world.name + "' has an occupancy grid, which the text " +
                                 "format cannot hold (keep its map file)");
        if (!world.hasStart() || !world.hasGoal())
            throw WorldFileError("writeWorld: world '" + world.name + "' has no start or no goal, which the text " +
                                 "format requires");
        // The format's name is one word; anything else would not read back as written.
        if (world.name.empty() || world.name.find_first_of(" \t\r\n\v\f#") != std::string::npos)
            throw WorldFileError("writeWorld: name '" + world.name + "' must be one word without '#'");
        const auto flags = output.flags();
        const auto precision = output.precision();
        output << std::setprecision(std::numeric_limits<double>::max_digits10);
        output << "format ompl_dirt_world " << kFormatVersion << "\n";
        for (std::string comment : comments)
        {
            std::replace_if(comment.begin(), comment.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
            output << "# " << comment << "\n";
        }
        output << "name " << world.name << "\n";
        output << "bounds " << world.xMin << ' ' << world.yMin << ' ' << world.xMax << ' ' << world.yMax << "\n";
        output << "start " << world.startX << ' ' << world.startY << ' ' << world.startTheta << ' '
               << world.startVLeft << ' ' << world.startVRight << "\n";
        output << "goal " << world.goalCentre.x << ' ' << world.goalCentre.y << ' ' << world.goalRadius;
        if (world.goalTheta)
            output << ' ' << *world.goalTheta << ' ' << world.goalHeadingTolerance;
        output << "\n";
        for (const OrientedBox &box : world.obstacles)
            output << "box " << box.centre.x << ' ' << box.centre.y << ' ' << box.sizeX << ' ' << box.sizeY << ' '
                   << box.yaw << "\n";
        output.flags(flags);
        output.precision(precision);
    }

    void saveWorld(const std::string &path, const World &world, const std::vector<std::string> &comments)
    {
        std::ofstream file(path);
        if (!file)
            fail(path, 0, "cannot open for writing");
        writeWorld(file, world, comments);
        if (!file)
            fail(path, 0, "write failed");
    }

    std::vector<std::string> defaultWorldNames()
    {
        return {"Greedy", "Explore"};
    }

    World defaultWorld(const std::string &name)
    {
        std::string lower = name;
        std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
        if (lower == "greedy")
            return parseWorldText(embedded::greedyWorld, "embedded:Greedy");
        if (lower == "explore")
            return parseWorldText(embedded::exploreWorld, "embedded:Explore");
        fail("defaultWorld", 0, "unknown world '" + name + "' (expected Greedy or Explore)");
    }
}  // namespace ompl_dirt
