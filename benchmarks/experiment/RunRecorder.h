#pragma once

#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    /// Seeds every run and records what all planners share in the log: the seed, the solution duration and the
    /// propagation count. Planner-specific statistics come from getPlannerData() (DIRT, SSTWithProgress), which the
    /// Benchmark copies into the run itself; RRT's are added here.
    class RunRecorder
    {
    public:
        RunRecorder(TreadedVehicleProblem &problem, std::uint32_t baseSeed, CountingStatePropagator &propagations)
          : problem_(problem), baseSeed_(baseSeed), propagations_(propagations)
        {
        }

        /// Installs the Benchmark's events: run k of each planner is seeded with baseSeed * 1000 + k. The planners
        /// in `stopsAtFirstSolution` get their first and best solution properties from the run's end.
        void attach(ompl::tools::Benchmark &benchmark, std::set<const ompl::base::Planner *> stopsAtFirstSolution = {});

        /// DirtStatistics::planningTime of every run of the DIRT planner named `name` recorded so far.
        std::vector<double> dirtPlanningTimes(const std::string &name) const;

    private:
        void record(const ompl::base::Planner &planner, ompl::tools::Benchmark::RunProperties &run);

        TreadedVehicleProblem &problem_;
        std::uint32_t baseSeed_;
        CountingStatePropagator &propagations_;
        std::uint32_t runIndex_ = 0;
        std::uint32_t runSeed_ = 0;
        std::set<const ompl::base::Planner *> stopsAtFirstSolution_;
        std::map<std::string, std::vector<double>> dirtTimes_;
    };
}  // namespace ompl_dirt::benchmark
