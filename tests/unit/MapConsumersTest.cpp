// What reads obstacles works on occupancy-grid maps: the learned samplers' local maps rasterise the blocked cells,
// the passage check goes round them, and the SVG picture draws the map as one small embedded PNG image.

#include "MapTestSupport.h"

#include "ompl_dirt/io/SvgWriter.h"
#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/PassageCheck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

using namespace ompl_dirt;
using namespace ompl_dirt::test;

namespace
{
    /// How far p lies from the nearest edge between the map's cells (m).
    double distanceToCellEdge(const OccupancyGrid &grid, const Point2 &p)
    {
        const double r = grid.resolution();
        const double fx = std::fmod(p.x - grid.origin().x, r), fy = std::fmod(p.y - grid.origin().y, r);
        return std::min({std::abs(fx), std::abs(r - fx), std::abs(fy), std::abs(r - fy)});
    }
}  // namespace

TEST(MapConsumers, LocalMapsRasteriseTheBlockedCells)
{
    const World world = depotProblemWorld();
    const LocalMapParameters parameters{32, 0.1, true};
    const LocalMapExtractor extractor(world, parameters, 0.7);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> ux(world.xMin, world.xMax), uy(world.yMin, world.yMax), ut(-M_PI, M_PI);
    const std::size_t n = parameters.size;
    std::vector<float> occupancy(n * n), heuristic(n * n);
    std::size_t occupied = 0, checked = 0;
    for (int trial = 0; trial < 200; ++trial)
    {
        const TreadedState s{ux(rng), uy(rng), ut(rng), 0.0, 0.0};
        extractor.extract(s, occupancy.data(), heuristic.data());
        for (std::size_t i = 0; i < n; ++i)
            for (std::size_t j = 0; j < n; ++j)
            {
                const double forward = (i + 0.5 - n / 2.0) * parameters.resolution;
                const double left = (j + 0.5 - n / 2.0) * parameters.resolution;
                const Point2 c{s.x + std::cos(s.theta) * forward - std::sin(s.theta) * left,
                               s.y + std::sin(s.theta) * forward + std::cos(s.theta) * left};
                // The raster's cells are the map's (0.05 m from the same corner): they agree but on a cell's edge.
                const bool expected = !world.inBounds(c) || world.grid->blockedAt(c);
                if (distanceToCellEdge(*world.grid, c) < 1e-9)
                    continue;
                ASSERT_EQ(occupancy[i * n + j] != 0.0f, expected) << c.x << ", " << c.y;
                occupied += expected;
                ++checked;
            }
    }
    EXPECT_GT(occupied, checked / 100);
}

TEST(MapConsumers, PassageCheckGoesRoundTheBlockedCells)
{
    const World depot = depotProblemWorld();
    const PassageCheck open = checkPassage(depot);
    EXPECT_TRUE(open.passable) << open.describe();
    EXPECT_GE(open.wayLength, 25.0 - 1.0);
    // A wall of cells across a 10 m x 4 m map blocks it; a gap of 1.6 m lets the footprint through.
    for (const int gapCells : {0, 16})
    {
        std::vector<std::uint8_t> cells(100 * 40, 0);
        for (int j = gapCells; j < 40; ++j)
            cells[static_cast<std::size_t>(j) * 100 + 50] = 1;
        World world = gridWorld(cells, 100, 40, 0.1, {0.0, 0.0}, "wall");
        setStart(world, 2.0, 3.0, 0.0);
        setGoal(world, {8.0, 3.0}, 0.5);
        EXPECT_EQ(checkPassage(world).passable, gapCells > 0) << gapCells;
    }
    EXPECT_THROW(checkPassage(loadWorld(depotYaml())), std::invalid_argument);  // no start, no goal
}

TEST(MapConsumers, SvgDrawsTheMapAsOneSmallImage)
{
    const TreadedVehicleProblem problem(depotProblemWorld());
    std::ostringstream svg;
    SvgWriter(problem).write(svg);
    const std::string text = svg.str();
    const std::string prefix = "<image id=\"map\" x=\"0";
    EXPECT_NE(text.find(prefix), std::string::npos);
    EXPECT_NE(text.find("xlink:href=\"data:image/png;base64,iVBORw0KGgo"), std::string::npos);  // the PNG signature
    EXPECT_NE(text.find("xmlns:xlink=\"http://www.w3.org/1999/xlink\""), std::string::npos);
    EXPECT_NE(text.find("image-rendering:pixelated"), std::string::npos);
    EXPECT_LT(text.size(), 60u * 1024u) << "the map of 185,428 cells should compress to a few kB";
    // A box world's picture has no image and no xlink namespace.
    std::ostringstream boxes;
    SvgWriter(TreadedVehicleProblem(defaultWorld("Greedy"))).write(boxes);
    EXPECT_EQ(boxes.str().find("<image"), std::string::npos);
    EXPECT_EQ(boxes.str().find("xlink"), std::string::npos);
}
