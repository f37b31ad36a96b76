#include "experiment/BenchmarkRunner.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "experiment/BenchmarkPlanners.h"
#include "experiment/Machine.h"
#include "experiment/ResumableExperiment.h"
#include "experiment/RunProgress.h"
#include "experiment/RunRecorder.h"
#include "experiment/ExperimentProperties.h"
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/session/PlanSession.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

namespace ompl_dirt::benchmark
{
    namespace ot = ompl::tools;
    namespace fs = std::filesystem;
    namespace P = properties;
    using cli::formatNumber;

    namespace
    {
        std::string logBase(const std::string &log)
        {
            const std::string suffix = ".log";
            if (log.size() > suffix.size() && log.compare(log.size() - suffix.size(), suffix.size(), suffix) == 0)
                return log.substr(0, log.size() - suffix.size());
            return log;
        }

        std::string integratorName(Integrator integrator)
        {
            return integrator == Integrator::Euler ? "euler" : "rk4";
        }

        using Properties = std::map<std::string, std::string>;

        void addProperty(Properties &properties, const ExperimentProperty &property, const std::string &value)
        {
            properties[property.logName()] = value;
        }

        /// The experiment name of `world`, loaded from `spec`: the [problem]'s name, else the world's own, else (a
        /// file without a name line) the file's stem; blanks become '_', since ompl_benchmark_statistics keeps only
        /// the last word of an experiment's name.
        std::string experimentName(const ProblemSpec &spec, const World &world)
        {
            std::string name = spec.name.empty() ? world.name : spec.name;
            if (spec.name.empty() && world.name == World{}.name && fs::is_regular_file(spec.world))
                name = fs::path(spec.world).stem().string();
            for (char &c : name)
                if (std::isspace(static_cast<unsigned char>(c)))
                    c = '_';
            return name.empty() ? World{}.name : name;
        }

        /// The world of `spec` with its start and goal overrides, named experimentName(). An error names the
        /// [problem] of a configuration file.
        World loadProblem(const ProblemSpec &spec, const Footprint &footprint)
        {
            try
            {
                World world = loadWorldByPathOrName(spec.world, footprint, spec.maps);
                if (spec.poses.any())
                    world = withStartAndGoal(world, spec.poses,
                                             spec.world + " with the start and goal of its [problem]", footprint);
                world.name = experimentName(spec, world);
                return world;
            }
            catch (const PlanError &e)
            {
                if (spec.origin.empty())
                    throw;
                throw cli::UsageError(spec.origin + ": " + e.detail());
            }
            catch (const std::exception &e)
            {
                if (spec.origin.empty())
                    throw;
                throw cli::UsageError(spec.origin + ": " + cli::withoutFlag(e.what(), "world"));
            }
        }

        /// What every log's setup records besides the problem and the planners: the command line and the
        /// configuration file's text ("|>>>", which would end the setup in the log, is spelled "| >>>").
        std::string setupNotes(const BenchmarkOptions &options)
        {
            std::string notes;
            if (!options.commandLine.empty())
                notes += "ompl_dirt_benchmark " + options.commandLine + "\n";
            if (!options.configurationFile.empty())
            {
                std::string text = options.configurationText;
                for (std::size_t at = text.find("|>>>"); at != std::string::npos; at = text.find("|>>>", at))
                    text.replace(at, 4, "| >>>");
                if (!text.empty() && text.back() != '\n')
                    text += '\n';
                notes += "Configuration file " + options.configurationFile + ":\n" + text;
            }
            return notes;
        }

        ot::Benchmark::Request makeRequest(const BenchmarkOptions &options, const WorldEntry &entry, double maxTime)
        {
            const auto runs = static_cast<unsigned int>(entry.runs.size());
            // The Benchmark stops a run when the process's memory grows by options.memoryLimit over its start.
            ot::Benchmark::Request request(maxTime, options.memoryLimit, runs, options.progressInterval);
            request.displayProgress = false;
            request.saveConsoleOutput = false;  // would write ompl_<host>_<date>.console into the working directory
            request.simplify = false;
            return request;
        }

        /// The mean "planning time" of the runs of the DIRT named `dirt` (without OMPL's "control_") in `experiment`,
        /// a run without one left out; NaN without any.
        double meanPlanningTime(const Experiment &experiment, const std::string &dirt)
        {
            double sum = 0;
            std::size_t count = 0;
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.planners)
                if (planner.name == "control_" + dirt)
                    for (const ot::Benchmark::RunProperties &run : planner.runs)
                        if (const auto time = run.find(P::kPlanningTime.logName()); time != run.end())
                        {
                            sum += std::stod(time->second);
                            ++count;
                        }
            return count == 0 ? std::numeric_limits<double>::quiet_NaN() : sum / static_cast<double>(count);
        }

        /// The wall time of an SST or RRT run: --budget, else --time-factor x the mean DIRT planning time.
        double timedBudget(const BenchmarkOptions &options, double meanDirtTime)
        {
            return options.budget ? *options.budget : options.timeFactor * meanDirtTime;
        }

        /// "30 runs", or a shard's "runs 15 to 29 (shard 2/4)".
        std::string runsText(const BenchmarkOptions &options, const WorldEntry &entry)
        {
            if (!options.shard.sharded())
                return std::to_string(entry.runs.size()) + " runs";
            const std::string shard = " (shard " + options.shard.text() + ")";
            if (entry.runs.size() == 1)
                return "run " + std::to_string(entry.runs.begin) + shard;
            return "runs " + std::to_string(entry.runs.begin) + " to " + std::to_string(entry.runs.end - 1) + shard;
        }

        /// How the runs of an experiment are budgeted.
        enum class Budget
        {
            EqualTime,   ///< --time-budget: every planner, DIRT included, the same wall time per run
            Iterations,  ///< DIRT's runs: the iteration budget (and the safety cap options.maxTime)
            WallTime     ///< SST's and RRT's runs: --budget, or --time-factor x the mean DIRT time
        };

        /// One experiment of a world: its planners, its budget and its log.
        struct ExperimentSpec
        {
            Budget budget = Budget::Iterations;
            PlannerSet set;
            double wallTime = 0.0;      ///< EqualTime and WallTime: the wall time of one run (s)
            double meanDirtTime = 0.0;  ///< WallTime: the mean DIRT planning time it came from (NaN without one)
            std::string log;
        };

        /// The properties of the wall-time budget that SST and RRT get from DIRT's mean planning time `mean`.
        void addWallTimeBudget(Properties &properties, const BenchmarkOptions &options, double mean)
        {
            addProperty(properties, P::kWallTimeBudget, formatNumber(timedBudget(options, mean), 17));
            addProperty(properties, P::kTimeFactor, formatNumber(options.timeFactor));
            addProperty(properties, P::kMeanDirtTime, formatNumber(mean, 17));
        }

        /// Every experiment property of `spec`'s experiment, the one place they are assembled. Planner Arena shows
        /// the runs of every experiment of one name (the world's) only when all of them carry the same experiment
        /// properties, so a DIRT experiment followed by SST or RRT records the budget it gives them (once its runs
        /// are done: closeDirtExperiment()), and theirs records DIRT's iteration budget.
        Properties experimentProperties(const BenchmarkOptions &options, const WorldEntry &entry,
                                        const ExperimentSpec &spec)
        {
            Properties properties;
            addProperty(properties, P::kBaseSeed, std::to_string(options.seed));
            addProperty(properties, P::kWorldSource, entry.source);
            addProperty(properties, P::kIntegrator, integratorName(options.problem.vehicle.integrator));
            addProperty(properties, P::kPropagationStep, formatNumber(options.problem.propagationStep));
            addProperty(properties, P::kMinSteps, std::to_string(options.problem.minControlSteps));
            addProperty(properties, P::kMaxSteps, std::to_string(options.problem.maxControlSteps));
            addProperty(properties, P::kBuildType, buildType());
            // From the version macros, as the log's first line: Debian's OMPL_VERSION is empty.
            addProperty(properties, P::kOmplVersion, omplVersion());
            addProperty(properties, P::kOmplDirtVersion, omplDirtVersion());
            if (!options.configurationFile.empty())
                addProperty(properties, P::kConfigurationFile, options.configurationFile);
            if (options.shard.sharded())
            {
                addProperty(properties, P::kShard, options.shard.text());
                addProperty(properties, P::kShardFirstRun, std::to_string(entry.runs.begin));
            }
            const std::string iterations = std::to_string(options.iterations);
            switch (spec.budget)
            {
                case Budget::EqualTime:
                    addProperty(properties, P::kTimeBudget, formatNumber(spec.wallTime));
                    addProperty(properties, P::kWallTimeBudget, formatNumber(spec.wallTime, 17));
                    break;
                case Budget::Iterations:
                    addProperty(properties, P::kIterationBudget, iterations);
                    break;
                case Budget::WallTime:
                    addWallTimeBudget(properties, options, spec.meanDirtTime);
                    if (options.has("dirt"))
                        addProperty(properties, P::kIterationBudget, iterations);
                    break;
            }
            addProperty(properties, P::kPlannerParameters, describePlannerParameters(spec.set.parameters));
            return properties;
        }

        /// "Greedy: DIRT-Random, 30 runs of 50000 iterations each (cap 60 s per run)": the experiment's line on the
        /// progress stream.
        std::string experimentTitle(const BenchmarkOptions &options, const WorldEntry &entry,
                                    const ExperimentSpec &spec)
        {
            const std::string head = entry.world.name + ": " + cli::join(spec.set.names) + ", " +
                                     runsText(options, entry) + " of ";
            switch (spec.budget)
            {
                case Budget::EqualTime:
                    return head + formatNumber(spec.wallTime, 4) + " s each (--time-budget)";
                case Budget::Iterations:
                    return head + std::to_string(options.iterations) + " iterations each (cap " +
                           formatNumber(options.maxTime) + " s per run)";
                case Budget::WallTime:
                    return head + formatNumber(spec.wallTime, 4) + " s each" +
                           (options.budget ? " (--budget)"
                                           : " (" + formatNumber(options.timeFactor) + " x mean DIRT time)");
            }
            return head;
        }

        /// What the experiments of one world share: the options, the world, its problem and the progress outputs.
        struct WorldRun
        {
            const BenchmarkOptions &options;
            const WorldEntry &entry;
            TreadedVehicleProblem &problem;
            RunRecorder &recorder;
            const std::function<bool()> &stop;
            std::ostream &progress;
            RunProgress *runs;
            WorldResult &result;
        };

        /// Runs `spec`'s planners as one experiment (ResumableExperiment.h) and adds it to the world's result;
        /// false, with the result's interruption set, when `stop` interrupted it.
        bool runExperiment(WorldRun &world, const ExperimentSpec &spec)
        {
            const BenchmarkOptions &options = world.options;
            const WorldEntry &entry = world.entry;
            ExperimentPlan plan;
            plan.name = entry.world.name;
            plan.setupNotes = setupNotes(options);
            plan.log = spec.log;
            plan.request =
                makeRequest(options, entry, spec.budget == Budget::Iterations ? options.maxTime : spec.wallTime);
            plan.firstRun = static_cast<unsigned int>(entry.runs.begin);
            plan.resume = options.resume;
            plan.properties = experimentProperties(options, entry, spec);
            if (spec.budget == Budget::Iterations && !timedPlanners(options).empty())
            {
                // The budget DIRT's runs give SST and RRT, known once they are done.
                for (const ExperimentProperty &property : {P::kMeanDirtTime, P::kWallTimeBudget, P::kTimeFactor})
                    plan.closingProperties.push_back(property.logName());
                plan.close = [&options, dirt = spec.set.names.front()](Experiment &data) {
                    addWallTimeBudget(data.parameters, options, meanPlanningTime(data, dirt));
                };
            }
            // Else SimpleSetup::setup() would allocate a default planner.
            world.problem.setup().setPlanner(spec.set.planners.front());
            ResumableExperiment experiment(world.problem, spec.set, plan);
            world.progress << experimentTitle(options, entry, spec) << std::endl;
            if (!experiment.resumedFrom().empty())
                world.progress << "  resumed from " << experiment.resumedFrom() << ": " << experiment.resumedRuns()
                               << " of " << entry.runs.size() * spec.set.planners.size() << " runs finished"
                               << std::endl;
            RunFinished finished;
            if (world.runs != nullptr)
            {
                world.runs->resumed(experiment.resumedRuns());
                finished = [runs = world.runs, &entry](const std::string &planner, unsigned int run,
                                                       const ot::Benchmark::RunProperties &properties) {
                    runs->finished(entry.world.name, planner, run, properties);
                };
            }
            ExperimentOutcome outcome = experiment.run(world.recorder, world.stop, finished);
            if (outcome.interrupted)
            {
                std::error_code error;
                const std::string partial = partialLogPath(spec.log);
                world.result.interruption = Interruption{entry.world.name, outcome.interruptedPlanner,
                                                         outcome.interruptedRun,
                                                         fs::exists(partial, error) ? partial : ""};
                return false;
            }
            world.result.experiments.push_back({std::move(outcome.data), spec.log});
            return true;
        }

        /// Whether any experiment of `worlds` has a log or a partial log.
        bool anyLogExists(const BenchmarkOptions &options, const std::vector<WorldEntry> &worlds)
        {
            std::error_code error;
            for (const WorldEntry &entry : worlds)
                for (const std::string &log : experimentLogs(options, entry))
                    if (fs::exists(log, error) || fs::exists(partialLogPath(log), error))
                        return true;
            return false;
        }

        /// Each world's cells of options.shard (see loadWorlds()).
        void assignShardRuns(const BenchmarkOptions &options, std::vector<WorldEntry> &worlds)
        {
            const unsigned long long cells = worlds.size() * static_cast<unsigned long long>(options.runs);
            if (options.shard.count > cells)
                throw cli::UsageError("--shard " + options.shard.text() + ": " + std::to_string(cells) +
                                      " (world, run) cells cannot fill " + std::to_string(options.shard.count) +
                                      " shards; use at most " + std::to_string(cells));
            const cli::ItemRange items = cli::shardItems(options.shard, cells);
            for (std::size_t w = 0; w < worlds.size(); ++w)
            {
                const unsigned long long first = w * options.runs, end = first + options.runs;
                const unsigned long long begin = std::clamp(items.begin, first, end);
                worlds[w].runs = {begin - first, std::clamp(items.end, begin, end) - first};
            }
        }
    }  // namespace

    std::vector<WorldEntry> loadWorlds(const BenchmarkOptions &options)
    {
        const Footprint footprint{options.problem.vehicle.bodyLength, options.problem.vehicle.bodyWidth};
        std::vector<WorldEntry> worlds;
        if (options.problems.empty() && options.randomWorlds.empty())
            for (const std::string &name : defaultWorldNames())
                worlds.push_back({defaultWorld(name), "embedded", "", {}});
        else
            for (const ProblemSpec &spec : options.problems)
                worlds.push_back({loadProblem(spec, footprint), spec.world, "", {}});
        if (!options.randomWorlds.empty())
            for (std::uint32_t k = options.randomWorlds[1]; k < options.randomWorlds[2]; ++k)
            {
                const std::string source =
                    "random " + std::to_string(options.randomWorlds[0]) + ":" + std::to_string(k);
                worlds.push_back({generateRandomWorld(options.randomWorlds[0], k), source, "", {}});
            }
        // Experiment names and log names, each unique: runs of two experiments of one name would merge in a
        // database, and two logs of one name would overwrite each other.
        std::set<std::string> names, slugs;
        for (WorldEntry &entry : worlds)
        {
            const std::string name = entry.world.name;
            for (int i = 2; names.count(entry.world.name) != 0; ++i)
                entry.world.name = name + "-" + std::to_string(i);
            names.insert(entry.world.name);
            const std::string slug = cli::slugOf(name, "world");
            entry.slug = slug;
            for (int i = 2; slugs.count(entry.slug) != 0; ++i)
                entry.slug = slug + "-" + std::to_string(i);
            slugs.insert(entry.slug);
        }
        assignShardRuns(options, worlds);
        return worlds;
    }

    void checkBeforeRunning(const BenchmarkOptions &options, const WorldEntry &entry)
    {
        TreadedVehicleProblem problem(entry.world, options.problem);
        PlannerSet set;
        if (options.has("dirt"))
            addDirtPlanners(options, problem, treadedSamplerRegistry(problem, options.models), 1.0, set);
        addTimedPlanners(options, problem, 1.0, set);
    }

    std::vector<std::string> experimentLogs(const BenchmarkOptions &options, const WorldEntry &entry)
    {
        const std::string base = logBase(options.log) + "." + entry.slug;
        const std::string end = (options.shard.sharded() ? "." + options.shard.label() : std::string()) + ".log";
        if (options.timeBudget)
            return {base + "." + cli::join(options.planners, "-") + end};
        std::vector<std::string> logs;
        if (options.has("dirt"))
            logs.push_back(base + ".dirt" + end);
        std::vector<std::string> timed;
        for (const PlannerKind *kind : timedPlanners(options))
            timed.push_back(kind->name);
        if (!timed.empty())
            logs.push_back(base + "." + cli::join(timed, "-") + end);
        return logs;
    }

    void checkResumable(const BenchmarkOptions &options, const std::vector<WorldEntry> &worlds)
    {
        // A shard of a resubmitted sweep may never have started: it starts now (the other shards still refuse the
        // logs of other flags).
        if (options.resume && !options.shard.sharded() && !anyLogExists(options, worlds))
            throw cli::UsageError("--resume: nothing to resume, no log of this command and no partial log (" +
                                  partialLogPath(experimentLogs(options, worlds.front()).front()) +
                                  ", ...) exists; run without --resume to start");
    }

    WorldResult runWorld(const BenchmarkOptions &options, const WorldEntry &entry, std::ostream &progress,
                         const std::function<bool()> &stop, RunProgress *runs)
    {
        WorldResult result;
        result.entry = &entry;
        TreadedVehicleProblem problem(entry.world, options.problem);
        // Counts the propagation steps of every planner, samplers included: the run property "propagations".
        const auto counter = CountingStatePropagator::install(problem.spaceInformation());
        RunRecorder recorder(problem, options.seed, *counter);
        // One registry for the world: a learned sampler's model and local maps are made once for all its DIRTs.
        const ManeuverSamplerRegistry samplers = treadedSamplerRegistry(problem, options.models);
        const std::vector<std::string> logs = experimentLogs(options, entry);

        WorldRun world{options, entry, problem, recorder, stop, progress, runs, result};
        if (options.timeBudget)
        {
            // Equal time: every planner, DIRT included, in one experiment with the same wall time per run.
            ExperimentSpec spec;
            spec.budget = Budget::EqualTime;
            spec.wallTime = result.budget = *options.timeBudget;
            spec.log = logs.front();
            if (options.has("dirt"))
                addDirtPlanners(options, problem, samplers, spec.wallTime, spec.set);
            addTimedPlanners(options, problem, spec.wallTime, spec.set);
            runExperiment(world, spec);
            return result;
        }
        if (options.has("dirt"))
        {
            ExperimentSpec spec;
            spec.log = logs.front();
            addDirtPlanners(options, problem, samplers, options.maxTime, spec.set);
            if (!runExperiment(world, spec))
                return result;
            result.meanDirtTime = meanPlanningTime(result.experiments.back().data, spec.set.names.front());
        }
        if (!timedPlanners(options).empty())
        {
            ExperimentSpec spec;
            spec.budget = Budget::WallTime;
            spec.wallTime = result.budget = timedBudget(options, result.meanDirtTime);
            spec.meanDirtTime = result.meanDirtTime;
            spec.log = logs.back();
            if (!(std::isfinite(spec.wallTime) && spec.wallTime > 0))
                throw std::runtime_error("no DIRT run finished on " + entry.world.name +
                                         ", so there is no wall-time budget for the other planners");
            addTimedPlanners(options, problem, spec.wallTime, spec.set);
            runExperiment(world, spec);
        }
        return result;
    }

    BenchmarkResult runBenchmark(const BenchmarkOptions &options, std::ostream &progress,
                                 const std::function<bool()> &stop, std::ostream *runLines)
    {
        BenchmarkResult result;
        result.worlds = loadWorlds(options);
        const std::size_t planners = plannerInstances(options).size();
        unsigned long long totalRuns = 0;
        for (const WorldEntry &entry : result.worlds)
            totalRuns += entry.runs.size() * planners;
        std::optional<RunProgress> runs;
        if (runLines != nullptr)
            runs.emplace(*runLines, totalRuns);
        const auto start = std::chrono::steady_clock::now();
        for (const WorldEntry &entry : result.worlds)
        {
            if (entry.runs.size() == 0)
                continue;  // none of its runs is in this shard
            result.results.push_back(runWorld(options, entry, progress, stop, runs ? &*runs : nullptr));
            if (result.results.back().interruption)
            {
                result.interruption = result.results.back().interruption;
                result.interruption->resumable = anyLogExists(options, result.worlds);
                break;
            }
        }
        result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
    }
}  // namespace ompl_dirt::benchmark
