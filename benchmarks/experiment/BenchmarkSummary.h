#pragma once

#include "experiment/BenchmarkRunner.h"

#include <ostream>
#include <string>

namespace ompl_dirt::benchmark
{
    /// Per planner of the world's experiments: solved runs, the median time to the first exact solution and the
    /// mean final cost of the solved runs.
    void printSummary(const WorldResult &result, std::ostream &out);

    /// "<program>: interrupted in run k of <planner> on <world>; ... --resume": where it stopped and how to go on.
    void printInterruption(const Interruption &interruption, const std::string &program, std::ostream &out);

    /// `seconds` with one decimal ("n/a" for NaN).
    std::string secondsCell(double seconds);
}  // namespace ompl_dirt::benchmark
