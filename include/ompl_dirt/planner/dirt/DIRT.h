#pragma once

#include "ompl_dirt/control/Heuristic.h"
#include "ompl_dirt/control/StateChecks.h"
#include "ompl_dirt/planner/dirt/DirtStatistics.h"
#include "ompl_dirt/datastructures/StateIndex.h"
#include "ompl_dirt/samplers/ManeuverSampler.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/Time.h>

#include <array>
#include <atomic>
#include <functional>
#include <limits>
#include <map>
#include <string>
#include <memory>
#include <mutex>
#include <vector>

namespace ompl_dirt
{
    namespace dirt
    {
        struct Node;
        struct Candidate;
        class Tree;
    }  // namespace dirt

    /// A class of states (an integer): DIRT's nodes dominate only nodes of their own class.
    using DominanceClassFn = std::function<int(const ompl::base::State *)>;

    /// Called for every node DIRT gives a maneuver set: its state, and the set (controls and steps).
    /// The pointers are valid during the call only.
    /// Admissible lower bound of the cost from `start` (one of the start states of the problem definition DIRT plans)
    /// to `state`. A problem's hook for informed sampling (DIRT::setCostToComeHeuristic).
    using CostToComeFn = std::function<double(const ompl::base::State *state, const ompl::base::State *start)>;

    /// Draws `state` uniformly from a set that holds every state whose cost-to-come from `start` (the only start
    /// state of the problem definition DIRT plans) plus heuristic is at most `costBound` (a superset of DIRT's
    /// informed set; DIRT still rejects the states outside the informed set), using `uniform` (a sampler of the
    /// whole space) and `rng` for the draws; false when it cannot, and DIRT then samples the whole space. A
    /// problem's direct informed sampling hook (DIRT::setInformedSampler).
    using InformedSamplerFn = std::function<bool(ompl::base::State *state, const ompl::base::State *start,
                                                 double costBound, ompl::base::StateSampler &uniform, ompl::RNG &rng)>;

    /// A lower bound of the propagation time (s) from `state` to any state that satisfies `goal`, whatever the controls
    /// and obstacles ignored (the treaded vehicle: the planar distance to its goal disc over the top planar speed);
    /// 0 where none is known. A problem's hook for goal truncation (DIRT::setGoalReachTime).
    using GoalReachTimeFn = std::function<double(const ompl::base::Goal &goal, const ompl::base::State *state)>;

    using ManeuverSetObserver = std::function<void(const ompl::base::State *, const std::vector<Maneuver> &)>;

    /**
       @anchor DIRT
       @par Short description
       DIRT (Dominance-Informed Region Tree) is an asymptotically optimal, heuristic-guided kinodynamic tree
       planner. Each node owns a dominance region whose radius shrinks as better nodes appear nearby;
       selection picks nodes whose regions contain a random sample, with a greedy descent whenever the last
       child improved the heuristic; each node propagates an informed maneuver set best-heuristic-first
       before falling back to random maneuvers (which keep it asymptotically optimal); branch and bound and
       region-containment pruning keep the tree small. Cost is control duration by default, or the problem's
       objective (optimize_objective).
       The maneuver set comes from a ManeuverSampler (random, curated or learned). A member the sampler hands with
       its roll-out (Maneuver::rollout: the screened learned samplers, the curated one) is not propagated again:
       DIRT reads its states for the goal truncation, the cost and the end state when the set is given, and for the
       validity check and a cut to the bound while that expansion lasts; a member tried in a later expansion is
       propagated, as an unhanded one is. The checks and their order are the same either way.
       @par External documentation
       Z. Littlefield, K. E. Bekris, Efficient and Asymptotically Optimal Kinodynamic Motion Planning via
       Dominance-Informed Regions, IROS 2018.
       A. Sivaramakrishnan, Z. Littlefield, K. E. Bekris, Towards Learning Efficient Maneuver Sets for
       Kinodynamic Motion Planning, 2019. See docs/dirt.md.
    */
    class DIRT : public ompl::base::Planner
    {
    public:
        explicit DIRT(const ompl::control::SpaceInformationPtr &si);
        ~DIRT() override;

        void setup() override;
        void clear() override;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        using ompl::base::Planner::solve;
        void getPlannerData(ompl::base::PlannerData &data) const override;
        /// A different problem definition starts a new tree (the same one keeps it, so solve() resumes).
        void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;

        /// Size B of a node's first (informed) maneuver set. >= 1.
        void setBlossomNumber(unsigned int b);
        unsigned int getBlossomNumber() const
        {
            return blossomNumber_;
        }
        /// Region-containment pruning and deactivation of dominated nodes.
        void setPruning(bool pruning)
        {
            pruning_ = pruning;
        }
        bool getPruning() const
        {
            return pruning_;
        }
        /// Exempt candidates that reach the goal with a better cost from region pruning (default true; false
        /// gives the published algorithm exactly). See docs/dirt.md.
        void setGoalPruningExemption(bool exempt)
        {
            goalPruningExemption_ = exempt;
        }
        bool getGoalPruningExemption() const
        {
            return goalPruningExemption_;
        }
        /// Probability of sampling the selection target in the goal (needs a GoalSampleableRegion).
        void setGoalBias(double bias);
        /// The bias in use: the one set, else the default: 0 with a heuristic (the paper), and
        /// uninformedGoalBias() without one, where sampling the goal is what brings the tree into a small goal.
        double getGoalBias() const
        {
            return goalBiasChosen_ ? goalBias_ : (heuristic_ ? 0.0 : uninformedGoalBias());
        }
        /// OMPL's control planners' goal bias (RRT, SST).
        static constexpr double uninformedGoalBias()
        {
            return 0.05;
        }
        /// Iterations per solve() call; 0 = no limit (the termination condition alone decides).
        void setMaxIterations(unsigned int n)
        {
            maxIterations_ = n;
        }
        unsigned int getMaxIterations() const
        {
            return maxIterations_;
        }
        /// Anytime: once a solution of cost c* exists, draw the selection target x_rand from the informed set
        /// {x : costToCome(x) + h(x) <= c*} (rejection sampling, at most informedSamplingAttempts() draws; the
        /// last draw is used when none falls inside). Every state of every path cheaper than c* lies in that set,
        /// and every node outside it is already removed by branch and bound, so the selection keeps its support
        /// over all nodes that can still improve the solution (asymptotic optimality is kept). See docs/dirt.md.
        void setInformedSampling(bool informed)
        {
            informedSampling_ = informed;
        }
        bool getInformedSampling() const
        {
            return informedSampling_;
        }
        /// Anytime: once a solution exists, the probability that a selection takes, among the nodes whose regions
        /// contain x_rand, the one with the least cost-to-come instead of a uniformly random one (SST's "best
        /// near" rule applied to DIRT's regions). In [0, 1]; default 0 (state_cost_selection took its place). Below
        /// 1, every node that a uniform pick could select keeps a positive probability, so asymptotic optimality is
        /// kept. See docs/dirt.md.
        void setCheapestSelection(double probability);
        double getCheapestSelection() const
        {
            return cheapestSelection_;
        }
        /// Anytime: once a solution exists, the share of iterations that refine the best path instead of expanding a
        /// selected node (incumbent refinement). Each such iteration changes one edge of the best path (shortens it,
        /// removes it, or replaces its maneuver by a random one no longer than it), re-propagates the rest of the
        /// path's maneuvers from there, ends the path at the first propagation step in the goal, and splices the
        /// result into the tree as ordinary nodes when it is valid and cheaper. In [0, 1]; 0 disables it. Below 1
        /// the tree keeps its share of iterations, so asymptotic optimality is kept. See docs/dirt.md.
        void setRefinementShare(double share);
        double getRefinementShare() const
        {
            return refinementShare_;
        }
        /// Anytime: once a solution of cost c* exists, a candidate whose end lies over the bound (g + c + h' > c*) is
        /// cut to its longest prefix whose every step stays within it (at least the minimum control duration)
        /// instead of being dropped, and the random tail draws no maneuver longer than c* - g(node). The cut
        /// candidate goes through the other checks as any other. See docs/dirt.md.
        void setBoundedCandidates(bool bounded)
        {
            boundedCandidates_ = bounded;
        }
        bool getBoundedCandidates() const
        {
            return boundedCandidates_;
        }
        /// Anytime: once a solution exists, a node's first maneuver set is tried in order of f = g + c + h' (the
        /// cheapest bound first) instead of the heuristic of the end states alone. See docs/dirt.md.
        void setFOrderedBlossoms(bool fOrdered)
        {
            fOrderedBlossoms_ = fOrdered;
        }
        bool getFOrderedBlossoms() const
        {
            return fOrderedBlossoms_;
        }
        /// A maneuver that enters the goal before its end ends there: the candidate is cut at its first propagation
        /// step (after the minimum control duration) that satisfies the goal. Without it only end states are tested,
        /// and a small goal is reached only by maneuvers that happen to stop inside it. See docs/dirt.md.
        void setGoalTruncation(bool truncate)
        {
            goalTruncation_ = truncate;
        }
        bool getGoalTruncation() const
        {
            return goalTruncation_;
        }
        /// With goal truncation, a maneuver's steps are tested against the goal only where `reachTime` (see
        /// GoalReachTimeFn) lets them be in it: after a tested step in state s, the steps less than reachTime(s)
        /// later are not. This saves the goal test and the usable-state check of most steps far from the goal;
        /// the candidates are the same. Empty (default): every step is tested. Does not clear the planner.
        void setGoalReachTime(GoalReachTimeFn reachTime)
        {
            goalReachTime_ = std::move(reachTime);
        }
        const GoalReachTimeFn &goalReachTime() const
        {
            return goalReachTime_;
        }
        /// Anytime: once a solution exists, the probability that a selection is made in state x cost space (AO-x):
        /// a cost level is drawn between the target's least cost-to-come and c* - h(target), and the node within
        /// max_radius of the target with the least d + max(0, g - level) is expanded (regions play no part in it).
        /// In [0, 1]; default 0.5. Below 1 the region selection keeps its share. Tried before cheapest_selection.
        void setStateCostSelection(double probability);
        double getStateCostSelection() const
        {
            return stateCostSelection_;
        }
        static constexpr unsigned int informedSamplingAttempts()
        {
            return 100;
        }
        /// Admissible lower bound of the cost from a start state to a state, for informed sampling (the treaded
        /// vehicle: planar distance from the start over the top speed); DIRT takes the least over the start states
        /// of the problem definition it plans (0 where that is not finite). Default: none, i.e. 0, so the informed
        /// set is {x : h(x) <= c*}. Does not clear the planner (it only shapes the selection target).
        void setCostToComeHeuristic(CostToComeFn costToCome)
        {
            costToCome_ = std::move(costToCome);
            informedSampler_ = nullptr;  // it was made for the old bounds
        }
        /// Direct informed sampling: once a solution exists, selection targets come from `sampler` (a superset of
        /// the informed set, see InformedSamplerFn), with rejection against the informed set as before, instead of
        /// rejection sampling of the whole space. Empty: rejection sampling only. Used only for a problem definition
        /// with one start state, and only with
        /// informed_sampling and direct_informed_sampling on. Set it after the heuristic and the cost-to-come
        /// heuristic: setting either drops it, since it depends on both. Does not clear the planner.
        void setInformedSampler(InformedSamplerFn sampler)
        {
            informedSampler_ = std::move(sampler);
        }
        /// Whether selection targets come from the informed sampler when one is set (default true).
        void setDirectInformedSampling(bool direct)
        {
            directInformedSampling_ = direct;
        }
        bool getDirectInformedSampling() const
        {
            return directInformedSampling_;
        }
        /// Whether `state` is in the current informed set (always true before the first solution).
        bool inInformedSet(const ompl::base::State *state) const;

        /// What DIRT minimises, as OMPL's optimising planners do: true (default) the problem definition's
        /// optimization objective when it has one, summed stepwise along each edge (objective->motionCost between
        /// consecutive propagation steps), and solve() returns once a solution meets the objective's cost threshold;
        /// control duration (the paper's cost) when it has none. false: control duration always. The objective must
        /// be additive and minimising: when it is not, setup() throws if true was set explicitly, and the default
        /// falls back to duration with a warning. Clears the planner. configureDirt() sets false for the treaded
        /// vehicle, whose objective is only a lower bound of the duration.
        void setOptimizeObjective(bool optimize);
        bool getOptimizeObjective() const
        {
            return optimizeObjective_;
        }

        /// The setters of the heuristic, the region metric and the maneuver sampler change what the tree means,
        /// so each of them clears the planner (the next solve() starts a new tree).

        /// Admissible estimate of the remaining cost (s of duration; objective units with optimize_objective): used
        /// for branch and bound and dominance, and to order maneuvers and pick greedy descents. When none is given,
        /// DIRT bounds with the objective's costToGo (optimize_objective) or 0, and orders by the goal's
        /// distanceGoal (a GoalRegion) — a guide that never enters a bound, so the guarantees stay. See docs/dirt.md.
        /// A state whose estimate is NaN is unusable and never enters the tree; +infinity orders a state last, and
        /// once a solution exists branch and bound removes it.
        void setHeuristic(HeuristicFn heuristic);
        /// Dominance only within a class of states (e.g. the direction the vehicle moves in, in sectors): a node's
        /// region is shrunk, and the node deactivated or a candidate pruned, only by nodes of the same class, so that
        /// a branch cannot shadow another that leaves the same place in another direction. Selection is unchanged.
        /// Fewer dominance relations keep asymptotic optimality. Empty (default): one class. Clears the planner.
        void setDominanceClass(DominanceClassFn dominanceClass);
        /// Region metric on states. Default: the state space distance, indexed by OMPL's GNAT.
        void setRegionMetric(RegionMetricFn metric);
        /// Region metric = Euclidean distance of a planar projection, indexed by a grid with cells of
        /// `cellSize` (faster than GNAT, removal is O(1)); throws ompl::Exception unless it is finite and > 0.
        void setPlanarRegionMetric(PlanarProjectionFn projection, double cellSize = 2.0);
        /// Where maneuver sets come from. Default: RandomManeuverSampler.
        void setManeuverSamplerAllocator(ManeuverSamplerAllocator allocator);
        /// Makes a sampler selectable by name through the "maneuver_sampler" parameter (e.g. from a benchmark's
        /// parameter sweep), in this planner only; `name` is lower case (ompl::Exception otherwise). "random" is
        /// always registered.
        void registerManeuverSampler(const std::string &name, ManeuverSamplerAllocator allocator);
        /// The samplers "maneuver_sampler" selects from (e.g. treadedSamplerRegistry()), in place of those
        /// registered before; every registry has "random", to which the selection goes back.
        void setManeuverSamplerRegistry(ManeuverSamplerRegistry registry);
        const ManeuverSamplerRegistry &maneuverSamplerRegistry() const
        {
            return samplers_;
        }
        /// Selects a registered sampler, making its allocator if it is the first use; throws ompl::Exception for
        /// an unknown name and what making it throws (e.g. a model file that does not load).
        void setManeuverSamplerName(const std::string &name);
        std::string getManeuverSamplerName() const
        {
            return samplerName_;
        }
        /// The allocator in use: the one set or selected by name; empty for the default random sampler.
        const ManeuverSamplerAllocator &maneuverSamplerAllocator() const
        {
            return samplerAllocator_;
        }
        /// How many trees grow at once, each in a thread of its own (default 1: one tree in the calling thread).
        /// With n > 1, solve() grows n independent trees (their own random streams, maneuver samplers and
        /// statistics) in rounds of kTeamRoundIterations iterations each; between rounds the trees share the best
        /// cost any of them has found, which every tree then uses for branch and bound, informed sampling and
        /// selection. Each tree publishes its solutions to the problem definition when it finds them.
        /// max_iterations is the budget of all trees together. Seeded runs with an iteration budget give the same
        /// trees for the same n (not the same as with another n); with goal_bias > 0 the goal's own sampler is
        /// shared, so only a goal that samples deterministically keeps that. The problem's goal, propagator and
        /// validity checker must be safe to use from several threads (OMPL's ParallelPlan asks the same); a
        /// maneuver-set observer is refused with n > 1. Clears the planner.
        void setThreads(unsigned int threads);
        unsigned int getThreads() const
        {
            return threads_;
        }
        /// With a planar region metric, find the regions that contain a point through an index over the regions
        /// (RegionIndex) instead of filtering every node within max_radius (default true). Both give the same
        /// nodes in the same order, so the same runs; the index visits far fewer nodes once the tree is large.
        void setRegionIndex(bool regionIndex)
        {
            regionIndex_ = regionIndex;
        }
        bool getRegionIndex() const
        {
            return regionIndex_;
        }
        /// Iterations each tree runs between two exchanges of the best cost when threads > 1.
        static constexpr unsigned int kTeamRoundIterations = 256;

        /// Observe every maneuver set given to a node (e.g. to record training data).
        void setManeuverSetObserver(ManeuverSetObserver observer)
        {
            observer_ = std::move(observer);
        }

        const DirtStatistics &statistics() const
        {
            return stats_;
        }
        /// The sampler of the current tree (allocated by the first solve() after clear()).
        const ManeuverSamplerPtr &maneuverSampler() const
        {
            return maneuverSampler_;
        }

        /// Structural facts for tests: nodes reachable from the root, and whether every node on the best
        /// path is still in the tree.
        std::size_t treeSize() const;
        bool bestPathIntact() const;

        /// Cost of the edges DIRT adds: "duration" or the objective's description; set when a tree starts.
        const std::string &costDescription() const
        {
            return costDescription_;
        }

    private:
        using Node = dirt::Node;
        using Candidate = dirt::Candidate;

        Node *selectNode();
        Node *selectByRadius(const ompl::base::State *target);
        Node *selectByRegions(const ompl::base::State *target);
        void collectContaining(double x, double y);
        void keepWithin(double x, double y, double radius);
        Node *pickContaining();
        double drawCostLevel(const ompl::base::State *target);
        Node *nearestInStateAndCost(double level) const;
        bool usesRegionIndex() const;
        void sampleTarget(ompl::base::State *target);
        void giveManeuverSet(Node *node);
        bool expand(Node *node);
        bool tryPending(Node *node);
        bool tryCandidate(Node *node, Candidate &candidate);
        bool cutToBound(const Node *node, Candidate &candidate);
        unsigned int boundedSteps(const Node *node, unsigned int steps);
        double dominatedRadius(const Node *parent, const Candidate &candidate, double f);
        double dominatedRadiusByRegions(const Candidate &candidate, double f, double radius);
        bool refineIncumbent();
        bool rollOutBestPath(std::size_t edge, unsigned int kind);
        void spliceRollout(Node *from);
        void dropRollout();
        Node *addChild(Node *parent, Candidate &candidate, double radius);
        void onGoalReached(Node *node);
        void publishPath(Node *node, bool approximate, double goalDistance);
        void collectNeighbours(const ompl::base::State *state, double radius);
        double metric(const ompl::base::State *a, const ompl::base::State *b) const;
        void propagateCandidate(const ompl::base::State *from, Candidate &candidate);
        void propagateToGoal(const ompl::base::State *from, Candidate &candidate);
        void readRollout(const ompl::base::State *from, Candidate &candidate);
        unsigned int validSteps(const Node *node, Candidate &candidate);
        bool endsInGoal(unsigned int step, const ompl::base::State *state) const;
        /// Goal truncation's test of step `step` of a maneuver of `steps` steps, in `state`, without an objective:
        /// true when the maneuver ends there. Steps before `nextTest` are not tested; a tested step moves
        /// `nextTest` past the steps the goal reach time proves out of the goal.
        bool endsAtStep(unsigned int step, const ompl::base::State *state, unsigned int steps,
                        unsigned int &nextTest) const;
        int dominanceClassOf(const ompl::base::State *state) const;
        bool usable(const ompl::base::State *state) const;
        /// The cost-to-come bound of `state`: the least over the problem definition's start states; 0 without one.
        double leastCostToCome(const ompl::base::State *state) const;
        bool beginSolve();
        void iterate(const ompl::base::PlannerTerminationCondition &ptc, unsigned long long iterations);
        ompl::base::PlannerStatus finishSolve();
        /// The best cost known to this tree: its own, or a smaller one another tree of its team found.
        double costBound() const
        {
            return bestCost_ < sharedBound_ ? bestCost_ : sharedBound_;
        }
        bool hasCostBound() const
        {
            return costBound() < std::numeric_limits<double>::infinity();
        }
        // Several trees (threads > 1, planner/dirt/DirtTeam.cpp).
        ompl::base::PlannerStatus solveWithTeam(const ompl::base::PlannerTerminationCondition &ptc);
        void runTeamRounds(const ompl::base::PlannerTerminationCondition &ptc);
        ompl::base::PlannerStatus finishTeam();
        std::unique_ptr<DIRT> makeTeamMember();
        void copySettingsTo(DIRT &member) const;
        void shareBound(double bound);
        void recordTeamSolution(unsigned long long ownIterations, double time, double cost);
        void mergeTeamStatistics();
        void startTree(const ompl::base::State *start);
        void resolveCost();
        void updateNodeCounts();

        const ompl::control::SpaceInformation *siC_;
        unsigned int blossomNumber_ = 5;
        bool pruning_ = true;
        bool goalPruningExemption_ = true;
        double goalBias_ = 0.0;
        bool goalBiasChosen_ = false;  ///< set by setGoalBias (else getGoalBias() gives the default)
        unsigned int maxIterations_ = 0;
        bool optimizeObjective_ = true;
        bool optimizeObjectiveChosen_ = false;  ///< set by setOptimizeObjective (else the default applies)
        bool informedSampling_ = true;
        double cheapestSelection_ = 0.0;
        double refinementShare_ = 0.0;
        double stateCostSelection_ = 0.5;
        bool boundedCandidates_ = false;
        bool fOrderedBlossoms_ = false;
        bool goalTruncation_ = true;
        GoalReachTimeFn goalReachTime_;  ///< the problem's lower bound of the time to the goal; empty: none
        bool directInformedSampling_ = true;
        InformedSamplerFn informedSampler_;  ///< the problem's direct informed sampling; empty: rejection only
        CostToComeFn costToCome_;  ///< admissible cost-to-come bound for informed sampling; empty: 0
        HeuristicFn heuristic_;  ///< the user's; empty: the defaults resolved when a tree starts
        HeuristicFn bound_;      ///< admissible: f-values, branch and bound, dominance
        HeuristicFn guide_;      ///< orders candidates and triggers the greedy descent; empty: bound_ does
        ompl::base::OptimizationObjectivePtr objective_;      ///< set when optimising the problem's objective
        ompl::base::OptimizationObjectivePtr durationCost_;   ///< the objective solutions are reported in (duration)
        std::string costDescription_ = "duration";
        UsableStateCheck usable_;  ///< finite and within bounds, resolved for the space in setup()
        RegionMetricFn regionMetric_;
        DominanceClassFn dominanceClass_;
        PlanarProjectionFn projection_;
        double cellSize_ = 2.0;
        ManeuverSamplerAllocator samplerAllocator_;
        ManeuverSamplerRegistry samplers_;
        std::string samplerName_ = ManeuverSamplerRegistry::randomSamplerName();
        ManeuverSamplerPtr maneuverSampler_;
        ManeuverSetObserver observer_;

        unsigned int threads_ = 1;
        bool regionIndex_ = true;
        std::vector<std::unique_ptr<DIRT>> team_;  ///< the trees when threads_ > 1 (this planner grows none)
        DIRT *leader_ = nullptr;                    ///< in a team member: the planner whose team it is in
        double sharedBound_;                        ///< the best cost of the team's other trees; +inf alone
        std::mutex teamMutex_;                      ///< the leader's: its solution record and the goal's sampler
        std::unique_ptr<dirt::Tree> tree_;  ///< nodes, pool, index, best path (planner/dirt/DirtTree.h)
        ompl::base::StateSamplerPtr stateSampler_;
        ompl::RNG rng_;

        ompl::base::State *scratch_ = nullptr;  ///< work state of the collision check (owned by tree_'s pool)
        ompl::base::State *costScratch_ = nullptr;  ///< work state of stepwise objective costs (owned by tree_'s pool)
        Node *greedyNext_ = nullptr;
        double bestCost_;
        ompl::time::point solveStart_;
        DirtStatistics stats_;
        /// Copies of the best cost and the iteration count for progress properties, which OMPL's benchmark reads
        /// from another thread while solve() runs.
        std::atomic<double> progressBestCost_{std::numeric_limits<double>::infinity()};
        std::atomic<unsigned long long> progressIterations_{0};
        std::vector<std::pair<Node *, double>> neighbours_;  ///< scratch: last neighbourhood query
        std::vector<Maneuver> setSlots_;                     ///< scratch: slots given to the sampler
        /// One edge of a refinement roll-out: its own control, steps, propagated end state and cost.
        struct RolloutEdge
        {
            ompl::control::Control *control;
            unsigned int steps;
            ompl::base::State *end;
            double cost;
        };
        std::vector<Node *> bestPath_;      ///< scratch: the best path's nodes, root first
        std::vector<RolloutEdge> rollout_;  ///< scratch: the edges of the current refinement roll-out
    };
}  // namespace ompl_dirt
