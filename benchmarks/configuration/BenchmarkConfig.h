#pragma once

// ompl_dirt_benchmark --config FILE.cfg: a benchmark described in OMPL.app's configuration layout (the INI file that
// OMPL.app's ompl_benchmark reads), read into BenchmarkOptions. docs/benchmarks.md has the keys; in short:
//
//   [problem]                 one or more; each is an experiment (OMPL.app reads one)
//   name = greedy             the experiment's name (default: the world's, else the world file's stem)
//   world = Greedy            a world file (relative to this file's directory) or an embedded world
//   start.x = 1               optional overrides: start.x, start.y, start.theta, goal.x, goal.y, goal.radius
//
//   [benchmark]
//   time_limit = 60           the Benchmark's time limit per run (s): a DIRT run's safety cap (--max-time)
//   mem_limit = 10000         the Benchmark's memory limit per run (MB)
//   run_count = 30            runs per planner (--runs)
//   output = results          directory of the logs, named after this file (default: the current directory)
//   iterations, seed, integrator, time_budget, time_factor, budget, min_steps, max_steps, progress_interval, models
//
//   [planner]
//   dirt =                    a planner: dirt, sst, sst-ompl or rrt, as often as wanted
//   dirt.maneuver_sampler = curated    its sampler (DIRT only; default random)
//   dirt.configuration = parity        its configuration (DIRT only; default default)
//   dirt.blossom_number = 10           any parameter it declares, for the latest planner of that kind
//   dirt.name = DIRT-Curated-B10       its name in the log (default: made of its kind, sampler and settings)
//
// Errors are cli::UsageError "<file>:<line>: <key>: <problem>": the tool prints them as one line and exits with 2.

#include "configuration/IniFile.h"
#include "experiment/BenchmarkOptions.h"

#include <functional>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark_tool
{
    /// A value that both a [benchmark] key and a flag set, parsed in this one place: `set` parses `value` with the
    /// flag parsers (CommandLineSupport.h), whose errors name `name` ("--<name>: ..."), into the options.
    struct BenchmarkSetting
    {
        const char *flag;  ///< without "--"; null for a key whose flag is a problem flag (ProblemArguments.h)
        const char *key;
        std::function<void(benchmark::BenchmarkOptions &options, const std::string &name, const std::string &value)>
            set;
        bool excludedByTimeBudget = false;  ///< a budget that time_budget (--time-budget) cannot be combined with
    };

    /// The settings, in the order the unknown-key error lists the [benchmark] keys.
    const std::vector<BenchmarkSetting> &benchmarkSettings();

    /// "<timeBudget> gives every planner the same wall time: it cannot be combined with <other>", the rule on
    /// time_budget and --time-budget that the file and the flags both check.
    std::string timeBudgetConflict(const std::string &timeBudget, const std::string &other);

    /// Sets what `file` says in `options`, keeping the rest: problems (one per [problem]), the [benchmark] values,
    /// and the planners of [planner] as options.instances, with options.planners their kinds. The log's base name
    /// becomes "<output>/<file stem>.log". configurationFile and configurationText are set to the file's.
    /// Throws cli::UsageError for an unknown section or key, a bad value, a missing [problem] or [planner] section,
    /// a [problem] without a world, a key given twice, a parameter before its planner, or two planners given one
    /// name. Parameter names and values that only the planner knows are checked when the planners are built
    /// (benchmark::checkBeforeRunning()), their errors naming the file and line too.
    void applyBenchmarkConfig(const IniFile &file, benchmark::BenchmarkOptions &options);

    /// applyBenchmarkConfig() of the file `path` (readIniFile()).
    void readBenchmarkConfig(const std::string &path, benchmark::BenchmarkOptions &options);
}  // namespace ompl_dirt::benchmark_tool
