#pragma once

#include "BenchmarkRuns.h"

#include <string>
#include <vector>

namespace ompl_dirt::report
{
    /// The report as Markdown: a title, then per experiment (world) the DIRT paper's table with the median time to
    /// a first solution and the rates, the medians over all runs, the best cost over time, DIRT's maneuver
    /// outcomes (when a planner reports them) and a line on the setup. Each table has a note saying which statistic
    /// each column is. The plots are scripts/benchmark_frame.py's (--plots DIR --markdown OUT.md links them).
    std::string markdownFor(const std::vector<Experiment> &experiments);
}  // namespace ompl_dirt::report
