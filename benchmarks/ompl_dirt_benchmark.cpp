// ompl_dirt_benchmark: DIRT against OMPL's control SST and RRT on treaded-vehicle worlds, run by
// ompl::tools::Benchmark, written as logs that ompl_benchmark_statistics loads. Run with --help for the flags.
//
// The path of one benchmark: main() -> parseCommandLine() (the flags over a --config file, BenchmarkConfig.h) ->
// checkBeforeRunning() -> runBenchmark()
// (benchmarks/experiment/BenchmarkRunner.h: per world a TreadedVehicleProblem, DIRT's experiment, then SST and
// RRT with DIRT's mean wall time per run) -> printSummary().
//
// Why SST and RRT get DIRT's wall time: DIRT runs to an iteration budget, as in the paper ("50k iterations").
// An iteration of SST or RRT is a different amount of work (one random propagation, against DIRT's selection,
// maneuver set and pruning), so equal iterations would not be a fair comparison; equal wall time on the same
// machine is. Each SST or RRT run gets --time-factor x the MEAN planning time of the DIRT runs on the same world,
// measured just before (the mean, so that a single slow DIRT run does not inflate it; DirtStatistics::planningTime,
// so that the Benchmark's bookkeeping around solve() is not counted).

#include "BenchmarkCommandLine.h"
#include "common/CommandLineSupport.h"
#include "experiment/BenchmarkRunner.h"
#include "experiment/ExperimentProperties.h"
#include "experiment/Machine.h"

#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace cli = ompl_dirt::cli;
namespace bm = ompl_dirt::benchmark;
namespace ot = ompl::tools;

namespace
{
    using cli::kExitOk;
    using ompl_dirt::benchmark_tool::CommandLine, ompl_dirt::benchmark_tool::optionsDescription,
        ompl_dirt::benchmark_tool::parseCommandLine;

    constexpr const char *kProgram = "ompl_dirt_benchmark";
    constexpr double kInfinity = std::numeric_limits<double>::infinity();

    void printHelp(std::ostream &out)
    {
        cli::printUsage(
            out, kProgram, {"[options]"},
            "Benchmarks DIRT against OMPL's control SST and RRT on treaded-vehicle worlds with\n"
            "ompl::tools::Benchmark, one experiment per world, and prints a summary per world.\n"
            "\n"
            "Configuration files. --config FILE.cfg reads the benchmark from a file in OMPL.app's layout:\n"
            "  [problem]   name = greedy, world = Greedy (a world file or embedded name); one section per world\n"
            "  [benchmark] time_limit, mem_limit, run_count, output, iterations, seed, integrator, time_budget\n"
            "  [planner]   dirt =, dirt.maneuver_sampler = curated, dirt.blossom_number = 10, sst =, rrt =\n"
            "Flags given as well override the file. Examples: benchmarks/configs/paper.cfg, quick.cfg.\n"
            "\n"
            "Budgets. DIRT runs to an iteration budget (--iterations, the paper's \"50k iterations\"); --max-time\n"
            "only guards against a runaway run. An SST or RRT iteration is a different amount of work, so equal\n"
            "iterations would not be fair; equal wall time on the same machine is. So DIRT's experiment runs\n"
            "first, and then each SST and RRT run gets --time-factor x the mean planning time of the DIRT runs\n"
            "on that world (enforced on every loop iteration, not only every 0.1 s as the Benchmark does).\n"
            "\n"
            "Seeds. Run k (from 0) of every planner starts from OMPL seed S*1000+k (--seed S), set just\n"
            "before the run; DIRT draws all its random streams when the run starts, so with its iteration\n"
            "budget run k is reproducible. SST and RRT stop on wall time, so theirs are not exactly. The seed\n"
            "of each run is logged as \"run seed\".\n"
            "\n"
            "Parameters. --param KIND.NAME=VALUE sets a declared parameter of every planner of that kind, e.g.\n"
            "--param dirt.blossom_number=7 --param sst.selection_radius=0.5; bad names and values are errors\n"
            "before anything runs. ompl_benchmark_statistics keeps them in plannerConfigs.settings.\n"
            "\n"
            "Progress. A line per finished run on stderr (planner, run, status, time, cost) with the time left\n"
            "at the pace so far; --quiet drops them.\n"
            "\n"
            "Logs. Each run records the solution duration (s; \"inf\" without an exact solution) and, for DIRT,\n"
            "its statistics (first and best solution iterations, time and cost; tree and edge counters); SST\n"
            "reports its best solution's duration as the progress property \"best cost\". Analyse with\n"
            "  ompl_benchmark_statistics -d OUT.db OUT.*.log\n"
            "  ompl_dirt_report OUT.db --markdown OUT.md\n"
            "  scripts/benchmark_frame.py OUT.db --plots plots --markdown OUT.md   (the SVG plots, matplotlib)\n"
            "  ompl_benchmark_statistics -d OUT.db -p     (box plots of every run column into OUT.pdf)\n"
            "or open OUT.db in Planner Arena (docs/benchmarks.md).\n"
            "\n"
            "Resuming. After each run the experiment's finished runs are in OUT.<world>.<planners>.log.partial,\n"
            "a log ompl_benchmark_statistics loads; the finished experiment replaces it by its log. SIGINT or\n"
            "SIGTERM abandons the run in progress and exits with 130; after that, or a kill, the same command\n"
            "with --resume runs only the missing runs (run k keeps its seed) and writes the same logs.\n"
            "\n"
            "Sharding. --shard K/N runs the K-th of N equal parts of the (world, run) grid, each run with its\n"
            "seed in the whole benchmark, into OUT.<world>.<planners>.shard-K-of-N.log; the N shards can run\n"
            "anywhere with one --log, and ompl_benchmark_statistics -d OUT.db OUT.*.log merges their logs.\n"
            "scripts/sweep.sh benchmark runs them as a Slurm job array or with GNU parallel.\n",
            optionsDescription(),
            "Exit status: 0 benchmark run and logs written; 1 a log could not be written;\n"
            "             2 bad command line, unusable world file or nothing to --resume (one line on stderr);\n"
            "             130 interrupted (the finished runs stay in the partial log).\n");
    }

    /// A run's number `key`; NaN without one.
    double numberOf(const ot::Benchmark::RunProperties &run, const std::string &key)
    {
        const auto it = run.find(key);
        if (it == run.end() || it->second.empty())
            return std::numeric_limits<double>::quiet_NaN();
        try
        {
            return std::stod(it->second);
        }
        catch (const std::exception &)
        {
            return std::numeric_limits<double>::quiet_NaN();
        }
    }

    std::string cell(double value, int decimals)
    {
        return cli::formatCell(value, decimals, "n/a", "none");
    }

    /// Per planner of the world's experiments: solved runs, the median time to the first exact solution and the
    /// mean final cost of the solved runs.
    void printSummary(const bm::WorldResult &result, std::ostream &out)
    {
        const bm::WorldEntry &entry = *result.entry;
        out << "\n" << entry.world.name << " (" << entry.source << ")";
        if (std::isfinite(result.meanDirtTime))
            out << ": mean DIRT planning time " << cell(result.meanDirtTime, 4) << " s per run";
        if (std::isfinite(result.budget))
            out << ", SST/RRT budget " << cell(result.budget, 4) << " s per run";
        out << "\n";
        // The planner column fits the longest name, e.g. DIRT-Random[cheapest_selection=0,informed_sampling=0].
        std::size_t width = 20;
        for (const bm::ExperimentResult &experiment : result.experiments)
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.data.planners)
                width = std::max(width, cli::plannerLabel(planner.name).size() + 2);
        const auto nameWidth = static_cast<int>(width);
        out << std::left << std::setw(nameWidth) << "planner" << std::setw(10) << "solved" << std::setw(30)
            << "median first solution (s)"
            << "mean final cost (s)\n";
        namespace P = ompl_dirt::properties;
        for (const bm::ExperimentResult &experiment : result.experiments)
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.data.planners)
            {
                std::size_t solved = 0;
                double costSum = 0;
                std::vector<double> firstTimes;
                for (const ot::Benchmark::RunProperties &run : planner.runs)
                {
                    const bool exact = numberOf(run, P::kSolved.logName()) == 1.0;
                    const double first = numberOf(run, P::kFirstSolutionTime.logName());
                    // Unsolved as +inf: the median is finite only when at least half of the runs solved.
                    firstTimes.push_back(exact && std::isfinite(first) ? first : kInfinity);
                    if (exact)
                    {
                        ++solved;
                        costSum += numberOf(run, P::kSolutionDuration.logName());
                    }
                }
                const std::string solvedText = std::to_string(solved) + "/" + std::to_string(planner.runs.size());
                out << std::left << std::setw(nameWidth) << cli::plannerLabel(planner.name) << std::setw(10)
                    << solvedText << std::setw(30) << cell(cli::median(firstTimes), 4)
                    << cell(solved > 0 ? costSum / static_cast<double>(solved) : kInfinity, 2) << "\n";
            }
        out << std::right;
    }

    /// "<program>: interrupted in run k of <planner> on <world>; ... --resume": where it stopped and how to go on.
    void printInterruption(const bm::Interruption &interruption, std::ostream &out)
    {
        out << kProgram << ": interrupted in run " << interruption.run << " of " << interruption.planner << " on "
            << interruption.world << "; "
            << (interruption.partialLog.empty() ? "no run of that experiment had finished"
                                                : "its finished runs are in " + interruption.partialLog)
            << (interruption.resumable ? ". Run the same command with --resume to finish the benchmark."
                                       : ". Nothing is left to resume: run the same command again to start over.")
            << std::endl;
    }
}  // namespace

int main(int argc, char **argv)
{
    CommandLine line;
    // What fails before benchmarking (the command line, a world file) is the user's to fix: exit 2 for any error.
    const auto check = [&] {
        line = parseCommandLine(argc, argv);
        if (!line.help)
        {
            const std::vector<bm::WorldEntry> worlds = bm::loadWorlds(line.options);
            bm::checkBeforeRunning(line.options, worlds.front());
            bm::checkResumable(line.options, worlds);
        }
        return line.help;
    };
    return cli::runCheckedTool(kProgram, check, printHelp, [&] {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        cli::catchInterruptions();
        const bm::BenchmarkResult result = bm::runBenchmark(line.options, std::cout, cli::interruptRequested,
                                                            line.options.quiet ? nullptr : &std::cerr);
        if (result.interruption)
        {
            printInterruption(*result.interruption, std::cerr);
            return cli::kExitInterrupted;
        }
        for (const bm::WorldResult &world : result.results)
            printSummary(world, std::cout);
        std::cout << "\n" << bm::machineDescription() << "\n";
        std::cout << "total wall time: " << cell(result.wallSeconds, 1) << " s\n";
        std::cout << "logs:";
        for (const bm::WorldResult &world : result.results)
            for (const bm::ExperimentResult &experiment : world.experiments)
                std::cout << " " << experiment.log;
        std::cout << std::endl;
        return kExitOk;
    });
}
