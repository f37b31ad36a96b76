// The region index against the query it replaces: on random sets of discs, through adds, removals and shrinking
// radii, the discs that contain a point, put in the planar index's visit order, are exactly the nodes within the
// largest radius whose discs contain the point, in the order that query gives them; the planar grid's place
// bookkeeping and its nearest query with a condition against brute force. DIRT with and without the index plans
// the same trees (DirtRegionIndex).

#include "ompl_dirt/datastructures/RegionIndex.h"
#include "ompl_dirt/datastructures/StateIndex.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <utility>
#include <vector>

namespace ob = ompl::base;
using namespace ompl_dirt;

namespace
{
    struct Disc
    {
        ob::State *state = nullptr;
        double px = 0, py = 0, radius = 0;
        GridPlace gridPlace;
        int regionLevel = -1;
    };

    using Pairs = std::vector<std::pair<Disc *, double>>;

    class RegionIndexTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            space_ = std::make_shared<ob::RealVectorStateSpace>(2);
        }
        void TearDown() override
        {
            for (Disc &d : discs_)
                space_->freeState(d.state);
        }
        void makeDiscs(unsigned int seed, std::size_t count)
        {
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> position(-15.0, 15.0), unit(0.0, 1.0);
            discs_.resize(count);
            for (Disc &d : discs_)
            {
                d.state = space_->allocState();
                auto *values = d.state->as<ob::RealVectorStateSpace::StateType>()->values;
                values[0] = position(rng);
                values[1] = position(rng);
                // Mostly small regions, a few large ones, some of radius 0 (roots).
                const double u = unit(rng);
                d.radius = u < 0.05 ? 0.0 : u < 0.9 ? 0.05 + 1.5 * unit(rng) : 2.0 + 6.0 * unit(rng);
            }
        }
        ob::State *point(double x, double y)
        {
            query_ = space_->allocState();
            auto *values = query_->as<ob::RealVectorStateSpace::StateType>()->values;
            values[0] = x;
            values[1] = y;
            return query_;
        }

        ob::StateSpacePtr space_;
        std::vector<Disc> discs_;
        ob::State *query_ = nullptr;
    };

    std::array<double, 2> project(const ob::State *s)
    {
        const auto *values = s->as<ob::RealVectorStateSpace::StateType>()->values;
        return {values[0], values[1]};
    }
}  // namespace

TEST_F(RegionIndexTest, ContainingDiscsInVisitOrderEqualTheFilteredRadiusQuery)
{
    for (unsigned int seed = 1; seed <= 4; ++seed)
    {
        makeDiscs(seed, 1500);
        PlanarStateIndex<Disc> planar(project, 2.0);
        RegionIndex<Disc> regions(0.25);
        std::vector<bool> indexed(discs_.size(), false);
        std::mt19937 rng(100 + seed);
        std::uniform_real_distribution<double> position(-16.0, 16.0), unit(0.0, 1.0);
        double largest = 0.0;
        for (std::size_t k = 0; k < discs_.size(); ++k)
        {
            planar.add(&discs_[k]);
            regions.add(&discs_[k]);
            indexed[k] = true;
            largest = std::max(largest, discs_[k].radius);
        }
        ob::State *target = point(0, 0);
        for (int step = 0; step < 3000; ++step)
        {
            // Change the set: remove or re-add a disc, or shrink one, as DIRT's tree does.
            const std::size_t k = std::uniform_int_distribution<std::size_t>(0, discs_.size() - 1)(rng);
            const double action = unit(rng);
            if (action < 0.2 && indexed[k])
            {
                planar.remove(&discs_[k]);
                regions.remove(&discs_[k]);
                indexed[k] = false;
            }
            else if (action < 0.3 && !indexed[k])
            {
                planar.add(&discs_[k]);
                regions.add(&discs_[k]);
                indexed[k] = true;
            }
            else if (action < 0.6 && indexed[k])
            {
                discs_[k].radius *= unit(rng);
                regions.update(&discs_[k]);
            }
            // Query: at a random point, and at a disc's own centre (DIRT's fallback query).
            for (const bool atCentre : {false, true})
            {
                const double x = atCentre ? discs_[k].px : position(rng), y = atCentre ? discs_[k].py : position(rng);
                target->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
                target->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
                Pairs expected;
                planar.within(target, largest, expected);
                expected.erase(std::remove_if(expected.begin(), expected.end(),
                                              [](const auto &nd) { return nd.second > nd.first->radius; }),
                               expected.end());
                Pairs found;
                regions.forEachContaining(x, y, [&found](Disc *d, double distance) { found.emplace_back(d, distance); });
                planar.mergeInVisitOrder(found, 0);
                ASSERT_EQ(found, expected) << "seed " << seed << " step " << step;
            }
        }
        EXPECT_EQ(regions.size(), planar.size());
        space_->freeState(query_);
        for (Disc &d : discs_)
            space_->freeState(d.state);
        discs_.clear();
    }
}

TEST_F(RegionIndexTest, NearestWithAConditionEqualsBruteForce)
{
    makeDiscs(9, 800);
    PlanarStateIndex<Disc> planar(project, 1.0);
    for (Disc &d : discs_)
        planar.add(&d);
    std::mt19937 rng(10);
    std::uniform_real_distribution<double> position(-20.0, 20.0), reach(0.0, 6.0);
    for (int q = 0; q < 2000; ++q)
    {
        const double x = position(rng), y = position(rng), radius = reach(rng);
        const auto accept = [](const Disc *d, double) { return d->radius > 0.7; };
        const auto found = planar.nearestWhere(x, y, radius, accept);
        const Disc *best = nullptr;
        double best2 = std::numeric_limits<double>::infinity();
        for (const Disc &d : discs_)
        {
            const double dx = d.px - x, dy = d.py - y, d2 = dx * dx + dy * dy;
            if (d2 <= radius * radius && accept(&d, d2) && d2 < best2)
            {
                best2 = d2;
                best = &d;
            }
        }
        ASSERT_EQ(found.first, best) << "query " << q;
        if (best != nullptr)
        {
            EXPECT_EQ(found.second, std::sqrt(best2));
        }
    }
}

namespace
{
    /// DIRT's tree and statistics on `world` for a seed and budget, with or without the region index.
    std::pair<std::vector<std::array<double, 2>>, DirtStatistics> planWithRegionIndex(const World &world, bool regionIndex,
                                                                                      unsigned int iterations)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        reseedOmpl(4);
        TreadedVehicleProblem problem(world);
        auto dirt = makeDirt(problem);
        dirt->setRegionIndex(regionIndex);
        dirt->setMaxIterations(iterations);
        problem.setup().setPlanner(dirt);
        problem.setup().setup();
        problem.setup().solve(ob::plannerNonTerminatingCondition());
        ob::PlannerData data(problem.spaceInformation());
        dirt->getPlannerData(data);
        std::vector<std::array<double, 2>> positions;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            positions.push_back(treadedPosition(data.getVertex(i).getState()));
        return {positions, dirt->statistics()};
    }
}  // namespace

TEST(DirtRegionIndex, PlansTheSameTreesAsTheRadiusQuery)
{
    for (const char *name : {"Greedy", "Explore"})
    {
        const World world = defaultWorld(name);
        const auto [withIndex, withStats] = planWithRegionIndex(world, true, 30000);
        const auto [without, withoutStats] = planWithRegionIndex(world, false, 30000);
        EXPECT_EQ(withIndex, without) << name;
        EXPECT_EQ(withStats.bestSolutionCost, withoutStats.bestSolutionCost) << name;
        EXPECT_EQ(withStats.randomEdges.accepted, withoutStats.randomEdges.accepted) << name;
        EXPECT_EQ(withStats.randomEdges.pruned, withoutStats.randomEdges.pruned) << name;
        EXPECT_EQ(withStats.freedNodes, withoutStats.freedNodes) << name;
    }
}
