// DIRT's tree on its own (src/planner/dirt/DirtTree.h): dominance shrinking, deactivation and freeing, branch and
// bound and the best path, the pool's recycling, and the free observer. Small hand-built trees in the plane.

#include "planner/dirt/DirtTree.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <memory>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;
using dirt::Candidate;
using dirt::Node;

namespace
{
    class DirtTreeTest : public ::testing::Test
    {
    protected:
        DirtTreeTest()
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(-10, 10);
            auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 1);
            controls->setBounds(ob::RealVectorBounds(1));
            si_ = std::make_shared<oc::SpaceInformation>(space, controls);
            const RegionMetricFn metric = [this](const ob::State *a, const ob::State *b) { return si_->distance(a, b); };
            tree_ = std::make_unique<dirt::Tree>(si_.get(), makeStateIndex<Node>(nullptr, metric, 1.0, space));
            tree_->setFreeObserver([this](const Node *n) { freed_.push_back(n); });
        }

        ob::State *at(double x, double y)
        {
            ob::State *s = tree_->pool().takeState();
            s->as<ob::RealVectorStateSpace::StateType>()->values[0] = x;
            s->as<ob::RealVectorStateSpace::StateType>()->values[1] = y;
            return s;
        }

        /// A child of `parent` at (x, y) with edge cost `cost`, heuristic `h` and region `radius`, added as DIRT adds
        /// one: with the active nodes within max(radius, max_radius) of it as neighbours.
        Node *child(Node *parent, double x, double y, double cost, double h, double radius, bool pruning = true,
                    int dominanceClass = 0)
        {
            Candidate c;
            c.dominanceClass = dominanceClass;
            c.end = at(x, y);
            c.control = tree_->pool().takeControl();
            c.steps = 1;
            c.cost = cost;
            c.h = h;
            c.guide = h;
            dirt::Neighbours neighbours;
            tree_->index().within(c.end, std::max(radius, tree_->maxRadius()), neighbours);
            return tree_->addChild(parent, c, radius, neighbours, pruning);
        }

        oc::SpaceInformationPtr si_;
        std::unique_ptr<dirt::Tree> tree_;
        std::vector<const Node *> freed_;
    };
}  // namespace

TEST_F(DirtTreeTest, AChildShrinksTheRegionsItDominatesAndSwallowedLeavesAreFreed)
{
    Node *root = tree_->addRoot(at(0, 0), 10.0, 10.0);
    Node *a = child(root, 2, 0, 2.0, 8.0, 2.0);  // f = 10, not below the root's: the root keeps its region
    EXPECT_EQ(root->radius, 0.0);
    EXPECT_EQ(tree_->maxRadius(), 2.0);
    // b dominates a (f 6 < 10) at distance 0.5: a's region shrinks to 0.5, and 0.5 + 0.5 < 1.5 swallows it; a keeps
    // its child b, so it stays in the tree, inactive.
    Node *b = child(a, 2.5, 0, 1.0, 3.0, 1.5);
    EXPECT_DOUBLE_EQ(a->radius, 0.5);
    EXPECT_TRUE(a->inactive);
    EXPECT_TRUE(a->alive);
    EXPECT_FALSE(b->inactive);
    EXPECT_TRUE(freed_.empty());
    // c is an active leaf that d swallows: inactive and childless, so freed at once, and reported.
    Node *c = child(root, -2, 0, 2.0, 18.0, 0.1);
    Node *d = child(root, -2.05, 0, 2.0, 1.0, 1.0);
    EXPECT_FALSE(d->inactive);
    ASSERT_EQ(freed_.size(), 1u);
    EXPECT_EQ(freed_[0], c);
    EXPECT_FALSE(c->alive);
    EXPECT_EQ(tree_->freedCount(), 1u);
    EXPECT_EQ(tree_->aliveCount(), 4u);  // root, a, b, d
    EXPECT_EQ(tree_->activeCount(), 3u);  // a is inactive
    EXPECT_EQ(tree_->reachableSize(), 4u);
    EXPECT_EQ(root->children.size(), 2u);
}

TEST_F(DirtTreeTest, NodesDominateOnlyTheirOwnDominanceClass)
{
    Node *root = tree_->addRoot(at(0, 0), 10.0, 10.0);
    Node *a = child(root, 2, 0, 2.0, 8.0, 2.0, true, 1);
    // b would swallow a, but it is of another class: a keeps its region and stays active.
    Node *b = child(a, 2.5, 0, 1.0, 3.0, 1.5, true, 2);
    EXPECT_EQ(b->dominanceClass, 2);
    EXPECT_DOUBLE_EQ(a->radius, 2.0);
    EXPECT_FALSE(a->inactive);
    // c, of a's class, does.
    child(a, 2.4, 0, 1.0, 3.0, 1.5, true, 1);
    EXPECT_DOUBLE_EQ(a->radius, 0.4);
    EXPECT_TRUE(a->inactive);
}

TEST_F(DirtTreeTest, WithoutPruningRegionsShrinkButNothingIsDeactivated)
{
    Node *root = tree_->addRoot(at(0, 0), 10.0, 10.0);
    Node *a = child(root, 2, 0, 2.0, 8.0, 2.0, false);
    child(a, 2.5, 0, 1.0, 3.0, 1.5, false);
    EXPECT_DOUBLE_EQ(a->radius, 0.5);
    EXPECT_FALSE(a->inactive);
    EXPECT_EQ(tree_->activeCount(), 3u);
}

TEST_F(DirtTreeTest, BranchAndBoundRemovesSubtreesOverTheBoundButNeverTheBestPath)
{
    Node *root = tree_->addRoot(at(0, 0), 4.0, 4.0);
    Node *a = child(root, 1, 0, 1.0, 3.0, 0.1);
    Node *goal = child(a, 2, 0, 3.0, 0.0, 0.1);  // f = 4
    tree_->setBestPath(goal);
    EXPECT_EQ(tree_->bestGoal(), goal);
    EXPECT_TRUE(tree_->bestPathIntact());
    Node *x = child(root, 0, 5, 2.0, 6.0, 0.1);  // f = 8 over the bound 5
    Node *y = child(x, 0, 6, 1.0, 0.0, 0.1);    // f = 3 itself, but below x
    Node *z = child(root, 0, -2, 1.0, 1.0, 0.1);  // f = 2 within the bound
    tree_->branchAndBound(5.0);
    EXPECT_FALSE(x->alive);
    EXPECT_FALSE(y->alive);
    EXPECT_TRUE(z->alive);
    EXPECT_EQ(freed_.size(), 2u);
    EXPECT_TRUE(tree_->bestPathIntact());
    // A bound below the best path's own f leaves the best path, even so.
    tree_->branchAndBound(1.0);
    EXPECT_TRUE(tree_->bestPathIntact());
    EXPECT_TRUE(goal->alive && a->alive);
    EXPECT_FALSE(z->alive);
}

TEST_F(DirtTreeTest, ANewBestPathFreesTheInactiveLeavesOfTheOldOne)
{
    Node *root = tree_->addRoot(at(0, 0), 0.0, 0.0);
    Node *first = child(root, 3, 0, 3.0, 0.0, 0.2);
    tree_->setBestPath(first);
    // A better goal node next to it dominates and swallows `first`, which the best path held until now.
    Node *second = child(root, 3.05, 0, 2.0, 0.0, 1.0);
    EXPECT_TRUE(first->inactive);
    EXPECT_TRUE(first->alive) << "on the best path: kept";
    tree_->setBestPath(second);
    EXPECT_FALSE(first->alive);
    ASSERT_EQ(freed_.size(), 1u);
    EXPECT_EQ(freed_[0], first);
    EXPECT_TRUE(tree_->bestPathIntact());
}

TEST_F(DirtTreeTest, ThePoolRecyclesWhatIsGivenBackAndRefreshLowersTheRadiusBound)
{
    ob::State *s = tree_->pool().takeState();
    tree_->pool().give(s);
    EXPECT_EQ(tree_->pool().takeState(), s);
    oc::Control *c = tree_->pool().takeControl();
    tree_->pool().give(c);
    EXPECT_EQ(tree_->pool().takeControl(), c);

    Node *root = tree_->addRoot(at(0, 0), 10.0, 10.0);
    Node *a = child(root, 3, 0, 1.0, 9.0, 3.0);
    child(root, 3.5, 0, 1.0, 1.0, 0.2, false);  // shrinks a's region to 0.5
    EXPECT_EQ(tree_->maxRadius(), 3.0);
    tree_->refreshMaxRadius();
    EXPECT_DOUBLE_EQ(tree_->maxRadius(), 0.5);
    EXPECT_DOUBLE_EQ(a->radius, 0.5);
}
