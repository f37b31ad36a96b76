#include "TrainCommandLine.h"

#include "common/CommandLineSupport.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <sstream>

namespace po = boost::program_options;

namespace ompl_dirt::train_tool
{
    namespace
    {
        using cli::UsageError;

        /// A number `min` <= v < `max` (`closedMax`: <= `max`) that is all of `value`; else a UsageError naming the
        /// flag.
        double parseNumber(const std::string &flag, const std::string &value, double min, double max,
                           bool closedMax)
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
    }  // namespace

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

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        const po::variables_map vm = cli::parseFlags(argc, argv, optionsDescription(), line.help);
        if (line.help)
            return line;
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
            *arch == "fc" ? NetworkArchitecture::FC : NetworkArchitecture::Conv;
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
        // With error codes: a name the system refuses (longer than NAME_MAX, say) cannot be written either. A file
        // that does not exist yet is the usual case; its status is not_found, with an error code set.
        std::error_code error;
        const std::filesystem::path outPath = std::filesystem::absolute(line.out, error);
        const bool absolute = !error;
        const std::filesystem::file_status status = std::filesystem::status(outPath, error);
        const bool known = !error || status.type() == std::filesystem::file_type::not_found;
        if (!absolute || !known || access(outPath.parent_path().c_str(), W_OK) != 0 ||
            std::filesystem::is_directory(status))
            throw UsageError("--out " + line.out + ": cannot write a file there");
        return line;
    }
}  // namespace ompl_dirt::train_tool
