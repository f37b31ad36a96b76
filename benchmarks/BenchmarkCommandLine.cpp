#include "BenchmarkCommandLine.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "common/Shard.h"
#include "configuration/BenchmarkConfig.h"
#include "experiment/BenchmarkPlanners.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"
#include "ompl_dirt/session/PlanSession.h"

#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <system_error>
#include <vector>

namespace po = boost::program_options;

namespace ompl_dirt::benchmark_tool
{
    namespace
    {
        namespace bm = benchmark;
        using bm::kMaxRuns, bm::kMaxSeed, cli::UsageError;

        constexpr unsigned int kQuickRuns = 3, kQuickIterations = 5000;

        std::string plannerNames()
        {
            return cli::join(plannerKindNames());
        }

    }  // namespace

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
             ("comma-separated maneuver samplers for DIRT, from " + samplerCatalogNames() +
              " (default random); each is its own planner in the DIRT experiment, logged as DIRT-<Sampler>. "
              "SST and RRT get the mean wall time of the first one's runs").c_str())
            ("runs", po::value<std::string>()->value_name("N"),
             ("runs per planner and world, 1 to " + std::to_string(kMaxRuns) + " (default 30)").c_str())
            ("iterations", po::value<std::string>()->value_name("N"),
             "DIRT's iteration budget per run (default 50000); the other planners get DIRT's mean wall time")
            ("time-budget", po::value<std::string>()->value_name("S"),
             "instead of --iterations: every planner, DIRT included, gets S seconds per run, in one experiment per "
             "world")
            ("config", po::value<std::string>()->value_name("FILE.cfg"),
             "read the benchmark from a configuration file in OMPL.app's layout ([problem], [benchmark] and "
             "[planner] sections; docs/benchmarks.md, benchmarks/configs/); the flags given as well override it, "
             "--planners, --sampler and --dirt-config replacing its planners, --world and --random-worlds its "
             "problems")
            ("dirt-config", po::value<std::string>()->value_name("LIST"),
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
             "also benchmark the random worlds A to B-1 of seed S (generateRandomWorld); the shipped "
             "models were trained on seed 1, so other seeds are held out")
            ("log", po::value<std::string>()->value_name("OUT.log"),
             "base name of the log files (default ompl_dirt_benchmark.log): OUT.<world>.dirt.log holds DIRT's "
             "experiment, OUT.<world>.<planners>.log (e.g. OUT.greedy.sst-rrt.log) the wall-time-budgeted one")
            ("param", po::value<std::vector<std::string>>()->value_name("KIND.NAME=VALUE"),
             "set a parameter (ompl::base::ParamSet) of every planner of KIND (dirt, sst or rrt) before the runs; "
             "repeatable, e.g. dirt.blossom_number=7 or sst.selection_radius=0.5. An unknown NAME's error lists "
             "the planner's; DIRT's maneuver_sampler and max_iterations are --sampler's and --iterations'. The "
             "values are in each planner's block of the log and in the experiment property \"planner parameters\"")
            ("mem-limit", po::value<std::string>()->value_name("MB"),
             "the Benchmark's memory limit: a run stops when the process grows by MB megabytes (default: out of "
             "reach; [benchmark] mem_limit)")
            ("quiet", po::bool_switch(), "no line on stderr per finished run (planner, run, status, time, cost, ETA)")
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
            ("shard", po::value<std::string>()->value_name("K/N"),
             "run only the K-th (from 1) of N equal parts of the grid of (world, run) cells, each run with the seed "
             "it has in the whole benchmark, into logs of its own: OUT.<world>.<planners>.shard-K-of-N.log, so all "
             "shards can share one --log and one directory, and ompl_benchmark_statistics -d OUT.db OUT.*.log "
             "merges them. SST and RRT then need --budget or --time-budget, as one shard's mean DIRT time is not "
             "the whole benchmark's. scripts/sweep.sh runs the shards on Slurm or with GNU parallel")
            ("progress-interval", po::value<std::string>()->value_name("S"),
             "how often the Benchmark samples the planners' progress properties (best cost), in seconds "
             "(default 0.01)")
            ("help", "print this help and exit");
        return options;
    }

    namespace
    {
        /// What the flags other than --help set in `line`.
        void readFlags(const po::variables_map &vm, CommandLine &line)
        {
            const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
            bm::BenchmarkOptions &o = line.options;
            o.models = learnedModels("");  // the shipped models, unless the file or --models name others

            // The file first, then the flags over it.
            if (const auto config = text("config"))
            {
                std::error_code error;
                const auto names = dirtConfigurationNames();
                if (!std::filesystem::exists(*config, error) &&
                    std::find(names.begin(), names.end(), config->substr(0, config->find(','))) != names.end())
                    throw UsageError("--config: no configuration file '" + *config + "'; DIRT's configurations are "
                                     "--dirt-config " + *config);
                readBenchmarkConfig(cli::requireNonEmpty("config", *config, "file name"), o);
            }

            if (vm.count("world") || vm.count("random-worlds"))
                o.problems.clear();
            if (vm.count("world"))
                for (const std::string &world : vm["world"].as<std::vector<std::string>>())
                {
                    bm::ProblemSpec spec;
                    spec.world = cli::requireNonEmpty("world", world, "file name");
                    o.problems.push_back(spec);
                }
            if (vm.count("planners") || vm.count("sampler") || vm.count("dirt-config"))
                o.instances.clear();
            if (const auto planners = text("planners"))
                o.planners = cli::parseNameList("planners", *planners, plannerKindNames(), "planner");
            if (vm.count("param"))
            {
                cli::flagChecked([&] {
                    o.parameters =
                        parsePlannerParameters(vm["param"].as<std::vector<std::string>>(), plannerKindNames(), true);
                    requireRunningKinds(o.parameters, o.planners,
                                        o.instances.empty() ? "--planners"
                                                            : "the [planner] section of " + o.configurationFile);
                });
            }
            if (const auto samplers = text("sampler"))
                o.samplers = cli::parseNameList("sampler", *samplers, cli::catalogSamplerNames(), "sampler");
            if (const auto configurations = text("dirt-config"))
                o.configurations =
                    cli::parseNameList("dirt-config", *configurations, dirtConfigurationNames(), "configuration");
            if (vm["quick"].as<bool>())
            {
                o.runs = kQuickRuns;
                o.iterations = kQuickIterations;
            }
            // The values a configuration file's [benchmark] also sets (BenchmarkConfig.h).
            const bool timeBudget = vm.count("time-budget") != 0;
            bool otherBudget = false;
            for (const BenchmarkSetting &setting : benchmarkSettings())
                if (const auto value = setting.flag != nullptr ? text(setting.flag) : std::nullopt)
                {
                    if (timeBudget && setting.excludedByTimeBudget)
                        throw UsageError(timeBudgetConflict("--time-budget", std::string("--") + setting.flag));
                    otherBudget = otherBudget || setting.excludedByTimeBudget;
                    setting.set(o, setting.flag, *value);
                }
            if (timeBudget)
                o.budget.reset();
            else if (otherBudget)
                o.timeBudget.reset();  // the flags' budgets over the file's time_budget
            if (vm.count("time-factor") && !vm.count("budget"))
                o.budget.reset();  // --time-factor over the file's fixed budget
            if (const auto models = text("models"))
                o.models = learnedModels(cli::requireNonEmpty("models", *models, "directory name"));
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
            if (!o.configurationFile.empty() && !vm.count("min-steps") && !vm.count("max-steps") &&
                o.problem.minControlSteps > o.problem.maxControlSteps)
                throw UsageError(o.configurationFile + ": [benchmark] min_steps (" +
                                 std::to_string(o.problem.minControlSteps) + ") exceeds max_steps (" +
                                 std::to_string(o.problem.maxControlSteps) + ")");
            o.problem = cli::readProblemFlags(vm).resolve(o.problem);
            o.resume = vm["resume"].as<bool>();
            o.quiet = vm["quiet"].as<bool>();
            if (const auto shard = text("shard"))
            {
                o.shard = cli::parseShard("shard", *shard);
                if (o.shard.sharded() && !bm::timedPlanners(o).empty() && !o.budget && !o.timeBudget)
                    throw UsageError("--shard with SST or RRT needs --budget S or --time-budget S: their default "
                                     "budget is the mean DIRT time over all runs of a world, which one shard does not "
                                     "know");
            }
            if (!o.has("dirt") && !bm::timedPlanners(o).empty() && !o.budget && !o.timeBudget)
                throw UsageError("--planners without dirt needs --budget S or --time-budget S (the wall time of one "
                                 "SST or RRT run; budget or time_budget in a configuration file's [benchmark])");

            cli::requireParentDirectory("log", o.log);  // before benchmarking, not after an hour of it
        }
    }  // namespace

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line = cli::readCommandLine<CommandLine>(argc, argv, optionsDescription(), readFlags);
        for (int i = 1; i < argc; ++i)
            line.options.commandLine += (i == 1 ? "" : " ") + std::string(argv[i]);
        return line;
    }
}  // namespace ompl_dirt::benchmark_tool
