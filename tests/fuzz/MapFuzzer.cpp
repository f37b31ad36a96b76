// Fuzz target `map`: the occupancy-grid map reader, and what a user builds from a map it accepts. The input is the
// YAML text, a NUL byte, then the image's bytes (without a NUL, all of it is YAML and the image is empty). The
// contract: every input is either rejected with a WorldFileError, or becomes a grid within OccupancyGrid::kMaxCells
// whose world validates, whose exact body test agrees with the separating-axis test against every blocked cell at
// the map's centre, and which, where a body fits at the centre, makes a problem whose start state is valid, whose
// heuristic is finite and whose validity checker agrees with the brute-force test at poses around the centre, within
// memory and time limits.

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/OccupancyMap.h"

#include <ompl/util/Console.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

namespace
{
    /// The separating-axis test of `body` against every blocked cell, each a square turned by the map's yaw about
    /// its centre in the world: slow, and independent of the strip test.
    bool touchesByBruteForce(const ompl_dirt::OccupancyGrid &grid, const ompl_dirt::OrientedBox &body)
    {
        const double r = grid.resolution();
        for (int j = 0; j < grid.height(); ++j)
            for (int i = 0; i < grid.width(); ++i)
                if (grid.blocked(i, j) && ompl_dirt::OrientedBox{grid.cellCentre(i, j), r, r, grid.yaw()}.intersects(body))
                    return true;
        return false;
    }

    [[noreturn]] void finding(const std::string &what)
    {
        std::cerr << what << "\n";
        std::abort();
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    const std::string input(reinterpret_cast<const char *>(data), size);
    const std::size_t separator = input.find('\0');
    const std::string yaml = input.substr(0, separator);
    const std::string image = separator == std::string::npos ? "" : input.substr(separator + 1);
    ompl_dirt::World world;
    try
    {
        world = ompl_dirt::gridWorld(ompl_dirt::parseOccupancyMap(yaml, image, "fuzz.yaml"), "fuzz");
    }
    catch (const ompl_dirt::WorldFileError &)
    {
        return 0;
    }
    const ompl_dirt::OccupancyGrid &grid = *world.grid;
    if (static_cast<double>(grid.width()) * grid.height() > static_cast<double>(ompl_dirt::OccupancyGrid::kMaxCells))
        finding("accepted a map of more than kMaxCells cells");
    const ompl_dirt::Point2 centre{0.5 * (world.xMin + world.xMax), 0.5 * (world.yMin + world.yMax)};
    const ompl_dirt::OrientedBox body{centre, 0.9, 0.6, 0.7};
    if (static_cast<double>(grid.width()) * grid.height() <= 65536 &&
        grid.touchesBlocked(body) != touchesByBruteForce(grid, body))
        finding("the exact body test disagrees with the brute-force one");

    try
    {
        ompl_dirt::setStart(world, centre.x, centre.y, 0.7);
        ompl_dirt::setGoal(world, centre, 0.5);
    }
    catch (const ompl_dirt::WorldFileError &)
    {
        return 0;  // no room for the body at the centre: a map may be full
    }
    ompl_dirt::TreadedVehicleProblem problem(world);
    const ompl::base::State *start = problem.setup().getProblemDefinition()->getStartState(0);
    const double toGo = problem.heuristic(start);
    if (!problem.spaceInformation()->isValid(start) || !std::isfinite(toGo) || toGo < 0)
        finding("an accepted map's start state is invalid (heuristic " + std::to_string(toGo) + ")");
    if (static_cast<double>(grid.width()) * grid.height() > 65536)
        return 0;
    // The checker's decisions (distance screen, verdict table, exact test) at poses around the centre, the table's
    // verdicts decided by the first of them, and then asked again.
    const ompl_dirt::WorldValidityChecker &checker = problem.validityChecker();
    const double step = 0.37 * grid.resolution();
    for (int round = 0; round < 2; ++round)
        for (int k = 0; k < 12; ++k)
        {
            const ompl_dirt::Point2 p{centre.x + (k % 4 - 1.5) * step * (k + 1), centre.y + (k / 4 - 1) * step * k};
            const double theta = 0.7 + 0.53 * k;
            const bool valid =
                world.inBounds(p) && !touchesByBruteForce(grid, ompl_dirt::OrientedBox{p, 0.9, 0.6, theta});
            if (checker.isPoseValid(p.x, p.y, theta) != valid)
                finding("the validity checker disagrees with the brute-force body test");
        }
    return 0;
}
