// ompl_dirt_benchmark: DIRT against OMPL's control SST and RRT on treaded-vehicle worlds, run by
// ompl::tools::Benchmark, written as logs that ompl_benchmark_statistics loads. Run with --help for the flags.
//
// The path of one benchmark: main() -> parseCommandLine() -> checkBeforeRunning() -> runBenchmark()
// (benchmarks/experiment/BenchmarkRunner.h: per world a TreadedVehicleProblem, DIRT's experiment, then SST and
// RRT with DIRT's mean wall time per run) -> printSummary().
//
// Why SST and RRT get DIRT's wall time: DIRT runs to an iteration budget, as in the paper ("50k iterations").
// An iteration of SST or RRT is a different amount of work (one random propagation, against DIRT's selection,
// maneuver set and pruning), so equal iterations would not be a fair comparison; equal wall time on the same
// machine is. Each SST or RRT run gets --time-factor x the MEAN planning time of the DIRT runs on the same world,
// measured just before (the mean, so that a single slow DIRT run does not inflate it; DirtStatistics::planningTime,
// so that the Benchmark's bookkeeping around solve() is not counted).

#include "common/CommandLineSupport.h"
#include "common/PlannerParameters.h"
#include "common/ProblemArguments.h"
#include "experiment/BenchmarkOptions.h"
#include "experiment/BenchmarkPlanners.h"
#include "experiment/BenchmarkRunner.h"
#include "experiment/BenchmarkSummary.h"
#include "experiment/Interruption.h"
#include "experiment/Machine.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include <ompl/util/Console.h>

#include <boost/program_options.hpp>

#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;
namespace bm = ompl_dirt::benchmark;

namespace
{
    using bm::kMaxRuns, bm::kMaxSeed, cli::kExitFailure, cli::kExitOk, cli::kExitUsage, cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_benchmark";
    constexpr unsigned int kQuickRuns = 3, kQuickIterations = 5000;

    struct CommandLine
    {
        bool help = false;
        bm::BenchmarkOptions options;
    };

    std::string plannerNames()
    {
        return cli::join(bm::plannerKinds());
    }

    std::vector<std::string> configurationNames()
    {
        std::vector<std::string> names;
        for (const bm::DirtConfiguration &configuration : bm::dirtConfigurations())
            names.push_back(configuration.name);
        return names;
    }

    std::vector<std::string> samplerNames()
    {
        std::vector<std::string> names;
        for (const ompl_dirt::SamplerDescription &sampler : ompl_dirt::samplerCatalog())
            names.push_back(sampler.name);
        return names;
    }

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
        options.add_options()
            ("world", po::value<std::vector<std::string>>()->multitoken()->value_name("FILE_OR_NAME..."),
             "worlds to benchmark, one experiment each: world files (docs/world-format.md) or the embedded "
             "worlds Greedy and Explore (case-insensitive). Default: both embedded worlds.")
            ("planners", po::value<std::string>()->value_name("LIST"),
             ("comma-separated planners, from " + plannerNames() +
              " (default dirt,sst,rrt). sst is SST with exact durations and the research implementation's radii "
              "on the planar distance; sst-ompl is OMPL 1.5.2's SST with its defaults, which optimises a lower bound "
              "of the duration").c_str())
            ("sampler", po::value<std::string>()->value_name("LIST"),
             ("comma-separated maneuver samplers for DIRT, from " + ompl_dirt::samplerCatalogNames() +
              " (default random); each is its own planner in the DIRT experiment, logged as DIRT-<Sampler>. "
              "SST and RRT get the mean wall time of the first one's runs").c_str())
            ("runs", po::value<std::string>()->value_name("N"),
             ("runs per planner and world, 1 to " + std::to_string(kMaxRuns) + " (default 30)").c_str())
            ("iterations", po::value<std::string>()->value_name("N"),
             "DIRT's iteration budget per run (default 50000); the other planners get DIRT's mean wall time")
            ("time-budget", po::value<std::string>()->value_name("S"),
             "instead of --iterations: every planner, DIRT included, gets S seconds per run, in one experiment per "
             "world")
            ("config", po::value<std::string>()->value_name("LIST"),
             "comma-separated DIRT configurations, each its own planner (default: default): default; classic (the "
             "defaults with uniform selection and sampling: cheapest_selection=0, informed_sampling=0); parity (the "
             "research implementation: classic and goal_pruning_exemption=0, heuristic speed 1 m/s); a planner that "
             "differs from the defaults carries the difference in its name, e.g. DIRT-Random[goal_pruning_exemption=0]")
            ("seed", po::value<std::string>()->value_name("S"),
             ("base seed, 1 to " + std::to_string(kMaxSeed) +
              " (default 1): run k (from 0) of every planner is seeded with S*1000+k").c_str())
            ("models", po::value<std::string>()->value_name("DIR"),
             "directory with fc.model and conv.model for the learned samplers (default: the shipped models, "
             "$OMPL_DIRT_MODELS if set)")
            ("random-worlds", po::value<std::string>()->value_name("S:A:B"),
             "also benchmark the random worlds A to B-1 of seed S (ompl_dirt::generateRandomWorld); the shipped "
             "models were trained on seed 1, so other seeds are held out")
            ("log", po::value<std::string>()->value_name("OUT.log"),
             "base name of the log files (default ompl_dirt_benchmark.log): OUT.<world>.dirt.log holds DIRT's "
             "experiment, OUT.<world>.<planners>.log (e.g. OUT.greedy.sst-rrt.log) the wall-time-budgeted one")
            ("param", po::value<std::vector<std::string>>()->value_name("KIND.NAME=VALUE"),
             "set a parameter (ompl::base::ParamSet) of every planner of KIND (dirt, sst or rrt) before the runs; "
             "repeatable, e.g. dirt.blossom_number=7 or sst.selection_radius=0.5. An unknown NAME's error lists "
             "the planner's; DIRT's maneuver_sampler and max_iterations are --sampler's and --iterations'. The "
             "values are in each planner's block of the log and in the experiment property \"planner parameters\"")
            ("quick", po::bool_switch(),
             ("a short run for CI: " + std::to_string(kQuickRuns) + " runs, " + std::to_string(kQuickIterations) +
              " iterations, unless --runs or --iterations are given").c_str());
        cli::addProblemFlags(options);
        options.add_options()
            ("time-factor", po::value<std::string>()->value_name("F"),
             "wall-time budget of an SST or RRT run = F x the mean planning time of the DIRT runs on the same "
             "world (default 1.0)")
            ("max-time", po::value<std::string>()->value_name("S"),
             "safety cap on one DIRT run in seconds (default 60); DIRT normally stops at its iteration budget")
            ("budget", po::value<std::string>()->value_name("S"),
             "fixed wall-time budget of an SST or RRT run in seconds, instead of F x the mean DIRT time; "
             "required when --planners has no dirt")
            ("resume", po::bool_switch(),
             "finish an interrupted benchmark: give the same flags again; finished logs are read, a partial log "
             "(OUT.<world>.<planners>.log.partial) is continued from its first missing run")
            ("progress-interval", po::value<std::string>()->value_name("S"),
             "how often the Benchmark samples the planners' progress properties (best cost), in seconds "
             "(default 0.01)")
            ("help", "print this help and exit");
        return options;
    }

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " [options]\n"
            << "\n"
            << "Benchmarks DIRT against OMPL's control SST and RRT on treaded-vehicle worlds with\n"
            << "ompl::tools::Benchmark, one experiment per world, and prints a summary per world.\n"
            << "\n"
            << "Budgets. DIRT runs to an iteration budget (--iterations, the paper's \"50k iterations\"); --max-time\n"
            << "only guards against a runaway run. An SST or RRT iteration is a different amount of work, so equal\n"
            << "iterations would not be fair; equal wall time on the same machine is. So DIRT's experiment runs\n"
            << "first, and then each SST and RRT run gets --time-factor x the mean planning time of the DIRT runs\n"
            << "on that world (enforced on every loop iteration, not only every 0.1 s as the Benchmark does).\n"
            << "\n"
            << "Seeds. Run k (from 0) of every planner starts from OMPL seed S*1000+k (--seed S), set just\n"
            << "before the run; DIRT draws all its random streams when the run starts, so with its iteration\n"
            << "budget run k is reproducible. SST and RRT stop on wall time, so theirs are not exactly. The seed\n"
            << "of each run is logged as \"run seed\".\n"
            << "\n"
            << "Parameters. --param KIND.NAME=VALUE sets a declared parameter of every planner of that kind, e.g.\n"
            << "--param dirt.blossom_number=7 --param sst.selection_radius=0.5; bad names and values are errors\n"
            << "before anything runs. ompl_benchmark_statistics keeps them in plannerConfigs.settings.\n"
            << "\n"
            << "Logs. Each run records the solution duration (s; \"inf\" without an exact solution) and, for DIRT,\n"
            << "its statistics (first and best solution iterations, time and cost; tree and edge counters); SST\n"
            << "reports its best solution's duration as the progress property \"best cost\". Analyse with\n"
            << "  ompl_benchmark_statistics -d OUT.db OUT.*.log\n"
            << "  ompl_dirt_report OUT.db --markdown OUT.md --plots plots\n"
            << "\n"
            << "Resuming. After each run the experiment's finished runs are in OUT.<world>.<planners>.log.partial,\n"
            << "a log ompl_benchmark_statistics loads; the finished experiment replaces it by its log. SIGINT or\n"
            << "SIGTERM abandons the run in progress and exits with 130; after that, or a kill, the same command\n"
            << "with --resume runs only the missing runs (run k keeps its seed) and writes the same logs.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 benchmark run and logs written; 1 a log could not be written;\n"
            << "             2 bad command line, unusable world file or nothing to --resume (one line on stderr);\n"
            << "             130 interrupted (the finished runs stay in the partial log).\n";
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        const po::variables_map vm = cli::parseFlags(argc, argv, optionsDescription());
        if (vm.count("help"))
        {
            line.help = true;
            return line;
        }
        const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
        bm::BenchmarkOptions &o = line.options;

        if (vm.count("world"))
        {
            o.worlds = vm["world"].as<std::vector<std::string>>();
            for (const std::string &world : o.worlds)
                cli::requireNonEmpty("world", world, "file name");
        }
        if (const auto planners = text("planners"))
            o.planners = cli::parseNameList("planners", *planners, bm::plannerKinds(), "planner");
        if (vm.count("param"))
        {
            o.parameters =
                cli::parsePlannerParameters(vm["param"].as<std::vector<std::string>>(), bm::plannerKinds(), true);
            cli::requireRunningKinds(o.parameters, o.planners, "--planners");
        }
        if (const auto samplers = text("sampler"))
            o.samplers = cli::parseNameList("sampler", *samplers, samplerNames(), "sampler");
        if (const auto configurations = text("config"))
            o.configurations = cli::parseNameList("config", *configurations, configurationNames(), "configuration");
        if (vm["quick"].as<bool>())
        {
            o.runs = kQuickRuns;
            o.iterations = kQuickIterations;
        }
        if (const auto seconds = text("time-budget"))
        {
            for (const char *flag : {"iterations", "time-factor", "budget"})
                if (vm.count(flag))
                    throw UsageError(std::string("--time-budget gives every planner the same wall time: it cannot "
                                                 "be combined with --") + flag);
            o.timeBudget = cli::parsePositiveNumber("time-budget", *seconds, 1e6);
        }
        if (const auto runs = text("runs"))
            o.runs = static_cast<unsigned int>(cli::parseInteger("runs", *runs, 1, kMaxRuns));
        if (const auto iterations = text("iterations"))
            o.iterations = static_cast<unsigned int>(
                cli::parseInteger("iterations", *iterations, 1, std::numeric_limits<unsigned int>::max()));
        if (const auto seed = text("seed"))
            o.seed = static_cast<std::uint32_t>(cli::parseInteger("seed", *seed, 1, kMaxSeed));
        if (const auto models = text("models"))
            o.models = cli::modelsFlag(cli::requireNonEmpty("models", *models, "directory name"));
        else
            o.models = cli::modelsFlag("");
        if (const auto spec = text("random-worlds"))
        {
            const auto first = spec->find(':'), second = spec->rfind(':');
            if (first == std::string::npos || second == first)
                throw UsageError("--random-worlds: '" + *spec + "' is not S:A:B");
            const auto number = [&](const std::string &part) {
                return static_cast<std::uint32_t>(cli::parseInteger("random-worlds", part, 0, 4294967295ull));
            };
            o.randomWorlds = {number(spec->substr(0, first)), number(spec->substr(first + 1, second - first - 1)),
                              number(spec->substr(second + 1))};
            if (o.randomWorlds[1] >= o.randomWorlds[2] || o.randomWorlds[2] - o.randomWorlds[1] > 1000)
                throw UsageError("--random-worlds: need A < B and at most 1000 worlds");
        }
        if (const auto log = text("log"))
            o.log = cli::requireNonEmpty("log", *log, "file name");
        cli::readProblemFlags(vm, o.problem);
        if (const auto factor = text("time-factor"))
            o.timeFactor = cli::parsePositiveNumber("time-factor", *factor, 1e6);
        if (const auto seconds = text("max-time"))
            o.maxTime = cli::parsePositiveNumber("max-time", *seconds, 1e6);
        if (const auto seconds = text("budget"))
            o.budget = cli::parsePositiveNumber("budget", *seconds, 1e6);
        o.resume = vm["resume"].as<bool>();
        if (const auto seconds = text("progress-interval"))
            o.progressInterval = cli::parsePositiveNumber("progress-interval", *seconds, 10.0);
        if (!o.has("dirt") && !bm::timedPlanners(o).empty() && !o.budget && !o.timeBudget)
            throw UsageError("--planners without dirt needs --budget S or --time-budget S (the wall time of one "
                             "SST or RRT run)");

        cli::requireParentDirectory("log", o.log);  // before benchmarking, not after an hour of it
        return line;
    }

}  // namespace

int main(int argc, char **argv)
{
    CommandLine line;
    // What fails before benchmarking (the command line, a world file) is the user's to fix: exit 2 for any error.
    const int checked = cli::runReportingErrors(kProgram, kExitUsage, [&] {
        line = parseCommandLine(argc, argv);
        if (!line.help)
        {
            const std::vector<bm::WorldEntry> worlds = bm::loadWorlds(line.options);
            bm::checkBeforeRunning(line.options, worlds.front());
            bm::checkResumable(line.options, worlds);
        }
        return kExitOk;
    });
    if (checked != kExitOk)
        return checked;
    if (line.help)
    {
        printHelp(std::cout);
        return kExitOk;
    }
    return cli::runReportingErrors(kProgram, kExitFailure, [&] {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        bm::catchInterruptions();
        const bm::BenchmarkResult result = bm::runBenchmark(line.options, std::cout, bm::interruptRequested);
        if (result.interruption)
        {
            bm::printInterruption(*result.interruption, kProgram, std::cerr);
            return bm::kExitInterrupted;
        }
        for (const bm::WorldResult &world : result.results)
            bm::printSummary(world, std::cout);
        std::cout << "\n" << bm::machineDescription() << "\n";
        std::cout << "total wall time: " << bm::secondsCell(result.wallSeconds) << " s\n";
        std::cout << "logs:";
        for (const bm::WorldResult &world : result.results)
            for (const bm::ExperimentResult &experiment : world.experiments)
                std::cout << " " << experiment.log;
        std::cout << std::endl;
        return kExitOk;
    });
}
