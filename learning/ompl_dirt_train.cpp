// ompl_dirt_train: trains the maneuver network of docs/learning.md on curated data files with libtorch and
// exports a model file that the planner's Eigen forward (ManeuverNetwork) runs without torch. Run with --help.
//
// The path of one run: main() -> parseCommandLine() -> training::trainModelFile() (learning/src/Training.h):
// readDatasets() -> train() on the torch network (learning/src/ManeuverNet.h) -> the Eigen check -> the model file.
// This file parses flags, shows progress and prints the result.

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
    using cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_train";

    struct CommandLine
    {
        bool help = false;
        std::vector<std::string> data;  ///< data files
        std::string out;                ///< the model file
        training::TrainOptions train;
    };

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
        // clang-format off
        options.add_options()
            ("data", po::value<std::vector<std::string>>()->multitoken()->value_name("FILE..."),
             "data files of ompl_dirt_collect (shards or merged files); they must agree on their header")
            ("arch", po::value<std::string>()->value_name("fc|conv"), "the network's map encoders")
            ("out", po::value<std::string>()->value_name("MODEL"), "the model file to write")
            ("epochs", po::value<std::string>()->value_name("N"), "passes over the training split (default 30)")
            ("batch", po::value<std::string>()->value_name("N"), "samples per Adam step (default 256)")
            ("lr", po::value<std::string>()->value_name("RATE"), "Adam's learning rate (default 1e-3)")
            ("hidden", po::value<std::string>()->value_name("N"), "hidden units of each head (default 128)")
            ("validation", po::value<std::string>()->value_name("F"),
             "fraction of the samples held out, 0 <= F < 1 (default 0.1)")
            ("seed", po::value<std::string>()->value_name("S"), "fixes split, weights and batches (default 1)")
            ("threads", po::value<std::string>()->value_name("N"),
             "torch threads (default 1: a seed then gives the same model file)")
            ("help,h", "print this help and exit");
        // clang-format on
        return options;
    }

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

    /// A number `min` <= v < `max` (`closedMax`: <= `max`) that is all of `value`; else a UsageError naming the flag.
    double parseNumber(const std::string &flag, const std::string &value, double min, double max, bool closedMax)
    {
        std::istringstream in(value);
        double parsed = std::numeric_limits<double>::quiet_NaN();
        in >> parsed;
        const bool inRange = parsed >= min && (closedMax ? parsed <= max : parsed < max);
        if (value.empty() || in.fail() || !in.eof() || !std::isfinite(parsed) || !inRange)
            cli::badValue(flag, value,
                          "a number from " + cli::formatNumber(min) + " to " + cli::formatNumber(max) +
                              (closedMax ? "" : " (exclusive)"));
        return parsed;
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
        if (vm.count("data"))
            line.data = vm["data"].as<std::vector<std::string>>();
        if (line.data.empty())
            throw UsageError("--data needs at least one data file");
        const auto arch = text("arch");
        if (!arch)
            throw UsageError("--arch fc|conv is required");
        if (*arch != "fc" && *arch != "conv")
            throw UsageError("--arch must be fc or conv, got '" + *arch + "'");
        line.train.architecture =
            *arch == "fc" ? ompl_dirt::NetworkArchitecture::FC : ompl_dirt::NetworkArchitecture::Conv;
        const auto out = text("out");
        if (!out || out->empty())
            throw UsageError("--out MODEL is required");
        line.out = *out;
        if (const auto epochs = text("epochs"))
            line.train.epochs = static_cast<int>(cli::parseInteger("epochs", *epochs, 1, 100000));
        if (const auto batch = text("batch"))
            line.train.batch = static_cast<int>(cli::parseInteger("batch", *batch, 1, 1 << 20));
        if (const auto lr = text("lr"))
            line.train.learningRate = parseNumber("lr", *lr, 1e-12, 10, true);
        if (const auto hidden = text("hidden"))
            line.train.hidden = static_cast<std::uint32_t>(cli::parseInteger("hidden", *hidden, 1, 16384));
        if (const auto validation = text("validation"))
            line.train.validation = parseNumber("validation", *validation, 0, 1, false);
        if (const auto seed = text("seed"))
            line.train.seed = cli::parseInteger("seed", *seed, 0, std::numeric_limits<std::int64_t>::max());
        if (const auto threads = text("threads"))
            line.train.threads = static_cast<int>(cli::parseInteger("threads", *threads, 1, 256));
        // The output fails before the training time is spent, not after it.
        const std::filesystem::path outPath = std::filesystem::absolute(line.out);
        if (access(outPath.parent_path().c_str(), W_OK) != 0 || std::filesystem::is_directory(outPath))
            throw UsageError("--out " + line.out + ": cannot write a file there");
        return line;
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
