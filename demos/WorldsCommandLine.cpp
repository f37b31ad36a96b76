#include "WorldsCommandLine.h"

#include <limits>
#include <tuple>

#include "common/CommandLineSupport.h"

namespace po = boost::program_options;

namespace ompl_dirt::worlds_tool
{
    namespace
    {
        using cli::UsageError;
        constexpr unsigned long long kMaxWorlds = 100000;
    }  // namespace

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
        options.add_options()("out", po::value<std::string>()->value_name("DIR"),
                              "directory of the world files, created if missing: DIR/<name>.world")(
            "worlds", po::value<std::string>()->value_name("A:B"), "the worlds A, A+1, ..., B-1 (at most 100000)")(
            "seed", po::value<std::string>()->value_name("S"),
            "world seed (default 1; the shipped models were trained on seed 1, so other seeds are held out)")(
            "family", po::value<std::string>()->value_name("NAME"),
            "scattered (default: random boxes, the training worlds) or hard (a U-shaped trap on the way with its "
            "mouth to the start, a wall across the workspace with one gap of 1.5-2 m, and boxes; always with a "
            "way through)")(
            "passable", po::bool_switch(),
            "scattered: only worlds with a way through for the vehicle (a search on a grid inflated by its "
            "footprint; a world without one is drawn again)")(
            "coverage", po::value<std::string>()->value_name("F"),
            "fraction of the workspace the boxes cover, 0 < F < 0.9 (default 1/3)")(
            "quiet", po::bool_switch(), "no line per world")("help", "print this help and exit");
        return options;
    }

    namespace
    {
        /// What the flags other than --help set in `line`.
        void readFlags(const po::variables_map &vm, CommandLine &line)
        {
            const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
            const auto out = text("out");
            if (!out) throw UsageError("--out DIR is required (see --help)");
            line.directory = cli::requireNonEmpty("out", *out, "directory name");
            const auto worlds = text("worlds");
            if (!worlds) throw UsageError("--worlds A:B is required (see --help)");
            std::tie(line.begin, line.end) = cli::parseWorldRange("worlds", *worlds);
            if (line.end - line.begin > kMaxWorlds)
                throw UsageError("--worlds: '" + *worlds + "' holds more than 100000 worlds");
            if (const auto seed = text("seed"))
                line.seed = cli::parseInteger("seed", *seed, 0, std::numeric_limits<std::uint32_t>::max());
            if (const auto family = text("family"))
            {
                if (*family == "hard")
                    line.world.family = WorldFamily::Hard;
                else if (*family != "scattered")
                    cli::badValue("family", *family, "scattered or hard");
            }
            line.world.requirePassage = vm["passable"].as<bool>();
            if (line.world.requirePassage && line.world.family == WorldFamily::Hard)
                throw UsageError("--passable goes with the scattered family: hard worlds always have a way through");
            if (const auto coverage = text("coverage"))
            {
                line.world.coverage = cli::parsePositiveNumber("coverage", *coverage, 0.9);
                if (!(line.world.coverage < 0.9)) cli::badValue("coverage", *coverage, "a fraction > 0 and < 0.9");
            }
            line.quiet = vm["quiet"].as<bool>();
        }
    }  // namespace

    CommandLine parseCommandLine(int argc, char **argv)
    {
        return cli::readCommandLine<CommandLine>(argc, argv, optionsDescription(), readFlags);
    }
}  // namespace ompl_dirt::worlds_tool
