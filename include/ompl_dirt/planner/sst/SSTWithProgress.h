#pragma once

#include "ompl_dirt/planner/SolutionStatistics.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/Time.h>

#include <atomic>
#include <limits>

namespace ompl_dirt
{
    /// Per-run statistics of SSTWithProgress, cumulative since the last clear(). Times are seconds inside solve();
    /// costs are solution durations (s). The same SolutionStatistics as DIRT, so benchmark logs line up.
    struct SstStatistics : SolutionStatistics
    {
    };

    /**
       @anchor SSTWithProgress
       @par Short description
       OMPL's control SST, unchanged in how it plans, plus what a benchmark needs to compare it with DIRT:
       - the progress property properties::kBestCost (RunProperties.h): the duration (s) of SST's current exact
         solution, "inf" before one. OMPL 1.5.2's SST has no progress properties and publishes its solution only
         when solve() returns.
       - per-run statistics (statistics(), and the same names as DIRT's in getPlannerData() properties):
         iterations, and iteration, time and duration of the first and of the current solution.
       - the witnesses' states and controls are freed on clear() and destruction (1.5.2 deletes the witness
         objects without freeing what each allocated).

       The statistics are taken between loop iterations: SST's loop evaluates its termination condition once per
       iteration, and solve() hands SST a condition that first looks at SST's protected prevSolutionCost_ and
       prevSolutionSteps_. So they are read on the planner's own thread, never while SST rewrites them; the
       progress property reads a copy in an atomic, so OMPL's Benchmark may poll it from another thread.

       SST ranks solutions by the objective's motion cost, which OMPL 1.5.2 computes from the two states only
       (for the treaded vehicle: a lower bound of the duration). The duration reported is that of the solution
       SST keeps, so it can rise when SST switches to a solution with a better bound.

       One instance per thread; not copyable (a planner).
       @par External documentation
       Y. Li, Z. Littlefield, K. E. Bekris, Asymptotically optimal sampling-based kinodynamic planning,
       IJRR 35(5), 2016.
    */
    class SSTWithProgress : public ompl::control::SST
    {
    public:
        explicit SSTWithProgress(const ompl::control::SpaceInformationPtr &si);
        ~SSTWithProgress() override;

        void clear() override;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        using ompl::base::Planner::solve;
        /// SST's tree, plus the statistics as PlannerData::properties (properties::kFirstSolutionTime, ...).
        void getPlannerData(ompl::base::PlannerData &data) const override;

        const SstStatistics &statistics() const
        {
            return stats_;
        }

    private:
        /// Records SST's solution if it changed since the last look. Planner thread only.
        void observeSolution();
        void freeWitnessMemory();

        SstStatistics stats_;
        double observedCost_ = std::numeric_limits<double>::infinity();  ///< prevSolutionCost_ at the last look
        std::atomic<double> bestDuration_{std::numeric_limits<double>::infinity()};
        ompl::time::point solveStart_;
    };
}  // namespace ompl_dirt
