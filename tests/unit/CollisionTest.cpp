// Tests of the collision stack: OrientedBox geometry, the distance grid pre-check against FCL on many random
// poses (the fast path must never change an answer), hand-made touching / missing cases, and bad inputs.

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "ompl_dirt/collision/FclWorldCollision.h"
#include "ompl_dirt/collision/ObstacleDistanceGrid.h"
#include "ompl_dirt/collision/WorldValidityChecker.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "ompl_dirt/world/Geometry.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        constexpr double kInf = std::numeric_limits<double>::infinity();

        /// A bare SpaceInformation over the vehicle's state space: enough for a validity checker, and it does not
        /// validate the world (so tests can build worlds a problem would refuse).
        ompl::base::SpaceInformationPtr makeSpaceInformation(const World &world)
        {
            ompl::base::RealVectorBounds bounds(2);
            bounds.setLow(0, world.xMin);
            bounds.setHigh(0, world.xMax);
            bounds.setLow(1, world.yMin);
            bounds.setHigh(1, world.yMax);
            return std::make_shared<ompl::base::SpaceInformation>(std::make_shared<TreadedStateSpace>(bounds, 0.7));
        }

        /// A checker together with the SpaceInformation it refers to.
        struct Checker
        {
            explicit Checker(const World &world, const ValidityCheckOptions &options = {},
                             const Footprint &footprint = {})
                : si(makeSpaceInformation(world)), checker(si, world, footprint, options)
            {
            }
            ompl::base::SpaceInformationPtr si;
            WorldValidityChecker checker;
        };

        /// The exact answer from plain geometry (separating axes), independent of FCL and the grid.
        bool geometryCollides(const World &world, double x, double y, double theta, const Footprint &footprint = {})
        {
            const OrientedBox body{{x, y}, footprint.length, footprint.width, theta};
            const double bodyRadius = 0.5 * std::hypot(footprint.length, footprint.width);
            for (const OrientedBox &box : world.obstacles)
                if (distance(box.centre, body.centre) <= bodyRadius + 0.5 * std::hypot(box.sizeX, box.sizeY) + 1e-9 &&
                    box.intersects(body))
                    return true;
            return false;
        }

        struct Agreement
        {
            int poses = 0, gridVsFcl = 0, fclVsGeometry = 0, valid = 0;
        };

        /// Random poses with x, y uniform in the bounds enlarged by `margin`, theta uniform.
        Agreement compareOnRandomPoses(const World &world, const WorldValidityChecker &checker, unsigned int seed,
                                       int count, double margin = 0.5)
        {
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> ux(world.xMin - margin, world.xMax + margin),
                uy(world.yMin - margin, world.yMax + margin), ut(-M_PI, M_PI);
            Agreement a;
            for (int i = 0; i < count; ++i)
            {
                const double x = ux(rng), y = uy(rng), theta = ut(rng);
                const bool fast = checker.isPoseValid(x, y, theta);
                const bool exact = checker.isPoseValidFclOnly(x, y, theta);
                const bool geometry = world.inBounds({x, y}) && !geometryCollides(world, x, y, theta);
                ++a.poses;
                a.valid += exact;
                if (fast != exact)
                {
                    if (++a.gridVsFcl <= 5)
                        ADD_FAILURE() << world.name << ": grid path says " << fast << ", FCL says " << exact << " at ("
                                      << x << ", " << y << ", " << theta << ")";
                }
                if (exact != geometry)
                {
                    if (++a.fclVsGeometry <= 5)
                        ADD_FAILURE() << world.name << ": FCL says " << exact << ", geometry says " << geometry
                                      << " at (" << x << ", " << y << ", " << theta << ")";
                }
            }
            return a;
        }

        double gridDecidedFraction(const ValidityCheckCounters &c)
        {
            const auto inBounds = c.calls - c.outOfBounds;
            return inBounds == 0 ? 0.0 : static_cast<double>(c.gridFree + c.gridCollision) / inBounds;
        }

        void expectCountersConsistent(const ValidityCheckCounters &c)
        {
            EXPECT_EQ(c.outOfBounds + c.gridFree + c.gridCollision + c.fclCalls, c.calls);
        }

        constexpr int kPoses = 100000;
    }  // namespace

    // ---------------------------------------------------------------- OrientedBox geometry

    TEST(GeometryTest, CornersAndArea)
    {
        const OrientedBox box{{1, 2}, 4, 2, 0};
        const auto c = box.corners();
        const double expected[4][2] = {{3, 3}, {-1, 3}, {-1, 1}, {3, 1}};
        for (int i = 0; i < 4; ++i)
        {
            EXPECT_DOUBLE_EQ(c[i].x, expected[i][0]) << i;
            EXPECT_DOUBLE_EQ(c[i].y, expected[i][1]) << i;
        }
        EXPECT_EQ(box.area(), 8.0);

        const OrientedBox turned{{1, 2}, 4, 2, M_PI_2};  // long axis along y
        for (const Point2 &p : turned.corners())
        {
            EXPECT_NEAR(std::abs(p.x - 1), 1.0, 1e-12);
            EXPECT_NEAR(std::abs(p.y - 2), 2.0, 1e-12);
        }
        EXPECT_DOUBLE_EQ(distance({0, 0}, {3, 4}), 5.0);
    }

    TEST(GeometryTest, DistanceToAxisAlignedAndRotatedBoxes)
    {
        const OrientedBox square{{0, 0}, 2, 2, 0};
        EXPECT_DOUBLE_EQ(square.distanceTo({3, 0}), 2.0);
        EXPECT_DOUBLE_EQ(square.distanceTo({0, -4}), 3.0);
        EXPECT_DOUBLE_EQ(square.distanceTo({3, 5}), std::hypot(2.0, 4.0));  // nearest point is a corner
        EXPECT_EQ(square.distanceTo({0.5, -0.2}), 0.0);                     // inside
        EXPECT_EQ(square.distanceTo({1, 0.3}), 0.0);                        // on the edge

        const OrientedBox diamond{{0, 0}, 2, 2, M_PI_4};  // corners on the axes at +-sqrt(2)
        EXPECT_NEAR(diamond.distanceTo({3, 0}), 3 - std::sqrt(2.0), 1e-12);
        EXPECT_NEAR(diamond.distanceTo({2, 2}), 2 * std::sqrt(2.0) - 1, 1e-12);  // a face, not a corner
        EXPECT_EQ(diamond.distanceTo({0.9, 0.0}), 0.0);

        const OrientedBox offset{{10, -5}, 4, 1, 0.3};
        // A point along the box's own y axis at 2 m from the centre is 1.5 m from the long face.
        EXPECT_NEAR(offset.distanceTo({10 - 2 * std::sin(0.3), -5 + 2 * std::cos(0.3)}), 1.5, 1e-12);
    }

    TEST(GeometryTest, ContainsIsClosedAndRespectsYaw)
    {
        const OrientedBox box{{5, 5}, 4, 1, 0};
        EXPECT_TRUE(box.contains({5, 5}));
        EXPECT_TRUE(box.contains({7, 5.5}));  // corner
        EXPECT_FALSE(box.contains({7.01, 5}));
        EXPECT_FALSE(box.contains({5, 5.51}));

        const OrientedBox turned{{5, 5}, 4, 1, M_PI_2};
        EXPECT_TRUE(turned.contains({5, 6.9}));
        EXPECT_FALSE(turned.contains({6.9, 5}));

        const OrientedBox diamond{{0, 0}, 2, 2, M_PI_4};
        EXPECT_TRUE(diamond.contains({1.4, 0}));
        EXPECT_FALSE(diamond.contains({1.43, 0}));
        EXPECT_FALSE(diamond.contains({0.9, 0.9}));  // inside the axis-aligned bounding box only
    }

    TEST(GeometryTest, IntersectsSeparatedOverlappingTouchingAndRotated)
    {
        const OrientedBox a{{0, 0}, 2, 2, 0};
        EXPECT_FALSE(a.intersects({{3, 0}, 1, 1, 0}));
        EXPECT_TRUE(a.intersects({{1.4, 0.3}, 1, 1, 0}));
        EXPECT_TRUE(a.intersects({{2, 0}, 2, 2, 0}));  // edge to edge: touching counts
        EXPECT_TRUE(a.intersects({{2, 2}, 2, 2, 0}));  // corner to corner
        EXPECT_FALSE(a.intersects({{2.001, 2}, 2, 2, 0}));
        EXPECT_TRUE(a.intersects({{0, 0}, 0.5, 0.5, 1}));  // contained
        EXPECT_TRUE(OrientedBox({{0, 0}, 0.5, 0.5, 1}).intersects(a));

        // A cross: no corner of either box lies inside the other, yet they overlap.
        const OrientedBox bar{{0, 0}, 4, 0.2, 0}, post{{0, 0}, 0.2, 4, 0};
        EXPECT_TRUE(bar.intersects(post));
        const OrientedBox tiltedBar{{0, 0}, 4, 0.2, 0.7};
        EXPECT_TRUE(tiltedBar.intersects(post));

        // Bounding boxes overlap but the boxes do not: only the diamond's own axes separate them.
        const OrientedBox diamond{{0, 0}, 2, 2, M_PI_4};
        EXPECT_FALSE(diamond.intersects({{1.25, 1.25}, 1, 1, 0}));  // nearest corner (0.75, 0.75): |x|+|y| = 1.5
        EXPECT_TRUE(diamond.intersects({{1.2, 1.2}, 1, 1, 0}));     // nearest corner (0.7, 0.7): 1.4 < sqrt(2)
        EXPECT_FALSE(OrientedBox({{1.25, 1.25}, 1, 1, 0}).intersects(diamond));

        // Two rotated bars side by side, parallel, 1 mm apart along their common normal.
        const double yaw = 0.4, nx = -std::sin(yaw), ny = std::cos(yaw);
        const OrientedBox left{{0, 0}, 3, 0.5, yaw};
        EXPECT_FALSE(left.intersects({{nx * 0.501, ny * 0.501}, 3, 0.5, yaw}));
        EXPECT_TRUE(left.intersects({{nx * 0.499, ny * 0.499}, 3, 0.5, yaw}));
    }

    TEST(GeometryTest, IntersectsIsSymmetricAndConsistentWithCorners)
    {
        std::mt19937 rng(17);
        std::uniform_real_distribution<double> pos(-3, 3), side(0.1, 3), angle(-M_PI, M_PI);
        int hits = 0, misses = 0;
        for (int i = 0; i < 20000; ++i)
        {
            const OrientedBox a{{pos(rng), pos(rng)}, side(rng), side(rng), angle(rng)};
            const OrientedBox b{{pos(rng), pos(rng)}, side(rng), side(rng), angle(rng)};
            const bool ab = a.intersects(b);
            ASSERT_EQ(ab, b.intersects(a)) << i;
            // The distance between two disjoint convex polygons is attained at a vertex of one of them.
            double minCornerDistance = std::numeric_limits<double>::infinity();
            for (const Point2 &c : a.corners()) minCornerDistance = std::min(minCornerDistance, b.distanceTo(c));
            for (const Point2 &c : b.corners()) minCornerDistance = std::min(minCornerDistance, a.distanceTo(c));
            if (minCornerDistance == 0.0)
            {
                ASSERT_TRUE(ab) << "a corner lies in the other box, case " << i;
            }
            if (!ab)
            {
                ASSERT_GT(minCornerDistance, 0.0) << i;
            }
            hits += ab;
            misses += !ab;
        }
        EXPECT_GT(hits, 1000);
        EXPECT_GT(misses, 1000);
    }

    // ---------------------------------------------------------------- grid pre-check versus FCL

    class GridAgreesWithFcl : public testing::TestWithParam<int>
    {
    };

    TEST_P(GridAgreesWithFcl, OnRandomPoses)
    {
        const int which = GetParam();
        const World world = which == 0   ? defaultWorld("Greedy")
                            : which == 1 ? defaultWorld("Explore")
                                         : generateRandomWorld(2024, which - 2);
        Checker c(world);
        const Agreement a = compareOnRandomPoses(world, c.checker, 1000u + which, kPoses);
        EXPECT_EQ(a.gridVsFcl, 0);
        EXPECT_EQ(a.fclVsGeometry, 0);

        const ValidityCheckCounters &n = c.checker.counters();
        EXPECT_EQ(n.calls, static_cast<unsigned long long>(kPoses));
        expectCountersConsistent(n);
        // About 5 % of the enlarged square lies outside the bounds.
        EXPECT_GT(n.outOfBounds, kPoses / 50u);
        EXPECT_LT(n.outOfBounds, kPoses / 10u);
        // The grid must actually decide most poses, and FCL must still see the hard ones.
        const double decided = gridDecidedFraction(n);
        RecordProperty("grid_decided_fraction", std::to_string(decided));
        EXPECT_GT(n.fclCalls, 0u);
        EXPECT_GT(n.gridFree, 0u);
        EXPECT_GT(n.gridCollision, 0u);
        if (which < 2)
            EXPECT_GT(decided, 0.95) << world.name;  // few, small obstacles
        else
        {
            EXPECT_GT(decided, 0.75) << world.name;  // about 0.88 at 0.1 m
            // A third of the area is covered: plenty of both answers.
            EXPECT_GT(a.valid, kPoses / 4);
            EXPECT_LT(a.valid, kPoses * 3 / 4);
        }
    }

    INSTANTIATE_TEST_SUITE_P(CollisionTest, GridAgreesWithFcl, testing::Values(0, 1, 2, 3, 4),
                             [](const testing::TestParamInfo<int> &info)
                             {
                                 return info.param == 0   ? std::string("Greedy")
                                        : info.param == 1 ? std::string("Explore")
                                                          : "Random" + std::to_string(info.param - 2);
                             });

    TEST(CollisionTest, GridAgreesWithFclForOtherResolutionsAndFootprints)
    {
        const World world = generateRandomWorld(77, 0);
        for (const double resolution : {0.03, 0.25, 0.5})
        {
            SCOPED_TRACE("resolution " + std::to_string(resolution));
            ValidityCheckOptions options;
            options.gridResolution = resolution;
            Checker c(world, options);
            const Agreement a = compareOnRandomPoses(world, c.checker, 5, 20000);
            EXPECT_EQ(a.gridVsFcl, 0);
            EXPECT_GT(gridDecidedFraction(c.checker.counters()), 0.3);
        }
        const Footprint longBody{2.0, 0.4};
        Checker c(world, {}, longBody);
        std::mt19937 rng(6);
        std::uniform_real_distribution<double> u(-10, 30), ut(-M_PI, M_PI);
        int mismatches = 0;
        for (int i = 0; i < 20000; ++i)
        {
            const double x = u(rng), y = u(rng), t = ut(rng);
            const bool exact = !geometryCollides(world, x, y, t, longBody);
            mismatches += c.checker.isPoseValid(x, y, t) != exact;
            mismatches += c.checker.isPoseValidFclOnly(x, y, t) != exact;
        }
        EXPECT_EQ(mismatches, 0);
    }

    TEST(CollisionTest, WithoutTheGridEveryInBoundsPoseGoesToFcl)
    {
        const World world = defaultWorld("Explore");
        ValidityCheckOptions options;
        options.useDistanceGrid = false;
        Checker c(world, options);
        const Agreement a = compareOnRandomPoses(world, c.checker, 8, 5000);
        EXPECT_EQ(a.gridVsFcl, 0);
        const ValidityCheckCounters &n = c.checker.counters();
        EXPECT_EQ(n.gridFree + n.gridCollision, 0u);
        EXPECT_EQ(n.fclCalls + n.outOfBounds, n.calls);
    }

    TEST(CollisionTest, AWorldTooLargeForTheGridIsCheckedByFclAlone)
    {
        // 1000 m x 1000 m at 0.1 m would be 10^8 grid points (400 MB).
        World world = defaultWorld("Greedy");
        world.xMax = world.xMin + kMaxWorldSide;
        world.yMax = world.yMin + kMaxWorldSide;
        ASSERT_NO_THROW(validateWorld(world, "large"));
        EXPECT_FALSE(ObstacleDistanceGrid::construction(world, 0.1, 1.0).affordable());
        EXPECT_THROW(ObstacleDistanceGrid(world, 0.1, 1.0), std::invalid_argument);
        Checker c(world);
        EXPECT_FALSE(c.checker.usesDistanceGrid());
        EXPECT_FALSE(c.checker.isPoseValid(10, 10, 0));  // inside Greedy's box
        EXPECT_TRUE(c.checker.isPoseValid(500, 500, 0));
        EXPECT_EQ(c.checker.counters().fclCalls, 2u);

        // Boxes whose bounding boxes each cover most of a grid the size of the limit: too many visits.
        World boxes = defaultWorld("Greedy");
        boxes.xMax = boxes.xMin + 390;
        boxes.yMax = boxes.yMin + 390;
        boxes.obstacles.assign(8, {{200, 200}, 500, 0.1, M_PI / 4});
        const ObstacleDistanceGrid::Cost cost = ObstacleDistanceGrid::construction(boxes, 0.1, 1.0);
        EXPECT_LE(cost.cells, ObstacleDistanceGrid::kMaxCells);
        EXPECT_GT(cost.obstacleCellVisits, ObstacleDistanceGrid::kMaxObstacleCellVisits);
        EXPECT_FALSE(Checker(boxes).checker.usesDistanceGrid());
        EXPECT_TRUE(Checker(defaultWorld("Explore")).checker.usesDistanceGrid());
    }

    TEST(CollisionTest, GridSeesObstaclesThatReachFarOutsideTheWorkspace)
    {
        // A wall whose left face is at x = 20 and which extends 1e9 m to the right (the format accepts it).
        World world = defaultWorld("Greedy");
        world.obstacles = {{{20 + 5e8, 0}, 1e9, 4, 0}};
        ASSERT_NO_THROW(validateWorld(world, "huge"));
        Checker c(world);
        EXPECT_FALSE(c.checker.isPoseValidFclOnly(21, 0, 0));
        EXPECT_FALSE(c.checker.isPoseValid(21, 0, 0)) << "the grid calls a pose inside the wall free";
        EXPECT_TRUE(c.checker.isPoseValid(19, 0, 0));
        const ObstacleDistanceGrid grid(world, 0.1, 1.0);
        EXPECT_EQ(grid.distanceNear(25, 0), 0.0);
    }

    // ---------------------------------------------------------------- hand-made cases on Greedy

    TEST(CollisionTest, HandCasesAgreeWithGeometry)
    {
        // Greedy's box spans [8.5, 11.5] x [8.5, 11.5]; the body is 0.9 x 0.6.
        const World world = defaultWorld("Greedy");
        Checker withGrid(world);
        ValidityCheckOptions noGridOptions;
        noGridOptions.useDistanceGrid = false;
        Checker noGrid(world, noGridOptions);

        struct Case
        {
            const char *what;
            double x, y, theta;
            bool valid;
        };
        const double s = 1.0 / std::sqrt(2.0);
        const double faceSupport = 0.45 * std::cos(M_PI / 6) + 0.3 * std::sin(M_PI / 6);  // body extent along +x
        const std::vector<Case> cases = {
            {"start", 0, 0, 0, true},
            {"next to the goal", 20, 20, 1.0, true},
            {"upright left of the box", 8.0, 10, M_PI_2, true},
            {"inside the box", 10, 10, 0.3, false},
            {"straddling the left face", 8.5, 10, 0, false},
            {"1 mm left of the face", 8.5 - 0.45 - 1e-3, 10, 0, true},
            {"1 mm into the face", 8.5 - 0.45 + 1e-3, 10, 0, false},
            {"1 um left of the face", 8.5 - 0.45 - 1e-6, 10, 0, true},
            {"1 um into the face", 8.5 - 0.45 + 1e-6, 10, 0, false},
            {"1 mm below the bottom face", 10, 8.5 - 0.3 - 1e-3, 0, true},
            {"1 mm into the bottom face", 10, 8.5 - 0.3 + 1e-3, 0, false},
            {"1 mm above the top face, heading backwards", 10, 11.5 + 0.3 + 1e-3, M_PI - 1e-12, true},
            {"tilted, 1 mm left of the face", 8.5 - faceSupport - 1e-3, 10, M_PI / 6, true},
            {"tilted, 1 mm into the face", 8.5 - faceSupport + 1e-3, 10, M_PI / 6, false},
            {"overlapping the lower-left corner by 1 cm", 8.5 - 0.45 + 0.01, 8.5 - 0.3 + 0.01, 0, false},
            {"below the corner, 1 cm overlap in x only", 8.5 - 0.45 + 0.01, 8.5 - 0.3 - 0.01, 0, true},
            {"diagonal, 1 mm short of the corner", 8.5 - (0.45 + 1e-3) * s, 8.5 - (0.45 + 1e-3) * s, M_PI_4, true},
            {"diagonal, corner 1 mm into the tip", 8.5 - (0.45 - 1e-3) * s, 8.5 - (0.45 - 1e-3) * s, M_PI_4, false},
            {"on the bounds corner", 30, 30, 0, true},
            {"on the lower bounds corner", -10, -10, 2, true},
        };
        for (const Case &k : cases)
        {
            SCOPED_TRACE(k.what);
            EXPECT_EQ(!geometryCollides(world, k.x, k.y, k.theta), k.valid) << "the case itself is wrong";
            EXPECT_EQ(withGrid.checker.isPoseValid(k.x, k.y, k.theta), k.valid);
            EXPECT_EQ(withGrid.checker.isPoseValidFclOnly(k.x, k.y, k.theta), k.valid);
            EXPECT_EQ(noGrid.checker.isPoseValid(k.x, k.y, k.theta), k.valid);
        }
        expectCountersConsistent(withGrid.checker.counters());
    }

    TEST(CollisionTest, ClearCutPosesAreDecidedByTheGrid)
    {
        const World world = defaultWorld("Greedy");
        Checker c(world);
        EXPECT_TRUE(c.checker.isPoseValid(0, 0, 0));
        EXPECT_EQ(c.checker.counters().gridFree, 1u);
        EXPECT_FALSE(c.checker.isPoseValid(10, 10, 0.5));
        EXPECT_EQ(c.checker.counters().gridCollision, 1u);
        EXPECT_FALSE(c.checker.isPoseValid(8.5 - 0.45 + 1e-3, 10, 0));  // grazing: FCL decides
        EXPECT_EQ(c.checker.counters().fclCalls, 1u);
        EXPECT_EQ(c.checker.counters().calls, 3u);
    }

    TEST(CollisionTest, FclWorldCollisionDirectlyAndAfterMove)
    {
        const World world = defaultWorld("Greedy");
        FclWorldCollision fcl(world, Footprint{});
        EXPECT_TRUE(fcl.bodyCollides(10, 10, 0));
        EXPECT_FALSE(fcl.bodyCollides(0, 0, 0));
        FclWorldCollision moved(std::move(fcl));
        EXPECT_TRUE(moved.bodyCollides(8.5 - 0.44, 10, 0));
        EXPECT_FALSE(moved.bodyCollides(8.5 - 0.46, 10, 0));
        // Touching exactly counts as a collision (1 x 0.5 body so that the numbers are exact).
        FclWorldCollision exact(world, Footprint{1.0, 0.5});
        EXPECT_TRUE(exact.bodyCollides(8.0, 10, 0));
        EXPECT_FALSE(exact.bodyCollides(std::nextafter(8.0, 0.0) - 1e-9, 10, 0));
    }

    // ---------------------------------------------------------------- bad states and bounds

    TEST(CollisionTest, NonFiniteAndOutOfBoundsPosesAreInvalid)
    {
        const World world = defaultWorld("Greedy");
        Checker c(world);
        for (const double bad : {kNaN, kInf, -kInf})
        {
            EXPECT_FALSE(c.checker.isPoseValid(bad, 0, 0));
            EXPECT_FALSE(c.checker.isPoseValid(0, bad, 0));
            EXPECT_FALSE(c.checker.isPoseValid(0, 0, bad));
            EXPECT_FALSE(c.checker.isPoseValidFclOnly(bad, 0, 0));
            EXPECT_FALSE(c.checker.isPoseValidFclOnly(0, bad, 0));
            EXPECT_FALSE(c.checker.isPoseValidFclOnly(0, 0, bad));
        }
        EXPECT_FALSE(c.checker.isPoseValid(1e300, 0, 0));
        EXPECT_FALSE(c.checker.isPoseValid(0, -1e300, 0));
        EXPECT_TRUE(c.checker.isPoseValid(0, 0, 1e6));  // a large heading is still a heading
        for (const auto &[x, y] : std::vector<std::pair<double, double>>{
                 {30.001, 0}, {-10.001, 0}, {0, 30.001}, {0, -10.001}, {std::nextafter(30.0, 31.0), 0}})
        {
            EXPECT_FALSE(c.checker.isPoseValid(x, y, 0)) << x << ", " << y;
            EXPECT_FALSE(c.checker.isPoseValidFclOnly(x, y, 0)) << x << ", " << y;
        }
        EXPECT_TRUE(c.checker.isPoseValid(30, 0, 0));  // the bounds are closed
        const ValidityCheckCounters &n = c.checker.counters();
        expectCountersConsistent(n);
        EXPECT_EQ(n.outOfBounds, 3u * 3u + 2u + 5u);
    }

    TEST(CollisionTest, NonFiniteAndOutOfBoundsStatesAreInvalid)
    {
        const World world = defaultWorld("Greedy");
        Checker c(world);
        ompl::base::ScopedState<> state(c.si->getStateSpace());
        const TreadedState good{1, 2, 0.5, 0.1, -0.1};
        TreadedStateSpace::write(good, state.get());
        EXPECT_TRUE(c.checker.isValid(state.get()));

        const auto spoiled = [&](auto change)
        {
            TreadedState s = good;
            change(s);
            TreadedStateSpace::write(s, state.get());
            return c.checker.isValid(state.get());
        };
        for (const double bad : {kNaN, kInf, -kInf})
        {
            EXPECT_FALSE(spoiled([&](TreadedState &s) { s.x = bad; }));
            EXPECT_FALSE(spoiled([&](TreadedState &s) { s.y = bad; }));
            EXPECT_FALSE(spoiled([&](TreadedState &s) { s.theta = bad; }));
            EXPECT_FALSE(spoiled([&](TreadedState &s) { s.vLeft = bad; }));
            EXPECT_FALSE(spoiled([&](TreadedState &s) { s.vRight = bad; }));
        }
        EXPECT_FALSE(spoiled([](TreadedState &s) { s.x = 31; }));
        EXPECT_FALSE(spoiled([](TreadedState &s) { s.y = -11; }));
        EXPECT_FALSE(spoiled([](TreadedState &s) { s.vLeft = 0.75; }));  // beyond the tread speed bound
        EXPECT_FALSE(spoiled([](TreadedState &s) { s.vRight = -0.75; }));
        EXPECT_TRUE(spoiled([](TreadedState &s) { s.vLeft = 0.7; }));  // the bound itself is allowed
        EXPECT_FALSE(spoiled(
            [](TreadedState &s)
            {
                s.x = 10;
                s.y = 10;
            }));  // in the box
        expectCountersConsistent(c.checker.counters());
    }

    TEST(CollisionTest, WorldWithoutObstaclesIsValidEverywhereInBounds)
    {
        World world;  // the spec's bounds, no boxes
        world.name = "empty";
        Checker c(world);
        std::mt19937 rng(4);
        std::uniform_real_distribution<double> u(-10, 30), outside(30.0001, 100), ut(-M_PI, M_PI);
        for (int i = 0; i < 10000; ++i)
        {
            const double x = u(rng), y = u(rng), t = ut(rng);
            ASSERT_TRUE(c.checker.isPoseValid(x, y, t)) << x << ", " << y;
            ASSERT_TRUE(c.checker.isPoseValidFclOnly(x, y, t)) << x << ", " << y;
            ASSERT_FALSE(c.checker.isPoseValid(outside(rng), y, t));
            ASSERT_FALSE(c.checker.isPoseValid(x, -outside(rng), t));
        }
        EXPECT_TRUE(c.checker.isPoseValid(-10, 30, 0));
        const ValidityCheckCounters &n = c.checker.counters();
        EXPECT_EQ(n.fclCalls, 0u);  // nothing to be unsure about
        EXPECT_EQ(n.gridFree, 10001u);
    }

    // ---------------------------------------------------------------- the grid itself

    TEST(CollisionTest, DistanceGridStoresClippedDistancesAtGridPoints)
    {
        const World world = generateRandomWorld(5, 0);
        const double resolution = 0.1, cap = 1.0;
        const ObstacleDistanceGrid grid(world, resolution, cap);
        EXPECT_EQ(grid.resolution(), resolution);
        std::mt19937 rng(9);
        std::uniform_int_distribution<int> cell(0, 400);
        for (int k = 0; k < 2000; ++k)
        {
            const double x = world.xMin + cell(rng) * resolution, y = world.yMin + cell(rng) * resolution;
            double exact = cap;
            for (const OrientedBox &box : world.obstacles) exact = std::min(exact, box.distanceTo({x, y}));
            // Stored in steps of quantum(), rounded down: a lower bound within one step.
            ASSERT_LE(grid.distanceNear(x, y), exact + 1e-12) << x << ", " << y;
            ASSERT_GT(grid.distanceNear(x, y), exact - grid.quantum() - 1e-12) << x << ", " << y;
            // Any point within half a cell rounds to that grid point.
            ASSERT_EQ(grid.distanceNear(x + 0.4 * resolution, y - 0.4 * resolution), grid.distanceNear(x, y));
        }
    }

    TEST(CollisionTest, DistanceGridVerdictsAreSound)
    {
        // Free means no obstacle within the outer radius; Collision means an obstacle within the inner radius.
        const World world = generateRandomWorld(6, 1);
        const double inner = 0.3, outer = 0.5 * std::hypot(0.9, 0.6);
        const ObstacleDistanceGrid grid(world, 0.1, outer + 0.3);
        std::mt19937 rng(10);
        std::uniform_real_distribution<double> u(-10, 30);
        int free = 0, collision = 0;
        for (int k = 0; k < 20000; ++k)
        {
            const double x = u(rng), y = u(rng);
            double exact = std::numeric_limits<double>::infinity();
            for (const OrientedBox &box : world.obstacles) exact = std::min(exact, box.distanceTo({x, y}));
            switch (grid.classify(x, y, inner, outer))
            {
                case ObstacleDistanceGrid::Verdict::Free:
                    ++free;
                    ASSERT_GT(exact, outer) << x << ", " << y;
                    break;
                case ObstacleDistanceGrid::Verdict::Collision:
                    ++collision;
                    ASSERT_LT(exact, inner) << x << ", " << y;
                    break;
                case ObstacleDistanceGrid::Verdict::Unknown:
                    break;
            }
        }
        EXPECT_GT(free, 5000);
        EXPECT_GT(collision, 2000);
    }

    TEST(CollisionTest, DistanceGridRejectsBadParameters)
    {
        const World world = defaultWorld("Greedy");
        EXPECT_THROW(ObstacleDistanceGrid(world, 0.0, 1.0), std::invalid_argument);
        EXPECT_THROW(ObstacleDistanceGrid(world, -0.1, 1.0), std::invalid_argument);
        EXPECT_THROW(ObstacleDistanceGrid(world, kNaN, 1.0), std::invalid_argument);
        EXPECT_THROW(ObstacleDistanceGrid(world, 0.1, 0.0), std::invalid_argument);
        EXPECT_THROW(ObstacleDistanceGrid(world, 0.1, kNaN), std::invalid_argument);
    }
}  // namespace ompl_dirt
