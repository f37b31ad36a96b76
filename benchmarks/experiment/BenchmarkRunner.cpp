#include "experiment/BenchmarkRunner.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "experiment/BenchmarkPlanners.h"
#include "experiment/Machine.h"
#include "experiment/RunRecorder.h"
#include "ompl_dirt/planner/RunProperties.h"
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <chrono>
#include <cmath>
#include <set>
#include <stdexcept>

namespace ompl_dirt::benchmark
{
    namespace ot = ompl::tools;
    namespace P = properties;
    using cli::formatNumber;

    namespace
    {
        // ompl::tools::Benchmark stops a run when the whole process's memory grows by this much over its start; it is
        // not a budget here, so it is set out of reach.
        constexpr double kMemoryLimitMb = 1024.0 * 1024.0;

        void addProperty(ot::Benchmark &benchmark, const ExperimentProperty &property, const std::string &value)
        {
            benchmark.addExperimentParameter(property.name(), property.typeName(), value);
        }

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

        void addCommonParameters(ot::Benchmark &benchmark, const BenchmarkOptions &options, const WorldEntry &entry)
        {
            addProperty(benchmark, P::kBaseSeed, std::to_string(options.seed));
            addProperty(benchmark, P::kWorldSource, entry.source);
            addProperty(benchmark, P::kIntegrator, integratorName(options.problem.vehicle.integrator));
            addProperty(benchmark, P::kPropagationStep, formatNumber(options.problem.propagationStep));
            addProperty(benchmark, P::kMinSteps, std::to_string(options.problem.minControlSteps));
            addProperty(benchmark, P::kMaxSteps, std::to_string(options.problem.maxControlSteps));
            addProperty(benchmark, P::kBuildType, buildType());
            // The log's own "OMPL version" line is empty with Debian's OMPL_VERSION.
            addProperty(benchmark, P::kOmplVersion, omplVersion());
        }

        ot::Benchmark::Request makeRequest(const BenchmarkOptions &options, double maxTime)
        {
            ot::Benchmark::Request request(maxTime, kMemoryLimitMb, options.runs, options.progressInterval);
            request.displayProgress = false;
            request.saveConsoleOutput = false;  // would write ompl_<host>_<date>.console into the working directory
            request.simplify = false;
            return request;
        }

        void saveLog(const ot::Benchmark &benchmark, const std::string &path)
        {
            cli::writeOutputFile(path, "the log",
                                 [&benchmark](std::ostream &out) { return benchmark.saveResultsToStream(out); });
        }

        /// Runs the planners of `set` on `problem` as one experiment and saves its log.
        ExperimentResult runExperiment(const BenchmarkOptions &options, const WorldEntry &entry,
                                       TreadedVehicleProblem &problem, const PlannerSet &set,
                                       const std::vector<std::pair<ExperimentProperty, std::string>> &properties,
                                       double maxTime, const std::string &log, RunRecorder &recorder)
        {
            ot::Benchmark benchmark(problem.setup(), entry.world.name);
            for (const ob::PlannerPtr &planner : set.planners)
                benchmark.addPlanner(planner);
            problem.setup().setPlanner(set.planners.front());  // else SimpleSetup::setup() would allocate a default one
            recorder.attach(benchmark, set.stopsAtFirstSolution);
            addCommonParameters(benchmark, options, entry);
            for (const auto &[property, value] : properties)
                addProperty(benchmark, property, value);
            addProperty(benchmark, P::kPlannerParameters, cli::describePlannerParameters(set.parameters));
            benchmark.benchmark(makeRequest(options, maxTime));
            ExperimentResult result{benchmark.getRecordedExperimentData(), log};
            saveLog(benchmark, log);
            return result;
        }
    }  // namespace

    std::vector<WorldEntry> loadWorlds(const BenchmarkOptions &options)
    {
        const Footprint footprint{options.problem.vehicle.bodyLength, options.problem.vehicle.bodyWidth};
        std::vector<WorldEntry> worlds;
        if (options.worlds.empty() && options.randomWorlds.empty())
            for (const std::string &name : defaultWorldNames())
                worlds.push_back({defaultWorld(name), "embedded", ""});
        else
            for (const std::string &spec : options.worlds)
                worlds.push_back({cli::loadWorldByPathOrName(spec, footprint), spec, ""});
        if (!options.randomWorlds.empty())
            for (std::uint32_t k = options.randomWorlds[1]; k < options.randomWorlds[2]; ++k)
                worlds.push_back({generateRandomWorld(options.randomWorlds[0], k),
                                  "random " + std::to_string(options.randomWorlds[0]) + ":" + std::to_string(k), ""});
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

    void checkBeforeRunning(const BenchmarkOptions &options, const WorldEntry &entry)
    {
        TreadedVehicleProblem problem(entry.world, options.problem);
        PlannerSet set;
        if (options.has("dirt"))
            addDirtPlanners(options, problem, treadedSamplerRegistry(problem, options.models), 1.0, set);
        addTimedPlanners(options, problem, 1.0, set);
    }

    WorldResult runWorld(const BenchmarkOptions &options, const WorldEntry &entry, std::ostream &progress)
    {
        WorldResult result;
        result.entry = &entry;
        TreadedVehicleProblem problem(entry.world, options.problem);
        // Counts the propagation steps of every planner, samplers included: the run property "propagations".
        const auto counter = CountingStatePropagator::install(problem.spaceInformation());
        RunRecorder recorder(problem, options.seed, *counter);
        // One registry for the world: a learned sampler's model and local maps are made once for all its DIRTs.
        const ManeuverSamplerRegistry samplers = treadedSamplerRegistry(problem, options.models);
        const std::string base = logBase(options.log) + "." + entry.slug;

        if (options.timeBudget)
        {
            // Equal time: every planner, DIRT included, in one experiment with the same wall time per run.
            result.budget = *options.timeBudget;
            PlannerSet set;
            if (options.has("dirt"))
                addDirtPlanners(options, problem, samplers, result.budget, set);
            addTimedPlanners(options, problem, result.budget, set);
            std::string kinds;
            for (const std::string &name : options.planners)
                kinds += (kinds.empty() ? "" : "-") + name;
            progress << entry.world.name << ": " << cli::join(set.names) << ", " << options.runs << " runs of "
                     << formatNumber(result.budget, 4) << " s each (--time-budget)" << std::endl;
            result.experiments.push_back(runExperiment(options, entry, problem, set,
                                                       {{P::kTimeBudget, formatNumber(result.budget)},
                                                        {P::kWallTimeBudget, formatNumber(result.budget, 17)}},
                                                       result.budget, base + "." + kinds + ".log", recorder));
            return result;
        }

        if (options.has("dirt"))
        {
            PlannerSet set;
            addDirtPlanners(options, problem, samplers, options.maxTime, set);
            progress << entry.world.name << ": " << cli::join(set.names) << ", " << options.runs << " runs of "
                     << options.iterations << " iterations each (cap " << formatNumber(options.maxTime) << " s per run)"
                     << std::endl;
            result.experiments.push_back(runExperiment(
                options, entry, problem, set, {{P::kIterationBudget, std::to_string(options.iterations)}},
                options.maxTime, base + ".dirt.log", recorder));
            const std::vector<double> times = recorder.dirtPlanningTimes(set.names.front());
            double sum = 0;
            for (double t : times)
                sum += t;
            if (!times.empty())
                result.meanDirtTime = sum / static_cast<double>(times.size());
        }

        if (!timedPlanners(options).empty())
        {
            result.budget = options.budget ? *options.budget : options.timeFactor * result.meanDirtTime;
            if (!(std::isfinite(result.budget) && result.budget > 0))
                throw std::runtime_error("no DIRT run finished on " + entry.world.name +
                                         ", so there is no wall-time budget for the other planners");
            PlannerSet set;
            addTimedPlanners(options, problem, result.budget, set);
            std::string kinds;
            for (const TimedPlannerChoice *choice : timedPlanners(options))
                kinds += (kinds.empty() ? "" : "-") + choice->name;
            progress << entry.world.name << ": " << cli::join(set.names) << ", " << options.runs << " runs of "
                     << formatNumber(result.budget, 4) << " s each"
                     << (options.budget ? " (--budget)"
                                        : " (" + formatNumber(options.timeFactor) + " x mean DIRT time)")
                     << std::endl;
            result.experiments.push_back(runExperiment(options, entry, problem, set,
                                                       {{P::kWallTimeBudget, formatNumber(result.budget, 17)},
                                                        {P::kTimeFactor, formatNumber(options.timeFactor)},
                                                        {P::kMeanDirtTime, formatNumber(result.meanDirtTime, 17)}},
                                                       result.budget, base + "." + kinds + ".log", recorder));
        }
        return result;
    }
    BenchmarkResult runBenchmark(const BenchmarkOptions &options, std::ostream &progress)
    {
        BenchmarkResult result;
        result.worlds = loadWorlds(options);
        const auto start = std::chrono::steady_clock::now();
        for (const WorldEntry &entry : result.worlds)
            result.results.push_back(runWorld(options, entry, progress));
        result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
    }
}  // namespace ompl_dirt::benchmark
