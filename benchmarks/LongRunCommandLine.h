#pragma once

// The command line of ompl_dirt_longrun: its flags and what they parse into. A library of its own
// (ompl_dirt_longrun_command_line), linked by the tool and by its fuzz target (tests/fuzz/LongrunFlagsFuzzer.cpp).

#include "common/ProblemArguments.h"
#include "ompl_dirt/session/PlannerParameters.h"

#include <boost/program_options.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_dirt::longrun_tool
{
    struct CommandLine
    {
        bool help = false;
        std::vector<std::string> worlds{"Greedy", "Explore"};  ///< world files or embedded world names
        std::vector<std::string> samplers;                     ///< samplerCatalog() names
        unsigned long long iterations = 1000000;               ///< DIRT iterations per run
        std::uint32_t seed = 1;                                ///< OMPL's seed for every run
        std::string models;                                    ///< model directory; empty: the shipped models
        cli::ProblemFlags problem;  ///< --vehicle, --integrator, --min-steps, --max-steps; resolved by the tool
        std::vector<PlannerParameter> parameters;  ///< --param: DIRT's parameters, set before each run's setup
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc); throws cli::UsageError for a bad one. Reads no world or model: the tool
    /// loads them before the first run.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::longrun_tool
