#pragma once

// DIRT's tree: its nodes, the candidate edges waiting at them, the pool that owns every state, control and node,
// the index of the active nodes, and what changes the tree's shape: adding a child (which shrinks the regions it
// dominates and deactivates the ones it swallows), freeing inactive leaves, the best path, branch and bound.
// Private to the library (src/planner); DIRT.cpp keeps the parameters, the selection, the expansion and solve().

#include "ompl_dirt/datastructures/RegionIndex.h"
#include "ompl_dirt/datastructures/StateIndex.h"

#include <ompl/base/State.h>
#include <ompl/control/Control.h>
#include <ompl/control/SpaceInformation.h>

#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace ompl_dirt::dirt
{
    /// A propagated maneuver waiting to be tried from its node.
    struct Candidate
    {
        ompl::control::Control *control = nullptr;
        ompl::base::State *end = nullptr;  ///< state after `steps` steps, collision not yet checked
        unsigned int steps = 0;
        double cost = 0;      ///< edge cost: duration, or the objective summed over the steps
        double h = 0;         ///< admissible heuristic of the end state (infinite when not usable)
        double guide = 0;     ///< ordering heuristic of the end state (infinite when not usable)
        bool usable = false;  ///< end state finite and within the space's bounds
        bool informed = false;
        int dominanceClass = 0;  ///< nodes dominate only nodes of their own class
        /// The sampler's states after 1, 2, ... steps (Maneuver::rollout), read in place of propagating; set only
        /// during the expansion that gave the maneuver set, nullptr otherwise (DIRT propagates).
        const ompl::base::State *const *rollout = nullptr;
    };

    struct Node
    {
        ompl::base::State *state = nullptr;
        ompl::control::Control *control = nullptr;  ///< edge from the parent (nullptr at the root)
        unsigned int steps = 0;
        double g = 0, h = 0, guide = 0, radius = 0;
        double px = 0, py = 0;  ///< planar projection, when the planar index is used
        GridPlace gridPlace;    ///< its place in the planar index (PlanarStateIndex keeps it)
        int regionLevel = -1;   ///< its level in the region index; -1: not in it
        int dominanceClass = 0;  ///< dominates, and is dominated by, only nodes of the same class
        Node *parent = nullptr;
        std::vector<Node *> children;
        std::vector<Candidate> pending;  ///< untried maneuvers, best first last
        bool blossomUsed = false, inactive = false, onBestPath = false, alive = false, informedEdge = false;

        double f() const
        {
            return g + h;
        }
    };

    /// (node, distance) pairs of a neighbourhood query.
    using Neighbours = std::vector<std::pair<Node *, double>>;

    /// Owns every state, control and node of one tree. Released objects go to free lists and are reused, so the
    /// planner stops allocating once its tree stops growing. Destroying it frees everything. Not copyable.
    class NodePool
    {
    public:
        explicit NodePool(const ompl::control::SpaceInformation *si) : si_(si) {}
        ~NodePool();
        NodePool(const NodePool &) = delete;
        NodePool &operator=(const NodePool &) = delete;

        ompl::base::State *takeState();
        ompl::control::Control *takeControl();
        void give(ompl::base::State *s);
        void give(ompl::control::Control *c);
        /// Gives back a candidate's state and control and clears its pointers.
        void give(Candidate &c);
        /// A clean node (recycled ones keep their vectors' capacity), alive.
        Node *takeNode();
        /// Returns the node's storage (state, control, pending maneuvers) and recycles the slot.
        void release(Node *n);

        /// Every node slot ever made, alive or not (stable addresses).
        std::deque<Node> &nodes()
        {
            return nodes_;
        }
        const std::deque<Node> &nodes() const
        {
            return nodes_;
        }
        std::size_t alive() const
        {
            return alive_;
        }

    private:
        const ompl::control::SpaceInformation *si_;
        std::vector<ompl::base::State *> states_, freeStates_;
        std::vector<ompl::control::Control *> controls_, freeControls_;
        std::deque<Node> nodes_;
        std::vector<Node *> freeNodes_;
        std::size_t alive_ = 0;
    };

    /**
       The tree of one DIRT run. Every node is in the pool; the active ones (selectable) are in the index too. A node
       is freed only when it is an inactive leaf off the best path, or by branch and bound, and every free is reported
       to the free observer (DIRT forgets a greedy-descent target that way). Not copyable.
    */
    class Tree
    {
    public:
        using FreeObserver = std::function<void(const Node *)>;

        Tree(const ompl::control::SpaceInformation *si, std::unique_ptr<StateIndex<Node>> index);
        Tree(const Tree &) = delete;
        Tree &operator=(const Tree &) = delete;

        void setFreeObserver(FreeObserver observer)
        {
            onFree_ = std::move(observer);
        }

        NodePool &pool()
        {
            return pool_;
        }
        StateIndex<Node> &index()
        {
            return *index_;
        }
        /// The planar index, when the tree's index is one; else nullptr.
        const PlanarStateIndex<Node> *planarIndex() const
        {
            return planar_;
        }
        /// The active nodes by their dominance regions, beside a planar index; else nullptr.
        const RegionIndex<Node> *regions() const
        {
            return regions_.get();
        }
        const std::vector<Node *> &roots() const
        {
            return roots_;
        }
        /// The goal node of the best solution; nullptr before the first.
        Node *bestGoal() const
        {
            return bestGoal_;
        }
        /// At least the largest region radius of the active nodes (a new node raises it, refreshMaxRadius() lowers it).
        double maxRadius() const
        {
            return maxRadius_;
        }

        /// A new root at `state` (taken from the pool; the tree keeps it), active.
        Node *addRoot(ompl::base::State *state, double h, double guide, int dominanceClass = 0);
        /// Adds `candidate` (its state and control move into the node) as a child of `parent` with region `radius`.
        /// `neighbours` holds the active nodes within max(radius, maxRadius()) of its end state, with their
        /// distances: every one of its dominance class that the child dominates shrinks its region to that distance,
        /// and with `pruning` becomes inactive when the child's region swallows it (freed when it is an inactive leaf
        /// off the best path).
        Node *addChild(Node *parent, Candidate &candidate, double radius, const Neighbours &neighbours, bool pruning);
        /// Makes the path from the root to `goal` the best path, and frees what of the previous one is no longer held.
        void setBestPath(Node *goal);
        /// Removes every node with f over `bound` whose parent is within it (or on the best path), and its subtree;
        /// never the best path. A root over the bound keeps only itself, inactive.
        void branchAndBound(double bound);
        /// Lowers maxRadius() to the largest radius of the active nodes (an O(nodes) scan).
        void refreshMaxRadius();

        /// Nodes reachable from the roots.
        std::size_t reachableSize() const;
        /// Whether every node of the best path is alive, marked and hangs from a root.
        bool bestPathIntact() const;
        std::size_t activeCount() const
        {
            return index_->size();
        }
        std::size_t aliveCount() const
        {
            return pool_.alive();
        }
        unsigned long long freedCount() const
        {
            return freed_;
        }

    private:
        void deactivate(Node *node);
        void index(Node *node);
        void unindex(Node *node);
        void freeUpwards(Node *node);
        void freeSubtree(Node *top);
        void free(Node *node);

        NodePool pool_;
        std::unique_ptr<StateIndex<Node>> index_;
        const PlanarStateIndex<Node> *planar_ = nullptr;
        std::unique_ptr<RegionIndex<Node>> regions_;
        FreeObserver onFree_;
        std::vector<Node *> roots_;
        Node *bestGoal_ = nullptr;
        double maxRadius_ = 0.0;
        unsigned long long freed_ = 0;
    };
}  // namespace ompl_dirt::dirt
