#pragma once

#include "BenchmarkRuns.h"

#include <string>
#include <vector>

namespace ompl_dirt::report
{
    /// The plots of one experiment, as the Markdown links them.
    struct PlotFiles
    {
        std::string bestCost, success;
    };

    /// The report as Markdown: a title, then per experiment (world) the DIRT paper's table with the median time to
    /// a first solution and the rates, the medians over all runs, the best cost over time, DIRT's maneuver
    /// outcomes (when a planner reports them), a line on the setup, and links to `plots[e]` for experiment e
    /// (none past the end of `plots`). Each table has a note saying which statistic each column is.
    std::string markdownFor(const std::vector<Experiment> &experiments, const std::vector<PlotFiles> &plots);
}  // namespace ompl_dirt::report
