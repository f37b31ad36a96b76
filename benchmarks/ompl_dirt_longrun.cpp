// ompl_dirt_longrun: long DIRT runs (a million iterations by default), one per maneuver sampler and world, one after
// another, reporting each run's peak resident memory, the tree's node counts and the iteration rate as the tree
// grows. Run with --help for the flags; docs/benchmarks.md ("Long runs") runs one world and sampler per process with
// GNU parallel.
//
// The path of one run: main() -> parseCommandLine() (LongRunCommandLine.h) -> per world and sampler runLongRun()
// (benchmarks/experiment/LongRun.h) -> printLongRunTable() and the machine.

#include "LongRunCommandLine.h"
#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "experiment/LongRun.h"
#include "experiment/Machine.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"
#include "ompl_dirt/session/PlanSession.h"

#include <ompl/util/Console.h>

#include <iostream>
#include <string>
#include <vector>

namespace cli = ompl_dirt::cli;
namespace bm = ompl_dirt::benchmark;

namespace
{
    using cli::kExitOk;
    using ompl_dirt::longrun_tool::CommandLine, ompl_dirt::longrun_tool::optionsDescription,
        ompl_dirt::longrun_tool::parseCommandLine;

    constexpr const char *kProgram = "ompl_dirt_longrun";

    void printHelp(std::ostream &out)
    {
        cli::printUsage(
            out, kProgram, {"[options]"},
            "Runs DIRT for --iterations iterations per maneuver sampler and world, one run after another, and\n"
            "prints a Markdown table: the run's peak resident memory (VmHWM, MiB; reset before each run, or the\n"
            "process's since it started where the kernel does not allow that, as the line under the table says;\n"
            "one world and sampler per invocation gives every run a process of its own), DIRT's active,\n"
            "inactive and freed nodes, the best solution's duration, and the iteration rate at 5 %, 20 % and\n"
            "100 % of the run (50k, 200k and 1M iterations for a million): the iterations of a window of 1 % of\n"
            "the run ending there over the planning thread's CPU time in it, so that other work on the machine\n"
            "does not lower it. 'last / first' is the rate at the end over the rate at 5 %. Then the machine and\n"
            "its load average before and after the runs.\n",
            optionsDescription(),
            "Exit status: 0 all runs done; 1 a run failed; 2 bad command line or world (one line on stderr).\n");
    }
}  // namespace

int main(int argc, char **argv)
{
    CommandLine line;
    std::string modelDirectory;
    ompl_dirt::ProblemOptions problem;
    const auto check = [&] {
        line = parseCommandLine(argc, argv);
        if (!line.help)
        {
            // Before the first run, not after an hour of runs.
            problem = line.problem.resolve();
            for (const std::string &world : line.worlds)
                ompl_dirt::loadWorldByPathOrName(world, {problem.vehicle.bodyLength, problem.vehicle.bodyWidth});
            modelDirectory = ompl_dirt::learnedModels(line.models).directory;
            bm::requireSamplerModels(line.samplers, modelDirectory);
            cli::flagChecked([&] { bm::requireDirtParameters(line.parameters, problem); });
        }
        return line.help;
    };
    return cli::runCheckedTool(kProgram, check, printHelp, [&] {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const std::string loadBefore = bm::loadDescription();
        std::vector<bm::LongRunResult> results;
        const std::size_t runs = line.worlds.size() * line.samplers.size();
        for (const std::string &world : line.worlds)
            for (const std::string &sampler : line.samplers)
            {
                std::cout << "run " << results.size() + 1 << "/" << runs << ": " << world << ", " << sampler << ", "
                          << line.iterations << " iterations" << std::endl;
                results.push_back(
                    bm::runLongRun({world, sampler, line.iterations, line.seed, modelDirectory, problem, line.parameters}));
            }
        std::cout << "\n";
        bm::printLongRunTable(results, std::cout);
        if (!line.parameters.empty())
            std::cout << "\nDIRT parameters: " << ompl_dirt::describePlannerParameters(line.parameters) << "\n";
        std::cout << "\n"
                  << bm::machineDescription() << "\n"
                  << "before the runs: " << loadBefore << "\nafter the runs: " << bm::loadDescription() << "\n";
        return kExitOk;
    });
}
