#include "ompl_dirt/planner/DIRT.h"

#include "DirtNodePool.h"
#include "Infinity.h"
#include "ompl_dirt/control/Propagation.h"
#include "ompl_dirt/control/StateChecks.h"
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
      : ob::Planner(si, "DIRT"), siC_(si.get()), bestCost_(kInfinity)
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
        declareParam<bool>("informed_sampling", this, &DIRT::setInformedSampling, &DIRT::getInformedSampling, "0,1");
        declareParam<double>("refinement_share", this, &DIRT::setRefinementShare, &DIRT::getRefinementShare,
                             "0.:.05:1.");
        declareParam<bool>("bounded_candidates", this, &DIRT::setBoundedCandidates, &DIRT::getBoundedCandidates,
                           "0,1");
        declareParam<bool>("goal_truncation", this, &DIRT::setGoalTruncation, &DIRT::getGoalTruncation, "0,1");
        declareParam<bool>("f_ordered_blossoms", this, &DIRT::setFOrderedBlossoms, &DIRT::getFOrderedBlossoms,
                           "0,1");
        declareParam<bool>("optimize_objective", this, &DIRT::setOptimizeObjective, &DIRT::getOptimizeObjective,
                           "0,1");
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
        if (changed && !roots_.empty())
            clear();
    }

    void DIRT::setHeuristic(HeuristicFn heuristic)
    {
        heuristic_ = std::move(heuristic);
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
        if (!heuristic_)
            OMPL_INFORM("%s: no heuristic set; bounding with %s and ordering maneuvers by the goal distance",
                        getName().c_str(), optimizeObjective_ ? "the objective's cost-to-go" : "0");
        if (!regionMetric_)
            regionMetric_ = [si = si_.get()](const ob::State *a, const ob::State *b) { return si->distance(a, b); };
        valueLocations_ = si_->getStateSpace()->getValueLocations();
        if (!storage_ || !index_)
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

    bool DIRT::usable(const ob::State *state) const
    {
        return finiteAndInBounds(*si_, valueLocations_, state);
    }

    void DIRT::clear()
    {
        ob::Planner::clear();
        index_.reset();
        storage_ = std::make_unique<Storage>(siC_);
        index_ = makeStateIndex<Node>(projection_,
                                      regionMetric_ ? regionMetric_ : [si = si_.get()](const ob::State *a,
                                                                                       const ob::State *b) {
                                          return si->distance(a, b);
                                      },
                                      cellSize_, si_->getStateSpace());
        scratch_ = storage_->takeState();
        costScratch_ = storage_->takeState();
        stateSampler_.reset();
        maneuverSampler_.reset();
        roots_.clear();
        greedyNext_ = bestGoalNode_ = nullptr;
        bound_ = guide_ = nullptr;  // resolved again, against the problem as it is then, when the next tree starts
        objective_.reset();
        bestCost_ = kInfinity;
        progressBestCost_.store(kInfinity);
        progressIterations_.store(0);
        maxRadius_ = 0.0;
        stats_ = DirtStatistics();
    }

    double DIRT::metric(const ob::State *a, const ob::State *b) const
    {
        return regionMetric_(a, b);
    }

    void DIRT::collectNeighbours(const ob::State *state, double radius)
    {
        neighbours_.clear();
        index_->within(state, radius, neighbours_);
    }

    void DIRT::propagateCandidate(const ob::State *from, Candidate &candidate)
    {
        if (objective_)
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
            for (unsigned int i = 1; candidate.usable && i < candidate.steps && !endsInGoal(i, candidate.end); ++i)
            {
                si_->copyState(costScratch_, candidate.end);
                propagator->propagate(costScratch_, candidate.control, dt, candidate.end);
                candidate.usable = usable(candidate.end);
                if (candidate.usable)
                    cost = objective_->combineCosts(cost, objective_->motionCost(costScratch_, candidate.end));
                if (candidate.usable && endsInGoal(i + 1, candidate.end))
                    candidate.steps = i + 1;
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
        propagator->propagate(from, candidate.control, dt, candidate.end);
        for (unsigned int k = 1; k < candidate.steps; ++k)
        {
            if (usable(candidate.end) && endsInGoal(k, candidate.end))
            {
                candidate.steps = k;
                return;
            }
            propagator->propagate(candidate.end, candidate.control, dt, candidate.end);
        }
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
        ob::State *target = storage_->takeState();
        sampleTarget(target);

        // The nearest node n* is the closest of the nodes within max_radius when there are any, so the index's
        // nearest query (which can scan far) is needed only when none is that close.
        collectNeighbours(target, maxRadius_);
        Node *nearest = closestOf(neighbours_);
        if (nearest == nullptr)
            nearest = index_->nearest(target);
        if (nearest == nullptr)
        {
            storage_->give(target);
            return roots_.front();  // nothing active (cannot happen after a child was added): expand a root
        }
        auto containing = std::remove_if(neighbours_.begin(), neighbours_.end(),
                                         [](const auto &nd) { return nd.second > nd.first->radius; });
        neighbours_.erase(containing, neighbours_.end());
        if (neighbours_.empty())
        {
            collectNeighbours(nearest->state, maxRadius_);
            containing = std::remove_if(neighbours_.begin(), neighbours_.end(),
                                        [](const auto &nd) { return nd.second > nd.first->radius; });
            neighbours_.erase(containing, neighbours_.end());
        }
        storage_->give(target);
        if (neighbours_.empty())
            return nearest;
        // Refinement: once a solution exists, sometimes take the node that reaches the target's neighbourhood
        // soonest (as SST's selection does); the uniform pick the rest of the time keeps every node selectable.
        if (bestGoalNode_ != nullptr && cheapestSelection_ > 0.0 && rng_.uniform01() < cheapestSelection_)
        {
            Node *cheapest = neighbours_.front().first;
            for (const auto &[n, d] : neighbours_)
                if (n->g < cheapest->g)
                    cheapest = n;
            return cheapest;
        }
        return neighbours_[rng_.uniformInt(0, static_cast<int>(neighbours_.size()) - 1)].first;
    }

    void DIRT::setCheapestSelection(double probability)
    {
        if (!(probability >= 0.0 && probability <= 1.0))
            throw ompl::Exception(getName(), "cheapest_selection must be in [0, 1]");
        cheapestSelection_ = probability;
    }

    bool DIRT::inInformedSet(const ob::State *state) const
    {
        if (bestGoalNode_ == nullptr || !bound_)
            return true;
        const double come = costToCome_ ? costToCome_(state) : 0.0;
        const double lower = come + bound_(state);
        return !(lower > bestCost_);  // a NaN bound excludes nothing
    }

    void DIRT::sampleTarget(ob::State *target)
    {
        auto *goal = dynamic_cast<ob::GoalSampleableRegion *>(pdef_->getGoal().get());
        const double goalBias = getGoalBias();
        if (goal != nullptr && goalBias > 0 && goal->canSample() && rng_.uniform01() < goalBias)
        {
            goal->sampleGoal(target);
            if (usable(target))  // a goal may hold states outside the bounds (an unwrapped angle)
                return;
        }
        const bool informed = informedSampling_ && bestGoalNode_ != nullptr;
        for (unsigned int attempt = 0; attempt < informedSamplingAttempts(); ++attempt)
        {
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
            slot = {storage_->takeControl(), 0};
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
                storage_->give(setSlots_[i].control);
                continue;
            }
            Candidate c;
            c.control = setSlots_[i].control;
            c.steps = setSlots_[i].steps;
            c.end = storage_->takeState();
            c.informed = i < informed;
            propagateCandidate(node->state, c);
            if (c.usable)
                node->pending.push_back(c);
            else
            {
                // Outside the bounds or not finite: never acceptable, so not kept pending.
                ++(c.informed ? stats_.informedEdges : stats_.randomEdges).collision;
                storage_->give(c);
            }
        }
        // Best first last, so that pop_back() takes it; ties keep the sampler's order. Once a solution exists the
        // order can be f, the bound through the candidate, rather than the guide of its end state alone.
        if (fOrderedBlossoms_ && bestGoalNode_ != nullptr)
            std::stable_sort(node->pending.begin(), node->pending.end(), [](const Candidate &a, const Candidate &b) {
                return a.cost + a.h > b.cost + b.h;
            });
        else
            std::stable_sort(node->pending.begin(), node->pending.end(),
                             [](const Candidate &a, const Candidate &b) { return a.guide > b.guide; });
    }

    bool DIRT::expand(Node *node)
    {
        if (!node->blossomUsed)
            giveManeuverSet(node);
        if (!node->pending.empty())
        {
            while (!node->pending.empty())
            {
                Candidate c = node->pending.back();
                node->pending.pop_back();
                if (tryCandidate(node, c))
                    return true;
                storage_->give(c);  // a rejected candidate leaves the tree unchanged: try the next one
            }
            return false;
        }
        Candidate c;
        c.control = storage_->takeControl();
        c.end = storage_->takeState();
        Maneuver m{c.control, 0};
        maneuverSampler_->sampleRandom(m);
        c.steps = boundedSteps(node, m.steps);
        if (c.steps == 0)
        {
            ++stats_.randomEdges.branchAndBound;  // no maneuver from this node fits under the bound
            storage_->give(c);
            return false;
        }
        propagateCandidate(node->state, c);
        if (tryCandidate(node, c))
            return true;
        storage_->give(c);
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
        if (bestGoalNode_ != nullptr && node->g + candidate.cost + candidate.h > bestCost_)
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
        // b. radius: shrunk by every neighbour that dominates the new node
        const double radius = dominatedRadius(node, candidate, f);
        // c. pruning: a dominating region swallows the new one. An edge that would improve the best solution
        // is exempt: its end state is in the goal, so no region can offer a better way to finish there.
        const bool improvesSolution =
            goalPruningExemption_ && g < bestCost_ && pdef_->getGoal()->isSatisfied(candidate.end);
        if (pruning_ && !improvesSolution)
            for (const auto &[n, d] : neighbours_)
                if (n->f() < f && radius + d < n->radius)
                {
                    ++outcome.pruned;
                    return false;
                }
        // d. validity of every propagation step
        const unsigned int validSteps = propagateWhileValid(*siC_, node->state, candidate.control, candidate.steps,
                                                            candidate.end, scratch_);
        if (validSteps != candidate.steps)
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
            propagator->propagate(previous, candidate.control, dt, scratch_);
            if (!usable(scratch_))
                break;
            if (objective_)
                cost = objective_->combineCosts(cost, objective_->motionCost(previous, scratch_));
            const double edgeCost = objective_ ? cost.value() : k * dt;
            const double h = bound_(scratch_);
            if (!(std::isfinite(edgeCost) && node->g + edgeCost + h <= bestCost_))
                break;
            si_->copyState(candidate.end, scratch_);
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
        if (!boundedCandidates_ || bestGoalNode_ == nullptr || objective_)
            return steps;
        const double dt = siC_->getPropagationStepSize();
        const unsigned int minSteps = siC_->getMinControlDuration();
        const double room = std::floor((bestCost_ - node->g) / dt + 1e-9);
        if (!(room >= minSteps))
            return 0;
        if (steps <= room)
            return steps;
        return minSteps + static_cast<unsigned int>(rng_.uniformInt(0, static_cast<int>(room) - static_cast<int>(minSteps)));
    }

    double DIRT::dominatedRadius(const Node *parent, const Candidate &candidate, double f)
    {
        // Leaves neighbours_ holding the active nodes within max(radius, max_radius) of the end state: every node
        // whose region could contain it (shrinkDominated and the pruning check use them).
        double radius = metric(candidate.end, parent->state);
        collectNeighbours(candidate.end, std::max(radius, maxRadius_));
        for (const auto &[n, d] : neighbours_)
            if (n->f() < f)
                radius = std::min(radius, d);
        return radius;
    }

    DIRT::Node *DIRT::addChild(Node *parent, Candidate &candidate, double radius)
    {
        Node *child = storage_->takeNode();
        child->state = candidate.end;
        child->control = candidate.control;
        candidate.end = nullptr;
        candidate.control = nullptr;
        child->steps = candidate.steps;
        child->g = parent->g + candidate.cost;
        child->h = candidate.h;
        child->guide = candidate.guide;
        child->radius = radius;
        child->parent = parent;
        child->informedEdge = candidate.informed;
        parent->children.push_back(child);
        maxRadius_ = std::max(maxRadius_, radius);
        shrinkDominated(child);
        index_->add(child);
        return child;
    }

    void DIRT::refreshMaxRadius()
    {
        // Every query that uses max_radius looks for regions that could contain a point, so the largest radius of
        // the active nodes answers the same as the largest ever assigned; regions only shrink, and a new node
        // raises the bound in addChild(), so between two refreshes it stays an upper bound. Smaller queries,
        // same answers.
        double largest = 0.0;
        for (const Node &n : storage_->nodes)
            if (n.alive && !n.inactive)
                largest = std::max(largest, n.radius);
        maxRadius_ = largest;
    }

    void DIRT::shrinkDominated(Node *child)
    {
        // neighbours_ holds the active nodes within max(radius, max_radius) of the child: every node whose
        // region could contain the child.
        const double f = child->f();
        for (const auto &[n, d] : neighbours_)
        {
            if (!n->alive || n->inactive || !(f < n->f()))
                continue;
            n->radius = std::min(n->radius, d);
            if (pruning_ && n->radius + d < child->radius)
                deactivate(n);
        }
    }

    void DIRT::deactivate(Node *node)
    {
        node->inactive = true;
        index_->remove(node);
        freeUpwards(node);
    }

    void DIRT::freeUpwards(Node *node)
    {
        while (node != nullptr && node->parent != nullptr && node->inactive && node->children.empty() &&
               !node->onBestPath)
        {
            Node *parent = node->parent;
            auto &siblings = parent->children;
            siblings.erase(std::find(siblings.begin(), siblings.end(), node));
            if (greedyNext_ == node)
                greedyNext_ = nullptr;
            storage_->release(node);
            ++stats_.freedNodes;
            node = parent;
        }
    }

    void DIRT::freeSubtree(Node *top)
    {
        std::vector<Node *> stack{top};
        while (!stack.empty())
        {
            Node *n = stack.back();
            stack.pop_back();
            stack.insert(stack.end(), n->children.begin(), n->children.end());
            if (!n->inactive)
                index_->remove(n);
            if (greedyNext_ == n)
                greedyNext_ = nullptr;
            storage_->release(n);
            ++stats_.freedNodes;
        }
    }

    void DIRT::onGoalReached(Node *node)
    {
        double distance = kInfinity;
        if (!pdef_->getGoal()->isSatisfied(node->state, &distance) || !(node->g < bestCost_))
            return;

        Node *previous = bestGoalNode_;
        for (Node *n = previous; n != nullptr; n = n->parent)
            n->onBestPath = false;
        for (Node *n = node; n != nullptr; n = n->parent)
            n->onBestPath = true;
        bestGoalNode_ = node;
        bestCost_ = node->g;
        progressBestCost_.store(bestCost_, std::memory_order_relaxed);
        if (previous != nullptr)
            freeUpwards(previous);

        const double now = stats_.planningTime + ompl::time::seconds(ompl::time::now() - solveStart_);
        stats_.recordSolution(stats_.iterations + 1, now, bestCost_);
        publishPath(node, false, 0.0);
        branchAndBound();
    }

    void DIRT::branchAndBound()
    {
        std::vector<Node *> overBound;
        for (Node &n : storage_->nodes)
            if (n.alive && !n.onBestPath && n.f() > bestCost_ && (n.parent == nullptr || n.parent->f() <= bestCost_ ||
                                                                  n.parent->onBestPath))
                overBound.push_back(&n);
        for (Node *n : overBound)
        {
            Node *parent = n->parent;
            if (parent == nullptr)
            {
                // A root is never removed, but one over the bound (another root holds the best path) can lead to
                // nothing better: its subtree goes and it stops being selectable.
                for (Node *child : n->children)
                    freeSubtree(child);
                n->children.clear();
                if (!n->inactive)
                {
                    n->inactive = true;
                    index_->remove(n);
                }
                continue;
            }
            auto &siblings = parent->children;
            siblings.erase(std::find(siblings.begin(), siblings.end(), n));
            freeSubtree(n);
            freeUpwards(parent);
        }
    }

    void DIRT::publishPath(Node *node, bool approximate, double goalDistance)
    {
        publishTreePath(*this, *siC_, node, node->g, objective_ ? objective_ : durationCost_, approximate,
                        goalDistance);
    }

    void DIRT::updateNodeCounts()
    {
        stats_.activeNodes = index_->size();
        stats_.inactiveNodes = storage_->alive - index_->size();
    }

    ob::PlannerStatus DIRT::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        solveStart_ = ompl::time::now();
        if (roots_.empty())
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
        if (roots_.empty())
        {
            OMPL_ERROR("%s: there is no valid start state", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }

        unsigned long long iterationsThisCall = 0;
        while (!ptc && (maxIterations_ == 0 || iterationsThisCall < maxIterations_))
        {
            if (bestGoalNode_ != nullptr && objective_ && objective_->isSatisfied(ob::Cost(bestCost_)))
                break;
            if (bestGoalNode_ != nullptr && refinementShare_ > 0.0 && rng_.uniform01() < refinementShare_)
                refineIncumbent();
            else
                expand(selectNode());
            ++stats_.iterations;
            if (stats_.iterations % kRadiusBoundRefreshPeriod == 0)
                refreshMaxRadius();
            ++iterationsThisCall;
            progressIterations_.store(stats_.iterations, std::memory_order_relaxed);
        }
        stats_.planningTime += ompl::time::seconds(ompl::time::now() - solveStart_);
        updateNodeCounts();
        stats_.peakResidentMemory = std::max(stats_.peakResidentMemory, peakResidentMemoryMiB().value_or(0.0));

        if (bestGoalNode_ != nullptr)
            return ob::PlannerStatus::EXACT_SOLUTION;
        // No exact solution: the node of the tree nearest to the goal, found once here rather than tracked
        // through every pruning step.
        Node *closest = nullptr;
        double closestDistance = kInfinity;
        for (Node &n : storage_->nodes)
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
        Node *root = storage_->takeNode();
        root->state = storage_->takeState();
        si_->copyState(root->state, start);
        root->h = bound_(root->state);
        root->guide = guide_ ? guide_(root->state) : root->h;
        roots_.push_back(root);
        index_->add(root);
        onGoalReached(root);
    }

    std::size_t DIRT::treeSize() const
    {
        std::size_t count = 0;
        std::vector<const Node *> stack(roots_.begin(), roots_.end());
        while (!stack.empty())
        {
            const Node *n = stack.back();
            stack.pop_back();
            ++count;
            stack.insert(stack.end(), n->children.begin(), n->children.end());
        }
        return count;
    }

    bool DIRT::bestPathIntact() const
    {
        if (bestGoalNode_ == nullptr)
            return true;
        for (const Node *n = bestGoalNode_; n != nullptr; n = n->parent)
            if (!n->alive || !n->onBestPath ||
                (n->parent == nullptr && std::find(roots_.begin(), roots_.end(), n) == roots_.end()))
                return false;
        return true;
    }

    void DIRT::getPlannerData(ob::PlannerData &data) const
    {
        ob::Planner::getPlannerData(data);
        if (roots_.empty())
            return;
        addTreeToPlannerData(data, *siC_, roots_, bestGoalNode_, [](const Node *n) { return n->inactive; });

        const DirtStatistics &s = stats_;
        s.writeProperties(data.properties);
        const auto put = [&data](const RunProperty &property, const auto &value) {
            setProperty(data.properties, property, value);
        };
        put(properties::kActiveNodes, index_->size());
        put(properties::kInactiveNodes, storage_->alive - index_->size());
        put(properties::kFreedNodes, s.freedNodes);
        put(properties::kManeuverSets, s.maneuverSets);
        put(properties::kInformedRejections, s.informedRejections);
        put(properties::kRefinementMoves, s.refinementMoves);
        put(properties::kRefinementImprovements, s.refinementImprovements);
        put(properties::kRefinementEdges, s.refinementEdges);
        put(properties::kBoundCutCandidates, s.boundCutCandidates);
        if (s.peakResidentMemory > 0.0)
            put(properties::kPeakResidentMemory, s.peakResidentMemory);
        for (const auto &[names, e] : {std::pair{&properties::kInformedEdges, s.informedEdges},
                                       std::pair{&properties::kRandomEdges, s.randomEdges}})
        {
            put(names->accepted, e.accepted);
            put(names->collision, e.collision);
            put(names->pruned, e.pruned);
            put(names->branchAndBound, e.branchAndBound);
        }
    }
}  // namespace ompl_dirt
