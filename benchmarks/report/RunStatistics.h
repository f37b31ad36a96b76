#pragma once

// What the report computes from the runs of one planner: the paper's means over solved runs, medians over all runs,
// rates, the edge outcomes summed, and the best cost a run holds over time.

#include "BenchmarkRuns.h"

#include <cstddef>
#include <optional>
#include <vector>

namespace ompl_dirt::report
{
    /// The time of the first exact solution of a run: the planner's own record (DIRT, SST, RRT as logged by
    /// ompl_dirt_benchmark), else the first finite "best cost" progress sample; +inf when the run did not solve,
    /// NaN when a solved run says nothing about it.
    double firstSolutionTime(const Run &run);

    /// The cost (duration, s) of the first exact solution, found as firstSolutionTime() finds its time.
    double firstSolutionCost(const Run &run);

    struct Summary
    {
        std::size_t runs = 0, solved = 0;
        double firstIterations, firstCost, finalIterations, finalCost;                    ///< means over solved runs
        double medianFirstTime, medianFirstIterations, medianFirstCost, medianFinalCost;  ///< over all runs
        double iterationsPerSecond, propagationsPerSecond;  ///< all of them over all run time
    };

    Summary summarise(const PlannerRuns &planner);

    /// The outcomes of one edge kind summed over the runs that report them; none when no run does.
    std::optional<EdgeOutcomes> totalEdgeOutcomes(const PlannerRuns &planner, const EdgeKind &kind);

    /// The duration of the solution a run holds at each of the (ascending) times (+inf before its first): its
    /// progress samples and its exactly timed first and final solutions, the last one at or before t. From the
    /// end of the run on it is the solution the run ended with (solution_duration, what FinalSolnCost averages),
    /// so that a planner without progress samples still has its final cost, and every view of a finished run
    /// agrees with the main table.
    std::vector<double> costOverTime(const Run &run, const std::vector<double> &times);

    /// The longest wall time of the experiment's runs (s); 0 when no run has one.
    double longestRunTime(const Experiment &experiment);
}  // namespace ompl_dirt::report
