#pragma once

// ompl_dirt_longrun's experiment: long DIRT runs, one per world and maneuver sampler, one after another in this
// process, measuring the peak resident memory, the tree's node counts and how the iteration rate changes as the tree
// grows.

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/session/PlannerParameters.h"

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    /// One long run: a world, a sampler, an iteration budget and a seed.
    struct LongRunRequest
    {
        std::string world;    ///< a world file or the name of an embedded world
        std::string sampler;  ///< a samplerCatalog() name
        unsigned long long iterations = 1000000;
        std::uint32_t seed = 1;      ///< OMPL's seed, set before the problem is built
        std::string modelDirectory;  ///< fc.model and conv.model for the learned samplers, read by the run itself
        ProblemOptions problem;      ///< the vehicle and the maneuver lengths
        std::vector<PlannerParameter> parameters;  ///< DIRT's, set before its setup
    };

    /// PlanError "param" when DIRT on the treaded vehicle (with `problem`'s options) refuses one of `parameters`:
    /// checked before the first run rather than at it.
    void requireDirtParameters(const std::vector<PlannerParameter> &parameters, const ProblemOptions &problem);

    /// The iteration rate measured at one point of a run.
    struct RateSample
    {
        unsigned long long iteration = 0;  ///< the checkpoint: the window ends here
        unsigned long long window = 0;     ///< iterations in the window
        double rate = 0.0;                 ///< window / CPU seconds of the planning thread in it (iterations/s)
    };

    /// What one long run measured.
    struct LongRunResult
    {
        std::string world, sampler;
        unsigned long long iterations = 0;
        /// MiB: the process's peak (DirtStatistics::peakResidentMemory) since the run began, or since the process
        /// started when the kernel did not let the run reset it (peakSinceRunStart false)
        double peakResidentMemory = 0.0;
        bool peakSinceRunStart = false;
        unsigned long long activeNodes = 0, inactiveNodes = 0, freedNodes = 0;
        double bestCost = 0.0;          ///< the best solution's duration (s); infinite without one
        std::vector<RateSample> rates;  ///< at longRunCheckpoints(iterations)
        double cpuSeconds = 0.0;        ///< CPU time of the planning thread, the whole run
        double wallSeconds = 0.0;       ///< wall time of the whole run

        /// The last rate over the first: how much of its early speed the run keeps (NaN without two rates).
        double rateRetained() const;
    };

    /// The iterations at which a run of `iterations` measures its rate: 5 %, 20 % and 100 % of it (50k, 200k and
    /// 1M for a million).
    std::vector<unsigned long long> longRunCheckpoints(unsigned long long iterations);
    /// The iterations of each rate window, which ends at its checkpoint: 1 % of the run (at least 1).
    unsigned long long longRunWindow(unsigned long long iterations);

    /// Runs `request` in this process: OMPL seeded, the world's problem, DIRT with the sampler (makeDirt()), solved
    /// in pieces that end at the checkpoints so that each rate window is timed alone. A run split so is the same
    /// search as one solve() of the whole budget. The run's peak memory is its own: it first hands the heap that
    /// earlier runs freed back to the system (malloc_trim) and resets the process's peak to the resident size
    /// (resetPeakResidentMemory()), and it reads its own models, which it frees at its end. Throws what loading the
    /// world or the sampler throws.
    LongRunResult runLongRun(const LongRunRequest &request);

    /// Throws cli::UsageError "--models: ..." unless every learned sampler of `samplers` finds its model in
    /// `directory`. The models read are freed on return: the runs read their own.
    void requireSamplerModels(const std::vector<std::string> &samplers, const std::string &directory);

    /// The results as a Markdown table: world, sampler, iterations, peak RSS, node counts, best cost, the rate at
    /// each checkpoint and the last over the first; then a line saying what the peaks are (each run's own, or the
    /// process's since it started).
    void printLongRunTable(const std::vector<LongRunResult> &results, std::ostream &out);
}  // namespace ompl_dirt::benchmark
