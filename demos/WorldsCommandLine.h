#pragma once

// The command line of ompl_dirt_worlds: its flags and what they parse into. A library of its own
// (ompl_dirt_worlds_command_line), linked by the tool and by its fuzz target (tests/fuzz/WorldsFlagsFuzzer.cpp).

#include <boost/program_options.hpp>
#include <cstdint>
#include <string>

#include "ompl_dirt/world/RandomWorldGenerator.h"

namespace ompl_dirt::worlds_tool
{
    struct CommandLine
    {
        bool help = false;
        RandomWorldOptions world;  ///< family, coverage, requirePassage
        std::uint64_t seed = 1;
        std::uint64_t begin = 0, end = 0;  ///< --worlds A:B
        std::string directory;             ///< --out DIR
        bool quiet = false;
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc); throws cli::UsageError for a bad one. Creates nothing.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::worlds_tool
