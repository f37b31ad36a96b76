#pragma once

// The command line of ompl_dirt_report: its flags and the report options they parse into. A library of its own
// (ompl_dirt_report_command_line), linked by the tool and by its fuzz target (tests/fuzz/ReportFlagsFuzzer.cpp).

#include <boost/program_options.hpp>

#include <string>

namespace ompl_dirt::report_tool
{
    constexpr const char *kProgram = "ompl_dirt_report";

    struct CommandLine
    {
        bool help = false;
        std::string database;  ///< made by `ompl_benchmark_statistics -d DB LOG...`
        std::string markdown;  ///< where the Markdown is also written; "" for stdout only
    };

    boost::program_options::options_description optionsDescription();

    /// The command line argv[0..argc); throws cli::UsageError for a bad one. Opens no database; the directory of
    /// --markdown is checked to exist.
    CommandLine parseCommandLine(int argc, char **argv);
}  // namespace ompl_dirt::report_tool
