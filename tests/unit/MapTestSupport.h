// The maps of the unit tests: the shipped depot map, the tb3_sandbox test map, and small maps written on the fly;
// the brute-force reference of the body against a map's blocked cells.
#pragma once

#include "ompl_dirt/world/OccupancyMap.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace ompl_dirt::test
{
    inline std::string depotYaml()
    {
        return std::string(OMPL_DIRT_SOURCE_DIR) + "/maps/depot.yaml";
    }

    inline std::string sandboxYaml()
    {
        return std::string(OMPL_DIRT_SOURCE_DIR) + "/tests/data/maps/tb3_sandbox.yaml";
    }

    /// The separating-axis test of `body` against the square of every blocked cell (turned with the map) near it:
    /// slow, and independent of the row scan of OccupancyGrid::touchesBlocked().
    inline bool bruteForceTouches(const OccupancyGrid &grid, const OrientedBox &body)
    {
        const double r = grid.resolution();
        const double reach = 0.5 * std::hypot(body.sizeX, body.sizeY) + r;
        const Point2 c = grid.toMapFrame(body.centre);
        const int i0 = clampedCellIndex(c.x - reach, grid.origin().x, r, grid.width());
        const int i1 = clampedCellIndex(c.x + reach, grid.origin().x, r, grid.width());
        const int j0 = clampedCellIndex(c.y - reach, grid.origin().y, r, grid.height());
        const int j1 = clampedCellIndex(c.y + reach, grid.origin().y, r, grid.height());
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                if (grid.blocked(i, j) && OrientedBox{grid.cellCentre(i, j), r, r, grid.yaw()}.intersects(body))
                    return true;
        return false;
    }

    /// The depot with a start in its west aisle and a goal at its east end, about 25 m apart.
    inline World depotProblemWorld()
    {
        World world = loadWorld(depotYaml());
        setStart(world, 2.5, 7.5, 0.0);
        setGoal(world, {27.5, 7.5}, 0.5);
        return world;
    }

    /// The sandbox arena, from its west side to its east side between the pillars.
    inline World sandboxProblemWorld()
    {
        World world = loadWorld(sandboxYaml());
        setStart(world, -1.7, 0.55, 0.0);
        setGoal(world, {1.9, 0.55}, 0.4);
        return world;
    }

    /// A scratch folder for one test, removed with it.
    class ScratchFolder
    {
    public:
        ScratchFolder()
          : path_(std::filesystem::path(testing::TempDir()) /
                  ("ompl_dirt_maps_" + std::to_string(::getpid()) + "_" +
                   testing::UnitTest::GetInstance()->current_test_info()->name()))
        {
            std::filesystem::create_directories(path_);
        }
        ~ScratchFolder()
        {
            std::error_code ignored;
            std::filesystem::remove_all(path_, ignored);
        }
        /// Writes `bytes` to the file `name` in the folder and returns its path.
        std::string write(const std::string &name, const std::string &bytes) const
        {
            const std::string file = (path_ / name).string();
            std::ofstream(file, std::ios::binary | std::ios::trunc) << bytes;
            return file;
        }

    private:
        std::filesystem::path path_;
    };
}  // namespace ompl_dirt::test
