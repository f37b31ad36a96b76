#pragma once

// DIRT's tree: a node, the candidate edges waiting at it, and the pool that owns every state, control and node of
// one tree. Private to src/planner (DIRT.cpp is its only user).

#include "ompl_dirt/planner/DIRT.h"

#include <ompl/base/State.h>
#include <ompl/control/Control.h>
#include <ompl/control/SpaceInformation.h>

#include <cstddef>
#include <deque>
#include <vector>

namespace ompl_dirt
{
    /// A propagated maneuver waiting to be tried from its node.
    struct DIRT::Candidate
    {
        ompl::control::Control *control = nullptr;
        ompl::base::State *end = nullptr;  ///< state after `steps` steps, collision not yet checked
        unsigned int steps = 0;
        double cost = 0;      ///< edge cost: duration, or the objective summed over the steps
        double h = 0;         ///< admissible heuristic of the end state (infinite when not usable)
        double guide = 0;     ///< ordering heuristic of the end state (infinite when not usable)
        bool usable = false;  ///< end state finite and within the space's bounds
        bool informed = false;
    };

    struct DIRT::Node
    {
        ompl::base::State *state = nullptr;
        ompl::control::Control *control = nullptr;  ///< edge from the parent (nullptr at the root)
        unsigned int steps = 0;
        double g = 0, h = 0, guide = 0, radius = 0;
        double px = 0, py = 0;  ///< planar projection, when the planar index is used
        Node *parent = nullptr;
        std::vector<Node *> children;
        std::vector<Candidate> pending;  ///< untried maneuvers, best heuristic last
        bool blossomUsed = false, inactive = false, onBestPath = false, alive = false, informedEdge = false;

        double f() const
        {
            return g + h;
        }
    };

    /// Owns every state, control and node DIRT ever allocates. Released objects go to free lists and are
    /// reused, so the planner stops allocating once its tree stops growing. Destroying it frees everything.
    struct DIRT::Storage
    {
        explicit Storage(const ompl::control::SpaceInformation *si) : si(si) {}
        ~Storage()
        {
            for (ompl::base::State *s : states)
                si->freeState(s);
            for (ompl::control::Control *c : controls)
                si->freeControl(c);
        }
        Storage(const Storage &) = delete;
        Storage &operator=(const Storage &) = delete;

        ompl::base::State *takeState()
        {
            return take(states, freeStates, [this] { return si->allocState(); });
        }
        ompl::control::Control *takeControl()
        {
            return take(controls, freeControls, [this] { return si->allocControl(); });
        }
        void give(ompl::base::State *s)
        {
            if (s != nullptr)
                freeStates.push_back(s);
        }
        void give(ompl::control::Control *c)
        {
            if (c != nullptr)
                freeControls.push_back(c);
        }
        void give(Candidate &c)
        {
            give(c.end);
            give(c.control);
            c.end = nullptr;
            c.control = nullptr;
        }

        Node *takeNode()
        {
            Node *n;
            if (freeNodes.empty())
            {
                nodes.emplace_back();
                n = &nodes.back();
            }
            else
            {
                n = freeNodes.back();
                freeNodes.pop_back();
            }
            // A recycled node starts clean (its vectors keep their capacity).
            n->state = nullptr;
            n->control = nullptr;
            n->steps = 0;
            n->g = n->h = n->guide = n->radius = n->px = n->py = 0;
            n->parent = nullptr;
            n->blossomUsed = n->inactive = n->onBestPath = n->informedEdge = false;
            n->alive = true;
            ++alive;
            return n;
        }
        /// Returns the node's storage (state, control, pending maneuvers) and recycles the slot.
        void release(Node *n)
        {
            give(n->state);
            give(n->control);
            for (Candidate &c : n->pending)
                give(c);
            n->pending.clear();
            n->children.clear();
            n->state = nullptr;
            n->control = nullptr;
            n->parent = nullptr;
            n->blossomUsed = n->inactive = n->onBestPath = n->alive = n->informedEdge = false;
            freeNodes.push_back(n);
            --alive;
        }

        /// A released object from `free` when there is one, else a new one from `allocate`, owned by `all`.
        template <class T, class Allocate>
        static T *take(std::vector<T *> &all, std::vector<T *> &free, Allocate allocate)
        {
            if (free.empty())
            {
                all.push_back(allocate());
                return all.back();
            }
            T *object = free.back();
            free.pop_back();
            return object;
        }

        const ompl::control::SpaceInformation *si;
        std::vector<ompl::base::State *> states, freeStates;
        std::vector<ompl::control::Control *> controls, freeControls;
        std::deque<Node> nodes;  // stable addresses
        std::vector<Node *> freeNodes;
        std::size_t alive = 0;
    };
}  // namespace ompl_dirt
