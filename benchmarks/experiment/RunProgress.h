#pragma once

// The line per finished run that ompl_dirt_benchmark writes on stderr while it benchmarks: which world, planner and
// run, how it ended (status, time, solution duration), and the time the remaining runs will take at the pace so far.

#include <ompl/tools/benchmark/Benchmark.h>

#include <chrono>
#include <ostream>
#include <string>

namespace ompl_dirt::benchmark
{
    class RunProgress
    {
    public:
        /// Reports to `out` on runs of a benchmark of `totalRuns` runs in all.
        RunProgress(std::ostream &out, unsigned long long totalRuns);

        /// `runs` runs were read from logs (--resume): done, but not part of the pace.
        void resumed(unsigned long long runs);

        /// Writes the line of run `run` of `planner` on `world`, e.g.
        /// "[4/150] Greedy DIRT-Random run 3: Exact solution, 0.183 s, cost 46.3 s; ETA 2 min 10 s".
        void finished(const std::string &world, const std::string &planner, unsigned int run,
                      const ompl::tools::Benchmark::RunProperties &properties);

    private:
        std::ostream &out_;
        unsigned long long total_;
        unsigned long long done_ = 0;  ///< finished or resumed
        unsigned long long ran_ = 0;   ///< finished in this process
        std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
    };

    /// "45 s", "2 min 10 s", "3 h 05 min": a duration for a person to read.
    std::string readableDuration(double seconds);
}  // namespace ompl_dirt::benchmark
