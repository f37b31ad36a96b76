// A map whose origin pose has a yaw (nav2's map_server turns the grid about the origin by it): the world's bounds
// hold the turned grid, and a state is valid on the turned map exactly when the same state carried into the map's
// frame is valid on the unturned copy; the heuristic, the passage check and the picture follow the turn.

#include "MapTestSupport.h"

#include "ompl_dirt/io/SvgWriter.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "ompl_dirt/world/PassageCheck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace ompl_dirt;
using namespace ompl_dirt::test;

namespace
{
    constexpr double kYaw = 0.6;  // rad

    /// The sandbox map's YAML with its origin's yaw replaced, and the image named by its absolute path.
    std::string sandboxYamlWithYaw(double yaw)
    {
        std::ostringstream text;
        text.precision(17);
        text << "image: " << OMPL_DIRT_SOURCE_DIR << "/tests/data/maps/tb3_sandbox.png\n"
             << "resolution: 0.05\norigin: [-10.0, -10.0, " << yaw << "]\nnegate: 0\noccupied_thresh: 0.65\n"
             << "free_thresh: 0.196\n";
        return text.str();
    }

    /// A pose of the unturned map carried onto the turned one: turned by kYaw about the shared origin.
    struct Pose
    {
        double x, y, theta;
    };
    Pose turned(const OccupancyGrid &turnedGrid, const Pose &p)
    {
        const Point2 q = turnedGrid.toWorld({p.x, p.y});
        return {q.x, q.y, p.theta + kYaw};
    }

    struct TurnedSandbox
    {
        ScratchFolder folder;
        World plain = loadWorld(folder.write("plain.yaml", sandboxYamlWithYaw(0.0)));
        World turnedWorld = loadWorld(folder.write("turned.yaml", sandboxYamlWithYaw(kYaw)));

        TurnedSandbox()
        {
            setStart(plain, -1.7, 0.55, 0.0);
            setGoal(plain, {1.9, 0.55}, 0.4);
            const Pose start = turned(*turnedWorld.grid, {-1.7, 0.55, 0.0});
            setStart(turnedWorld, start.x, start.y, start.theta);
            setGoal(turnedWorld, turnedWorld.grid->toWorld({1.9, 0.55}), 0.4);
        }
    };
}  // namespace

TEST(TurnedMap, TheBoundsHoldTheTurnedGrid)
{
    const TurnedSandbox maps;
    const OccupancyGrid &grid = *maps.turnedWorld.grid;
    EXPECT_TRUE(grid.turned());
    EXPECT_DOUBLE_EQ(grid.yaw(), kYaw);
    const double side = 384 * 0.05, c = std::cos(kYaw), s = std::sin(kYaw);
    // Corners (0, 0), (side, 0), (side, side), (0, side) from the origin (-10, -10), turned about it.
    EXPECT_NEAR(maps.turnedWorld.xMin, -10.0 - side * s, 1e-9);
    EXPECT_NEAR(maps.turnedWorld.xMax, -10.0 + side * c, 1e-9);
    EXPECT_NEAR(maps.turnedWorld.yMin, -10.0, 1e-9);
    EXPECT_NEAR(maps.turnedWorld.yMax, -10.0 + side * (s + c), 1e-9);
    // The bounds' corners lie off the grid, and a centre there is out of bounds.
    EXPECT_FALSE(maps.turnedWorld.inBounds({maps.turnedWorld.xMax - 0.01, maps.turnedWorld.yMax - 0.01}));
    EXPECT_TRUE(maps.turnedWorld.inBounds(grid.toWorld({-10.0 + side / 2, -10.0 + side / 2})));
}

TEST(TurnedMap, ValidOnTheTurnedMapExactlyWhereValidOnThePlainOne)
{
    const TurnedSandbox maps;
    ProblemOptions exactOnly;
    exactOnly.validity.useDistanceGrid = false;
    const TreadedVehicleProblem plain(maps.plain), turnedProblem(maps.turnedWorld),
        turnedExact(maps.turnedWorld, exactOnly);
    const OccupancyGrid &grid = *maps.turnedWorld.grid;
    std::mt19937 rng(11);
    // The arena and the space around it (unknown cells, blocked), and the whole turned world's bounds.
    std::uniform_real_distribution<double> arena(-3.5, 3.5), ut(-M_PI, M_PI);
    std::uniform_real_distribution<double> ux(maps.turnedWorld.xMin, maps.turnedWorld.xMax),
        uy(maps.turnedWorld.yMin, maps.turnedWorld.yMax);
    std::size_t valid = 0, invalid = 0;
    for (int k = 0; k < 20000; ++k)
    {
        // One way: a pose of the plain map carried onto the turned one.
        const Pose p{arena(rng), arena(rng), ut(rng)};
        const Pose q = turned(grid, p);
        const bool expected = plain.validityChecker().isPoseValid(p.x, p.y, p.theta);
        ASSERT_EQ(turnedProblem.validityChecker().isPoseValid(q.x, q.y, q.theta), expected) << p.x << ", " << p.y;
        ASSERT_EQ(turnedExact.validityChecker().isPoseValid(q.x, q.y, q.theta), expected) << p.x << ", " << p.y;
        valid += expected;
        invalid += !expected;
        // The other way: a pose anywhere in the turned world's bounds, carried into the map's frame.
        const Pose w{ux(rng), uy(rng), ut(rng)};
        const Point2 inFrame = grid.toMapFrame({w.x, w.y});
        ASSERT_EQ(turnedProblem.validityChecker().isPoseValid(w.x, w.y, w.theta),
                  plain.validityChecker().isPoseValid(inFrame.x, inFrame.y, w.theta - kYaw))
            << w.x << ", " << w.y;
    }
    EXPECT_GT(valid, 1000u);
    EXPECT_GT(invalid, 1000u);
}

TEST(TurnedMap, HeuristicPassageAndPictureFollowTheTurn)
{
    const TurnedSandbox maps;
    const TreadedVehicleProblem plain(maps.plain), turnedProblem(maps.turnedWorld);
    // The wavefront's cells are the world's, not the map's, so the heuristics agree within a few cells' length.
    const auto heuristicAt = [](const TreadedVehicleProblem &problem, const Pose &p) {
        ompl::base::State *state = problem.spaceInformation()->allocState();
        TreadedStateSpace::write({p.x, p.y, p.theta, 0.0, 0.0}, state);
        const double h = problem.heuristic(state);
        problem.spaceInformation()->freeState(state);
        return h;
    };
    for (const Pose &p : {Pose{-1.7, 0.55, 0.0}, Pose{0.0, -1.5, 1.0}, Pose{-1.5, 1.8, 2.0}})
    {
        const double h = heuristicAt(plain, p), hTurned = heuristicAt(turnedProblem, turned(*maps.turnedWorld.grid, p));
        ASSERT_TRUE(std::isfinite(h));
        EXPECT_NEAR(hTurned, h, 0.1 * h + 0.5) << p.x << ", " << p.y;
    }
    // The passage check's cells are the world's too, so its counts differ; its verdict does not (the sandbox's
    // pillars leave no way for a disc round the whole footprint, inflated by 0.61 m, on either).
    EXPECT_EQ(checkPassage(maps.turnedWorld).passable, checkPassage(maps.plain).passable);
    // The picture's map image covers the map's frame from the origin, turned about it by the yaw in degrees.
    std::ostringstream svg;
    SvgWriter(turnedProblem).write(svg);
    const std::string text = svg.str();
    const std::size_t image = text.find("<image id=\"map\" x=\"-10.0");
    ASSERT_NE(image, std::string::npos);
    const std::string tag = text.substr(image, text.find("xlink:href", image) - image);
    EXPECT_NE(tag.find("width=\"19.2"), std::string::npos) << tag;
    EXPECT_NE(tag.find("transform=\"rotate(34.37"), std::string::npos) << tag;
    std::ostringstream plainSvg;
    SvgWriter(plain).write(plainSvg);
    EXPECT_EQ(plainSvg.str().find("rotate("), std::string::npos);
}
