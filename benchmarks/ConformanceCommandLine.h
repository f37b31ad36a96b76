#pragma once

// The command line of ompl_dirt_conformance: its flags and what they parse into. A library of its own
// (ompl_dirt_conformance_command_line), linked by the tool and by its fuzz target
// (tests/fuzz/ConformanceFlagsFuzzer.cpp).

#include <boost/program_options.hpp>

#include <cstdint>

namespace ompl_dirt::conformance_tool
{
    struct CommandLine
    {
        bool help = false;
        std::uint32_t runs = 20;               ///< seeded runs per planner and problem
        unsigned long long iterations = 20000;  ///< iteration budget per run
        double objectiveSeconds = 1.0;          ///< wall time per run of the path-length comparison (s)
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc) (--quick: 3 runs of 5000 iterations and 0.1 s unless given); throws cli::UsageError
    /// for a bad one.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::conformance_tool
