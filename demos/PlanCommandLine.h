#pragma once

// The command line of ompl_dirt_plan: its flags and what they parse into. A library of its own
// (ompl_dirt_plan_command_line), linked by the tool and by its fuzz target (tests/fuzz/PlanFlagsFuzzer.cpp).

#include "common/ProblemArguments.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"
#include "ompl_dirt/session/PlannerParameters.h"
#include "ompl_dirt/world/OccupancyMap.h"

#include <boost/program_options.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt::plan_tool
{
    constexpr double kDefaultSeconds = 10.0;
    constexpr const char *kDefaultWorld = "Greedy";
    constexpr const char *kDefaultPlanner = "dirt";
    constexpr const char *kNoArgumentSvg = "greedy_plan.svg";

    struct CommandLine
    {
        bool help = false;
        std::string world = kDefaultWorld;             ///< a world file, or the name of an embedded world
        std::string planner = kDefaultPlanner;         ///< a plannerKinds() name
        std::string sampler = ManeuverSamplerRegistry::randomSamplerName();  ///< DIRT's or RRT's
        std::string models;                            ///< model directory; empty: the shipped models
        std::optional<std::uint32_t> seed;             ///< unseeded when empty
        std::optional<double> seconds;                 ///< planning time budget (s); kDefaultSeconds when empty
        std::optional<unsigned long long> iterations;  ///< planner loop iteration budget; excludes seconds
        std::string svg;                               ///< output picture; none when empty
        std::string path;                              ///< output solution path table; none when empty
        std::string trajectory;                        ///< output trajectory (.csv or .yaml); none when empty
        double period = 0.1;                           ///< its sample period (s)
        std::string tree;                              ///< output planner data GraphML; none when empty
        std::vector<PlannerParameter> parameters; ///< --param, bare or qualified with --planner's kind
        bool quiet = false;                            ///< OMPL log level warn
        cli::ProblemFlags problem;  ///< --vehicle (read when planning), --integrator, --min-steps, --max-steps
        StartAndGoal poses;                            ///< --start, --goal, --goal-radius, --heading-tolerance
        OccupancyMapOptions maps;                      ///< --unknown-free
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc): without arguments, the embedded Greedy world drawn into kNoArgumentSvg.
    /// Throws cli::UsageError for a bad one; reads no file (output directories are checked to exist).
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::plan_tool
