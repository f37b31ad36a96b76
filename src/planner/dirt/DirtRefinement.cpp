// DIRT's incumbent refinement: iterations after a first solution that change one edge of the best path, re-propagate
// the rest of its maneuvers and splice a cheaper result into the tree (docs/dirt.md, "Anytime").

#include "DirtTree.h"
#include "../Infinity.h"
#include "ompl_dirt/control/StateChecks.h"
#include "ompl_dirt/planner/dirt/DIRT.h"

#include <ompl/base/Goal.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        /// How one edge of the best path is changed before the rest of the path is propagated again.
        enum RefinementMove : unsigned int
        {
            kShorten = 0,  ///< the same maneuver, fewer steps
            kRemove = 1,   ///< the edge left out: the next maneuver starts where this one started
            kReplace = 2,   ///< a random maneuver no longer than the edge
            kSaturate = 3,  ///< the same maneuver with each control component pushed to its bound on its side
            kMoveCount = 4
        };
    }  // namespace

    bool DIRT::refineIncumbent()
    {
        ++stats_.refinementMoves;
        bestPath_.clear();
        for (Node *n = tree_->bestGoal(); n != nullptr; n = n->parent)
            bestPath_.push_back(n);
        std::reverse(bestPath_.begin(), bestPath_.end());
        const std::size_t edges = bestPath_.size() - 1;
        if (edges == 0)
            return false;  // a start in the goal: nothing to refine
        // Edge e leads from bestPath_[e - 1] to bestPath_[e].
        const auto edge = static_cast<std::size_t>(rng_.uniformInt(1, static_cast<int>(edges)));
        auto move = static_cast<unsigned int>(rng_.uniformInt(0, kMoveCount - 1));
        if (const char *forced = std::getenv("DIRT_MOVE")) move = static_cast<unsigned int>(std::atoi(forced));  // TEMP
        if (!rollOutBestPath(edge, move))
        {
            dropRollout();
            return false;
        }
        ++stats_.refinementImprovements;
        spliceRollout(bestPath_[edge - 1]);
        return true;
    }

    bool DIRT::rollOutBestPath(std::size_t edge, unsigned int move)
    {
        const unsigned int minSteps = siC_->getMinControlDuration();
        const Node *changed = bestPath_[edge];
        // The changed edge's maneuver (none when removed), then the path's own maneuvers after it.
        rollout_.clear();
        if (move != kRemove)
        {
            if (changed->steps <= minSteps && move == kShorten)
                return false;
            const auto *vectorControls = dynamic_cast<const oc::RealVectorControlSpace *>(siC_->getControlSpace().get());
            if (move == kSaturate && vectorControls == nullptr)
                return false;
            RolloutEdge first{tree_->pool().takeControl(), 0, nullptr, 0.0};
            rollout_.push_back(first);
            if (move == kShorten)
            {
                siC_->copyControl(first.control, changed->control);
                rollout_.back().steps = static_cast<unsigned int>(
                    rng_.uniformInt(static_cast<int>(minSteps), static_cast<int>(changed->steps) - 1));
            }
            else if (move == kReplace)
            {
                Maneuver m{first.control, 0};
                maneuverSampler_->sampleRandom(m);
                rollout_.back().steps = std::min(m.steps, changed->steps);
            }
            else
            {
                // Bang-bang: a component that pushes one way pushes as hard as the bounds allow.
                siC_->copyControl(first.control, changed->control);
                const ob::RealVectorBounds &bounds = vectorControls->getBounds();
                double *values = first.control->as<oc::RealVectorControlSpace::ControlType>()->values;
                bool changedAny = false;
                for (std::size_t c = 0; c < bounds.low.size(); ++c)
                {
                    const double pushed = values[c] > 0.0 ? bounds.high[c] : values[c] < 0.0 ? bounds.low[c] : 0.0;
                    changedAny = changedAny || pushed != values[c];
                    values[c] = pushed;
                }
                rollout_.back().steps = changed->steps;
                if (!changedAny)
                    return false;
            }
        }
        else if (edge == bestPath_.size() - 1)
            return false;  // removing the last edge leaves the path where it was before the goal
        for (std::size_t e = edge + 1; e < bestPath_.size(); ++e)
        {
            RolloutEdge next{tree_->pool().takeControl(), bestPath_[e]->steps, nullptr, 0.0};
            siC_->copyControl(next.control, bestPath_[e]->control);
            rollout_.push_back(next);
        }

        // Propagate step by step: every state usable and valid, every edge end within the bound, and the path ends
        // at the first step (after the minimum duration of its edge) that satisfies the goal. Each of the path's own
        // maneuvers after the change is re-timed to re-join the path: it ends at the step (within its minimum and
        // the maximum control duration) nearest, in the region metric, to the state it ended at before, so the
        // change does not drift the rest of the path away open-loop.
        const oc::StatePropagatorPtr &propagator = siC_->getStatePropagator();
        const double dt = siC_->getPropagationStepSize();
        const unsigned int maxSteps = siC_->getMaxControlDuration();
        const ob::Goal &goal = *pdef_->getGoal();
        const ob::State *previous = bestPath_[edge - 1]->state;
        double g = bestPath_[edge - 1]->g;
        const std::size_t changedEdges = (move == kRemove) ? 0 : 1;
        for (std::size_t i = 0; i < rollout_.size(); ++i)
        {
            RolloutEdge &r = rollout_[i];
            r.end = tree_->pool().takeState();
            // The changed edge keeps its steps; the path's own edges re-join the node they led to.
            const ob::State *target = i < changedEdges ? nullptr : bestPath_[edge + 1 + i - changedEdges]->state;
            const unsigned int limit =
                target == nullptr ? r.steps : std::max(minSteps, std::min(maxSteps, 2 * r.steps));
            ob::Cost cost = objective_ ? objective_->identityCost() : ob::Cost(0.0), endCost = cost;
            double nearest = kInfinity;
            unsigned int endStep = 0;
            bool endsInGoal = false;
            ob::State *current = costScratch_, *next = scratch_;  // the states after k and k + 1 steps
            for (unsigned int k = 1; k <= limit; ++k)
            {
                const ob::State *from = k == 1 ? previous : current;
                propagator->propagate(from, r.control, dt, next);
                if (!usable(next) || !si_->isValid(next))
                    break;
                if (objective_)
                    cost = objective_->combineCosts(cost, objective_->motionCost(from, next));
                std::swap(current, next);
                const bool goalHere = k >= minSteps && goal.isSatisfied(current);
                double d = kInfinity;
                const bool end = goalHere || (target == nullptr ? k == limit
                                                                : k >= minSteps && (d = metric(current, target)) < nearest);
                if (end)
                {
                    nearest = d;
                    endStep = k;
                    endCost = cost;
                    endsInGoal = goalHere;
                    si_->copyState(r.end, current);
                }
                if (goalHere)
                    break;
            }
            if (endStep == 0)
                return false;  // an invalid step before the edge could end
            r.steps = endStep;
            r.cost = objective_ ? endCost.value() : endStep * dt;
            if (!std::isfinite(r.cost) || r.cost < 0.0)
                return false;
            g += r.cost;
            previous = r.end;
            if (endsInGoal)
            {
                // The rest of the path is not needed: give its controls back now.
                for (std::size_t j = i + 1; j < rollout_.size(); ++j)
                    tree_->pool().give(rollout_[j].control);
                rollout_.resize(i + 1);
                return g < bestCost_;
            }
            const double h = bound_(r.end);
            if (std::isnan(h) || g + h > bestCost_)
                return false;  // branch and bound: no continuation of this prefix can improve the solution
        }
        return false;  // the changed path no longer reaches the goal
    }

    void DIRT::spliceRollout(Node *from)
    {
        // The roll-out's edges become ordinary nodes: regions shrunk by the nodes that dominate them, the nodes they
        // dominate shrunk in turn; region pruning does not apply, since they form a better solution.
        Node *parent = from;
        for (RolloutEdge &r : rollout_)
        {
            Candidate c;
            c.control = r.control;
            c.end = r.end;
            c.steps = r.steps;
            c.cost = r.cost;
            c.h = bound_(r.end);
            c.guide = guide_ ? guide_(r.end) : c.h;
            c.usable = true;
            c.dominanceClass = dominanceClassOf(r.end);
            const double radius = dominatedRadius(parent, c, parent->g + c.cost + c.h);
            parent = addChild(parent, c, radius);
            ++stats_.refinementEdges;
        }
        rollout_.clear();
        onGoalReached(parent);
    }

    void DIRT::dropRollout()
    {
        for (RolloutEdge &r : rollout_)
        {
            tree_->pool().give(r.control);
            tree_->pool().give(r.end);
        }
        rollout_.clear();
    }
}  // namespace ompl_dirt
