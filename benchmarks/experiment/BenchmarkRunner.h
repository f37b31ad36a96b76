#pragma once

// One ompl_dirt_benchmark run: per world a TreadedVehicleProblem -> the DIRT experiment (to an iteration budget; its
// mean planning time per run) -> the wall-time-budgeted experiment (SST, SST-OMPL and RRT with that time per run),
// or with a time budget one experiment of all planners; each experiment is an ompl::tools::Benchmark whose log is
// saved for ompl_benchmark_statistics.

#include "common/Shard.h"
#include "experiment/BenchmarkOptions.h"
#include "experiment/RunProgress.h"
#include "ompl_dirt/world/World.h"

#include <ompl/tools/benchmark/Benchmark.h>

#include <functional>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    struct WorldEntry
    {
        World world;
        std::string source;  ///< the --world argument, or "embedded"
        std::string slug;    ///< lower-case file name part, unique among the worlds
        cli::ItemRange runs;  ///< the runs of this world in options.shard: all runs 0 .. options.runs - 1 unsharded
    };

    /// The worlds of `options`: those of options.problems and the random worlds, or both embedded ones, each with a
    /// unique, blank-free name (a world file without a name line gets its file's stem) and a unique slug.
    /// With options.shard, each world's `runs` are its (world, run) cells of the shard: cell w * runs + k is run k of
    /// world w, and the shard holds the cells cli::shardItems() gives it (a world may have none). Throws
    /// cli::UsageError or WorldFileError for a world that does not load, cli::UsageError for more shards than cells.
    std::vector<WorldEntry> loadWorlds(const BenchmarkOptions &options);

    /// Builds every planner of `options` on `entry`'s problem: a bad --param, a duplicate planner name or a model
    /// that does not load is a cli::UsageError before anything runs, not after the first experiment.
    void checkBeforeRunning(const BenchmarkOptions &options, const WorldEntry &entry);

    /// The logs of the experiments of `entry` in the order they run: OUT.<world>.dirt.log and
    /// OUT.<world>.<planners>.log (the wall-time-budgeted one), or with a time budget the one log of all planners.
    /// A shard's logs carry it before ".log": OUT.<world>.dirt.shard-2-of-4.log.
    std::vector<std::string> experimentLogs(const BenchmarkOptions &options, const WorldEntry &entry);

    /// With options.resume: a cli::UsageError when no experiment of `worlds` has a log or a partial log to resume;
    /// not for a shard, which may be one that never started.
    void checkResumable(const BenchmarkOptions &options, const std::vector<WorldEntry> &worlds);

    struct ExperimentResult
    {
        ompl::tools::Benchmark::CompleteExperiment data;
        std::string log;
    };

    /// Where an interrupted benchmark stopped.
    struct Interruption
    {
        std::string world, planner;
        unsigned int run = 0;      ///< the abandoned run of `planner`
        std::string partialLog;    ///< the finished runs of the experiment (absent before its first run ended)
        bool resumable = false;    ///< some log or partial log of the benchmark exists for --resume
    };

    struct WorldResult
    {
        const WorldEntry *entry = nullptr;
        std::vector<ExperimentResult> experiments;  ///< the finished ones
        double meanDirtTime = std::numeric_limits<double>::quiet_NaN();
        double budget = std::numeric_limits<double>::quiet_NaN();
        std::optional<Interruption> interruption;  ///< set when `stop` ended an experiment
    };

    /// Runs the experiments of one world (see ResumableExperiment.h), writes their logs and a line per experiment
    /// on `progress`, and tells `runs` (may be null) of each run. `stop` (may be empty) is polled while planning:
    /// when it returns true the run in progress is abandoned and the result says where.
    WorldResult runWorld(const BenchmarkOptions &options, const WorldEntry &entry, std::ostream &progress,
                         const std::function<bool()> &stop = {}, RunProgress *runs = nullptr);

    struct BenchmarkResult
    {
        std::vector<WorldEntry> worlds;
        std::vector<WorldResult> results;  ///< one per world begun; each points into `worlds`
        double wallSeconds = 0.0;          ///< of all experiments
        std::optional<Interruption> interruption;  ///< the benchmark stopped there, the later worlds not begun
    };

    /// runWorld() for every world of `options`, until `stop` interrupts one; a line per finished run, with the
    /// time left, on `runLines` unless it is null (RunProgress).
    BenchmarkResult runBenchmark(const BenchmarkOptions &options, std::ostream &progress,
                                 const std::function<bool()> &stop = {}, std::ostream *runLines = nullptr);
}  // namespace ompl_dirt::benchmark
