#pragma once

// The command line of ompl_dirt_collect: its flags and what they parse into. A library of its own
// (ompl_dirt_collect_command_line), linked by the tool and by its fuzz target (tests/fuzz/CollectFlagsFuzzer.cpp).

#include "common/ProblemArguments.h"
#include "common/Shard.h"
#include "ompl_dirt/collection/DataCollection.h"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace ompl_dirt::collect_tool
{
    struct CommandLine
    {
        bool help = false;
        CollectionOptions collect;        ///< what to collect, unless merging; with a shard, its part of --worlds
        cli::Shard shard;                 ///< --shard K/N
        std::string merge;                ///< output file of --merge; collecting when empty
        std::vector<std::string> inputs;  ///< --merge inputs: files or directories of shards
        bool quiet = false;               ///< no progress output
        cli::ProblemFlags problem;        ///< --vehicle and the maneuver flags; the tool resolves them into collect
    };

    /// The flags --help lists (not the positional inputs of --merge).
    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc); throws cli::UsageError for a bad one. Reads and creates nothing.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::collect_tool
