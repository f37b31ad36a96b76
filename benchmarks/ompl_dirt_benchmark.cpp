// ompl_dirt_benchmark: DIRT against OMPL's control SST and RRT on treaded-vehicle worlds, run by
// ompl::tools::Benchmark, written as logs that ompl_benchmark_statistics loads. Run with --help for the flags.
//
// The path of one benchmark through this file: main() -> parseCommandLine() -> loadWorlds() -> runWorld() per
// world: a TreadedVehicleProblem -> runDirtExperiment() (DIRT to an iteration budget; its mean planning time
// per run) -> runTimedExperiment() (SST and RRT, each with that wall time per run) -> printSummary().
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
#include "ompl_dirt/planner/DIRT.h"
#include "ompl_dirt/planner/DurationSST.h"
#include "ompl_dirt/planner/RunProperties.h"
#include "ompl_dirt/planner/SSTWithProgress.h"
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/config.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#ifndef OMPL_DIRT_BUILD_TYPE
#define OMPL_DIRT_BUILD_TYPE "unknown"
#endif

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace ot = ompl::tools;
namespace po = boost::program_options;
namespace P = ompl_dirt::properties;
namespace cli = ompl_dirt::cli;

namespace
{
    using cli::formatNumber, cli::kExitFailure, cli::kExitOk, cli::kExitUsage, cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_benchmark";
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    constexpr unsigned int kMaxRuns = 1000;           // run k of seed S uses S*1000+k: k stays below 1000
    constexpr unsigned long long kMaxSeed = 4294966;  // S*1000+999 still fits OMPL's 32-bit seed
    constexpr unsigned int kQuickRuns = 3, kQuickIterations = 5000;
    // ompl::tools::Benchmark stops a run when the whole process's memory grows by this much over its start; it is
    // not a budget here, so it is set out of reach.
    constexpr double kMemoryLimitMb = 1024.0 * 1024.0;

    /// The entry of `choices` (a table of structs with a `name`) named `name`; nullptr when none is.
    template <class Choice>
    const Choice *findNamed(const std::vector<Choice> &choices, const std::string &name)
    {
        for (const Choice &choice : choices)
            if (choice.name == name)
                return &choice;
        return nullptr;
    }

    // ---- Planners --------------------------------------------------------------------------------------------

    /// OMPL's RRT and SST evaluate the termination condition once per loop iteration, so this counts their
    /// iterations. It also enforces the wall-time budget exactly: ompl::tools::Benchmark's own time limit is
    /// polled by a thread only every 0.1 s, which would hand a planner up to 0.1 s more than DIRT's mean time.
    /// The planner's name and parameters are Base's.
    class LoopCounter
    {
    public:
        virtual ~LoopCounter() = default;
        virtual unsigned long long loopIterations() const = 0;
        /// The problem's propagation count when solve() returned (CountingStatePropagator), before the Benchmark
        /// re-propagates the solution to check it; 0 without a counting propagator.
        virtual unsigned long long propagationsAtReturn() const = 0;
    };

    template <class Base>
    class Budgeted : public Base, public LoopCounter
    {
    public:
        Budgeted(const oc::SpaceInformationPtr &si, double budgetSeconds) : Base(si), budget_(budgetSeconds)
        {
        }

        ob::PlannerStatus solve(const ob::PlannerTerminationCondition &ptc) override
        {
            const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(budget_);
            const ob::PlannerTerminationCondition bounded([this, &ptc, deadline] {
                if (ptc || std::chrono::steady_clock::now() >= deadline)
                    return true;
                ++iterations_;
                return false;
            });
            const ob::PlannerStatus status = Base::solve(bounded);
            const auto *si = dynamic_cast<const oc::SpaceInformation *>(this->getSpaceInformation().get());
            const auto *counter = si == nullptr ? nullptr :
                                  dynamic_cast<const ompl_dirt::CountingStatePropagator *>(
                                      si->getStatePropagator().get());
            propagations_ = counter == nullptr ? 0 : counter->count();
            return status;
        }
        using ob::Planner::solve;

        void clear() override
        {
            Base::clear();
            iterations_ = 0;
            propagations_ = 0;
        }

        unsigned long long loopIterations() const override
        {
            return iterations_;
        }
        unsigned long long propagationsAtReturn() const override
        {
            return propagations_;
        }

    private:
        double budget_;
        unsigned long long iterations_ = 0;
        unsigned long long propagations_ = 0;
    };

    /// One of the wall-time-budgeted planners of --planners.
    struct TimedPlannerChoice
    {
        std::string name;           ///< the --planners value
        bool stopsAtFirstSolution;  ///< its first solution is its final one (RRT)
        std::function<ob::PlannerPtr(const ompl_dirt::TreadedVehicleProblem &, double budget)> make;
    };

    const std::vector<TimedPlannerChoice> &timedPlannerChoices()
    {
        static const std::vector<TimedPlannerChoice> choices = {
            // SST as its authors run it: exact control durations, radii on the planar distance (DurationSST).
            {"sst", false,
             [](const ompl_dirt::TreadedVehicleProblem &problem, double budget) {
                 auto sst = std::make_shared<Budgeted<ompl_dirt::DurationSST>>(problem.spaceInformation(), budget);
                 ompl_dirt::configureDurationSst(*sst);
                 sst->setName("SST");
                 return sst;
             }},
            // OMPL 1.5.2's SST with its defaults: it ranks by the objective's motionCost, a lower bound of the
            // duration here, and so optimises that bound rather than the duration it reports.
            {"sst-ompl", false,
             [](const ompl_dirt::TreadedVehicleProblem &problem, double budget) {
                 auto sst = std::make_shared<Budgeted<ompl_dirt::SSTWithProgress>>(problem.spaceInformation(), budget);
                 sst->setName("SST-OMPL");
                 return sst;
             }},
            {"rrt", true,
             [](const ompl_dirt::TreadedVehicleProblem &problem, double budget) {
                 return std::make_shared<Budgeted<oc::RRT>>(problem.spaceInformation(), budget);
             }},
        };
        return choices;
    }

    /// A named configuration of DIRT (--config): parameters set before --param, and the heuristic. Each is its
    /// own planner in the experiment, named with what it changes, e.g. DIRT-Random[goal_pruning_exemption=0].
    struct DirtConfiguration
    {
        std::string name;  ///< the --config value
        std::vector<cli::PlannerParameter> parameters;
        ompl_dirt::DirtProblemOptions options;
        std::string description;
    };

    const std::vector<DirtConfiguration> &dirtConfigurations()
    {
        static const std::vector<DirtConfiguration> configurations = {
            {"default", {}, {}, "this project's defaults"},
            // The defaults without the anytime mechanisms: uniform selection among containing regions, uniform
            // selection targets (the published algorithm's selection).
            {"classic", {{"dirt", "cheapest_selection", "0"}, {"dirt", "informed_sampling", "0"}}, {},
             "the defaults with uniform selection and sampling"},
            // What the research implementation does where the paper allows: uniform selection and sampling, no
            // pruning exemption for edges that improve the solution, and a weaker heuristic (the distance to the goal
            // disc at 1 m/s instead of over the top speed, 0.7 m/s).
            {"parity",
             {{"dirt", "cheapest_selection", "0"}, {"dirt", "informed_sampling", "0"},
              {"dirt", "goal_pruning_exemption", "0"}},
             {1.0},
             "the research implementation: uniform selection and sampling, goal_pruning_exemption=0, heuristic speed "
             "1 m/s"},
        };
        return configurations;
    }

    const DirtConfiguration *findConfiguration(const std::string &name)
    {
        return findNamed(dirtConfigurations(), name);
    }

    /// "" for no change from the defaults, else "[name=value,...]": appended to a planner's name in the log.
    std::string configurationLabel(const std::vector<cli::PlannerParameter> &parameters,
                                   const ompl_dirt::DirtProblemOptions &options = {})
    {
        std::vector<std::string> changes;
        for (const cli::PlannerParameter &parameter : parameters)
            changes.push_back(parameter.name + "=" + parameter.value);
        if (options.heuristicSpeed != 0.0)
            changes.push_back("heuristic_speed=" + formatNumber(options.heuristicSpeed));
        if (changes.empty())
            return "";
        std::string label;
        for (const std::string &change : changes)
            label += (label.empty() ? "[" : ",") + change;
        return label + "]";
    }

    const TimedPlannerChoice *findTimedPlanner(const std::string &name)
    {
        return findNamed(timedPlannerChoices(), name);
    }

    /// One of DIRT's maneuver samplers (--sampler). A new sampler adds a line to samplerChoices(); DIRT is
    /// named after the sampler ("DIRT-Random", "DIRT-Curated"), so every configuration has its own log name.
    struct SamplerChoice
    {
        std::string name;  ///< the --sampler value, also DIRT's "maneuver_sampler" parameter
        std::function<ompl_dirt::ManeuverSamplerAllocator(const ompl_dirt::TreadedVehicleProblem &,
                                                          const ompl_dirt::LearnedModels &)>
            allocator;
        bool learned = false;  ///< needs the models of --models
    };

    ompl_dirt::ManeuverSamplerAllocator learned(const ompl_dirt::TreadedVehicleProblem &problem,
                                                const std::shared_ptr<const ompl_dirt::ManeuverNetworkModel> &model,
                                                ompl_dirt::LearnedMode mode)
    {
        return ompl_dirt::learnedSamplerAllocator(problem, model, mode);
    }

    const std::vector<SamplerChoice> &samplerChoices()
    {
        static const std::vector<SamplerChoice> choices = {
            {"random",
             [](const ompl_dirt::TreadedVehicleProblem &, const ompl_dirt::LearnedModels &)
                 -> ompl_dirt::ManeuverSamplerAllocator {
                 return [](const oc::SpaceInformation *si) {
                     return std::make_shared<ompl_dirt::RandomManeuverSampler>(si);
                 };
             }},
            {"curated",
             [](const ompl_dirt::TreadedVehicleProblem &problem, const ompl_dirt::LearnedModels &) {
                 return ompl_dirt::curatedSamplerAllocator(problem);
             }},
            {"fc-exploit",
             [](const auto &problem, const auto &models) {
                 return learned(problem, models.fc, ompl_dirt::LearnedMode::Exploit);
             },
             true},
            {"fc-all",
             [](const auto &problem, const auto &models) {
                 return learned(problem, models.fc, ompl_dirt::LearnedMode::All);
             },
             true},
            {"conv-exploit",
             [](const auto &problem, const auto &models) {
                 return learned(problem, models.conv, ompl_dirt::LearnedMode::Exploit);
             },
             true},
            {"conv-all",
             [](const auto &problem, const auto &models) {
                 return learned(problem, models.conv, ompl_dirt::LearnedMode::All);
             },
             true},
        };
        return choices;
    }

    const SamplerChoice *findSampler(const std::string &name)
    {
        return findNamed(samplerChoices(), name);
    }

    std::string samplerNames()
    {
        std::string names;
        for (const SamplerChoice &choice : samplerChoices())
            names += (names.empty() ? "" : ", ") + choice.name;
        return names;
    }

    // ---- Command line --------------------------------------------------------------------------------------

    struct CommandLine
    {
        bool help = false;
        std::vector<std::string> worlds;                       ///< files or embedded names; empty: all embedded
        std::vector<std::string> planners{"dirt", "sst", "rrt"};
        std::vector<std::string> samplers{"random"};           ///< DIRT's maneuver samplers (SamplerChoices)
        std::vector<std::string> configurations{"default"};    ///< DIRT's configurations (DirtConfiguration)
        std::optional<double> timeBudget;                      ///< every planner gets this many s per run
        unsigned int runs = 30;
        unsigned int iterations = 50000;                       ///< DIRT's budget per run, without --time-budget
        std::uint32_t seed = 1;                                ///< S: run k uses S*1000+k
        std::string log = "ompl_dirt_benchmark.log";           ///< base of the log file names
        std::string models;                                    ///< model directory; empty: the shipped models
        std::vector<std::uint32_t> randomWorlds;               ///< --random-worlds S:A:B as S, A, B
        ompl_dirt::LearnedModels learnedModels;                ///< loaded when a learned sampler is asked for
        double timeFactor = 1.0;                               ///< SST/RRT budget = factor x mean DIRT time
        double maxTime = 60.0;                                 ///< safety cap of a DIRT run (s)
        std::optional<double> budget;                          ///< fixed SST/RRT budget instead (s)
        double progressInterval = 0.01;                        ///< progress property sampling period (s)
        ompl_dirt::ProblemOptions problem;                     ///< integrator and maneuver step range
        std::vector<cli::PlannerParameter> parameters;         ///< --param, each qualified with a planner kind

        bool has(const std::string &planner) const
        {
            return std::find(planners.begin(), planners.end(), planner) != planners.end();
        }
        /// The wall-time-budgeted planners, in --planners order.
        std::vector<const TimedPlannerChoice *> timedPlanners() const
        {
            std::vector<const TimedPlannerChoice *> timed;
            for (const std::string &name : planners)
                if (const TimedPlannerChoice *choice = findTimedPlanner(name))
                    timed.push_back(choice);
            return timed;
        }
    };

    /// The --planners values, also the kinds that qualify --param names.
    std::vector<std::string> plannerKinds()
    {
        std::vector<std::string> kinds = {"dirt"};
        for (const TimedPlannerChoice &choice : timedPlannerChoices())
            kinds.push_back(choice.name);
        return kinds;
    }

    std::string plannerNames()
    {
        return cli::join(plannerKinds());
    }

    /// What --param may not set: DIRT's sampler is each configuration's own (--sampler, which names it), and its
    /// iteration budget is --iterations, which the experiment records.
    const std::vector<cli::ReservedParameter> kReservedParameters = {{"dirt", "maneuver_sampler", "--sampler"},
                                                                     {"dirt", "max_iterations", "--iterations"}};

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
             ("comma-separated maneuver samplers for DIRT, from " + samplerNames() +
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
            << optionsDescription() << "\n"
            << "Exit status: 0 benchmark run and logs written; 1 a log could not be written;\n"
            << "             2 bad command line or unusable world file (one line on stderr).\n";
    }

    std::vector<std::string> splitList(const std::string &text)
    {
        std::vector<std::string> items;
        std::string item;
        std::istringstream in(text);
        while (std::getline(in, item, ','))
            items.push_back(item);
        if (!text.empty() && text.back() == ',')
            items.emplace_back();
        return items;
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

        if (vm.count("world"))
        {
            line.worlds = vm["world"].as<std::vector<std::string>>();
            for (const std::string &world : line.worlds)
                cli::requireNonEmpty("world", world, "file name");
        }
        if (const auto planners = text("planners"))
        {
            line.planners.clear();
            for (const std::string &name : splitList(*planners))
            {
                if (name != "dirt" && findTimedPlanner(name) == nullptr)
                    throw UsageError("--planners: unknown planner '" + name + "' (expected a comma-separated list of " +
                                     plannerNames() + ")");
                if (line.has(name))
                    throw UsageError("--planners: '" + name + "' is listed twice");
                line.planners.push_back(name);
            }
        }
        if (vm.count("param"))
        {
            line.parameters =
                cli::parsePlannerParameters(vm["param"].as<std::vector<std::string>>(), plannerKinds(), true);
            cli::requireRunningKinds(line.parameters, line.planners, "--planners");
        }
        if (const auto samplers = text("sampler"))
        {
            line.samplers.clear();
            for (const std::string &name : splitList(*samplers))
            {
                if (findSampler(name) == nullptr)
                    throw UsageError("--sampler: unknown sampler '" + name + "' (expected one of: " +
                                     samplerNames() + ")");
                if (std::find(line.samplers.begin(), line.samplers.end(), name) != line.samplers.end())
                    throw UsageError("--sampler: '" + name + "' is listed twice");
                line.samplers.push_back(name);
            }
        }
        if (const auto configurations = text("config"))
        {
            line.configurations.clear();
            for (const std::string &name : splitList(*configurations))
            {
                if (findConfiguration(name) == nullptr)
                    throw UsageError("--config: unknown configuration '" + name + "' (expected a comma-separated "
                                     "list of default, classic, parity)");
                if (std::find(line.configurations.begin(), line.configurations.end(), name) !=
                    line.configurations.end())
                    throw UsageError("--config: '" + name + "' is listed twice");
                line.configurations.push_back(name);
            }
        }
        if (vm["quick"].as<bool>())
        {
            line.runs = kQuickRuns;
            line.iterations = kQuickIterations;
        }
        if (const auto seconds = text("time-budget"))
        {
            for (const char *flag : {"iterations", "time-factor", "budget"})
                if (vm.count(flag))
                    throw UsageError(std::string("--time-budget gives every planner the same wall time: it cannot "
                                                 "be combined with --") + flag);
            line.timeBudget = cli::parsePositiveNumber("time-budget", *seconds, 1e6);
        }
        if (const auto runs = text("runs"))
            line.runs = static_cast<unsigned int>(cli::parseInteger("runs", *runs, 1, kMaxRuns));
        if (const auto iterations = text("iterations"))
            line.iterations = static_cast<unsigned int>(
                cli::parseInteger("iterations", *iterations, 1, std::numeric_limits<unsigned int>::max()));
        if (const auto seed = text("seed"))
            line.seed = static_cast<std::uint32_t>(cli::parseInteger("seed", *seed, 1, kMaxSeed));
        if (const auto models = text("models"))
            line.models = cli::requireNonEmpty("models", *models, "directory name");
        if (const auto spec = text("random-worlds"))
        {
            const auto first = spec->find(':'), second = spec->rfind(':');
            if (first == std::string::npos || second == first)
                throw UsageError("--random-worlds: '" + *spec + "' is not S:A:B");
            const auto number = [&](const std::string &part) {
                return static_cast<std::uint32_t>(cli::parseInteger("random-worlds", part, 0, 4294967295ull));
            };
            line.randomWorlds = {number(spec->substr(0, first)), number(spec->substr(first + 1, second - first - 1)),
                                 number(spec->substr(second + 1))};
            if (line.randomWorlds[1] >= line.randomWorlds[2] || line.randomWorlds[2] - line.randomWorlds[1] > 1000)
                throw UsageError("--random-worlds: need A < B and at most 1000 worlds");
        }
        for (const std::string &name : line.samplers)
            if (findSampler(name)->learned && !line.learnedModels.fc)
                line.learnedModels = cli::loadModelsFlag(line.models);
        if (const auto log = text("log"))
            line.log = cli::requireNonEmpty("log", *log, "file name");
        cli::readProblemFlags(vm, line.problem);
        if (const auto factor = text("time-factor"))
            line.timeFactor = cli::parsePositiveNumber("time-factor", *factor, 1e6);
        if (const auto seconds = text("max-time"))
            line.maxTime = cli::parsePositiveNumber("max-time", *seconds, 1e6);
        if (const auto seconds = text("budget"))
            line.budget = cli::parsePositiveNumber("budget", *seconds, 1e6);
        if (const auto seconds = text("progress-interval"))
            line.progressInterval = cli::parsePositiveNumber("progress-interval", *seconds, 10.0);
        if (!line.has("dirt") && !line.timedPlanners().empty() && !line.budget && !line.timeBudget)
            throw UsageError("--planners without dirt needs --budget S or --time-budget S (the wall time of one "
                             "SST or RRT run)");

        cli::requireParentDirectory("log", line.log);  // before benchmarking, not after an hour of it
        return line;
    }

    // ---- Worlds --------------------------------------------------------------------------------------------

    struct WorldEntry
    {
        ompl_dirt::World world;
        std::string source;  ///< the --world argument, or "embedded"
        std::string slug;    ///< lower-case file name part, unique among the worlds
    };

    std::vector<WorldEntry> loadWorlds(const CommandLine &line)
    {
        const ompl_dirt::Footprint footprint{line.problem.vehicle.bodyLength, line.problem.vehicle.bodyWidth};
        std::vector<WorldEntry> worlds;
        if (line.worlds.empty() && line.randomWorlds.empty())
            for (const std::string &name : ompl_dirt::defaultWorldNames())
                worlds.push_back({ompl_dirt::defaultWorld(name), "embedded", ""});
        else
            for (const std::string &spec : line.worlds)
                worlds.push_back({cli::loadWorldByPathOrName(spec, footprint), spec, ""});
        if (!line.randomWorlds.empty())
            for (std::uint32_t k = line.randomWorlds[1]; k < line.randomWorlds[2]; ++k)
                worlds.push_back({ompl_dirt::generateRandomWorld(line.randomWorlds[0], k),
                                  "random " + std::to_string(line.randomWorlds[0]) + ":" + std::to_string(k), ""});
        std::set<std::string> used;
        for (WorldEntry &entry : worlds)
        {
            const std::string base = cli::slugOf(entry.world.name, "world");
            entry.slug = base;
            for (int i = 2; used.count(entry.slug) != 0; ++i)
                entry.slug = base + "-" + std::to_string(i);
            used.insert(entry.slug);
        }
        return worlds;
    }

    // ---- Running the experiments ---------------------------------------------------------------------------

    std::string logBase(const std::string &log)
    {
        const std::string suffix = ".log";
        if (log.size() > suffix.size() && log.compare(log.size() - suffix.size(), suffix.size(), suffix) == 0)
            return log.substr(0, log.size() - suffix.size());
        return log;
    }

    /// Seeds every run and records what all planners share in the log: the seed and the solution duration.
    /// Planner-specific statistics come from getPlannerData() (DIRT, SSTWithProgress), which the Benchmark copies
    /// into the run itself; RRT's are added here.
    class RunRecorder
    {
    public:
        RunRecorder(ompl_dirt::TreadedVehicleProblem &problem, std::uint32_t baseSeed,
                    ompl_dirt::CountingStatePropagator &propagations)
          : problem_(problem), baseSeed_(baseSeed), propagations_(propagations)
        {
        }

        void attach(ot::Benchmark &benchmark, std::set<const ob::Planner *> stopsAtFirstSolution = {})
        {
            stopsAtFirstSolution_ = std::move(stopsAtFirstSolution);
            benchmark.setPlannerSwitchEvent([this](const ob::PlannerPtr &) { runIndex_ = 0; });
            benchmark.setPreRunEvent([this](const ob::PlannerPtr &) {
                runSeed_ = baseSeed_ * 1000U + runIndex_++;
                ompl_dirt::reseedOmpl(runSeed_);
                propagations_.reset();
            });
            benchmark.setPostRunEvent(
                [this](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run) { record(*planner, run); });
        }

        /// DirtStatistics::planningTime of every run of the DIRT planner named `name` recorded so far.
        std::vector<double> dirtPlanningTimes(const std::string &name) const
        {
            const auto it = dirtTimes_.find(name);
            return it == dirtTimes_.end() ? std::vector<double>() : it->second;
        }

    private:
        void record(const ob::Planner &planner, ot::Benchmark::RunProperties &run)
        {
            const ob::ProblemDefinitionPtr &pdef = problem_.setup().getProblemDefinition();
            double duration = kInfinity;
            if (pdef->hasExactSolution())
                duration = pdef->getSolutionPath()->as<oc::PathControl>()->length();
            run[P::kSolutionDuration.logName()] = formatNumber(duration, 17);
            run[P::kRunSeed.logName()] = std::to_string(runSeed_);
            const auto *counted = dynamic_cast<const LoopCounter *>(&planner);
            run[P::kPropagations.logName()] =
                std::to_string(counted != nullptr ? counted->propagationsAtReturn() : propagations_.count());

            if (const auto *dirt = dynamic_cast<const ompl_dirt::DIRT *>(&planner))
                dirtTimes_[dirt->getName()].push_back(dirt->statistics().planningTime);
            const auto *counter = dynamic_cast<const LoopCounter *>(&planner);
            if (counter != nullptr && run.count(P::kIterations.logName()) == 0)
                run[P::kIterations.logName()] = std::to_string(counter->loopIterations());
            if (counter != nullptr && stopsAtFirstSolution_.count(&planner) != 0)
            {
                // Its first solution ends the run, so the run's time and the loop count are the first solution's.
                const bool solved = std::isfinite(duration);
                const std::string iterations = solved ? std::to_string(counter->loopIterations()) : "0";
                const std::string time = solved ? run[P::kTime.logName()] : "inf";
                const std::string cost = formatNumber(duration, 17);
                run[P::kFirstSolutionIterations.logName()] = iterations;
                run[P::kFirstSolutionTime.logName()] = time;
                run[P::kFirstSolutionCost.logName()] = cost;
                run[P::kBestSolutionIterations.logName()] = iterations;
                run[P::kBestSolutionTime.logName()] = time;
                run[P::kBestSolutionCost.logName()] = cost;
            }
        }

        ompl_dirt::TreadedVehicleProblem &problem_;
        std::uint32_t baseSeed_;
        ompl_dirt::CountingStatePropagator &propagations_;
        std::uint32_t runIndex_ = 0;
        std::uint32_t runSeed_ = 0;
        std::set<const ob::Planner *> stopsAtFirstSolution_;
        std::map<std::string, std::vector<double>> dirtTimes_;
    };

    std::string omplVersion()
    {
        const long version = OMPL_VERSION_VALUE;
        return std::to_string(version / 1000000) + "." + std::to_string((version / 1000) % 1000) + "." +
               std::to_string(version % 1000);
    }

    std::string integratorName(ompl_dirt::Integrator integrator)
    {
        return integrator == ompl_dirt::Integrator::Euler ? "euler" : "rk4";
    }

    void addCommonParameters(ot::Benchmark &benchmark, const CommandLine &line, const WorldEntry &entry)
    {
        const auto add = [&benchmark](const ompl_dirt::ExperimentProperty &property, const std::string &value)
        { benchmark.addExperimentParameter(property.name(), property.typeName(), value); };
        add(P::kBaseSeed, std::to_string(line.seed));
        add(P::kWorldSource, entry.source);
        add(P::kIntegrator, integratorName(line.problem.vehicle.integrator));
        add(P::kPropagationStep, formatNumber(line.problem.propagationStep));
        add(P::kMinSteps, std::to_string(line.problem.minControlSteps));
        add(P::kMaxSteps, std::to_string(line.problem.maxControlSteps));
        add(P::kBuildType, OMPL_DIRT_BUILD_TYPE);
        // The log's own "OMPL version" line is empty with Debian's OMPL_VERSION.
        add(P::kOmplVersion, omplVersion());
    }

    ot::Benchmark::Request makeRequest(const CommandLine &line, double maxTime)
    {
        ot::Benchmark::Request request(maxTime, kMemoryLimitMb, line.runs, line.progressInterval);
        request.displayProgress = false;
        request.saveConsoleOutput = false;  // would write ompl_<host>_<date>.console into the working directory
        request.simplify = false;
        return request;
    }

    void saveLog(const ot::Benchmark &benchmark, const std::string &path)
    {
        cli::writeOutputFile(path, "the log", [&benchmark](std::ostream &out) {
            return benchmark.saveResultsToStream(out);
        });
    }

    struct ExperimentResult
    {
        ot::Benchmark::CompleteExperiment data;
        std::string log;
    };

    struct WorldResult
    {
        const WorldEntry *entry = nullptr;
        std::vector<ExperimentResult> experiments;
        double meanDirtTime = std::numeric_limits<double>::quiet_NaN();
        double budget = std::numeric_limits<double>::quiet_NaN();
    };

    /// The planners of one experiment and the read-back values of --param they were given.
    struct PlannerSet
    {
        std::vector<ob::PlannerPtr> planners;
        std::vector<std::string> names;
        std::vector<cli::PlannerParameter> parameters;
        std::set<const ob::Planner *> stopsAtFirstSolution;
    };

    /// The parameters in `applied` with one entry per name, the last one set.
    std::vector<cli::PlannerParameter> lastPerName(const std::vector<cli::PlannerParameter> &applied)
    {
        std::vector<cli::PlannerParameter> result;
        for (const cli::PlannerParameter &parameter : applied)
        {
            const auto same = std::find_if(result.begin(), result.end(),
                                           [&](const cli::PlannerParameter &p) { return p.name == parameter.name; });
            if (same != result.end())
                result.erase(same);
            result.push_back(parameter);
        }
        return result;
    }

    /// Adds a DIRT per --config and --sampler, each stopping at `budget` seconds of wall time, and at --iterations
    /// unless --time-budget is given.
    void addDirtPlanners(const CommandLine &line, const ompl_dirt::TreadedVehicleProblem &problem, double budget,
                         PlannerSet &set)
    {
        for (const std::string &configurationName : line.configurations)
        {
            const DirtConfiguration &configuration = *findConfiguration(configurationName);
            for (const std::string &samplerName : line.samplers)
            {
                const SamplerChoice &samplerChoice = *findSampler(samplerName);
                const ompl_dirt::ManeuverSamplerAllocator sampler =
                    samplerChoice.allocator(problem, line.learnedModels);
                auto dirt = std::make_shared<Budgeted<ompl_dirt::DIRT>>(problem.spaceInformation(), budget);
                ompl_dirt::configureDirt(*dirt, problem, {}, configuration.options);
                std::vector<cli::PlannerParameter> applied =
                    cli::applyPlannerParameters(*dirt, "dirt", configuration.parameters, kReservedParameters);
                set.parameters = cli::applyPlannerParameters(*dirt, "dirt", line.parameters, kReservedParameters);
                applied.insert(applied.end(), set.parameters.begin(), set.parameters.end());
                // Registered by name, so the log's "maneuver_sampler" parameter names it.
                dirt->registerManeuverSampler(samplerChoice.name, sampler);
                dirt->setManeuverSamplerName(samplerChoice.name);
                dirt->setName("DIRT-" + sampler(problem.spaceInformation().get())->name() +
                              configurationLabel(lastPerName(applied), configuration.options));
                dirt->setMaxIterations(line.timeBudget ? 0 : line.iterations);
                if (std::find(set.names.begin(), set.names.end(), dirt->getName()) != set.names.end())
                    throw UsageError("--config and --param make two DIRT configurations the same planner, " +
                                     dirt->getName());
                set.planners.push_back(dirt);
                set.names.push_back(dirt->getName());
            }
        }
    }

    /// Adds the wall-time-budgeted planners of --planners (SST, SST-OMPL, RRT), each with `budget` seconds per run.
    void addTimedPlanners(const CommandLine &line, const ompl_dirt::TreadedVehicleProblem &problem, double budget,
                          PlannerSet &set)
    {
        for (const TimedPlannerChoice *choice : line.timedPlanners())
        {
            const ob::PlannerPtr planner = choice->make(problem, budget);
            const std::vector<cli::PlannerParameter> applied =
                cli::applyPlannerParameters(*planner, choice->name, line.parameters, kReservedParameters);
            set.parameters.insert(set.parameters.end(), applied.begin(), applied.end());
            planner->setName(planner->getName() + configurationLabel(applied));
            if (choice->stopsAtFirstSolution)
                set.stopsAtFirstSolution.insert(planner.get());
            set.planners.push_back(planner);
            set.names.push_back(planner->getName());
        }
    }

    /// Sets --param in a planner of each kind that runs, on `entry`'s problem: a bad name or value is a usage
    /// error before anything runs, not after the first experiment.
    void checkPlannerParameters(const CommandLine &line, const WorldEntry &entry)
    {
        if (line.parameters.empty())
            return;
        ompl_dirt::TreadedVehicleProblem problem(entry.world, line.problem);
        PlannerSet set;
        if (line.has("dirt"))
            addDirtPlanners(line, problem, 1.0, set);
        addTimedPlanners(line, problem, 1.0, set);
    }

    /// Runs the planners of `set` on `problem` as one experiment and saves its log.
    ExperimentResult runExperiment(const CommandLine &line, const WorldEntry &entry,
                                   ompl_dirt::TreadedVehicleProblem &problem, const PlannerSet &set,
                                   const std::vector<std::pair<std::string, std::string>> &properties,
                                   double maxTime, const std::string &log, RunRecorder &recorder)
    {
        ot::Benchmark benchmark(problem.setup(), entry.world.name);
        for (const ob::PlannerPtr &planner : set.planners)
            benchmark.addPlanner(planner);
        problem.setup().setPlanner(set.planners.front());  // else SimpleSetup::setup() would allocate a default one
        recorder.attach(benchmark, set.stopsAtFirstSolution);
        addCommonParameters(benchmark, line, entry);
        for (const auto &[name, value] : properties)
        {
            const std::size_t space = name.rfind(' ');
            benchmark.addExperimentParameter(name.substr(0, space), name.substr(space + 1), value);
        }
        benchmark.addExperimentParameter(P::kPlannerParameters.name(), P::kPlannerParameters.typeName(),
                                         cli::describePlannerParameters(set.parameters));
        benchmark.benchmark(makeRequest(line, maxTime));
        ExperimentResult result{benchmark.getRecordedExperimentData(), log};
        saveLog(benchmark, log);
        return result;
    }

    WorldResult runWorld(const CommandLine &line, const WorldEntry &entry)
    {
        WorldResult result;
        result.entry = &entry;
        ompl_dirt::TreadedVehicleProblem problem(entry.world, line.problem);
        // Counts the propagation steps of every planner, samplers included: the run property "propagations".
        const auto counter = ompl_dirt::CountingStatePropagator::install(problem.spaceInformation());
        RunRecorder recorder(problem, line.seed, *counter);
        const std::string base = logBase(line.log) + "." + entry.slug;

        if (line.timeBudget)
        {
            // Equal time: every planner, DIRT included, in one experiment with the same wall time per run.
            result.budget = *line.timeBudget;
            PlannerSet set;
            if (line.has("dirt"))
                addDirtPlanners(line, problem, result.budget, set);
            addTimedPlanners(line, problem, result.budget, set);
            std::string kinds;
            for (const std::string &name : line.planners)
                kinds += (kinds.empty() ? "" : "-") + name;
            std::cout << entry.world.name << ": " << cli::join(set.names) << ", " << line.runs << " runs of "
                      << formatNumber(result.budget, 4) << " s each (--time-budget)" << std::endl;
            result.experiments.push_back(
                runExperiment(line, entry, problem, set,
                              {{P::kTimeBudget.logName(), formatNumber(result.budget)},
                               {P::kWallTimeBudget.logName(), formatNumber(result.budget, 17)}},
                              result.budget, base + "." + kinds + ".log", recorder));
            return result;
        }

        if (line.has("dirt"))
        {
            PlannerSet set;
            addDirtPlanners(line, problem, line.maxTime, set);
            std::cout << entry.world.name << ": " << cli::join(set.names) << ", " << line.runs << " runs of "
                      << line.iterations << " iterations each (cap " << formatNumber(line.maxTime) << " s per run)"
                      << std::endl;
            result.experiments.push_back(runExperiment(
                line, entry, problem, set, {{P::kIterationBudget.logName(), std::to_string(line.iterations)}},
                line.maxTime, base + ".dirt.log", recorder));
            const std::vector<double> times = recorder.dirtPlanningTimes(set.names.front());
            double sum = 0;
            for (double t : times)
                sum += t;
            if (!times.empty())
                result.meanDirtTime = sum / static_cast<double>(times.size());
        }

        if (!line.timedPlanners().empty())
        {
            result.budget = line.budget ? *line.budget : line.timeFactor * result.meanDirtTime;
            if (!(std::isfinite(result.budget) && result.budget > 0))
                throw std::runtime_error("no DIRT run finished on " + entry.world.name +
                                         ", so there is no wall-time budget for the other planners");
            PlannerSet set;
            addTimedPlanners(line, problem, result.budget, set);
            std::string kinds;
            for (const TimedPlannerChoice *choice : line.timedPlanners())
                kinds += (kinds.empty() ? "" : "-") + choice->name;
            std::cout << entry.world.name << ": " << cli::join(set.names) << ", " << line.runs << " runs of "
                      << formatNumber(result.budget, 4) << " s each"
                      << (line.budget ? " (--budget)" : " (" + formatNumber(line.timeFactor) + " x mean DIRT time)")
                      << std::endl;
            result.experiments.push_back(
                runExperiment(line, entry, problem, set,
                              {{P::kWallTimeBudget.logName(), formatNumber(result.budget, 17)},
                               {P::kTimeFactor.logName(), formatNumber(line.timeFactor)},
                               {P::kMeanDirtTime.logName(), formatNumber(result.meanDirtTime, 17)}},
                              result.budget, base + "." + kinds + ".log", recorder));
        }
        return result;
    }

    // ---- Summary -------------------------------------------------------------------------------------------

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
        if (std::isnan(value))
            return "n/a";
        if (std::isinf(value))
            return "none";
        return cli::formatFixed(value, decimals);
    }

    void printSummary(const WorldResult &result)
    {
        const WorldEntry &entry = *result.entry;
        std::cout << "\n" << entry.world.name << " (" << entry.source << ")";
        if (std::isfinite(result.meanDirtTime))
            std::cout << ": mean DIRT planning time " << cell(result.meanDirtTime, 4) << " s per run";
        if (std::isfinite(result.budget))
            std::cout << ", SST/RRT budget " << cell(result.budget, 4) << " s per run";
        std::cout << "\n";
        std::cout << std::left << std::setw(20) << "planner" << std::setw(10) << "solved" << std::setw(30)
                  << "median first solution (s)" << "mean final cost (s)\n";
        for (const ExperimentResult &experiment : result.experiments)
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
                std::cout << std::left << std::setw(20) << cli::plannerLabel(planner.name) << std::setw(10)
                          << solvedText << std::setw(30) << cell(cli::median(firstTimes), 4)
                          << cell(solved > 0 ? costSum / static_cast<double>(solved) : kInfinity, 2) << "\n";
            }
        std::cout << std::right;
    }

    std::string cpuModel()
    {
        std::ifstream cpuinfo("/proc/cpuinfo");
        std::string text;
        while (std::getline(cpuinfo, text))
            if (text.rfind("model name", 0) == 0)
            {
                const std::size_t colon = text.find(':');
                if (colon != std::string::npos)
                {
                    std::string model = text.substr(colon + 1);
                    model.erase(0, model.find_first_not_of(" \t"));
                    return model;
                }
            }
        return "unknown CPU";
    }

    void printMachine()
    {
        std::cout << "machine: " << cpuModel() << ", " << std::thread::hardware_concurrency()
                  << " hardware threads; OMPL " << omplVersion() << " (OMPL_VERSION_VALUE " << OMPL_VERSION_VALUE
                  << "); build " << OMPL_DIRT_BUILD_TYPE
                  << "; planning is single-threaded\n";
    }

    int benchmarkAll(const CommandLine &line)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const std::vector<WorldEntry> worlds = loadWorlds(line);
        const auto start = std::chrono::steady_clock::now();
        std::vector<WorldResult> results;
        for (const WorldEntry &entry : worlds)
            results.push_back(runWorld(line, entry));
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

        for (const WorldResult &result : results)
            printSummary(result);
        std::cout << "\n";
        printMachine();
        std::cout << "total wall time: " << cell(wall, 1) << " s\n";
        std::cout << "logs:";
        for (const WorldResult &result : results)
            for (const ExperimentResult &experiment : result.experiments)
                std::cout << " " << experiment.log;
        std::cout << "\n";
        std::cout.flush();
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    CommandLine line;
    // What fails before benchmarking (the command line, a world file) is the user's to fix: exit 2 for any error.
    const int checked = cli::runReportingErrors(kProgram, kExitUsage, [&] {
        line = parseCommandLine(argc, argv);
        if (!line.help)
            checkPlannerParameters(line, loadWorlds(line).front());  // loaded (and checked) before anything runs
        return kExitOk;
    });
    if (checked != kExitOk)
        return checked;
    if (line.help)
    {
        printHelp(std::cout);
        return kExitOk;
    }
    return cli::runReportingErrors(kProgram, kExitFailure, [&] { return benchmarkAll(line); });
}
