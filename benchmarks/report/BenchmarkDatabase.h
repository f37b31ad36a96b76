#pragma once

#include "BenchmarkRuns.h"

#include <string>
#include <vector>

namespace ompl_dirt::report
{
    /// Reads the database `ompl_benchmark_statistics -d DB LOG...` made of benchmark logs: the experiments, grouped
    /// by name in the order of their first row, each with its planners in the order of their first run, and the
    /// runs with their progress samples. Columns are found by name (RunProperties.h): a column of OMPL's own
    /// schema (runs.solved, runs.time, the ids) the database lacks is an error; a run property of this project's
    /// planners that a log lacks (other tools' logs, older logs) reads as missing. Experiments without runs are
    /// left out.
    ///
    /// Throws cli::UsageError when `path` is no file, no SQLite database, lacks a table or a column OMPL always
    /// writes ("'<path>' is not an ompl_benchmark_statistics database (no column runs.time)"), or holds no runs.
    std::vector<Experiment> readBenchmarkDatabase(const std::string &path);
}  // namespace ompl_dirt::report
