#pragma once

// The command line of ompl_dirt_benchmark: its flags and the benchmark options they parse into. A library of its own
// (ompl_dirt_benchmark_command_line), linked by the tool and by its fuzz target (tests/fuzz/BenchmarkFlagsFuzzer.cpp).

#include "experiment/BenchmarkOptions.h"

#include <boost/program_options.hpp>

namespace ompl_dirt::benchmark_tool
{
    struct CommandLine
    {
        bool help = false;
        benchmark::BenchmarkOptions options;
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc); throws cli::UsageError for a bad one. Reads no world or model (the tool
    /// checks them before running); the directory of --log is checked to exist.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::benchmark_tool
