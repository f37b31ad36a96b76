#include "ompl_dirt/planner/dirt/DIRT.h"

#include "DirtTree.h"
#include "../Infinity.h"
#include "ompl_dirt/control/Propagation.h"
#include "ompl_dirt/planner/ControlDurationObjective.h"
#include "ompl_dirt/planner/ProcessMemory.h"
#include "ompl_dirt/planner/RunProperties.h"
#include "ompl_dirt/planner/TreePath.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/control/PathControl.h>
#include <ompl/tools/config/SelfConfig.h>
#include <ompl/util/Exception.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        /// How many of the steps of `dt` after a state are surely out of the goal, given a lower bound `reachTime` of
        /// the time to it: the steps j = 1, 2, ... with j dt < reachTime, at most `steps` (0 for a NaN). The bound is
        /// shrunk by a relative 1e-9 against its own rounding and that of j dt.
        unsigned int stepsOutOfReach(double reachTime, double dt, unsigned int steps)
        {
            const double out = std::floor(reachTime * (1.0 - 1e-9) / dt);
            if (!(out >= 1.0))  // also a NaN
                return 0;
            return out >= steps ? steps : static_cast<unsigned int>(out);
        }

        /// Iterations between two recomputations of max_radius over the active nodes (an O(nodes) scan).
        constexpr unsigned long long kRadiusBoundRefreshPeriod = 1024;

        /// True when `objective` behaves like a sum of non-negative costs that DIRT's f = g + h can carry:
        /// combining adds, the identity is 0, lower is better.
        bool isAdditiveMinimising(const ob::OptimizationObjective &objective)
        {
            const double combined = objective.combineCosts(ob::Cost(1.0), ob::Cost(2.0)).value();
            return objective.identityCost().value() == 0.0 && combined == 3.0 &&
                   objective.isCostBetterThan(ob::Cost(1.0), ob::Cost(2.0)) &&
                   !objective.isCostBetterThan(ob::Cost(2.0), ob::Cost(1.0));
        }

        /// Why optimize_objective cannot use `objective`; empty when it can.
        std::string objectiveRefusal(const ob::OptimizationObjective &objective)
        {
            if (isAdditiveMinimising(objective))
                return "";
            return "optimize_objective: the objective '" + objective.getDescription() +
                   "' is not a minimised sum of costs (see docs/dirt.md)";
        }
    }  // namespace

    DIRT::DIRT(const oc::SpaceInformationPtr &si)
      : ob::Planner(si, "DIRT"), siC_(si.get()), sharedBound_(kInfinity), bestCost_(kInfinity)
    {
        specs_.approximateSolutions = true;
        specs_.optimizingPaths = true;
        specs_.canReportIntermediateSolutions = true;
        specs_.directed = true;

        declareParam<unsigned int>("blossom_number", this, &DIRT::setBlossomNumber, &DIRT::getBlossomNumber, "1:1:50");
        declareParam<bool>("pruning", this, &DIRT::setPruning, &DIRT::getPruning, "0,1");
        declareParam<bool>("goal_pruning_exemption", this, &DIRT::setGoalPruningExemption,
                           &DIRT::getGoalPruningExemption, "0,1");
        declareParam<double>("goal_bias", this, &DIRT::setGoalBias, &DIRT::getGoalBias, "0.:.05:1.");
        declareParam<std::string>("maneuver_sampler", this, &DIRT::setManeuverSamplerName,
                                  &DIRT::getManeuverSamplerName);
        declareParam<unsigned int>("max_iterations", this, &DIRT::setMaxIterations, &DIRT::getMaxIterations,
                                   "0:1000:1000000");
        declareParam<double>("cheapest_selection", this, &DIRT::setCheapestSelection, &DIRT::getCheapestSelection,
                             "0.:.1:1.");
        declareParam<double>("state_cost_selection", this, &DIRT::setStateCostSelection,
                             &DIRT::getStateCostSelection, "0.:.1:1.");
        declareParam<bool>("informed_sampling", this, &DIRT::setInformedSampling, &DIRT::getInformedSampling, "0,1");
        declareParam<bool>("direct_informed_sampling", this, &DIRT::setDirectInformedSampling,
                           &DIRT::getDirectInformedSampling, "0,1");
        declareParam<double>("refinement_share", this, &DIRT::setRefinementShare, &DIRT::getRefinementShare,
                             "0.:.05:1.");
        declareParam<bool>("bounded_candidates", this, &DIRT::setBoundedCandidates, &DIRT::getBoundedCandidates,
                           "0,1");
        declareParam<bool>("goal_truncation", this, &DIRT::setGoalTruncation, &DIRT::getGoalTruncation, "0,1");
        declareParam<bool>("f_ordered_blossoms", this, &DIRT::setFOrderedBlossoms, &DIRT::getFOrderedBlossoms,
                           "0,1");
        declareParam<bool>("optimize_objective", this, &DIRT::setOptimizeObjective, &DIRT::getOptimizeObjective,
                           "0,1");
        declareParam<unsigned int>("threads", this, &DIRT::setThreads, &DIRT::getThreads, "1:1:64");
        declareParam<bool>("region_index", this, &DIRT::setRegionIndex, &DIRT::getRegionIndex, "0,1");
        durationCost_ = std::make_shared<ControlDurationObjective>(si);

        addPlannerProgressProperty(properties::kBestCost.logName(),
                                   [this] { return std::to_string(progressBestCost_.load()); });
        addPlannerProgressProperty(properties::kIterations.logName(),
                                   [this] { return std::to_string(progressIterations_.load()); });
    }

    DIRT::~DIRT() = default;

    void DIRT::setBlossomNumber(unsigned int b)
    {
        if (b < 1)
            throw ompl::Exception(getName(), "blossom_number must be at least 1");
        blossomNumber_ = b;
    }

    void DIRT::setGoalBias(double bias)
    {
        if (!(bias >= 0.0 && bias <= 1.0))
            throw ompl::Exception(getName(), "goal_bias must be in [0, 1]");
        goalBias_ = bias;
        goalBiasChosen_ = true;
    }

    void DIRT::setRefinementShare(double share)
    {
        if (!(share >= 0.0 && share <= 1.0))
            throw ompl::Exception(getName(), "refinement_share must be in [0, 1]");
        refinementShare_ = share;
    }

    void DIRT::setThreads(unsigned int threads)
    {
        if (threads < 1)
            throw ompl::Exception(getName(), "threads must be at least 1");
        if (threads != threads_)
        {
            threads_ = threads;
            clear();
        }
    }

    void DIRT::setOptimizeObjective(bool optimize)
    {
        optimizeObjectiveChosen_ = true;
        if (optimize != optimizeObjective_)
        {
            optimizeObjective_ = optimize;
            clear();
            setup_ = false;  // setup() checks the objective again
        }
    }

    void DIRT::setProblemDefinition(const ob::ProblemDefinitionPtr &pdef)
    {
        const bool changed = pdef != pdef_;
        ob::Planner::setProblemDefinition(pdef);
        if (changed && ((tree_ && !tree_->roots().empty()) || !team_.empty()))
            clear();
    }

    void DIRT::setHeuristic(HeuristicFn heuristic)
    {
        heuristic_ = std::move(heuristic);
        informedSampler_ = nullptr;  // it was made for the old heuristic
        clear();
    }

    void DIRT::setDominanceClass(DominanceClassFn dominanceClass)
    {
        dominanceClass_ = std::move(dominanceClass);
        clear();
    }

    void DIRT::setRegionMetric(RegionMetricFn metric)
    {
        regionMetric_ = std::move(metric);
        projection_ = nullptr;
        clear();
    }

    void DIRT::setPlanarRegionMetric(PlanarProjectionFn projection, double cellSize)
    {
        if (!projection || !(cellSize > 0 && std::isfinite(cellSize)))
            throw ompl::Exception(getName(), "planar region metric needs a projection and a finite cell size > 0");
        projection_ = std::move(projection);
        cellSize_ = cellSize;
        regionMetric_ = [p = projection_](const ob::State *a, const ob::State *b) {
            const auto pa = p(a), pb = p(b);
            return std::hypot(pa[0] - pb[0], pa[1] - pb[1]);
        };
        clear();
    }

    void DIRT::setManeuverSamplerAllocator(ManeuverSamplerAllocator allocator)
    {
        samplerAllocator_ = std::move(allocator);
        samplerName_ = "custom";
        clear();
    }

    void DIRT::registerManeuverSampler(const std::string &name, ManeuverSamplerAllocator allocator)
    {
        if (name.empty() || !allocator)
            throw ompl::Exception(getName(), "a registered maneuver sampler needs a name and an allocator");
        if (ManeuverSamplerRegistry::nameOf(name) != name)
            throw ompl::Exception(getName(), "maneuver sampler names are lower case: '" + name + "'");
        samplers_.add(name, "registered by the user", [allocator = std::move(allocator)] { return allocator; });
    }

    void DIRT::setManeuverSamplerRegistry(ManeuverSamplerRegistry registry)
    {
        samplers_ = std::move(registry);
        setManeuverSamplerName(ManeuverSamplerRegistry::randomSamplerName());
    }

    void DIRT::setManeuverSamplerName(const std::string &name)
    {
        ManeuverSamplerAllocator allocator;
        try
        {
            allocator = samplers_.allocator(name);
        }
        catch (const ompl::Exception &e)
        {
            throw ompl::Exception(getName(), e.what());
        }
        setManeuverSamplerAllocator(std::move(allocator));
        samplerName_ = name;
    }

    void DIRT::setup()
    {
        ob::Planner::setup();
        const auto refuse = [this](const std::string &why) {
            setup_ = false;  // a failed setup() leaves the planner not set up, so that a retry checks again
            throw ompl::Exception(getName(), why);
        };
        if (!(siC_->getPropagationStepSize() > 0.0))
            refuse("the propagation step size must be positive");
        if (siC_->getMinControlDuration() < 1 || siC_->getMinControlDuration() > siC_->getMaxControlDuration())
            refuse("the control duration range must satisfy 1 <= min <= max steps");
        if (!siC_->getStatePropagator())
            refuse("the space information has no state propagator");
        // An objective DIRT cannot optimise is an error when the user asked for it, and the default's fallback to
        // duration (with a warning) otherwise.
        if (optimizeObjective_ && optimizeObjectiveChosen_ && pdef_ && pdef_->hasOptimizationObjective())
            if (const std::string why = objectiveRefusal(*pdef_->getOptimizationObjective()); !why.empty())
                refuse(why);
        if (threads_ > 1 && observer_)
            refuse("a maneuver-set observer needs threads = 1 (it would be called from several threads)");
        if (!heuristic_)
            OMPL_INFORM("%s: no heuristic set; bounding with %s and ordering maneuvers by the goal distance",
                        getName().c_str(), optimizeObjective_ ? "the objective's cost-to-go" : "0");
        if (!regionMetric_)
            regionMetric_ = [si = si_.get()](const ob::State *a, const ob::State *b) { return si->distance(a, b); };
        usable_ = UsableStateCheck(si_);
        if (!tree_)
            clear();
    }

    void DIRT::resolveCost()
    {
        objective_.reset();
        costDescription_ = "duration";
        if (optimizeObjective_)
        {
            if (!pdef_->hasOptimizationObjective())
            {
                if (optimizeObjectiveChosen_)
                    OMPL_WARN("%s: optimize_objective is set but the problem has no objective; optimising duration",
                              getName().c_str());
            }
            else if (const std::string why = objectiveRefusal(*pdef_->getOptimizationObjective()); !why.empty())
            {
                if (optimizeObjectiveChosen_)
                    throw ompl::Exception(getName(), why);  // the objective was set after setup()
                OMPL_WARN("%s: %s; optimising duration instead", getName().c_str(), why.c_str());
            }
            else
            {
                objective_ = pdef_->getOptimizationObjective();
                costDescription_ = objective_->getDescription();
            }
        }
        guide_ = nullptr;  // the bound guides too
        if (heuristic_)
        {
            bound_ = heuristic_;
            return;
        }
        const ob::GoalPtr goal = pdef_->getGoal();
        const auto *region = dynamic_cast<const ob::GoalRegion *>(goal.get());
        // OMPL's cost-to-go heuristics (goalRegionCostToGo) assume a GoalRegion without checking; for other goals
        // the bound is 0.
        if (objective_ && region != nullptr)
            bound_ = [objective = objective_, goal](const ob::State *s) {
                return std::max(0.0, objective->costToGo(s, goal.get()).value());
            };
        else
            bound_ = [](const ob::State *) { return 0.0; };
        if (region != nullptr)
            guide_ = [region, goal](const ob::State *s) { return region->distanceGoal(s); };
    }

    bool DIRT::usesRegionIndex() const
    {
        return regionIndex_ && tree_->regions() != nullptr;
    }

    bool DIRT::usable(const ob::State *state) const
    {
        return usable_(state);
    }

    void DIRT::clear()
    {
        ob::Planner::clear();
        team_.clear();
        sharedBound_ = kInfinity;
        tree_.reset();
        tree_ = std::make_unique<dirt::Tree>(
            siC_, makeStateIndex<Node>(projection_,
                                       regionMetric_ ? regionMetric_ : [si = si_.get()](const ob::State *a,
                                                                                        const ob::State *b) {
                                           return si->distance(a, b);
                                       },
                                       cellSize_, si_->getStateSpace()));
        // A freed node is no longer a greedy-descent target.
        tree_->setFreeObserver([this](const Node *freed) {
            if (greedyNext_ == freed)
                greedyNext_ = nullptr;
        });
        scratch_ = tree_->pool().takeState();
        costScratch_ = tree_->pool().takeState();
        stateSampler_.reset();
        maneuverSampler_.reset();
        greedyNext_ = nullptr;
        bound_ = guide_ = nullptr;  // resolved again, against the problem as it is then, when the next tree starts
        objective_.reset();
        bestCost_ = kInfinity;
        progressBestCost_.store(kInfinity);
        progressIterations_.store(0);
        stats_ = DirtStatistics();
    }

    double DIRT::metric(const ob::State *a, const ob::State *b) const
    {
        return regionMetric_(a, b);
    }

    void DIRT::collectNeighbours(const ob::State *state, double radius)
    {
        neighbours_.clear();
        tree_->index().within(state, radius, neighbours_);
    }

    void DIRT::propagateCandidate(const ob::State *from, Candidate &candidate)
    {
        if (candidate.rollout != nullptr)
            readRollout(from, candidate);
        else if (objective_)
        {
            // The objective summed over the steps, on exactly the states SpaceInformation::propagate computes.
            const oc::StatePropagatorPtr &propagator = siC_->getStatePropagator();
            const double dt = siC_->getPropagationStepSize();
            // Every step is checked before the objective sees it (its motionCost may use the space's distance).
            ob::Cost cost = objective_->identityCost();
            propagator->propagate(from, candidate.control, dt, candidate.end);
            candidate.usable = usable(candidate.end);
            if (candidate.usable)
                cost = objective_->combineCosts(cost, objective_->motionCost(from, candidate.end));
            for (unsigned int i = 1; candidate.usable && i < candidate.steps; ++i)
            {
                if (endsInGoal(i, candidate.end))
                {
                    candidate.steps = i;  // the maneuver entered the goal after i steps: it ends there
                    break;
                }
                si_->copyState(costScratch_, candidate.end);
                propagator->propagate(costScratch_, candidate.control, dt, candidate.end);
                candidate.usable = usable(candidate.end);
                if (candidate.usable)
                    cost = objective_->combineCosts(cost, objective_->motionCost(costScratch_, candidate.end));
            }
            candidate.cost = cost.value();
        }
        else
        {
            if (goalTruncation_)
                propagateToGoal(from, candidate);
            else
                siC_->propagate(from, candidate.control, static_cast<int>(candidate.steps), candidate.end);
            // Nothing else sees an end state before it is known to be finite and within bounds: a space's distance
            // may assert on it (SO(2) does), a heuristic or goal test may not expect it.
            candidate.usable = usable(candidate.end);
            candidate.cost = candidate.steps * siC_->getPropagationStepSize();
        }
        candidate.usable = candidate.usable && std::isfinite(candidate.cost) && candidate.cost >= 0.0;
        if (!candidate.usable)
        {
            candidate.h = candidate.guide = kInfinity;
            return;
        }
        candidate.h = bound_(candidate.end);
        candidate.guide = guide_ ? guide_(candidate.end) : candidate.h;
        if (std::isnan(candidate.h) || std::isnan(candidate.guide))
        {
            // A NaN would break the best-first order; such a state is as unusable as an out-of-bounds one.
            candidate.usable = false;
            candidate.h = candidate.guide = kInfinity;
        }
    }

    int DIRT::dominanceClassOf(const ob::State *state) const
    {
        return dominanceClass_ ? dominanceClass_(state) : 0;
    }

    bool DIRT::endsInGoal(unsigned int step, const ob::State *state) const
    {
        // The caller knows `state` is usable.
        return goalTruncation_ && step >= siC_->getMinControlDuration() && pdef_->getGoal()->isSatisfied(state);
    }

    void DIRT::propagateToGoal(const ob::State *from, Candidate &candidate)
    {
        // SpaceInformation::propagate's sequence of states (in place after the first step), ending at the first
        // step in the goal: a maneuver that passes through a small goal counts as reaching it.
        const oc::StatePropagatorPtr &propagator = siC_->getStatePropagator();
        const double dt = siC_->getPropagationStepSize();
        unsigned int nextTest = 1;  // the first step that may be in the goal, as far as the reach time tells
        propagator->propagate(from, candidate.control, dt, candidate.end);
        for (unsigned int k = 1; k < candidate.steps; ++k)
        {
            if (endsAtStep(k, candidate.end, candidate.steps, nextTest))
            {
                candidate.steps = k;
                return;
            }
            propagator->propagate(candidate.end, candidate.control, dt, candidate.end);
        }
    }

    bool DIRT::endsAtStep(unsigned int step, const ob::State *state, unsigned int steps, unsigned int &nextTest) const
    {
        if (step < nextTest || !usable(state))
            return false;
        if (endsInGoal(step, state))
            return true;
        if (goalReachTime_)
            nextTest = step + 1 +
                       stepsOutOfReach(goalReachTime_(*pdef_->getGoal(), state), siC_->getPropagationStepSize(), steps);
        return false;
    }

    void DIRT::readRollout(const ob::State *from, Candidate &candidate)
    {
        // The states the paths above propagate, handed by the sampler: the same checks on the same states in the
        // same order, without a propagation (the objective's sum, or the duration, and the goal truncation).
        const ob::State *const *states = candidate.rollout;
        ob::Cost cost = objective_ ? objective_->identityCost() : ob::Cost(0.0);
        const ob::State *previous = from;
        const ob::State *last = states[0];
        candidate.usable = true;
        unsigned int nextTest = 1;  // without an objective, as in propagateToGoal()
        for (unsigned int k = 1; k <= candidate.steps; ++k)
        {
            last = states[k - 1];
            if (objective_)
            {
                candidate.usable = usable(last);
                if (!candidate.usable)
                    break;
                cost = objective_->combineCosts(cost, objective_->motionCost(previous, last));
            }
            // With an objective every step was found usable above and is tested, as in propagateCandidate().
            if (k < candidate.steps && goalTruncation_ &&
                (objective_ ? endsInGoal(k, last) : endsAtStep(k, last, candidate.steps, nextTest)))
            {
                candidate.steps = k;
                break;
            }
            previous = last;
        }
        si_->copyState(candidate.end, last);
        if (!objective_)
            candidate.usable = usable(candidate.end);
        candidate.cost = objective_ ? cost.value() : candidate.steps * siC_->getPropagationStepSize();
    }

    DIRT::Node *DIRT::selectNode()
    {
        if (greedyNext_ != nullptr)
        {
            Node *next = greedyNext_;
            greedyNext_ = nullptr;
            if (next->alive && !next->inactive)
                return next;
        }
        ob::State *target = tree_->pool().takeState();
        sampleTarget(target);
        Node *chosen = usesRegionIndex() ? selectByRegions(target) : selectByRadius(target);
        tree_->pool().give(target);
        return chosen;
    }

    DIRT::Node *DIRT::selectByRadius(const ob::State *target)
    {
        // The nearest node n* is the closest of the nodes within max_radius when there are any, so the index's
        // nearest query (which can scan far) is needed only when none is that close.
        collectNeighbours(target, tree_->maxRadius());
        Node *nearest = closestOf(neighbours_);
        if (nearest == nullptr)
            nearest = tree_->index().nearest(target);
        if (nearest == nullptr)
            return tree_->roots().front();  // nothing active (cannot happen after a child was added): expand a root
        if (hasCostBound() && stateCostSelection_ > 0.0 && !neighbours_.empty() &&
            rng_.uniform01() < stateCostSelection_)
            return nearestInStateAndCost(drawCostLevel(target));
        const auto outside = [](const auto &nd) { return nd.second > nd.first->radius; };
        neighbours_.erase(std::remove_if(neighbours_.begin(), neighbours_.end(), outside), neighbours_.end());
        if (neighbours_.empty())
        {
            collectNeighbours(nearest->state, tree_->maxRadius());
            neighbours_.erase(std::remove_if(neighbours_.begin(), neighbours_.end(), outside), neighbours_.end());
        }
        return neighbours_.empty() ? nearest : pickContaining();
    }

    DIRT::Node *DIRT::selectByRegions(const ob::State *target)
    {
        // selectByRadius()'s choice, with the same random draws, from the region index: the regions that contain
        // the target, the nearest node, and for a selection in state x cost space only the nodes that can beat n*.
        const PlanarStateIndex<Node> &planar = *tree_->planarIndex();
        Node *nearest = tree_->index().nearest(target);
        if (nearest == nullptr)
            return tree_->roots().front();
        const std::array<double, 2> p = planar.project(target);
        const double dx = nearest->px - p[0], dy = nearest->py - p[1], d2 = dx * dx + dy * dy;
        const double maxRadius = tree_->maxRadius();
        const bool nodesWithinMaxRadius = d2 <= maxRadius * maxRadius;
        if (nodesWithinMaxRadius)
        {
            // selectByRadius() takes the first of the nearest nodes in the index's order: the same among the few at
            // n*'s distance (with a margin for the rounding of a square root squared).
            collectNeighbours(target, RegionIndex<Node>::withMargin(std::sqrt(d2)));
            keepWithin(p[0], p[1], maxRadius);
            nearest = closestOf(neighbours_);
        }
        if (hasCostBound() && stateCostSelection_ > 0.0 && nodesWithinMaxRadius &&
            rng_.uniform01() < stateCostSelection_)
        {
            // Only a node with d <= d(n*) + max(0, g(n*) - level) can beat n*.
            const double level = drawCostLevel(target);
            const double beat = std::sqrt(d2) + std::max(0.0, nearest->g - level);
            collectNeighbours(target, std::min(maxRadius, RegionIndex<Node>::withMargin(beat)));
            return nearestInStateAndCost(level);
        }
        collectContaining(p[0], p[1]);
        if (neighbours_.empty())
            collectContaining(nearest->px, nearest->py);
        return neighbours_.empty() ? nearest : pickContaining();
    }

    void DIRT::collectContaining(double x, double y)
    {
        // The regions that contain (x, y), as selectByRadius() finds them among the nodes within max_radius.
        neighbours_.clear();
        tree_->regions()->forEachContaining(x, y, [this](Node *n, double d) { neighbours_.emplace_back(n, d); });
        tree_->planarIndex()->mergeInVisitOrder(neighbours_, 0);
        keepWithin(x, y, tree_->maxRadius());
    }

    void DIRT::keepWithin(double x, double y, double radius)
    {
        // Exactly the nodes a within(x, y, radius) query gives: the index compares squared distances, and near the
        // boundary the square root of one can round onto the radius either way.
        const double r2 = radius * radius;
        neighbours_.erase(std::remove_if(neighbours_.begin(), neighbours_.end(),
                                         [x, y, r2](const auto &nd) {
                                             const double dx = nd.first->px - x, dy = nd.first->py - y;
                                             return !(dx * dx + dy * dy <= r2);
                                         }),
                          neighbours_.end());
    }

    DIRT::Node *DIRT::pickContaining()
    {
        // Refinement: once a solution exists, sometimes take the node that reaches the target's neighbourhood
        // soonest (as SST's selection does); the uniform pick the rest of the time keeps every node selectable.
        if (hasCostBound() && cheapestSelection_ > 0.0 && rng_.uniform01() < cheapestSelection_)
        {
            Node *cheapest = neighbours_.front().first;
            for (const auto &[n, d] : neighbours_)
                if (n->g < cheapest->g)
                    cheapest = n;
            return cheapest;
        }
        return neighbours_[rng_.uniformInt(0, static_cast<int>(neighbours_.size()) - 1)].first;
    }

    double DIRT::drawCostLevel(const ob::State *target)
    {
        // AO-x's selection in state x cost space: a cost level drawn between the least cost-to-come of the target and
        // the most a path through it may cost.
        const double come = std::max(0.0, leastCostToCome(target));
        const double most = std::max(come, costBound() - std::max(0.0, bound_(target)));
        return std::isfinite(most) ? come + rng_.uniform01() * (most - come) : come;
    }

    DIRT::Node *DIRT::nearestInStateAndCost(double level) const
    {
        // The node of neighbours_ nearest to (target, level) in the metric d(x, x_n) + max(0, g(n) - level): a node
        // that reaches the target's neighbourhood too late counts as far away by the excess.
        Node *chosen = neighbours_.front().first;
        double best = kInfinity;
        for (const auto &[n, d] : neighbours_)
        {
            const double augmented = d + std::max(0.0, n->g - level);
            if (augmented < best)
            {
                best = augmented;
                chosen = n;
            }
        }
        return chosen;
    }

    void DIRT::setStateCostSelection(double probability)
    {
        if (!(probability >= 0.0 && probability <= 1.0))
            throw ompl::Exception(getName(), "state_cost_selection must be in [0, 1]");
        stateCostSelection_ = probability;
    }

    void DIRT::setCheapestSelection(double probability)
    {
        if (!(probability >= 0.0 && probability <= 1.0))
            throw ompl::Exception(getName(), "cheapest_selection must be in [0, 1]");
        cheapestSelection_ = probability;
    }

    bool DIRT::inInformedSet(const ob::State *state) const
    {
        if (!tree_ || !hasCostBound() || !bound_)
            return true;
        const double lower = leastCostToCome(state) + bound_(state);
        return !(lower > costBound());  // a NaN bound excludes nothing
    }

    double DIRT::leastCostToCome(const ob::State *state) const
    {
        if (!costToCome_)
            return 0.0;
        double least = kInfinity;
        for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i)
            least = std::min(least, costToCome_(state, pdef_->getStartState(i)));
        return std::isfinite(least) ? least : 0.0;
    }

    void DIRT::sampleTarget(ob::State *target)
    {
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        const double goalBias = getGoalBias();
        if (goal != nullptr && goalBias > 0 && goal->canSample() && rng_.uniform01() < goalBias)
        {
            {
                // The trees of a team share the goal, and OMPL's goals sample with an RNG of their own.
                std::unique_lock<std::mutex> lock;
                if (leader_ != nullptr)
                    lock = std::unique_lock<std::mutex>(leader_->teamMutex_);
                goal->sampleGoal(target);
            }
            if (usable(target))  // a goal may hold states outside the bounds (an unwrapped angle)
                return;
        }
        const bool informed = informedSampling_ && hasCostBound();
        const bool direct = informed && directInformedSampling_ && informedSampler_ && pdef_->getStartStateCount() == 1;
        for (unsigned int attempt = 0; attempt < informedSamplingAttempts(); ++attempt)
        {
            if (!direct || !informedSampler_(target, pdef_->getStartState(0), costBound(), *stateSampler_, rng_))
                stateSampler_->sampleUniform(target);
            if (!informed || inInformedSet(target))
                return;
            ++stats_.informedRejections;
        }
    }

    void DIRT::giveManeuverSet(Node *node)
    {
        node->blossomUsed = true;
        ++stats_.maneuverSets;
        setSlots_.resize(blossomNumber_);
        for (Maneuver &slot : setSlots_)
            slot = {tree_->pool().takeControl(), 0};
        const std::size_t count = maneuverSampler_->sampleManeuverSet(node->state, setSlots_);
        if (observer_)
        {
            const std::vector<Maneuver> given(setSlots_.begin(), setSlots_.begin() + static_cast<long>(count));
            observer_(node->state, given);
        }
        const std::size_t informed = maneuverSampler_->informedMembers(count);
        for (std::size_t i = 0; i < setSlots_.size(); ++i)
        {
            if (i >= count)
            {
                tree_->pool().give(setSlots_[i].control);
                continue;
            }
            Candidate c;
            c.control = setSlots_[i].control;
            c.steps = setSlots_[i].steps;
            c.rollout = setSlots_[i].rollout;
            c.end = tree_->pool().takeState();
            c.informed = i < informed;
            propagateCandidate(node->state, c);
            if (c.usable)
                node->pending.push_back(c);
            else
            {
                // Outside the bounds or not finite: never acceptable, so not kept pending.
                ++(c.informed ? stats_.informedEdges : stats_.randomEdges).collision;
                tree_->pool().give(c);
            }
        }
        // Best first last, so that pop_back() takes it; ties keep the sampler's order. Once a solution exists the
        // order can be f, the bound through the candidate, rather than the guide of its end state alone.
        if (fOrderedBlossoms_ && hasCostBound())
            std::stable_sort(node->pending.begin(), node->pending.end(), [](const Candidate &a, const Candidate &b) {
                return a.cost + a.h > b.cost + b.h;
            });
        else
            std::stable_sort(node->pending.begin(), node->pending.end(),
                             [](const Candidate &a, const Candidate &b) { return a.guide > b.guide; });
    }

    bool DIRT::expand(Node *node)
    {
        const bool newSet = !node->blossomUsed;
        if (newSet)
            giveManeuverSet(node);
        if (!node->pending.empty())
        {
            const bool accepted = tryPending(node);
            // The sampler's next set overwrites the roll-outs: the candidates left propagate when they are tried.
            // The node is still alive: a child was added to it, or the tree is unchanged.
            if (newSet)
                for (Candidate &c : node->pending)
                    c.rollout = nullptr;
            return accepted;
        }
        Candidate c;
        c.control = tree_->pool().takeControl();
        c.end = tree_->pool().takeState();
        Maneuver m{c.control, 0};
        maneuverSampler_->sampleRandom(m);
        c.steps = boundedSteps(node, m.steps);
        if (c.steps == 0)
        {
            ++stats_.randomEdges.branchAndBound;  // no maneuver from this node fits under the bound
            tree_->pool().give(c);
            return false;
        }
        propagateCandidate(node->state, c);
        if (tryCandidate(node, c))
            return true;
        tree_->pool().give(c);
        return false;
    }

    bool DIRT::tryPending(Node *node)
    {
        while (!node->pending.empty())
        {
            Candidate c = node->pending.back();
            node->pending.pop_back();
            if (tryCandidate(node, c))
                return true;
            tree_->pool().give(c);  // a rejected candidate leaves the tree unchanged: try the next one
        }
        return false;
    }

    bool DIRT::tryCandidate(Node *node, Candidate &candidate)
    {
        EdgeOutcomes &outcome = candidate.informed ? stats_.informedEdges : stats_.randomEdges;
        if (!candidate.usable)
        {
            ++outcome.collision;  // outside the bounds or not finite: invalid, like a collision
            return false;
        }
        // a. branch and bound, with the child's heuristic; a candidate over the bound may keep a prefix within it
        if (hasCostBound() && node->g + candidate.cost + candidate.h > costBound())
        {
            if (!boundedCandidates_ || !cutToBound(node, candidate))
            {
                ++outcome.branchAndBound;
                return false;
            }
            ++stats_.boundCutCandidates;
        }
        const double g = node->g + candidate.cost;
        const double f = g + candidate.h;
        // b. radius: shrunk by every neighbour of its dominance class that dominates the new node
        candidate.dominanceClass = dominanceClassOf(candidate.end);
        const double radius = dominatedRadius(node, candidate, f);
        // c. pruning: a dominating region swallows the new one. An edge that would improve the best solution
        // is exempt: its end state is in the goal, so no region can offer a better way to finish there.
        const bool improvesSolution =
            goalPruningExemption_ && g < bestCost_ && pdef_->getGoal()->isSatisfied(candidate.end);
        if (pruning_ && !improvesSolution)
            for (const auto &[n, d] : neighbours_)
                if (n->dominanceClass == candidate.dominanceClass && n->f() < f && radius + d < n->radius)
                {
                    ++outcome.pruned;
                    return false;
                }
        // d. validity of every propagation step
        if (validSteps(node, candidate) != candidate.steps)
        {
            ++outcome.collision;
            return false;
        }
        ++outcome.accepted;
        Node *child = addChild(node, candidate, radius);
        if (child->guide < node->guide)
            greedyNext_ = child;
        onGoalReached(child);
        return true;
    }

    unsigned int DIRT::validSteps(const Node *node, Candidate &candidate)
    {
        // Leaves the last valid state in candidate.end, as propagateWhileValid() does; a handed roll-out's states
        // are checked in the same order, and its end state is already there.
        if (candidate.rollout == nullptr)
            return propagateWhileValid(*siC_, node->state, candidate.control, candidate.steps, candidate.end,
                                       scratch_);
        unsigned int valid = 0;
        while (valid < candidate.steps && siC_->isValid(candidate.rollout[valid]))
            ++valid;
        if (valid < candidate.steps)
            si_->copyState(candidate.end, valid == 0 ? node->state : candidate.rollout[valid - 1]);
        return valid;
    }

    bool DIRT::cutToBound(const Node *node, Candidate &candidate)
    {
        // The maneuver again, step by step: the longest prefix whose every step keeps g + h within the bound. The
        // states are exactly those the validity check propagates again (propagateWhileValid's sequence).
        const unsigned int minSteps = siC_->getMinControlDuration();
        if (candidate.steps <= minSteps)
            return false;
        const oc::StatePropagatorPtr &propagator = siC_->getStatePropagator();
        const double dt = siC_->getPropagationStepSize();
        ob::Cost cost = objective_ ? objective_->identityCost() : ob::Cost(0.0);
        unsigned int kept = 0;
        double keptCost = 0.0, keptH = 0.0;
        const ob::State *previous = node->state;
        for (unsigned int k = 1; k < candidate.steps; ++k)
        {
            const ob::State *state = scratch_;
            if (candidate.rollout != nullptr)
                state = candidate.rollout[k - 1];
            else
                propagator->propagate(previous, candidate.control, dt, scratch_);
            if (!usable(state))
                break;
            if (objective_)
                cost = objective_->combineCosts(cost, objective_->motionCost(previous, state));
            const double edgeCost = objective_ ? cost.value() : k * dt;
            const double h = bound_(state);
            if (!(std::isfinite(edgeCost) && node->g + edgeCost + h <= costBound()))
                break;
            si_->copyState(candidate.end, state);
            previous = candidate.end;
            kept = k;
            keptCost = edgeCost;
            keptH = h;
        }
        if (kept < minSteps)
            return false;
        candidate.steps = kept;
        candidate.cost = keptCost;
        candidate.h = keptH;
        candidate.guide = guide_ ? guide_(candidate.end) : keptH;
        return !std::isnan(candidate.guide);
    }

    unsigned int DIRT::boundedSteps(const Node *node, unsigned int steps)
    {
        // With duration as the cost, an edge from `node` costs steps * dt and the bound is admissible (>= 0), so no
        // edge longer than c* - g(node) can lead to a better solution: redraw such a duration within the room left.
        if (!boundedCandidates_ || !hasCostBound() || objective_)
            return steps;
        const double dt = siC_->getPropagationStepSize();
        const unsigned int minSteps = siC_->getMinControlDuration();
        const double room = std::floor((costBound() - node->g) / dt + 1e-9);
        if (!(room >= minSteps))
            return 0;
        if (steps <= room)
            return steps;
        return minSteps +
               static_cast<unsigned int>(rng_.uniformInt(0, static_cast<int>(room) - static_cast<int>(minSteps)));
    }

    double DIRT::dominatedRadius(const Node *parent, const Candidate &candidate, double f)
    {
        // Leaves neighbours_ holding the active nodes within max(radius, max_radius) of the end state: every node
        // whose region could contain it (shrinkDominated and the pruning check use them).
        double radius = metric(candidate.end, parent->state);
        if (usesRegionIndex())
            return dominatedRadiusByRegions(candidate, f, radius);
        collectNeighbours(candidate.end, std::max(radius, tree_->maxRadius()));
        for (const auto &[n, d] : neighbours_)
            if (n->dominanceClass == candidate.dominanceClass && n->f() < f)
                radius = std::min(radius, d);
        return radius;
    }

    double DIRT::dominatedRadiusByRegions(const Candidate &candidate, double f, double radius)
    {
        // dominatedRadius()'s radius and, in neighbours_, in the same order, just the nodes of its neighbours that
        // the pruning check and addChild() act on. Only a dominating node nearer than the radius lowers it: the
        // nearest one, among the nodes the query within max(radius, max_radius) gives. Then the nodes within the
        // new radius (only they can be swallowed by the new region) and those whose regions contain the end state
        // (only they can swallow it, or be shrunk by it); a margin for the rounding of squared distances, and of
        // those exactly the ones that query gives.
        const PlanarStateIndex<Node> &planar = *tree_->planarIndex();
        const std::array<double, 2> p = planar.project(candidate.end);
        const double queried = std::max(radius, tree_->maxRadius()), queried2 = queried * queried;
        const int dominanceClass = candidate.dominanceClass;
        const auto dominating = planar.nearestWhere(
            p[0], p[1], RegionIndex<Node>::withMargin(radius), [dominanceClass, f, queried2](const Node *n, double d2) {
                return d2 <= queried2 && n->dominanceClass == dominanceClass && n->f() < f;
            });
        radius = std::min(radius, dominating.second);
        collectNeighbours(candidate.end, RegionIndex<Node>::withMargin(radius));
        const std::size_t ordered = neighbours_.size();
        tree_->regions()->forEachContaining(p[0], p[1], [this](Node *n, double d) { neighbours_.emplace_back(n, d); });
        planar.mergeInVisitOrder(neighbours_, ordered);
        keepWithin(p[0], p[1], queried);
        return radius;
    }

    DIRT::Node *DIRT::addChild(Node *parent, Candidate &candidate, double radius)
    {
        // neighbours_ holds the active nodes within max(radius, max_radius) of the child (dominatedRadius()).
        return tree_->addChild(parent, candidate, radius, neighbours_, pruning_);
    }

    void DIRT::onGoalReached(Node *node)
    {
        double distance = kInfinity;
        if (!pdef_->getGoal()->isSatisfied(node->state, &distance) || !(node->g < bestCost_))
            return;
        tree_->setBestPath(node);
        bestCost_ = node->g;
        progressBestCost_.store(bestCost_, std::memory_order_relaxed);

        const double now = stats_.planningTime + ompl::time::seconds(ompl::time::now() - solveStart_);
        stats_.recordSolution(stats_.iterations + 1, now, bestCost_);
        if (leader_ != nullptr)
            leader_->recordTeamSolution(stats_.iterations + 1, now, bestCost_);
        publishPath(node, false, 0.0);
        tree_->branchAndBound(costBound());
    }

    void DIRT::publishPath(Node *node, bool approximate, double goalDistance)
    {
        publishTreePath(*this, *siC_, node, node->g, objective_ ? objective_ : durationCost_, approximate,
                        goalDistance);
    }

    void DIRT::updateNodeCounts()
    {
        stats_.activeNodes = tree_->activeCount();
        stats_.inactiveNodes = tree_->aliveCount() - tree_->activeCount();
        stats_.freedNodes = tree_->freedCount();
    }

    ob::PlannerStatus DIRT::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        if (threads_ > 1)
            return solveWithTeam(ptc);
        solveStart_ = ompl::time::now();
        if (!beginSolve())
            return ob::PlannerStatus::INVALID_START;
        iterate(ptc, maxIterations_);
        stats_.planningTime += ompl::time::seconds(ompl::time::now() - solveStart_);
        return finishSolve();
    }

    bool DIRT::beginSolve()
    {
        if (tree_->roots().empty())
        {
            // Fresh random streams for a fresh tree: a run depends only on the global seed at its start.
            resolveCost();
            rng_ = ompl::RNG();
            stateSampler_ = si_->allocStateSampler();
            maneuverSampler_ = samplerAllocator_ ? samplerAllocator_(siC_) :
                                                   std::make_shared<RandomManeuverSampler>(siC_);
            if (!maneuverSampler_)
                throw ompl::Exception(getName(), "the maneuver sampler allocator returned null");
        }
        // Every start state (valid and within bounds: PlannerInputStates checks) is a root; later solve() calls
        // pick up starts added since.
        while (const ob::State *start = pis_.nextStart())
            startTree(start);
        if (tree_->roots().empty())
        {
            OMPL_ERROR("%s: there is no valid start state", getName().c_str());
            return false;
        }
        return true;
    }

    void DIRT::iterate(const ob::PlannerTerminationCondition &ptc, unsigned long long iterations)
    {
        unsigned long long iterationsThisCall = 0;
        while (!ptc && (iterations == 0 || iterationsThisCall < iterations))
        {
            if (tree_->bestGoal() != nullptr && objective_ && objective_->isSatisfied(ob::Cost(bestCost_)))
                break;
            if (tree_->bestGoal() != nullptr && refinementShare_ > 0.0 && rng_.uniform01() < refinementShare_)
                refineIncumbent();
            else
                expand(selectNode());
            ++stats_.iterations;
            if (stats_.iterations % kRadiusBoundRefreshPeriod == 0)
                tree_->refreshMaxRadius();
            ++iterationsThisCall;
            progressIterations_.store(stats_.iterations, std::memory_order_relaxed);
        }
    }

    ob::PlannerStatus DIRT::finishSolve()
    {
        updateNodeCounts();
        stats_.peakResidentMemory = std::max(stats_.peakResidentMemory, peakResidentMemoryMiB().value_or(0.0));

        if (tree_->bestGoal() != nullptr)
            return ob::PlannerStatus::EXACT_SOLUTION;
        // No exact solution: the node of the tree nearest to the goal, found once here rather than tracked
        // through every pruning step.
        Node *closest = nullptr;
        double closestDistance = kInfinity;
        for (Node &n : tree_->pool().nodes())
        {
            double d = kInfinity;
            if (n.alive && n.parent != nullptr)
            {
                pdef_->getGoal()->isSatisfied(n.state, &d);
                if (d < closestDistance)
                {
                    closestDistance = d;
                    closest = &n;
                }
            }
        }
        if (closest == nullptr)
            return ob::PlannerStatus::TIMEOUT;
        publishPath(closest, true, closestDistance);
        return ob::PlannerStatus::APPROXIMATE_SOLUTION;
    }

    void DIRT::startTree(const ob::State *start)
    {
        if (!usable(start))
        {
            OMPL_WARN("%s: skipping a start state with a non-finite value", getName().c_str());
            return;
        }
        ob::State *state = tree_->pool().takeState();
        si_->copyState(state, start);
        const double h = bound_(state);
        Node *root = tree_->addRoot(state, h, guide_ ? guide_(state) : h, dominanceClassOf(state));
        onGoalReached(root);
    }

    std::size_t DIRT::treeSize() const
    {
        std::size_t size = tree_ ? tree_->reachableSize() : 0;
        for (const auto &member : team_)
            size += member->treeSize();
        return size;
    }

    bool DIRT::bestPathIntact() const
    {
        return (!tree_ || tree_->bestPathIntact()) &&
               std::all_of(team_.begin(), team_.end(), [](const auto &member) { return member->bestPathIntact(); });
    }

    void DIRT::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        if (!team_.empty())
        {
            // Every tree of the team, and the team's statistics (mergeTeamStatistics() at the end of solve()).
            for (const auto &member : team_)
                if (member->tree_ && !member->tree_->roots().empty())
                    addTreeToPlannerData(data, *siC_, member->tree_->roots(), member->tree_->bestGoal(),
                                         [](const Node *n) { return n->inactive; });
            stats_.writeProperties(data.properties);
            return;
        }
        if (!tree_ || tree_->roots().empty())
            return;
        addTreeToPlannerData(data, *siC_, tree_->roots(), tree_->bestGoal(),
                             [](const Node *n) { return n->inactive; });

        DirtStatistics s = stats_;  // the tree's counts as they are now, also between solve() calls
        s.activeNodes = tree_->activeCount();
        s.inactiveNodes = tree_->aliveCount() - tree_->activeCount();
        s.freedNodes = tree_->freedCount();
        s.writeProperties(data.properties);
    }
}  // namespace ompl_dirt
