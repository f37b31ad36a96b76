#pragma once

#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <ompl/base/Planner.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <cstdint>
#include <functional>
#include <set>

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

        /// Installs the events of `benchmark`, whose planner does its runs `firstRun`, `firstRun` + 1, ... (from 0):
        /// run k is seeded with baseSeed * 1000 + k, whichever runs came before it in this process, just after
        /// `beforeEachRun` (may be empty) is called. The planners in `stopsAtFirstSolution` get their first and best
        /// solution properties from the run's end.
        void attach(ompl::tools::Benchmark &benchmark, std::uint32_t firstRun,
                    const std::set<const ompl::base::Planner *> &stopsAtFirstSolution,
                    const std::function<void()> &beforeEachRun);

    private:
        void record(const ompl::base::Planner &planner, ompl::tools::Benchmark::RunProperties &run);

        TreadedVehicleProblem &problem_;
        std::uint32_t baseSeed_;
        CountingStatePropagator &propagations_;
        std::uint32_t nextRun_ = 0;
        std::uint32_t runSeed_ = 0;
        std::set<const ompl::base::Planner *> stopsAtFirstSolution_;
    };
}  // namespace ompl_dirt::benchmark
