#include "ompl_dirt/planner/sst/DurationSST.h"

#include "../Infinity.h"
#include "ompl_dirt/planner/ControlDurationObjective.h"
#include "ompl_dirt/planner/RunProperties.h"
#include "ompl_dirt/planner/TreePath.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/control/PathControl.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    struct DurationSST::Node
    {
        ob::State *state = nullptr;
        oc::Control *control = nullptr;  ///< edge from the parent (nullptr at a root)
        unsigned int steps = 0;
        double cost = 0;        ///< duration from the root (s)
        double px = 0, py = 0;  ///< planar projection, when the planar index is used
        Node *parent = nullptr;
        std::vector<Node *> children;
        Witness *witness = nullptr;  ///< the witness this node represents (nullptr once replaced)
        bool active = false, onBestPath = false, alive = false;
    };

    struct DurationSST::Witness
    {
        ob::State *state = nullptr;
        double px = 0, py = 0;
        Node *representative = nullptr;  ///< the cheapest node that reached this neighbourhood; nullptr: none alive
    };

    /// Owns every state, control, node and witness of one tree; released nodes are reused, so the planner stops
    /// allocating once its tree stops growing. Destroying it frees everything.
    struct DurationSST::Storage
    {
        Storage(const oc::SpaceInformation *si, unsigned int maxSteps)
            : si(si), target(si->allocState()), control(si->allocControl())
        {
            for (unsigned int i = 0; i < maxSteps; ++i)
                trajectory.push_back(si->allocState());
        }
        ~Storage()
        {
            si->freeState(target);
            si->freeControl(control);
            for (ob::State *s : trajectory)
                si->freeState(s);
            for (Node &n : nodes)
            {
                if (n.state != nullptr)
                    si->freeState(n.state);
                if (n.control != nullptr)
                    si->freeControl(n.control);
            }
            for (Witness &w : witnesses)
                si->freeState(w.state);
        }
        Storage(const Storage &) = delete;
        Storage &operator=(const Storage &) = delete;

        /// A node with its own state and control (kept across reuse), parent and children cleared.
        Node *takeNode()
        {
            Node *n;
            if (freeNodes.empty())
            {
                nodes.emplace_back();
                n = &nodes.back();
                n->state = si->allocState();
                n->control = si->allocControl();
            }
            else
            {
                n = freeNodes.back();
                freeNodes.pop_back();
            }
            n->steps = 0;
            n->cost = 0;
            n->parent = nullptr;
            n->children.clear();
            n->witness = nullptr;
            n->active = n->onBestPath = false;
            n->alive = true;
            ++alive;
            return n;
        }
        void give(Node *n)
        {
            n->alive = false;
            freeNodes.push_back(n);
            --alive;
        }
        Witness *takeWitness(const ob::State *state)
        {
            witnesses.emplace_back();
            Witness *w = &witnesses.back();
            w->state = si->cloneState(state);
            return w;
        }

        const oc::SpaceInformation *si;
        ob::State *target;                    ///< the sampled selection target
        oc::Control *control;                 ///< the control of one extension
        std::vector<ob::State *> trajectory;  ///< the states of one extension, step by step
        std::deque<Node> nodes;               // stable addresses
        std::vector<Node *> freeNodes;
        std::deque<Witness> witnesses;
        std::size_t alive = 0;
    };

    void DurationSstStatistics::writeProperties(std::map<std::string, std::string> &properties) const
    {
        SolutionStatistics::writeProperties(properties);
        namespace P = ompl_dirt::properties;
        setProperty(properties, P::kActiveNodes, activeNodes);
        setProperty(properties, P::kInactiveNodes, inactiveNodes);
        setProperty(properties, P::kFreedNodes, freedNodes);
        setProperty(properties, P::kWitnesses, witnesses);
        setProperty(properties, P::kBranchAndBoundRejected, branchAndBoundRejected);
        setProperty(properties, P::kDominatedRejected, dominatedRejected);
        setProperty(properties, P::kCollisionRejected, collisionRejected);
    }

    DurationSST::DurationSST(const oc::SpaceInformationPtr &si) : ob::Planner(si, "DurationSST"), siC_(si.get())
    {
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = true;
        specs_.canReportIntermediateSolutions = true;
        durationCost_ = std::make_shared<ControlDurationObjective>(si);
        declareParam<double>("selection_radius", this, &DurationSST::setSelectionRadius,
                             &DurationSST::getSelectionRadius, "0.:.1:100.");
        declareParam<double>("pruning_radius", this, &DurationSST::setPruningRadius, &DurationSST::getPruningRadius,
                             "0.01:.1:100.");
        declareParam<double>("goal_bias", this, &DurationSST::setGoalBias, &DurationSST::getGoalBias, "0.:.05:1.");
        addPlannerProgressProperty(properties::kBestCost.logName(),
                                   [this] { return std::to_string(progressBestCost_.load()); });
    }

    DurationSST::~DurationSST() = default;

    void DurationSST::setSelectionRadius(double radius)
    {
        if (!(radius >= 0.0 && std::isfinite(radius)))
            throw ompl::Exception("DurationSST: selection_radius must be finite and >= 0");
        selectionRadius_ = radius;
    }

    void DurationSST::setPruningRadius(double radius)
    {
        // Witnesses are never freed, so a radius of 0 (a witness per propagated end state) would grow without bound.
        if (!(radius > 0.0 && std::isfinite(radius)))
            throw ompl::Exception("DurationSST: pruning_radius must be finite and > 0");
        pruningRadius_ = radius;
    }

    void DurationSST::setGoalBias(double bias)
    {
        if (!(bias >= 0.0 && bias <= 1.0))
            throw ompl::Exception("DurationSST: goal_bias must be in [0, 1]");
        goalBias_ = bias;
    }

    void DurationSST::setPlanarProjection(PlanarProjectionFn projection)
    {
        projection_ = std::move(projection);
        clear();
    }

    void DurationSST::setMetric(RegionMetricFn metric)
    {
        metric_ = std::move(metric);
        clear();
    }

    void DurationSST::setProblemDefinition(const ob::ProblemDefinitionPtr &pdef)
    {
        const bool changed = pdef != pdef_;
        ob::Planner::setProblemDefinition(pdef);
        if (changed && storage_)
            clear();
    }

    void DurationSST::setup()
    {
        ob::Planner::setup();
        usable_ = UsableStateCheck(si_);
    }

    void DurationSST::clear()
    {
        ob::Planner::clear();
        active_.reset();
        witnessIndex_.reset();
        roots_.clear();
        storage_.reset();
        stateSampler_.reset();
        controlSampler_.reset();
        bestGoalNode_ = closestNode_ = nullptr;
        closestDistance_ = kInfinity;
        bestCost_ = kInfinity;
        stats_ = DurationSstStatistics();
        progressBestCost_.store(kInfinity);
    }

    bool DurationSST::usable(const ob::State *state) const
    {
        return usable_(state);
    }

    void DurationSST::startTree(const ob::State *start)
    {
        if (!usable(start))
        {
            OMPL_WARN("%s: skipping a start state that is not finite or not within the bounds", getName().c_str());
            return;
        }
        Node *root = storage_->takeNode();
        si_->copyState(root->state, start);
        root->active = true;
        active_->add(root);
        Witness *witness = closestWitness(root->state);
        if (witness == nullptr)
            witness = addWitness(root->state);
        if (witness->representative == nullptr)
        {
            witness->representative = root;
            root->witness = witness;
        }
        roots_.push_back(root);
        double distance = kInfinity;
        if (pdef_->getGoal()->isSatisfied(root->state, &distance))
            onGoalReached(root);
        else if (distance < closestDistance_)
        {
            closestDistance_ = distance;
            closestNode_ = root;
        }
    }

    DurationSST::Node *DurationSST::select(const ob::State *target)
    {
        near_.clear();
        active_->within(target, selectionRadius_, near_);
        Node *best = nullptr;
        for (const auto &[node, distance] : near_)
            if (best == nullptr || node->cost < best->cost)
                best = node;
        return best != nullptr ? best : active_->nearest(target);
    }

    DurationSST::Witness *DurationSST::closestWitness(const ob::State *state)
    {
        nearWitnesses_.clear();
        witnessIndex_->within(state, pruningRadius_, nearWitnesses_);
        return closestOf(nearWitnesses_);
    }

    DurationSST::Witness *DurationSST::addWitness(const ob::State *state)
    {
        Witness *created = storage_->takeWitness(state);
        witnessIndex_->add(created);
        return created;
    }

    bool DurationSST::extend(Node *node)
    {
        oc::Control *control = storage_->control;
        controlSampler_->sample(control);
        const unsigned int steps = static_cast<unsigned int>(rng_.uniformInt(
            static_cast<int>(siC_->getMinControlDuration()), static_cast<int>(siC_->getMaxControlDuration())));
        const double dt = siC_->getPropagationStepSize();
        const double cost = node->cost + steps * dt;
        // No heuristic, as in SST: an extension must be cheaper than the best solution by its own cost.
        if (cost >= bestCost_)
        {
            ++stats_.branchAndBoundRejected;
            return false;
        }
        // Step by step, as SpaceInformation::propagate computes them, so a path's states are exactly the
        // propagated ones (PathControl::check re-propagates).
        const oc::StatePropagatorPtr &propagator = siC_->getStatePropagator();
        const ob::State *previous = node->state;
        for (unsigned int i = 0; i < steps; ++i)
        {
            propagator->propagate(previous, control, dt, storage_->trajectory[i]);
            previous = storage_->trajectory[i];
        }
        const ob::State *end = storage_->trajectory[steps - 1];
        // Nothing sees an end state before it is known to be finite and within bounds (a metric may assert).
        if (!usable(end))
        {
            ++stats_.collisionRejected;
            return false;
        }
        // As in the research implementation, the witness is found (or made) before the collision check.
        Witness *witness = closestWitness(end);
        if (witness == nullptr)
            witness = addWitness(end);
        if (witness->representative != nullptr && witness->representative->cost <= cost)
        {
            ++stats_.dominatedRejected;
            return false;
        }
        // Collision checking last: it is the expensive test, and most extensions fail the witness test.
        for (unsigned int i = 0; i < steps; ++i)
            if (!si_->isValid(storage_->trajectory[i]))
            {
                ++stats_.collisionRejected;
                return false;
            }

        Node *child = storage_->takeNode();
        si_->copyState(child->state, end);
        siC_->copyControl(child->control, control);
        child->steps = steps;
        child->cost = cost;
        child->parent = node;
        node->children.push_back(child);
        child->active = true;
        active_->add(child);
        // The old representative is never an ancestor of the child (ancestors are cheaper), so replacing it
        // cannot free the child's branch.
        Node *replaced = witness->representative;
        witness->representative = child;
        child->witness = witness;
        if (replaced != nullptr)
            replace(replaced);

        double distance = kInfinity;
        if (pdef_->getGoal()->isSatisfied(child->state, &distance))
            onGoalReached(child);
        else if (distance < closestDistance_)
        {
            closestDistance_ = distance;
            closestNode_ = child;
        }
        return true;
    }

    void DurationSST::replace(Node *old)
    {
        old->witness = nullptr;
        if (old->active)
        {
            active_->remove(old);
            old->active = false;
        }
        freeUpwards(old);
    }

    void DurationSST::freeUpwards(Node *node)
    {
        while (node != nullptr && node->alive && node->parent != nullptr && node->children.empty() && !node->active &&
               !node->onBestPath)
        {
            Node *parent = node->parent;
            parent->children.erase(std::find(parent->children.begin(), parent->children.end(), node));
            release(node);
            node = parent;
        }
    }

    void DurationSST::release(Node *node)
    {
        if (node->witness != nullptr && node->witness->representative == node)
            node->witness->representative = nullptr;
        if (node->active)
            active_->remove(node);
        if (node == closestNode_)
        {
            closestNode_ = nullptr;
            closestDistance_ = kInfinity;
        }
        storage_->give(node);
        ++stats_.freedNodes;
    }

    void DurationSST::onGoalReached(Node *node)
    {
        if (!(node->cost < bestCost_))
            return;
        for (Node *n = bestGoalNode_; n != nullptr; n = n->parent)
            n->onBestPath = false;
        bestGoalNode_ = node;
        for (Node *n = node; n != nullptr; n = n->parent)
            n->onBestPath = true;
        bestCost_ = node->cost;

        const double now = stats_.planningTime + ompl::time::seconds(ompl::time::now() - solveStart_);
        stats_.recordSolution(std::max(1ULL, stats_.iterations), now, bestCost_);
        progressBestCost_.store(bestCost_);
        publishPath(node, false, 0.0);
        branchAndBound();
    }

    void DurationSST::branchAndBound()
    {
        // Costs grow along every edge, so the nodes at least as expensive as the best solution (bar its goal
        // node) form whole subtrees: none of them can lead to a better solution.
        const auto bounded = [this](const Node &n) {
            return n.alive && n.parent != nullptr && !n.onBestPath && n.cost >= bestCost_;
        };
        std::vector<Node *> doomed, survivingParents;
        for (Node &n : storage_->nodes)
            if (bounded(n))
                doomed.push_back(&n);
        for (Node *n : doomed)
            if (!bounded(*n->parent))
            {
                Node *parent = n->parent;
                parent->children.erase(std::find(parent->children.begin(), parent->children.end(), n));
                survivingParents.push_back(parent);
            }
        for (Node *n : doomed)
            release(n);
        for (Node *parent : survivingParents)
            freeUpwards(parent);
    }

    void DurationSST::publishPath(const Node *node, bool approximate, double goalDistance)
    {
        publishTreePath(*this, *siC_, node, node->cost, durationCost_, approximate, goalDistance);
    }

    void DurationSST::countNodes(DurationSstStatistics &statistics) const
    {
        statistics.activeNodes = active_ ? active_->size() : 0;
        statistics.inactiveNodes = storage_ ? storage_->alive - statistics.activeNodes : 0;
        statistics.witnesses = storage_ ? storage_->witnesses.size() : 0;
    }

    ob::PlannerStatus DurationSST::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        solveStart_ = ompl::time::now();
        if (!storage_)
        {
            // Fresh random streams for a fresh tree: a run depends only on the global seed at its start.
            rng_ = ompl::RNG();
            storage_ = std::make_unique<Storage>(siC_, siC_->getMaxControlDuration());
            const RegionMetricFn metric = metric_ ? metric_ : [si = si_.get()](const ob::State *a, const ob::State *b) {
                return si->distance(a, b);
            };
            active_ = makeStateIndex<Node>(projection_, metric, std::max(selectionRadius_, 0.1), si_->getStateSpace());
            witnessIndex_ =
                makeStateIndex<Witness>(projection_, metric, std::max(2.0 * pruningRadius_, 0.1), si_->getStateSpace());
            stateSampler_ = si_->allocStateSampler();
            controlSampler_ = siC_->allocControlSampler();
        }
        while (const ob::State *start = pis_.nextStart())
            startTree(start);
        if (roots_.empty())
        {
            OMPL_ERROR("%s: there is no valid start state", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }

        const auto *goalSampler = dynamic_cast<const ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        ob::State *target = storage_->target;
        while (!ptc)
        {
            ++stats_.iterations;
            if (goalSampler != nullptr && goalBias_ > 0.0 && rng_.uniform01() < goalBias_ && goalSampler->canSample())
            {
                goalSampler->sampleGoal(target);
                if (!usable(target))  // a goal sample outside the bounds: the metric may not accept it
                    stateSampler_->sampleUniform(target);
            }
            else
                stateSampler_->sampleUniform(target);
            // No node when every distance to the target is NaN (a projection that returns NaN): skip it.
            if (Node *node = select(target))
                extend(node);
        }
        stats_.planningTime += ompl::time::seconds(ompl::time::now() - solveStart_);
        countNodes(stats_);

        if (bestGoalNode_ != nullptr)
            return ob::PlannerStatus::EXACT_SOLUTION;
        if (closestNode_ != nullptr)
        {
            publishPath(closestNode_, true, closestDistance_);
            return ob::PlannerStatus::APPROXIMATE_SOLUTION;
        }
        return ob::PlannerStatus::TIMEOUT;
    }

    void DurationSST::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        addTreeToPlannerData(data, *siC_, roots_, bestGoalNode_, [](const Node *n) { return !n->active; });
        DurationSstStatistics statistics = stats_;  // counted now: getPlannerData may be called mid-run
        countNodes(statistics);
        statistics.writeProperties(data.properties);
    }
}  // namespace ompl_dirt
