#pragma once

#include "ompl_dirt/control/StateChecks.h"

#include <ompl/base/Planner.h>
#include <ompl/base/StateSampler.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <deque>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "ompl_dirt/planner/SolutionStatistics.h"
#include "ompl_dirt/datastructures/StateIndex.h"

namespace ompl_dirt
{
    /// Per-run statistics of DurationSST, cumulative since the last clear(). Times are seconds inside solve();
    /// costs are solution durations (s).
    struct DurationSstStatistics : SolutionStatistics
    {
        std::size_t activeNodes = 0;  ///< selectable nodes (each a witness's representative)
        std::size_t inactiveNodes =
            0;  ///< replaced by a better node, kept because they have children or are on the best path
        unsigned long long freedNodes = 0;  ///< replaced or bounded nodes given back to the pool
        std::size_t witnesses = 0;
        unsigned long long branchAndBoundRejected = 0;  ///< extensions no cheaper than the best solution
        unsigned long long dominatedRejected = 0;       ///< extensions no cheaper than their witness's node
        unsigned long long collisionRejected = 0;       ///< extensions with an invalid step

        /// SolutionStatistics' properties plus the node and witness counts and the three rejection counts
        /// (properties::kActiveNodes ... kCollisionRejected in RunProperties.h).
        void writeProperties(std::map<std::string, std::string> &properties) const;
    };

    /**
       @anchor DurationSST
       @par Short description
       Stable Sparse RRT that minimises the duration of the controls, as its authors' research implementation does,
       for control problems whose cost is time. Each iteration samples a state, selects the cheapest active node
       within the selection radius of it (the nearest node if none), applies a uniformly random control for a
       uniformly random number of steps, and keeps the new node only if it is cheaper than the node representing the
       witness nearest to its end (a new witness when none is within the pruning radius) and every step is valid.
       The replaced node is deactivated; inactive leaves are freed, walking up the tree. When a solution improves,
       every node at least as expensive is freed (branch and bound, no heuristic).

       Differences from OMPL 1.5.2's control SST (`sst-ompl` in the benchmark): the cost is the exact control
       duration of each edge (OMPL's SST can only call the objective's motionCost between two states, a lower bound
       here); the radii apply to a metric of the planner's own (a planar projection, e.g. (x, y), or any metric;
       default: the state space's distance); replaced nodes really are deactivated and freed (1.5.2 tests its
       inactive flag before ever setting it); an edge is collision-checked only after it passes the witness test;
       nodes come from a recycling pool; the progress property properties::kBestCost reports the best duration.

       Parameters (declareParam): selection_radius (default 1.1), pruning_radius (0.3), goal_bias (0), the research
       implementation's values for the treaded vehicle with the planar metric.

       One instance per thread; not copyable (a planner).
       @par External documentation
       Y. Li, Z. Littlefield, K. E. Bekris, Asymptotically optimal sampling-based kinodynamic planning,
       IJRR 35(5), 2016.
    */
    class DurationSST : public ompl::base::Planner
    {
    public:
        explicit DurationSST(const ompl::control::SpaceInformationPtr &si);
        ~DurationSST() override;

        void setup() override;
        void clear() override;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        using ompl::base::Planner::solve;
        /// The tree (inactive nodes tagged 1), controls and durations on the edges, and the statistics as properties.
        void getPlannerData(ompl::base::PlannerData &data) const override;
        /// A different problem definition starts a new tree (the same one keeps it, so solve() resumes).
        void setProblemDefinition(const ompl::base::ProblemDefinitionPtr &pdef) override;

        /// Radius (in the selection metric) around a sample in which the cheapest active node is selected. >= 0.
        void setSelectionRadius(double radius);
        double getSelectionRadius() const
        {
            return selectionRadius_;
        }
        /// Radius of a witness's neighbourhood: one representative node per neighbourhood. > 0.
        void setPruningRadius(double radius);
        double getPruningRadius() const
        {
            return pruningRadius_;
        }
        /// Probability of sampling the selection target in the goal (needs a GoalSampleableRegion). In [0, 1].
        void setGoalBias(double bias);
        double getGoalBias() const
        {
            return goalBias_;
        }
        /// Measure both radii as the Euclidean distance of this projection (e.g. a vehicle's (x, y)); clears.
        void setPlanarProjection(PlanarProjectionFn projection);
        /// Measure both radii in this metric instead of the state space's distance; clears.
        void setMetric(RegionMetricFn metric);

        const DurationSstStatistics &statistics() const
        {
            return stats_;
        }

    private:
        struct Node;
        struct Witness;
        struct Storage;

        void startTree(const ompl::base::State *start);
        Node *select(const ompl::base::State *target);
        /// One random extension of a selected node; true when it added a node.
        bool extend(Node *node);
        /// The nearest witness within the pruning radius; nullptr when none.
        Witness *closestWitness(const ompl::base::State *state);
        Witness *addWitness(const ompl::base::State *state);
        void replace(Node *old);
        void freeUpwards(Node *node);
        void release(Node *node);
        void onGoalReached(Node *node);
        void branchAndBound();
        void publishPath(const Node *node, bool approximate, double goalDistance);
        bool usable(const ompl::base::State *state) const;
        /// Fills the node and witness counts of `statistics` from the tree as it is now.
        void countNodes(DurationSstStatistics &statistics) const;

        const ompl::control::SpaceInformation *siC_;
        double selectionRadius_ = 1.1;
        double pruningRadius_ = 0.3;
        double goalBias_ = 0.0;
        PlanarProjectionFn projection_;
        RegionMetricFn metric_;

        std::unique_ptr<Storage> storage_;
        std::unique_ptr<StateIndex<Node>> active_;  ///< selectable nodes
        std::unique_ptr<StateIndex<Witness>> witnessIndex_;
        ompl::base::StateSamplerPtr stateSampler_;
        ompl::control::ControlSamplerPtr controlSampler_;
        ompl::base::OptimizationObjectivePtr durationCost_;
        UsableStateCheck usable_;  ///< finite and within bounds, resolved for the space in setup()
        ompl::RNG rng_;

        std::vector<Node *> roots_;
        std::vector<std::pair<Node *, double>> near_;  ///< scratch: a selection query
        std::vector<std::pair<Witness *, double>> nearWitnesses_;
        Node *bestGoalNode_ = nullptr;
        Node *closestNode_ = nullptr;  ///< nearest to the goal, for an approximate solution
        double closestDistance_ = std::numeric_limits<double>::infinity();
        double bestCost_ = std::numeric_limits<double>::infinity();
        ompl::time::point solveStart_;
        DurationSstStatistics stats_;
        std::atomic<double> progressBestCost_{std::numeric_limits<double>::infinity()};
    };
}  // namespace ompl_dirt
