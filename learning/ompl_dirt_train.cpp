// ompl_dirt_train: trains the maneuver network of docs/learning.md on curated data files with libtorch and
// exports a model file that the planner's Eigen forward (ManeuverNetwork) runs without torch. Run with --help.
//
// The path of one run: main() -> parseCommandLine() -> training::trainModelFile() (learning/src/Training.h):
// readDatasets() -> train() on the torch network (learning/src/ManeuverNet.h) -> the Eigen check -> the model file.
// This file parses flags, shows progress and prints the result.

#include "TrainCommandLine.h"
#include "Training.h"
#include "common/CommandLineSupport.h"
#include "common/Progress.h"

#include <boost/program_options.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;
namespace training = ompl_dirt::training;

namespace
{
    using ompl_dirt::train_tool::CommandLine, ompl_dirt::train_tool::optionsDescription,
        ompl_dirt::train_tool::parseCommandLine;

    constexpr const char *kProgram = "ompl_dirt_train";

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " --data FILE... --arch fc|conv --out MODEL [options]\n"
            << "\n"
            << "Trains the maneuver network on curated data files (ompl_dirt_collect) and writes a model file\n"
            << "for the learned samplers. See docs/learning.md.\n"
            << "Progress goes to stderr: a bar on a terminal, and one line per epoch.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 done; 1 failure while training or writing; 2 bad command line or data file.\n";
    }

    /// The command line for the model's provenance comment; a --data list of more than 4 files is shortened to its
    /// count, first and last file.
    std::string commandText(int argc, char **argv)
    {
        std::string text = kProgram;
        for (int i = 1; i < argc; ++i)
        {
            text += std::string(" ") + argv[i];
            if (std::string(argv[i]) != "--data")
                continue;
            int end = i + 1;
            while (end < argc && std::string(argv[end]).compare(0, 2, "--") != 0)
                ++end;
            if (end - i - 1 > 4)
            {
                text += " <" + std::to_string(end - i - 1) + " files: " + argv[i + 1] + " ... " + argv[end - 1] + ">";
                i = end - 1;
            }
        }
        return text;
    }

    /// "epoch 3/30 12% 812 batches/s, ETA 2m13s"
    std::string batchStatus(const training::BatchProgress &p)
    {
        char buffer[128];
        std::snprintf(buffer, sizeof buffer, "epoch %d/%d %3d%% %7.0f batches/s, ETA ", p.epoch, p.epochs,
                      static_cast<int>(100 * p.batch / std::max<std::size_t>(p.batches, 1)),
                      p.epochSeconds > 0 ? static_cast<double>(p.batch) / p.epochSeconds : 0.0);
        return buffer + cli::formatDuration(cli::remainingSeconds(p.seconds, p.fractionOfAll));
    }
}  // namespace

int main(int argc, char **argv)
{
    // A data file that cannot be read is the user's to fix, like a bad flag.
    return cli::runReportingErrors<ompl_dirt::DatasetError>(kProgram, cli::kExitFailure, [&] {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return cli::kExitOk;
        }
        cli::Progress progress(cli::Progress::modeFor(false), std::chrono::milliseconds(100));
        training::TrainObserver observer;
        observer.batchDone = [&progress](const training::BatchProgress &p) {
            progress.draw((p.epoch - 1 + double(p.batch) / p.batches) / p.epochs, [&p] { return batchStatus(p); },
                          p.batch == p.batches);
        };
        observer.line = [&progress](const std::string &text) { progress.print(text); };
        const training::TrainResult result =
            training::trainModelFile(line.data, line.out, line.train, commandText(argc, argv), observer);
        progress.finish();
        std::printf("wrote %s: %s, %zu parameters, epoch %d, %.1f s\n", line.out.c_str(),
                    ompl_dirt::architectureName(result.model.config.architecture).c_str(),
                    result.model.config.parameterCount(), result.exportedEpoch, result.seconds);
        return cli::kExitOk;
    });
}
