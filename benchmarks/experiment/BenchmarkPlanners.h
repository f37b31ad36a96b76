#pragma once

// The planners of an ompl_dirt_benchmark experiment: DIRT in each configuration and with each sampler asked for, and
// the wall-time-budgeted SST, SST-OMPL and RRT, each wrapped so that it counts its loop iterations and keeps its
// budget exactly.

#include "common/PlannerParameters.h"
#include "experiment/BenchmarkOptions.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/SpaceInformation.h>

#include <chrono>
#include <functional>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace ompl_dirt::benchmark
{
    namespace ob = ompl::base;
    namespace oc = ompl::control;

    /// OMPL's RRT and SST evaluate the termination condition once per loop iteration, so this counts their
    /// iterations. It also enforces the wall-time budget exactly: ompl::tools::Benchmark's own time limit is
    /// polled by a thread only every 0.1 s, which would hand a planner up to 0.1 s more than DIRT's mean time.
    /// The planner's name and parameters are Base's.
    class LoopCounter
    {
    public:
        virtual ~LoopCounter() = default;
        virtual unsigned long long loopIterations() const = 0;
        /// The problem's propagation count when solve() returned (CountingStatePropagator), before the Benchmark
        /// re-propagates the solution to check it; 0 without a counting propagator.
        virtual unsigned long long propagationsAtReturn() const = 0;
        /// From now on solve() also stops as soon as `stop` (may be empty) returns true: an interrupted benchmark
        /// abandons its run at once.
        virtual void stopWhen(std::function<bool()> stop) = 0;
    };

    template <class Base>
    class Budgeted : public Base, public LoopCounter
    {
    public:
        Budgeted(const oc::SpaceInformationPtr &si, double budgetSeconds) : Base(si), budget_(budgetSeconds)
        {
        }

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(budget_);
            const ob::PlannerTerminationCondition bounded([this, &ptc, deadline] {
                if (ptc || std::chrono::steady_clock::now() >= deadline || (stop_ && stop_()))
                    return true;
                ++iterations_;
                return false;
            });
            const ob::PlannerStatus status = Base::solve(bounded);
            const auto *si = dynamic_cast<const oc::SpaceInformation *>(this->getSpaceInformation().get());
            const auto *counter =
                si == nullptr ? nullptr : dynamic_cast<const CountingStatePropagator *>(si->getStatePropagator().get());
            propagations_ = counter == nullptr ? 0 : counter->count();
            return status;
        }
        using ob::Planner::solve;

        void clear() override
        {
            Base::clear();
            iterations_ = 0;
            propagations_ = 0;
        }

        unsigned long long loopIterations() const override
        {
            return iterations_;
        }
        unsigned long long propagationsAtReturn() const override
        {
            return propagations_;
        }
        void stopWhen(std::function<bool()> stop) override
        {
            stop_ = std::move(stop);
        }

    private:
        double budget_;
        std::function<bool()> stop_;
        unsigned long long iterations_ = 0;
        unsigned long long propagations_ = 0;
    };

    /// One of the wall-time-budgeted planners of --planners.
    struct TimedPlannerChoice
    {
        std::string name;           ///< the --planners value
        bool stopsAtFirstSolution;  ///< its first solution is its final one (RRT)
        std::function<ob::PlannerPtr(const TreadedVehicleProblem &, double budget)> make;
    };

    /// sst (DurationSST as its authors run it), sst-ompl (OMPL 1.5.2's SST with its defaults) and rrt.
    const std::vector<TimedPlannerChoice> &timedPlannerChoices();
    const TimedPlannerChoice *findTimedPlanner(const std::string &name);
    /// The wall-time-budgeted planners of `options`, in --planners order.
    std::vector<const TimedPlannerChoice *> timedPlanners(const BenchmarkOptions &options);
    /// The --planners values, also the kinds that qualify --param names: dirt and the timed ones.
    std::vector<std::string> plannerKinds();

    /// A named configuration of DIRT (--dirt-config, dirt.configuration in a configuration file): parameters set
    /// before the planner's own and --param, and the heuristic. Each is its own planner in the experiment, named
    /// with what it changes, e.g. DIRT-Random[goal_pruning_exemption=0].
    struct DirtConfiguration
    {
        std::string name;  ///< the --dirt-config value
        std::vector<cli::PlannerParameter> parameters;
        DirtProblemOptions options;
        std::string description;
    };

    /// default, classic (no anytime mechanisms) and parity (the research implementation).
    const std::vector<DirtConfiguration> &dirtConfigurations();
    const DirtConfiguration *findConfiguration(const std::string &name);
    /// The names of dirtConfigurations(), in order.
    std::vector<std::string> dirtConfigurationNames();

    /// What --param may not set: DIRT's sampler is each configuration's own (--sampler, which names it), and its
    /// iteration budget is --iterations, which the experiment records.
    const std::vector<cli::ReservedParameter> &reservedParameters();

    /// The planners of `options`: options.instances, or else one per kind of options.planners, DIRT one per
    /// configuration and sampler (configurations outside, samplers inside).
    std::vector<PlannerInstance> plannerInstances(const BenchmarkOptions &options);

    /// The planners of one experiment and the read-back values of the parameters they were given (their own and
    /// --param, each distinct value once; not those of DIRT's configurations, which their names carry).
    struct PlannerSet
    {
        std::vector<ob::PlannerPtr> planners;
        std::vector<std::string> names;
        std::vector<cli::PlannerParameter> parameters;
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
