// ompl_dirt_report: the DIRT paper's comparison table, as Markdown, from the SQLite database that
// `ompl_benchmark_statistics -d DB LOG...` makes of ompl_dirt_benchmark's logs; its plots are matplotlib's
// (scripts/benchmark_frame.py DB --plots DIR --markdown OUT.md). Run with --help for the usage.
//
// The path of one report: main() -> parseCommandLine() -> report::readBenchmarkDatabase()
// (benchmarks/report/BenchmarkDatabase.h: experiments, runs, progress, read by column name; grouped by experiment
// name, i.e. world, then planner) -> report::markdownFor() with summarise() and totalEdgeOutcomes() per planner ->
// printed here, and written to --markdown.

#include "ReportCommandLine.h"
#include "common/CommandLineSupport.h"
#include "report/BenchmarkDatabase.h"
#include "report/MarkdownReport.h"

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
    using cli::kExitFailure, cli::kExitOk;
    using ompl_dirt::report_tool::CommandLine, ompl_dirt::report_tool::kProgram,
        ompl_dirt::report_tool::optionsDescription, ompl_dirt::report_tool::parseCommandLine;

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " DB [--markdown OUT.md]\n"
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
            << "error, a run property a log lacks is left out of the tables. The plots (best cost and success over\n"
            << "time per world, as SVG) are matplotlib's: scripts/benchmark_frame.py DB --plots DIR --markdown OUT.md\n"
            << "writes them and links them at the end of OUT.md.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 report written; 1 an output file could not be written;\n"
            << "             2 bad command line, or DB missing or not such a database (one line on stderr).\n";
    }

    int run(int argc, char **argv)
    {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return kExitOk;
        }
        namespace report = ompl_dirt::report;
        const std::string markdown = report::markdownFor(report::readBenchmarkDatabase(line.database));
        std::cout << markdown;
        std::cout.flush();
        if (!line.markdown.empty())
        {
            std::ofstream out(line.markdown);
            out << markdown;
            if (!(out << std::flush))
                throw std::runtime_error("cannot write '" + line.markdown + "'");
        }
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runReportingErrors(kProgram, kExitFailure, [&] { return run(argc, argv); });
}
