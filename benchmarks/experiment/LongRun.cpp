#include "experiment/LongRun.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/planner/ProcessMemory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/session/PlanSession.h"
#include "ompl_dirt/session/PlannerTable.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <limits>

namespace ompl_dirt::benchmark
{
    namespace ob = ompl::base;

    namespace
    {
        /// CPU seconds of the calling thread: the planning thread's own time, which other processes on a shared
        /// machine do not stretch as they stretch wall time.
        double threadCpuSeconds()
        {
            timespec now{};
            clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
            return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
        }

        std::string rateCell(double rate)
        {
            return cli::formatCell(rate, 0, "n/a", "n/a");
        }
    }  // namespace

    double LongRunResult::rateRetained() const
    {
        if (rates.size() < 2 || !(rates.front().rate > 0.0))
            return std::numeric_limits<double>::quiet_NaN();
        return rates.back().rate / rates.front().rate;
    }

    std::vector<unsigned long long> longRunCheckpoints(unsigned long long iterations)
    {
        std::vector<unsigned long long> checkpoints;
        for (const unsigned long long at : {iterations / 20, iterations / 5, iterations})
            if (at >= longRunWindow(iterations) && (checkpoints.empty() || at > checkpoints.back()))
                checkpoints.push_back(at);
        return checkpoints;
    }

    unsigned long long longRunWindow(unsigned long long iterations)
    {
        return std::max<unsigned long long>(1, iterations / 100);
    }

    void requireSamplerModels(const std::vector<std::string> &samplers, const std::string &directory)
    {
        const LearnedModels check = LearnedModels::fromDirectory(directory);
        for (const NetworkArchitecture architecture : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
            for (const LearnedMode mode : {LearnedMode::Exploit, LearnedMode::All})
            {
                const std::string name = ManeuverSamplerRegistry::nameOf(learnedSamplerLabel(architecture, mode));
                if (std::find(samplers.begin(), samplers.end(), name) == samplers.end())
                    continue;
                try
                {
                    if (!check.model(architecture))
                        throw cli::UsageError("--models: no " + architectureName(architecture) + " model for '" + name +
                                              "'");
                }
                catch (const ModelFileError &e)
                {
                    throw cli::UsageError(std::string("--models: ") + e.what());
                }
            }
    }

    void requireDirtParameters(const std::vector<PlannerParameter> &parameters, const ProblemOptions &problem)
    {
        if (parameters.empty())
            return;
        TreadedVehicleProblem probe(defaultWorld("Greedy"), problem);
        applyPlannerParameters(*makeDirt(probe), "dirt", parameters, reservedParameters());
    }

    LongRunResult runLongRun(const LongRunRequest &request)
    {
        const auto wallStart = std::chrono::steady_clock::now();
        const double cpuStart = threadCpuSeconds();
        reseedOmpl(request.seed);
        // The peak from here on: what earlier runs freed is given back first, so that it does not count as this run's.
        malloc_trim(0);
        const bool peakReset = resetPeakResidentMemory();

        const ProblemOptions &options = request.problem;
        const World world =
            loadWorldByPathOrName(request.world, {options.vehicle.bodyLength, options.vehicle.bodyWidth});
        TreadedVehicleProblem problem(world, options);
        const std::shared_ptr<DIRT> dirt = makeDirt(problem, LearnedModels::fromDirectory(request.modelDirectory));
        selectSampler(*dirt, request.sampler);
        applyPlannerParameters(*dirt, "dirt", request.parameters, reservedParameters());
        problem.setup().setPlanner(dirt);
        problem.setup().setup();

        LongRunResult result;
        result.world = request.world;
        result.sampler = request.sampler;
        unsigned long long done = 0;
        const auto solveTo = [&](unsigned long long iteration) {
            // In pieces of at most what max_iterations (an unsigned int) can say.
            while (done < iteration)
            {
                const auto piece = static_cast<unsigned int>(
                    std::min<unsigned long long>(iteration - done, std::numeric_limits<unsigned int>::max()));
                dirt->setMaxIterations(piece);
                dirt->solve(ob::plannerNonTerminatingCondition());
                done += piece;
            }
        };
        const unsigned long long window = longRunWindow(request.iterations);
        for (const unsigned long long checkpoint : longRunCheckpoints(request.iterations))
        {
            solveTo(checkpoint - window);
            const double before = threadCpuSeconds();
            solveTo(checkpoint);
            const double seconds = threadCpuSeconds() - before;
            result.rates.push_back(
                {checkpoint, window, seconds > 0.0 ? static_cast<double>(window) / seconds : std::nan("")});
        }

        const DirtStatistics &statistics = dirt->statistics();
        result.iterations = statistics.iterations;
        result.peakResidentMemory = statistics.peakResidentMemory;
        result.peakSinceRunStart = peakReset;
        result.activeNodes = statistics.activeNodes;
        result.inactiveNodes = statistics.inactiveNodes;
        result.freedNodes = statistics.freedNodes;
        result.bestCost = statistics.bestSolutionCost;
        result.cpuSeconds = threadCpuSeconds() - cpuStart;
        result.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
        return result;
    }

    void printLongRunTable(const std::vector<LongRunResult> &results, std::ostream &out)
    {
        out << "| world | sampler | iterations | peak RSS (MiB) | active | inactive | freed | best cost (s) |";
        const std::vector<unsigned long long> checkpoints =
            results.empty() ? std::vector<unsigned long long>() : longRunCheckpoints(results.front().iterations);
        for (const unsigned long long checkpoint : checkpoints)
            out << " it/s at " << checkpoint << " |";
        out << " last / first | CPU (s) | wall (s) |\n|---|---|";
        for (std::size_t column = 0; column < 9 + checkpoints.size(); ++column)
            out << "---:|";
        out << "\n";
        for (const LongRunResult &r : results)
        {
            out << "| " << r.world << " | " << r.sampler << " | " << r.iterations << " | "
                << cli::formatFixed(r.peakResidentMemory, 1) << " | " << r.activeNodes << " | " << r.inactiveNodes
                << " | " << r.freedNodes << " | " << cli::formatCell(r.bestCost, 2, "n/a", "none") << " |";
            for (const RateSample &sample : r.rates)
                out << " " << rateCell(sample.rate) << " |";
            out << " " << cli::formatCell(r.rateRetained(), 2, "n/a", "n/a") << " | "
                << cli::formatFixed(r.cpuSeconds, 1) << " | " << cli::formatFixed(r.wallSeconds, 1) << " |\n";
        }
        const bool ownPeaks = std::all_of(results.begin(), results.end(),
                                          [](const LongRunResult &r) { return r.peakSinceRunStart; });
        out << "\npeak RSS: "
            << (ownPeaks ? "each run's own, the process's peak (VmHWM) since the run began"
                         : "the process's peak (VmHWM) since it started, so a run's includes the runs before it (the "
                           "kernel did not allow resetting it); run one world and sampler per process for their own")
            << "\n";
    }
}  // namespace ompl_dirt::benchmark
