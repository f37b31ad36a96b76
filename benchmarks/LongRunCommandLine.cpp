#include "LongRunCommandLine.h"

#include <algorithm>

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;

namespace ompl_dirt::longrun_tool
{
    namespace
    {
        constexpr unsigned long long kQuickIterations = 10000, kMinIterations = 100, kMaxIterations = 4294967295ull;
    }  // namespace

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
        options.add_options()
            ("iterations", po::value<std::string>()->value_name("N"),
             ("DIRT iterations per run, " + std::to_string(kMinIterations) + " or more (default " +
              std::to_string(CommandLine{}.iterations) + ")").c_str())
            ("sampler", po::value<std::string>()->value_name("LIST"),
             ("comma-separated maneuver samplers, from " + ompl_dirt::samplerCatalogNames() +
              " (default: all but the collision-screened ones)")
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
            ("param", po::value<std::vector<std::string>>()->value_name("NAME=VALUE"),
             "set a parameter DIRT declares before each run's setup; repeatable, NAME or dirt.NAME, e.g. "
             "region_index=0 (its maneuver_sampler is --sampler's, max_iterations the run's; the rates count the "
             "calling thread's CPU time, so threads > 1 reads high)")
            ("help", "print this help and exit");
        cli::addProblemFlags(options);
        return options;
    }

    namespace
    {
        /// What the flags other than --help set in `line`.
        void readFlags(const po::variables_map &vm, CommandLine &line)
        {
            const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
            if (vm["quick"].as<bool>())
                line.iterations = kQuickIterations;
            if (const auto iterations = text("iterations"))
                line.iterations = cli::parseInteger("iterations", *iterations, kMinIterations, kMaxIterations);
            line.samplers = cli::catalogSamplerNames();
            // The default is the six samplers of the measured long runs (docs/benchmarks.md); the screened ones on
            // request.
            const auto screened = [](const std::string &name) {
                const std::string suffix = "-screened";
                return name.size() > suffix.size() &&
                       name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0;
            };
            line.samplers.erase(std::remove_if(line.samplers.begin(), line.samplers.end(), screened),
                                line.samplers.end());
            if (const auto samplers = text("sampler"))
                line.samplers = cli::parseNameList("sampler", *samplers, cli::catalogSamplerNames(), "sampler");
            if (vm.count("world"))
            {
                line.worlds = vm["world"].as<std::vector<std::string>>();
                for (const std::string &world : line.worlds)
                    cli::requireNonEmpty("world", world, "file name");
            }
            if (const auto seed = text("seed"))
                line.seed = static_cast<std::uint32_t>(cli::parseInteger("seed", *seed, 1, 4294967295ull));
            if (const auto models = text("models"))
                line.models = cli::requireNonEmpty("models", *models, "directory name");
            line.problem = cli::readProblemFlags(vm);
            if (vm.count("param"))
                cli::flagChecked([&] {
                    line.parameters =
                        parsePlannerParameters(vm["param"].as<std::vector<std::string>>(), {"dirt"}, false);
                    requireRunningKinds(line.parameters, {"dirt"}, "the long run");
                });
        }
    }  // namespace

    CommandLine parseCommandLine(int argc, char **argv)
    {
        return cli::readCommandLine<CommandLine>(argc, argv, optionsDescription(), readFlags);
    }
}  // namespace ompl_dirt::longrun_tool
