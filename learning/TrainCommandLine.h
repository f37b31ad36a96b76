#pragma once

// The command line of ompl_dirt_train: its flags and the training options they parse into. A library of its own
// (ompl_dirt_train_command_line) that needs no libtorch, linked by the tool and by its fuzz target
// (tests/fuzz/TrainFlagsFuzzer.cpp).

#include "Training.h"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace ompl_dirt::train_tool
{
    struct CommandLine
    {
        bool help = false;
        std::vector<std::string> data;  ///< data files
        std::string out;                ///< the model file
        training::TrainOptions train;
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc); throws cli::UsageError for a bad one. Reads no data file; the directory of
    /// --out is checked to be writable.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::train_tool
