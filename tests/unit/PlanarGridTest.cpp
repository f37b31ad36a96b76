#include "ompl_dirt/datastructures/PlanarGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

using ompl_dirt::PlanarGrid;

namespace
{
    struct Point
    {
        double x, y;
        int id;
    };

    /// Points mostly in a 40 m square, some far outside it (the array grows to them), some absurdly far (they
    /// stay in the overflow list).
    std::vector<Point> makePoints(unsigned int seed, int count)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> near(-20.0, 20.0), far(-300.0, 300.0), absurd(-1e12, 1e12);
        std::vector<Point> points;
        for (int k = 0; k < count; ++k)
        {
            const int kind = k % 50;
            if (kind == 7)
                points.push_back({far(rng), far(rng), k});
            else if (kind == 13)
                points.push_back({absurd(rng), absurd(rng), k});
            else
                points.push_back({near(rng), near(rng), k});
        }
        return points;
    }
}  // namespace

TEST(PlanarGridTest, AgreesWithBruteForceThroughAddsAndRemovals)
{
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> query(-40.0, 40.0);
    std::vector<Point> points = makePoints(1, 2000);
    PlanarGrid<int> grid(1.5);
    for (const Point &p : points)
        grid.add(p.x, p.y, p.id);
    ASSERT_EQ(grid.size(), points.size());
    // Remove every third point, then check queries against a linear scan of the rest.
    std::vector<Point> kept;
    for (const Point &p : points)
        if (p.id % 3 == 0)
            EXPECT_TRUE(grid.remove(p.x, p.y, p.id));
        else
            kept.push_back(p);
    EXPECT_FALSE(grid.remove(points[0].x, points[0].y, points[0].id));  // already removed
    ASSERT_EQ(grid.size(), kept.size());

    for (int q = 0; q < 300; ++q)
    {
        const double x = query(rng), y = query(rng), radius = 0.1 + std::abs(query(rng)) / 4.0;
        double best = INFINITY;
        std::vector<int> expected;
        for (const Point &p : kept)
        {
            const double d = std::hypot(p.x - x, p.y - y);
            best = std::min(best, d);
            if (d <= radius)
                expected.push_back(p.id);
        }
        const auto *nearest = grid.nearest(x, y);
        ASSERT_NE(nearest, nullptr);
        EXPECT_DOUBLE_EQ(std::hypot(nearest->x - x, nearest->y - y), best);
        std::vector<int> found;
        grid.forEachWithin(x, y, radius, [&](const auto &e, double d) {
            found.push_back(e.item);
            EXPECT_NEAR(d, std::hypot(e.x - x, e.y - y), 1e-12);
        });
        std::sort(found.begin(), found.end());
        std::sort(expected.begin(), expected.end());
        EXPECT_EQ(found, expected);
    }
    std::size_t visited = 0;
    grid.forEach([&](const auto &) { ++visited; });
    EXPECT_EQ(visited, kept.size());
}

TEST(PlanarGridTest, NearestFindsAFarOutlierAndClearEmpties)
{
    PlanarGrid<int> grid(2.0);
    EXPECT_EQ(grid.nearest(0.0, 0.0), nullptr);
    grid.add(1e15, -1e15, 1);  // beyond the dense array's reach: kept in the overflow list
    grid.add(NAN, 0.0, 2);     // a non-finite coordinate must not crash or grow the array without bound
    ASSERT_NE(grid.nearest(0.0, 0.0), nullptr);
    grid.add(0.5, 0.5, 3);
    EXPECT_EQ(grid.nearest(0.0, 0.0)->item, 3);
    EXPECT_EQ(grid.nearest(1e15, -1e15)->item, 1);
    EXPECT_TRUE(grid.remove(1e15, -1e15, 1));
    EXPECT_EQ(grid.size(), 2u);
    grid.clear();
    EXPECT_EQ(grid.size(), 0u);
    EXPECT_EQ(grid.nearest(0.0, 0.0), nullptr);
}
