#pragma once

#include <string>

namespace ompl_dirt::report
{
    /// What ompl_dirt_report is asked for.
    struct ReportOptions
    {
        std::string database;  ///< made by `ompl_benchmark_statistics -d DB LOG...`
        std::string markdown;  ///< where the Markdown will be written, for the plot links; "" for stdout only
        std::string plots;     ///< directory for the SVG plots, created if missing; none when empty
    };

    /// Reads the database, writes two SVG plots per experiment into `options.plots` (<world>_best_cost.svg and
    /// <world>_success.svg, the world's name as a file name, made unique) when it is given, and returns the
    /// Markdown report, which links the plots relative to `options.markdown`'s directory.
    ///
    /// Throws cli::UsageError for a database the user has to fix (readBenchmarkDatabase()) and
    /// std::runtime_error when a plot cannot be written.
    std::string makeReport(const ReportOptions &options);
}  // namespace ompl_dirt::report
