// ompl_dirt_report: the DIRT paper's comparison table, as Markdown, and SVG plots, from the SQLite database that
// `ompl_benchmark_statistics -d DB LOG...` makes of ompl_dirt_benchmark's logs. Run with --help for the usage.
//
// The path of one report: main() -> parseCommandLine() -> report::makeReport() (benchmarks/report/Report.h):
// readBenchmarkDatabase() (experiments, runs, progress, read by column name; grouped by experiment name, i.e. world,
// then planner) -> per experiment timeGrid(), plotBestCost() and plotSuccess() (ompl_dirt::SvgLinePlot) ->
// markdownFor() with summarise() and totalEdgeOutcomes() per planner -> printed here, and written to --markdown.

#include "common/CommandLineSupport.h"
#include "report/Report.h"

#include <boost/program_options.hpp>

#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace cli = ompl_dirt::cli;
namespace po = boost::program_options;

namespace
{
    using cli::kExitFailure, cli::kExitOk, cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_report";

    struct CommandLine
    {
        bool help = false;
        ompl_dirt::report::ReportOptions options;
    };

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        options.add_options()("markdown", po::value<std::string>()->value_name("OUT.md"),
                              "also write the Markdown to OUT.md");
        options.add_options()(
            "plots", po::value<std::string>()->value_name("DIR"),
            "write two SVG plots per experiment into DIR (created if missing): <world>_best_cost.svg, "
            "the median over runs of the best solution's duration over time, with a band from the "
            "runs' 25 % to 75 % quantile (a run without a solution counting as infinite), and "
            "<world>_success.svg, the fraction of runs with a solution by time t; the Markdown "
            "links them");
        options.add_options()("help,h", "print this help and exit");
        return options;
    }

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " DB [--markdown OUT.md] [--plots DIR]\n"
            << "\n"
            << "Reads DB, made by `ompl_benchmark_statistics -d DB LOG...` from ompl_dirt_benchmark's logs, and\n"
            << "prints per experiment (world) the DIRT paper's table as Markdown: NumSolns, FirstSolnIters,\n"
            << "FirstSolnCost, FinalSolnIters, FinalSolnCost, the median time to a first solution and the\n"
            << "iterations per second of each planner (and propagation steps per second, when the runs log\n"
            << "\"propagations\"); the best cost over time: per planner and time t of 0.01, 0.03, 0.1, ... s up to\n"
            << "the longest run, the mean / median (solved/runs) of the solution durations the runs hold at t; and\n"
            << "for DIRT the maneuver outcomes: how many of its informed and random candidate edges were accepted,\n"
            << "collided, were pruned or cut by branch and bound, summed over the runs (a note under each table says\n"
            << "which statistic each is). Columns are read by name; a column OMPL always writes that DB lacks is an\n"
            << "error, a run property a log lacks is left out of the tables.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 report written; 1 an output file could not be written;\n"
            << "             2 bad command line, or DB missing or not such a database (one line on stderr).\n";
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        po::options_description all = optionsDescription();
        all.add_options()("database", po::value<std::vector<std::string>>());
        po::positional_options_description positionals;
        positionals.add("database", -1);
        const po::variables_map vm = cli::parseFlags(argc, argv, all, positionals);
        CommandLine line;
        if (vm.count("help"))
        {
            line.help = true;
            return line;
        }
        if (const auto markdown = cli::flagText(vm, "markdown"))
            line.options.markdown = cli::requireNonEmpty("markdown", *markdown, "path");
        if (const auto plots = cli::flagText(vm, "plots"))
            line.options.plots = cli::requireNonEmpty("plots", *plots, "path");
        const std::vector<std::string> databases =
            vm.count("database") ? vm["database"].as<std::vector<std::string>>() : std::vector<std::string>();
        if (databases.empty())
            throw UsageError("no database given (usage: " + std::string(kProgram) +
                             " DB [--markdown OUT.md] [--plots DIR])");
        if (databases.size() > 1)
            throw UsageError("more than one database: '" + databases[0] + "' and '" + databases[1] + "'");
        line.options.database = databases.front();
        if (!line.options.markdown.empty())
            cli::requireParentDirectory("markdown", line.options.markdown);
        return line;
    }

    int run(int argc, char **argv)
    {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return kExitOk;
        }
        const std::string markdown = ompl_dirt::report::makeReport(line.options);
        std::cout << markdown;
        std::cout.flush();
        if (!line.options.markdown.empty())
        {
            std::ofstream out(line.options.markdown);
            out << markdown;
            if (!(out << std::flush))
                throw std::runtime_error("cannot write '" + line.options.markdown + "'");
        }
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runReportingErrors(kProgram, kExitFailure, [&] { return run(argc, argv); });
}
