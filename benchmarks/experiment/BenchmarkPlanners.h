#pragma once

// The planners of an ompl_dirt_benchmark experiment, built from the library's planner table (PlannerTable.h): DIRT in
// each configuration and with each sampler asked for, and the wall-time-budgeted SST, SST-OMPL and RRT, each inside a
// BudgetedPlanner that counts its loop iterations and keeps its budget exactly.

#include "experiment/BenchmarkOptions.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/session/PlannerTable.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include <functional>
#include <set>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    namespace ob = ompl::base;

    /// A planner as the benchmark runs it, an adapter around a planner of the table: it has the planner's name,
    /// parameters, progress properties, planner data and problem, and its solve() stops at the wall-time budget on
    /// every loop iteration (ompl::tools::Benchmark's own time limit is polled by a thread only every 0.1 s, which
    /// would hand a planner up to 0.1 s more than DIRT's mean time). OMPL's RRT and SST evaluate the termination
    /// condition once per loop iteration, so it also counts their iterations.
    class BudgetedPlanner : public ob::Planner
    {
    public:
        /// `planner`, named and configured, with `budgetSeconds` of wall time per solve().
        BudgetedPlanner(ob::PlannerPtr planner, double budgetSeconds);

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override;
        using ob::Planner::solve;
        void clear() override;
        void clearQuery() override;
        void setProblemDefinition(const ob::ProblemDefinitionPtr &pdef) override;
        void setup() override;
        void checkValidity() override;
        void getPlannerData(ob::PlannerData &data) const override;
        void printProperties(std::ostream &out) const override;
        void printSettings(std::ostream &out) const override;

        /// The planner it runs.
        const ob::Planner &planner() const
        {
            return *planner_;
        }
        unsigned long long loopIterations() const
        {
            return iterations_;
        }
        /// The problem's propagation count when solve() returned (CountingStatePropagator), before the Benchmark
        /// re-propagates the solution to check it; 0 without a counting propagator.
        unsigned long long propagationsAtReturn() const
        {
            return propagations_;
        }
        /// From now on solve() also stops as soon as `stop` (may be empty) returns true: an interrupted benchmark
        /// abandons its run at once.
        void stopWhen(std::function<bool()> stop)
        {
            stop_ = std::move(stop);
        }

    private:
        ob::PlannerPtr planner_;
        double budget_;
        std::function<bool()> stop_;
        unsigned long long iterations_ = 0;
        unsigned long long propagations_ = 0;
    };

    /// The kinds of options.planners other than dirt, which get wall-time budgets, in --planners order.
    std::vector<const PlannerKind *> timedPlanners(const BenchmarkOptions &options);

    /// The planners of `options`: options.instances, or else one per kind of options.planners, DIRT one per
    /// configuration and sampler (configurations outside, samplers inside).
    std::vector<PlannerInstance> plannerInstances(const BenchmarkOptions &options);

    /// The planners of one experiment and the read-back values of the parameters they were given (their own and
    /// --param, each distinct value once; not those of DIRT's configurations, which their names carry).
    struct PlannerSet
    {
        std::vector<ob::PlannerPtr> planners;  ///< BudgetedPlanners
        std::vector<std::string> names;
        std::vector<PlannerParameter> parameters;
        std::set<const ob::Planner *> stopsAtFirstSolution;
    };

    /// Adds the DIRTs of plannerInstances(options), each stopping at `budget` seconds of wall time, and at
    /// options.iterations unless options.timeBudget is set. The DIRTs select from `samplers` (of `problem`).
    /// cli::UsageError for a parameter a planner refuses or a name already in `set`, prefixed by the place in the
    /// configuration file that declared it.
    void addDirtPlanners(const BenchmarkOptions &options, const TreadedVehicleProblem &problem,
                         const ManeuverSamplerRegistry &samplers, double budget, PlannerSet &set);

    /// Adds the wall-time-budgeted planners of plannerInstances(options), each with `budget` seconds per run, with
    /// addDirtPlanners()' errors.
    void addTimedPlanners(const BenchmarkOptions &options, const TreadedVehicleProblem &problem, double budget,
                          PlannerSet &set);
}  // namespace ompl_dirt::benchmark
