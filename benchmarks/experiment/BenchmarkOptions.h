#pragma once

// What one ompl_dirt_benchmark run is asked to do: the command line as data.

#include "ompl_dirt/session/PlannerParameters.h"
#include "common/Shard.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"
#include "ompl_dirt/world/OccupancyMap.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    constexpr unsigned int kMaxRuns = 1000;           // run k of seed S uses S*1000+k: k stays below 1000
    constexpr unsigned long long kMaxSeed = 4294966;  // S*1000+999 still fits OMPL's 32-bit seed

    /// One problem of the benchmark, one experiment (or two, see BenchmarkRunner.h): a --world argument or a
    /// [problem] section of a configuration file.
    struct ProblemSpec
    {
        std::string world;  ///< a world file or an embedded world's name
        std::string name;   ///< the experiment's name; empty: the world's, else the file's stem
        StartAndGoal poses;  ///< changes of the world's start pose and goal
        OccupancyMapOptions maps;  ///< how a map's unknown cells count
        std::string origin;  ///< "FILE.cfg:LINE: world" of its [problem], prefixed to its errors; empty for --world
        std::string nameOrigin;  ///< "FILE.cfg:LINE" of its name
    };

    /// One planner of the benchmark, as a [planner] section of a configuration file declares it ("dirt=" and the
    /// "dirt.NAME=VALUE" lines after it). Without a configuration file, --planners, --sampler and --dirt-config
    /// make one per planner kind, DIRT one per configuration and sampler.
    struct PlannerInstance
    {
        std::string kind;                          ///< a --planners value: dirt, sst, sst-ompl, rrt
        std::string configuration = "default";     ///< DIRT's (dirtConfigurations())
        std::string sampler = ManeuverSamplerRegistry::randomSamplerName();  ///< DIRT's (samplerCatalog())
        std::vector<PlannerParameter> parameters;  ///< set after the configuration's, before --param
        std::vector<std::string> parameterOrigins;     ///< "FILE.cfg:LINE" of each parameter
        std::string name;    ///< the planner's name in the log; empty: made of its kind, sampler and settings
        std::string origin;  ///< "FILE.cfg:LINE" of its "KIND=" line; empty from flags
        std::string nameOrigin;  ///< "FILE.cfg:LINE" of its "KIND.name=" line
    };

    struct BenchmarkOptions
    {
        std::vector<ProblemSpec> problems;  ///< empty: the embedded worlds (unless randomWorlds)
        /// The planner kinds, in order; with `instances` the kinds of the instances, each once.
        std::vector<std::string> planners{"dirt", "sst", "rrt"};
        std::vector<std::string> samplers{ManeuverSamplerRegistry::randomSamplerName()};  ///< samplerCatalog() names
        std::vector<std::string> configurations{"default"};  ///< DIRT's configurations (dirtConfigurations())
        /// The planners of a configuration file; empty: those of planners, samplers and configurations.
        std::vector<PlannerInstance> instances;
        std::optional<double> timeBudget;                    ///< every planner gets this many s per run
        unsigned int runs = 30;
        unsigned int iterations = 50000;                ///< DIRT's budget per run, without timeBudget
        std::uint32_t seed = 1;                         ///< S: run k uses S*1000+k
        std::string log = "ompl_dirt_benchmark.log";    ///< base of the log file names
        double memoryLimit = 1024.0 * 1024.0;            ///< MB a run may grow the process by (out of reach)
        LearnedModels models;                           ///< read when a learned sampler is first used
        std::string modelsOrigin;  ///< "FILE.cfg:LINE: models" when a configuration file named them
        std::vector<std::uint32_t> randomWorlds;        ///< --random-worlds S:A:B as S, A, B
        double timeFactor = 1.0;                        ///< SST/RRT budget = factor x mean DIRT time
        double maxTime = 60.0;                          ///< safety cap of a DIRT run (s)
        std::optional<double> budget;                   ///< fixed SST/RRT budget instead (s)
        double progressInterval = 0.01;                 ///< progress property sampling period (s)
        ProblemOptions problem;                         ///< integrator and maneuver step range
        std::vector<PlannerParameter> parameters;  ///< --param, each qualified with a planner kind
        bool resume = false;                            ///< continue the logs and partial logs of these options
        cli::Shard shard;  ///< run only this part of the (world, run) grid (BenchmarkRunner.h), into logs of its own
        bool quiet = false;  ///< no line per finished run on the progress stream
        std::string configurationFile;  ///< the --config file, empty without one
        std::string configurationText;  ///< its text, recorded in every log's setup
        std::string commandLine;        ///< the tool's arguments, recorded in every log's setup

        bool has(const std::string &planner) const
        {
            return std::find(planners.begin(), planners.end(), planner) != planners.end();
        }
    };
}  // namespace ompl_dirt::benchmark
