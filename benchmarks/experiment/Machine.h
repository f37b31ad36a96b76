#pragma once

// What a benchmark ran on, for its logs and its output: benchmarks print the machine they measured. The machine's
// facts are OMPL's (ompl::machine, which ompl::tools::Benchmark also logs); this adds the versions and the build.

#include <string>

namespace ompl_dirt::benchmark
{
    /// "1.5.2": the OMPL the tools were built against, from its version macros (Debian's OMPL_VERSION is empty).
    std::string omplVersion();
    /// "0.1.0": this project's version (CMake's PROJECT_VERSION).
    std::string omplDirtVersion();
    /// The CMake build type of the tools ("Release", ...).
    std::string buildType();
    /// "machine: <CPU>, N hardware threads; OMPL 1.5.2 (OMPL_VERSION_VALUE ...); build Release; one planning thread
    /// per planner unless it sets threads" (DIRT's threads parameter, in the planner's name), the CPU from
    /// ompl::machine::getCPUInfo() ("unknown CPU" without a model name).
    std::string machineDescription();
    /// "load average: 0.39 0.12 0.03 (1, 5, 15 min)" (getloadavg()): how busy the machine was, which stretches wall
    /// times; "load average: unknown" without it.
    std::string loadDescription();
}  // namespace ompl_dirt::benchmark
