#pragma once

// Benchmark logs as data: an ompl::tools::Benchmark::CompleteExperiment written in OMPL 1.5.2's log format (by OMPL's
// own Benchmark::saveResultsToStream) and read back, so that a resumed benchmark continues the log of the runs an
// earlier process finished.

#include <ompl/control/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <stdexcept>
#include <string>

namespace ompl_dirt::benchmark
{
    using Experiment = ompl::tools::Benchmark::CompleteExperiment;

    /// A log that cannot be read back: what() is one line "<path>: line <n>: <problem>".
    class BenchmarkLogError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Reads a log as saveResultsToStream() writes it. Writing the result again with writeBenchmarkLog() gives the
    /// same text but for the "OMPL version" line, which this build writes anew. Throws BenchmarkLogError.
    Experiment readBenchmarkLog(const std::string &path);

    /// Writes `experiment` with saveResultsToStream() (`setup` is only what a Benchmark is made with), its first line
    /// naming OMPL's version from the version macros where Debian's OMPL_VERSION leaves it empty, into
    /// "<path>.tmp" and renames that over `path`: a reader, or a process killed meanwhile, never sees half a log.
    /// Throws std::runtime_error when it cannot.
    void writeBenchmarkLog(const std::string &path, const Experiment &experiment, ompl::control::SimpleSetup &setup);
}  // namespace ompl_dirt::benchmark
