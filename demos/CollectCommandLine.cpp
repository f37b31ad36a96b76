#include "CollectCommandLine.h"

#include "common/CommandLineSupport.h"
#include "common/Shard.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <tuple>

namespace po = boost::program_options;

namespace ompl_dirt::collect_tool
{
    namespace
    {
        using cli::UsageError;
    }  // namespace

    po::options_description optionsDescription()
    {
        const LocalMapParameters maps;
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
        // clang-format off
        options.add_options()
            ("out", po::value<std::string>()->value_name("DIR"),
             "directory of the shards, created if missing; world k goes to DIR/shard_S_k.ods")
            ("worlds", po::value<std::string>()->value_name("A:B"),
             "collect the random training worlds A, A+1, ..., B-1")
            ("seed", po::value<std::string>()->value_name("S"),
             "world seed: world k is generateRandomWorld(S, k), planned with OMPL reseeded to (S * 100003 + k) "
             "mod 2^32 (default 1)")
            ("iterations", po::value<std::string>()->value_name("N"), "DIRT iterations per world (default 3000)")
            ("candidates", po::value<std::string>()->value_name("M"),
             "random maneuvers the curator propagates per set (default 1000)")
            ("map-size", po::value<std::string>()->value_name("N"),
             ("local maps are N x N cells, 1 to 256 (default " + std::to_string(maps.size) + ")").c_str())
            ("map-resolution", po::value<std::string>()->value_name("M"),
             "local map cell size in metres (default 0.25)")
            ("world-frame", po::bool_switch(), "world-aligned local maps (default: rotated with the heading)")
            ("map-offset", po::value<std::string>()->value_name("M"),
             "the local maps' centre M metres ahead of the robot along its heading, 0 to half the window "
             "(default 0)")
            ("heuristic-cap", po::value<std::string>()->value_name("S"),
             "the heuristic state feature saturates at S seconds, up to 1e6 (default 20)")
            ("learner", po::value<std::string>()->value_name("MODEL"),
             "a data-aggregation (DAgger) round: DIRT plans with the learned sampler of MODEL (a model file, whose "
             "maps may differ from the recorded ones) instead of the curator, and every state it asks that sampler "
             "about is recorded with the curator's set for it; use a new --out per round")
            ("learner-mode", po::value<std::string>()->value_name("MODE"),
             "with --learner: all (every member from the network, default) or exploit (u^0 only)")
            ("max-samples", po::value<std::string>()->value_name("N"),
             "stop after the world in which the samples in DIR's shards of the range reach N (whole worlds only, "
             "so a shard always holds its entire world)")
            ("shard", po::value<std::string>()->value_name("K/N"),
             "collect only the K-th (from 1) of N equal parts of the worlds A:B (e.g. --worlds 0:100 --shard 2/4 "
             "collects 25:50); the shards of a world are the same whichever process makes them, so N processes "
             "with one --out make the files of the whole range, and --merge OUT.ods DIR joins them")
            ("merge", po::value<std::string>()->value_name("OUT.ods"),
             "merge the data files given as arguments (files, or directories whose *.ods files are taken in name "
             "order) into OUT.ods instead of collecting")
            ("quiet", po::bool_switch(), "no progress output")
            ("help", "print this help and exit");
        // clang-format on
        cli::addProblemFlags(options);
        return options;
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        po::options_description all = optionsDescription();
        all.add_options()("input", po::value<std::vector<std::string>>());
        po::positional_options_description positionals;
        positionals.add("input", -1);
        const po::variables_map vm = cli::parseFlags(argc, argv, all, line.help, positionals);
        if (line.help)
            return line;
        const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
        line.quiet = vm["quiet"].as<bool>();
        if (vm.count("input"))
            line.inputs = vm["input"].as<std::vector<std::string>>();

        if (const auto merge = text("merge"))
        {
            line.merge = cli::requireNonEmpty("merge", *merge, "file name");
            for (const char *flag :
                 {"out", "worlds", "seed", "iterations", "candidates", "map-size", "map-resolution", "map-offset",
                  "heuristic-cap", "max-samples", "shard", "learner", "learner-mode", "vehicle", "integrator",
                  "min-steps", "max-steps"})
                if (vm.count(flag))
                    throw UsageError(std::string("--merge takes input files, not --") + flag);
            if (vm["world-frame"].as<bool>())
                throw UsageError("--merge takes input files, not --world-frame");
            if (line.inputs.empty())
                throw UsageError("--merge: no input files given");
            return line;
        }

        if (!line.inputs.empty())
            throw UsageError("unexpected argument '" + line.inputs.front() + "' (input files go with --merge)");
        const auto out = text("out");
        if (!out || out->empty())
            throw UsageError("--out DIR is required (see --help)");
        line.collect.directory = *out;
        const auto worlds = text("worlds");
        if (!worlds)
            throw UsageError("--worlds A:B is required (see --help)");
        std::tie(line.collect.worldsBegin, line.collect.worldsEnd) = cli::parseWorldRange("worlds", *worlds);
        if (const auto seed = text("seed"))
            line.collect.seed = static_cast<std::uint32_t>(
                cli::parseInteger("seed", *seed, 0, std::numeric_limits<std::uint32_t>::max()));
        if (const auto iterations = text("iterations"))
            line.collect.iterations =
                static_cast<unsigned int>(cli::parseInteger("iterations", *iterations, 1, 1000000000));
        if (const auto candidates = text("candidates"))
            line.collect.candidates =
                static_cast<unsigned int>(cli::parseInteger("candidates", *candidates, 1, 1000000));
        if (const auto size = text("map-size"))
            line.collect.maps.size = static_cast<std::uint32_t>(cli::parseInteger("map-size", *size, 1, 256));
        if (const auto resolution = text("map-resolution"))
            line.collect.maps.resolution = cli::parsePositiveNumber("map-resolution", *resolution, 100.0);
        line.collect.maps.robotFrame = !vm["world-frame"].as<bool>();
        if (const auto offset = text("map-offset"))
        {
            // Parsed against a hair over half the window, so that the half window as printed passes, then clamped.
            const double halfWindow = 0.5 * line.collect.maps.size * line.collect.maps.resolution;
            line.collect.maps.forwardOffset =
                std::min(cli::parseNumberInRange("map-offset", *offset, 0.0, halfWindow * (1 + 1e-12)), halfWindow);
        }
        if (const auto cap = text("heuristic-cap"))
            line.collect.maps.heuristicCap = cli::parsePositiveNumber("heuristic-cap", *cap, 1e6);
        if (const auto learner = text("learner"))
        {
            line.collect.learner = CollectionLearner{cli::requireNonEmpty("learner", *learner, "model file"),
                                                     LearnedMode::All};
            if (const auto mode = text("learner-mode"))
            {
                if (*mode == "exploit")
                    line.collect.learner->mode = LearnedMode::Exploit;
                else if (*mode != "all")
                    cli::badValue("learner-mode", *mode, "all or exploit");
            }
        }
        else if (vm.count("learner-mode"))
            throw UsageError("--learner-mode goes with --learner MODEL");
        line.problem = cli::readProblemFlags(vm);
        if (const auto maxSamples = text("max-samples"))
            line.collect.maxSamples =
                cli::parseInteger("max-samples", *maxSamples, 1, std::numeric_limits<long long>::max());
        if (const auto shardText = text("shard"))
        {
            if (line.collect.maxSamples)
                throw UsageError("--shard cannot be combined with --max-samples: where the whole range would stop "
                                 "depends on the worlds before a shard's");
            line.shard = cli::parseShard("shard", *shardText);
            const unsigned long long worlds = line.collect.worldsEnd - line.collect.worldsBegin;
            if (line.shard.count > worlds)
                throw UsageError("--shard " + *shardText + ": the " + std::to_string(worlds) +
                                 " worlds of --worlds cannot fill " + std::to_string(line.shard.count) + " shards");
            const cli::ItemRange part = cli::shardItems(line.shard, worlds);
            line.collect.worldsEnd = line.collect.worldsBegin + part.end;
            line.collect.worldsBegin += part.begin;
        }
        return line;
    }

}  // namespace ompl_dirt::collect_tool
