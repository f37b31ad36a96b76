#pragma once

#include "BenchmarkRuns.h"

#include <string>
#include <vector>

namespace ompl_dirt::report
{
    /// The times the plots of `experiment` are drawn at: 200, log-spaced from a little before the earliest first
    /// solution to the longest run.
    std::vector<double> timeGrid(const Experiment &experiment);

    /// Writes to `path` the SVG plot of the median over runs of the best solution's duration over `grid`, with a
    /// band from the runs' 25 % to 75 % quantile (a run without a solution counting as infinite), per planner.
    void plotBestCost(const Experiment &experiment, const std::vector<double> &grid, const std::string &path);

    /// Writes to `path` the SVG plot of the fraction of runs with a solution by time t, per planner.
    void plotSuccess(const Experiment &experiment, const std::vector<double> &grid, const std::string &path);
}  // namespace ompl_dirt::report
