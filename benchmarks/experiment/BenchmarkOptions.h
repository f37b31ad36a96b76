#pragma once

// What one ompl_dirt_benchmark run is asked to do: the command line as data.

#include "common/PlannerParameters.h"
#include "common/Shard.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    constexpr unsigned int kMaxRuns = 1000;           // run k of seed S uses S*1000+k: k stays below 1000
    constexpr unsigned long long kMaxSeed = 4294966;  // S*1000+999 still fits OMPL's 32-bit seed

    struct BenchmarkOptions
    {
        std::vector<std::string> worlds;  ///< files or embedded names; empty: all embedded
        std::vector<std::string> planners{"dirt", "sst", "rrt"};
        std::vector<std::string> samplers{ManeuverSamplerRegistry::randomSamplerName()};  ///< samplerCatalog() names
        std::vector<std::string> configurations{"default"};  ///< DIRT's configurations (dirtConfigurations())
        std::optional<double> timeBudget;                    ///< every planner gets this many s per run
        unsigned int runs = 30;
        unsigned int iterations = 50000;                ///< DIRT's budget per run, without timeBudget
        std::uint32_t seed = 1;                         ///< S: run k uses S*1000+k
        std::string log = "ompl_dirt_benchmark.log";    ///< base of the log file names
        LearnedModels models;                           ///< read when a learned sampler is first used
        std::vector<std::uint32_t> randomWorlds;        ///< --random-worlds S:A:B as S, A, B
        double timeFactor = 1.0;                        ///< SST/RRT budget = factor x mean DIRT time
        double maxTime = 60.0;                          ///< safety cap of a DIRT run (s)
        std::optional<double> budget;                   ///< fixed SST/RRT budget instead (s)
        double progressInterval = 0.01;                 ///< progress property sampling period (s)
        ProblemOptions problem;                         ///< integrator and maneuver step range
        std::vector<cli::PlannerParameter> parameters;  ///< --param, each qualified with a planner kind
        bool resume = false;                            ///< continue the logs and partial logs of these options
        cli::Shard shard;  ///< run only this part of the (world, run) grid (BenchmarkRunner.h), into logs of its own

        bool has(const std::string &planner) const
        {
            return std::find(planners.begin(), planners.end(), planner) != planners.end();
        }
    };
}  // namespace ompl_dirt::benchmark
