#include "ConformanceCommandLine.h"

#include "common/CommandLineSupport.h"

namespace po = boost::program_options;

namespace ompl_dirt::conformance_tool
{
    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        options.add_options()("runs", po::value<std::string>()->value_name("N"),
                              "seeded runs per planner and problem (default 20)")(
            "iterations", po::value<std::string>()->value_name("N"), "iteration budget per run (default 20000)")(
            "objective-time", po::value<std::string>()->value_name("S"),
            "seconds per run of the second table, DIRT against OMPL's SST with each problem's path-length "
            "objective (default 1)")("quick", po::bool_switch(), "3 runs of 5000 iterations and 0.1 s, for CI")(
            "help", "print this help and exit");
        return options;
    }

    namespace
    {
        /// What the flags other than --help set in `line`.
        void readFlags(const po::variables_map &flags, CommandLine &line)
        {
            const bool quick = flags["quick"].as<bool>();
            const auto runsText = cli::flagText(flags, "runs");
            const auto iterationsText = cli::flagText(flags, "iterations");
            line.runs = static_cast<std::uint32_t>(runsText ? cli::parseInteger("runs", *runsText, 1, 1000)
                                                   : quick  ? 3
                                                            : 20);
            line.iterations = iterationsText ? cli::parseInteger("iterations", *iterationsText, 1, 100000000)
                              : quick        ? 5000
                                             : 20000;
            const auto objectiveText = cli::flagText(flags, "objective-time");
            line.objectiveSeconds = objectiveText ? cli::parsePositiveNumber("objective-time", *objectiveText, 3600.0)
                                    : quick       ? 0.1
                                                  : 1.0;
        }
    }  // namespace

    CommandLine parseCommandLine(int argc, char **argv)
    {
        return cli::readCommandLine<CommandLine>(argc, argv, optionsDescription(), readFlags);
    }
}  // namespace ompl_dirt::conformance_tool
