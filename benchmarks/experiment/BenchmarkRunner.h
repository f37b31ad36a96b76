#pragma once

// One ompl_dirt_benchmark run: per world a TreadedVehicleProblem -> the DIRT experiment (to an iteration budget; its
// mean planning time per run) -> the wall-time-budgeted experiment (SST, SST-OMPL and RRT with that time per run),
// or with a time budget one experiment of all planners; each experiment is an ompl::tools::Benchmark whose log is
// saved for ompl_benchmark_statistics.

#include "experiment/BenchmarkOptions.h"
#include "ompl_dirt/world/World.h"

#include <ompl/tools/benchmark/Benchmark.h>

#include <limits>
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
    };

    /// The worlds of `options`: the files and names of options.worlds and the random worlds, or both embedded ones.
    /// Throws cli::UsageError or WorldFileError for a world that does not load.
    std::vector<WorldEntry> loadWorlds(const BenchmarkOptions &options);

    /// Builds every planner of `options` on `entry`'s problem: a bad --param, a duplicate planner name or a model
    /// that does not load is a cli::UsageError before anything runs, not after the first experiment.
    void checkBeforeRunning(const BenchmarkOptions &options, const WorldEntry &entry);

    struct ExperimentResult
    {
        ompl::tools::Benchmark::CompleteExperiment data;
        std::string log;
    };

    struct WorldResult
    {
        const WorldEntry *entry = nullptr;
        std::vector<ExperimentResult> experiments;
        double meanDirtTime = std::numeric_limits<double>::quiet_NaN();
        double budget = std::numeric_limits<double>::quiet_NaN();
    };

    /// Runs the experiments of one world, writes their logs and a line per experiment on `progress`.
    WorldResult runWorld(const BenchmarkOptions &options, const WorldEntry &entry, std::ostream &progress);

    struct BenchmarkResult
    {
        std::vector<WorldEntry> worlds;
        std::vector<WorldResult> results;  ///< one per world; each points into `worlds`
        double wallSeconds = 0.0;          ///< of all experiments
    };

    /// runWorld() for every world of `options`.
    BenchmarkResult runBenchmark(const BenchmarkOptions &options, std::ostream &progress);
}  // namespace ompl_dirt::benchmark
