// ompl_dirt_worlds: writes generated worlds as world files, e.g. a held-out suite of worlds with a way through for
// the vehicle, or worlds of the hard family. Each file's comments say how it was made: family, seed, index and the
// attempt that gave it, its coverage and its passage check. Run with --help for the flags.
//
// The path of one world: main() -> parseCommandLine() (WorldsCommandLine.h) -> generateWorld()
// (world/RandomWorldGenerator.h, checkPassage() in world/PassageCheck.h) -> saveWorld().

#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <string>

#include "WorldsCommandLine.h"
#include "common/CommandLineSupport.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

namespace cli = ompl_dirt::cli;
namespace fs = std::filesystem;

namespace
{
    using cli::kExitFailure, cli::kExitOk, cli::UsageError;
    using ompl_dirt::worlds_tool::CommandLine, ompl_dirt::worlds_tool::optionsDescription,
        ompl_dirt::worlds_tool::parseCommandLine;

    constexpr const char *kProgram = "ompl_dirt_worlds";

    void printHelp(std::ostream &out)
    {
        cli::printUsage(
            out, kProgram, {"--out DIR --worlds A:B [options]"},
            "Writes the generated worlds A to B-1 of a seed as world files (docs/world-format.md), to benchmark\n"
            "with ompl_dirt_benchmark --world DIR/*.world. World k of seed S is always the same world. The\n"
            "scattered family is the training worlds' (random boxes covering a third of the workspace);\n"
            "--passable keeps only worlds with a way through for the vehicle, drawing a world again until one\n"
            "has (the search: docs/worlds.md). The hard family adds a trap and a narrow gap. Each file's\n"
            "comments record the family, seed, index and attempt, the coverage and the passage check.\n",
            optionsDescription(),
            "Exit status: 0 written; 1 a world could not be made or written; 2 bad command line.\n");
    }

    int writeWorlds(const CommandLine &line)
    {
        std::error_code error;
        if (fs::exists(line.directory, error) && !fs::is_directory(line.directory, error))
            throw UsageError("--out: '" + line.directory + "' exists and is not a directory");
        fs::create_directories(line.directory, error);
        if (error) throw UsageError("--out: cannot create directory '" + line.directory + "': " + error.message());
        const auto start = std::chrono::steady_clock::now();
        unsigned long long redrawn = 0, firstAttempt = 0;
        for (unsigned long long k = line.begin; k < line.end; ++k)
        {
            const ompl_dirt::GeneratedWorld made = ompl_dirt::generateWorld(line.seed, k, line.world);
            const std::string path = (fs::path(line.directory) / (made.world.name + ".world")).string();
            ompl_dirt::saveWorld(path, made.world, made.comments(line.seed, k));
            redrawn += static_cast<unsigned long long>(made.attempt);
            firstAttempt += made.attempt == 0 ? 1 : 0;
            if (!line.quiet)
                std::cout << path << ": attempt " << made.attempt << ", " << made.comments(line.seed, k)[1]
                          << (made.passage ? ", " + made.passage->describe() : std::string()) << "\n";
        }
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const unsigned long long count = line.end - line.begin;
        std::cout << std::fixed << std::setprecision(1) << count << " worlds in " << line.directory << " (" << seconds
                  << " s); " << firstAttempt << " from the first attempt, " << redrawn << " drawn again in all\n";
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runReportingErrors(kProgram, kExitFailure,
                                   [&]
                                   {
                                       const CommandLine line = parseCommandLine(argc, argv);
                                       if (line.help)
                                       {
                                           printHelp(std::cout);
                                           return kExitOk;
                                       }
                                       return writeWorlds(line);
                                   });
}
