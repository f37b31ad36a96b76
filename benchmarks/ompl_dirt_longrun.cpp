// ompl_dirt_longrun: long DIRT runs (a million iterations by default), one per maneuver sampler and world, each in a
// process of its own, reporting the peak resident memory, the tree's node counts and the iteration rate as the tree
// grows. Run with --help for the flags.
//
// The path of one run: main() -> parseCommandLine() -> per world and sampler runLongRunInChildProcess()
// (benchmarks/experiment/LongRun.h) -> printLongRunTable() and the machine.

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "experiment/LongRun.h"
#include "experiment/Machine.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include <ompl/util/Console.h>

#include <boost/program_options.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;
namespace bm = ompl_dirt::benchmark;

namespace
{
    using cli::kExitFailure, cli::kExitOk, cli::kExitUsage;

    constexpr const char *kProgram = "ompl_dirt_longrun";
    constexpr unsigned long long kDefaultIterations = 1000000, kQuickIterations = 10000, kMinIterations = 100,
                                 kMaxIterations = 4294967295ull;

    struct CommandLine
    {
        bool help = false;
        std::vector<std::string> worlds{"Greedy", "Explore"};
        std::vector<std::string> samplers;  ///< samplerCatalog() names
        unsigned long long iterations = kDefaultIterations;
        std::uint32_t seed = 1;
        ompl_dirt::LearnedModels models;
    };

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
        options.add_options()
            ("iterations", po::value<std::string>()->value_name("N"),
             ("DIRT iterations per run, " + std::to_string(kMinIterations) + " or more (default " +
              std::to_string(kDefaultIterations) + ")").c_str())
            ("sampler", po::value<std::string>()->value_name("LIST"),
             ("comma-separated maneuver samplers, from " + ompl_dirt::samplerCatalogNames() + " (default: all)")
                 .c_str())
            ("world", po::value<std::vector<std::string>>()->multitoken()->value_name("FILE_OR_NAME..."),
             "worlds: world files (docs/world-format.md) or the embedded worlds Greedy and Explore "
             "(case-insensitive). Default: Greedy Explore.")
            ("seed", po::value<std::string>()->value_name("N"),
             "OMPL's seed for every run, 1 to 4294967295 (default 1): each run is reproducible")
            ("models", po::value<std::string>()->value_name("DIR"),
             "directory with fc.model and conv.model (default: the shipped models, $OMPL_DIRT_MODELS if set)")
            ("quick", po::bool_switch(),
             ("a short run for CI: " + std::to_string(kQuickIterations) + " iterations unless --iterations is given")
                 .c_str())
            ("help", "print this help and exit");
        return options;
    }

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " [options]\n"
            << "\n"
            << "Runs DIRT for --iterations iterations per maneuver sampler and world, each run in a child process\n"
            << "of its own, and prints a Markdown table: the run's peak resident memory (VmHWM, MiB), DIRT's active,\n"
            << "inactive and freed nodes, the best solution's duration, and the iteration rate at 5 %, 20 % and\n"
            << "100 % of the run (50k, 200k and 1M iterations for a million): the iterations of a window of 1 % of\n"
            << "the run ending there over the planning thread's CPU time in it, so that other work on the machine\n"
            << "does not lower it. 'last / first' is the rate at the end over the rate at 5 %. Then the machine and\n"
            << "its load average before and after the runs.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 all runs done; 1 a run failed; 2 bad command line or world (one line on stderr).\n";
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        const po::variables_map vm = cli::parseFlags(argc, argv, optionsDescription());
        if (vm.count("help"))
        {
            line.help = true;
            return line;
        }
        const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
        if (vm["quick"].as<bool>())
            line.iterations = kQuickIterations;
        if (const auto iterations = text("iterations"))
            line.iterations = cli::parseInteger("iterations", *iterations, kMinIterations, kMaxIterations);
        line.samplers = cli::catalogSamplerNames();
        if (const auto samplers = text("sampler"))
            line.samplers = cli::parseNameList("sampler", *samplers, cli::catalogSamplerNames(), "sampler");
        if (vm.count("world"))
        {
            line.worlds = vm["world"].as<std::vector<std::string>>();
            for (const std::string &world : line.worlds)
                cli::loadWorldByPathOrName(cli::requireNonEmpty("world", world, "file name"), {});
        }
        if (const auto seed = text("seed"))
            line.seed = static_cast<std::uint32_t>(cli::parseInteger("seed", *seed, 1, 4294967295ull));
        const auto models = text("models");
        line.models = cli::modelsFlag(models ? cli::requireNonEmpty("models", *models, "directory name") : "");
        bm::requireSamplerModels(line.samplers, line.models);
        return line;
    }
}  // namespace

int main(int argc, char **argv)
{
    CommandLine line;
    const int checked = cli::runReportingErrors(kProgram, kExitUsage, [&] {
        line = parseCommandLine(argc, argv);
        return kExitOk;
    });
    if (checked != kExitOk)
        return checked;
    if (line.help)
    {
        printHelp(std::cout);
        return kExitOk;
    }
    return cli::runReportingErrors(kProgram, kExitFailure, [&] {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        const std::string loadBefore = bm::loadDescription();
        std::vector<bm::LongRunResult> results;
        const std::size_t runs = line.worlds.size() * line.samplers.size();
        for (const std::string &world : line.worlds)
            for (const std::string &sampler : line.samplers)
            {
                std::cout << "run " << results.size() + 1 << "/" << runs << ": " << world << ", " << sampler << ", "
                          << line.iterations << " iterations" << std::endl;  // flushed before the child starts
                results.push_back(
                    bm::runLongRunInChildProcess({world, sampler, line.iterations, line.seed, line.models}));
            }
        std::cout << "\n";
        bm::printLongRunTable(results, std::cout);
        std::cout << "\n"
                  << bm::machineDescription() << "\n"
                  << "before the runs: " << loadBefore << "\nafter the runs: " << bm::loadDescription() << "\n";
        return kExitOk;
    });
}
