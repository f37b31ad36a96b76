#include "common/CommandLineSupport.h"

#include "ompl_dirt/util/Integers.h"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

namespace po = boost::program_options;

namespace ompl_dirt::cli
{
    namespace
    {
        /// Boost 1.74's error_with_option_name::what() replaces each placeholder "%name%" of its message by its value
        /// for as long as the message holds one, so a value that holds its own placeholder never ends: the word
        /// "-%original_token%" hung every tool. The values are the user's words; what() gets them with each '%'
        /// swapped for a byte no message has, and the message gets the '%' back.
        class OptionErrorMessage : po::error_with_option_name
        {
        public:
            static std::string of(po::error_with_option_name &error)
            {
                constexpr char kStandIn = '\x1a';  // ASCII SUB, not in any template or sensible argument
                std::map<std::string, std::string> &values = error.*(&OptionErrorMessage::m_substitutions);
                for (auto &entry : values)
                    std::replace(entry.second.begin(), entry.second.end(), '%', kStandIn);
                std::string message = error.what();
                std::replace(message.begin(), message.end(), kStandIn, '%');
                return message;
            }
        };
    }  // namespace

    void printError(const std::string &program, const std::string &message)
    {
        // The libraries' messages are one line already; this keeps the promise for those that are not.
        std::string line = message;
        std::replace(line.begin(), line.end(), '\n', ' ');
        std::replace(line.begin(), line.end(), '\r', ' ');
        std::cout.flush();
        std::cerr << program << ": error: " << line << std::endl;
    }

    void printUsage(std::ostream &out, const std::string &program, const std::vector<std::string> &synopses,
                    const std::string &about, const po::options_description &options, const std::string &exitStatus)
    {
        for (std::size_t i = 0; i < synopses.size(); ++i)
            out << (i == 0 ? "Usage: " : "       ") << program << " " << synopses[i] << "\n";
        out << "\n" << about << "\n" << options;
        if (!exitStatus.empty())
            out << "\n" << exitStatus;
    }

    int runCheckedTool(const std::string &program, const std::function<bool()> &check,
                       const std::function<void(std::ostream &)> &printHelp, const std::function<int()> &work)
    {
        bool help = false;
        const int checked = runReportingErrors(program, kExitUsage, [&] {
            help = check();
            return kExitOk;
        });
        if (checked != kExitOk)
            return checked;
        if (!help)
            return runReportingErrors(program, kExitFailure, work);
        printHelp(std::cout);
        return kExitOk;
    }

    namespace
    {
        // Lock-free, so that both the signal handler and any thread may touch it.
        std::atomic<bool> interrupted{false};
        static_assert(std::atomic<bool>::is_always_lock_free);

        extern "C" void onInterrupt(int)
        {
            interrupted.store(true);
        }
    }  // namespace

    void catchInterruptions()
    {
        std::signal(SIGINT, onInterrupt);
        std::signal(SIGTERM, onInterrupt);
    }

    bool interruptRequested()
    {
        return interrupted.load();
    }

    // ---- Flag values -----------------------------------------------------------------------------------------

    std::vector<std::string> parseNameList(const std::string &flag, const std::string &text,
                                           const std::vector<std::string> &known, const std::string &what)
    {
        std::vector<std::string> items;
        std::string item;
        std::istringstream in(text);
        while (std::getline(in, item, ','))
            items.push_back(item);
        if (!text.empty() && text.back() == ',')
            items.emplace_back();
        std::vector<std::string> names;
        for (const std::string &name : items)
        {
            if (std::find(known.begin(), known.end(), name) == known.end())
                throw UsageError("--" + flag + ": unknown " + what + " '" + name +
                                 "' (expected a comma-separated list of " + join(known) + ")");
            if (std::find(names.begin(), names.end(), name) != names.end())
                throw UsageError("--" + flag + ": '" + name + "' is listed twice");
            names.push_back(name);
        }
        return names;
    }

    void badValue(const std::string &flag, const std::string &value, const std::string &expected)
    {
        throw UsageError("--" + flag + ": '" + value + "' is not " + expected);
    }

    std::string withoutFlag(const std::string &message, const std::string &flag)
    {
        const std::string prefix = "--" + flag + ": ";
        return message.compare(0, prefix.size(), prefix) == 0 ? message.substr(prefix.size()) : message;
    }

    std::pair<unsigned long long, unsigned long long> parseWorldRange(const std::string &flag, const std::string &value)
    {
        const std::size_t colon = value.find(':');
        if (colon == std::string::npos)
            badValue(flag, value, "a range A:B of world indices (e.g. 0:100)");
        constexpr unsigned long long kMaxIndex = std::numeric_limits<std::uint32_t>::max();
        const unsigned long long begin = parseInteger(flag, value.substr(0, colon), 0, kMaxIndex);
        const unsigned long long end = parseInteger(flag, value.substr(colon + 1), 0, kMaxIndex + 1);
        if (begin >= end)
            throw UsageError("--" + flag + ": empty range '" + value + "' (A:B holds the worlds A to B - 1, so A < B)");
        return {begin, end};
    }

    unsigned long long parseInteger(const std::string &flag, const std::string &value, unsigned long long min,
                                    unsigned long long max)
    {
        const std::optional<unsigned long long> parsed = parseWholeInteger<unsigned long long>(value);
        if (!parsed || *parsed < min || *parsed > max)
            badValue(flag, value, "an integer from " + std::to_string(min) + " to " + std::to_string(max));
        return *parsed;
    }

    namespace
    {
        /// All of `value` as a number, or NaN.
        double wholeNumber(const std::string &value)
        {
            try
            {
                std::size_t used = 0;
                const double parsed = std::stod(value, &used);
                if (used == value.size()) return parsed;
            }
            catch (const std::exception &)
            {
            }
            return std::numeric_limits<double>::quiet_NaN();
        }
    }  // namespace

    double parsePositiveNumber(const std::string &flag, const std::string &value, double max, const std::string &what)
    {
        const double parsed = wholeNumber(value);
        if (!(std::isfinite(parsed) && parsed > 0.0 && parsed <= max))
            badValue(flag, value, what + " > 0 and <= " + formatNumber(max));
        return parsed;
    }

    double parseNumberInRange(const std::string &flag, const std::string &value, double min, double max)
    {
        const double parsed = wholeNumber(value);
        if (!(std::isfinite(parsed) && parsed >= min && parsed <= max))
            badValue(flag, value, "a number from " + formatNumber(min) + " to " + formatNumber(max));
        return parsed;
    }

    const std::string &requireNonEmpty(const std::string &flag, const std::string &value, const std::string &what)
    {
        if (value.empty())
            throw UsageError("--" + flag + ": empty " + what);
        return value;
    }

    void requireParentDirectory(const std::string &flag, const std::string &path)
    {
        const std::filesystem::path parent = std::filesystem::path(path).parent_path();
        std::error_code error;
        if (!parent.empty() && !std::filesystem::is_directory(parent, error))
            throw UsageError("--" + flag + ": directory '" + parent.string() + "' does not exist");
    }

    void requireOutputFiles(const std::vector<std::pair<std::string, std::string>> &outputs)
    {
        for (std::size_t i = 0; i < outputs.size(); ++i)
        {
            const auto &[flag, path] = outputs[i];
            if (path.empty())
                continue;
            for (std::size_t j = 0; j < i; ++j)
                if (std::filesystem::path(path).lexically_normal() ==
                    std::filesystem::path(outputs[j].second).lexically_normal())
                    throw UsageError("--" + flag + ": '" + path + "' is also the file of --" + outputs[j].first);
            requireParentDirectory(flag, path);
        }
    }

    void writeOutputFile(const std::string &path, const std::string &what,
                         const std::function<bool(std::ostream &)> &write)
    {
        std::ofstream out(path);
        if (!out || !write(out) || !(out << std::flush))
            throw std::runtime_error("cannot write " + what + " '" + path + "'");
    }

    // ---- boost::program_options ------------------------------------------------------------------------------

    po::variables_map parseFlags(int argc, char **argv, const po::options_description &options,
                                 const po::positional_options_description &positionals)
    {
        po::variables_map flags;
        try
        {
            po::store(po::command_line_parser(argc, argv).options(options).positional(positionals).run(), flags);
            po::notify(flags);
        }
        catch (po::error_with_option_name &e)
        {
            throw UsageError(OptionErrorMessage::of(e) + " (see --help)");
        }
        catch (const po::error &e)
        {
            throw UsageError(std::string(e.what()) + " (see --help)");
        }
        return flags;
    }

    po::variables_map parseFlags(int argc, char **argv, const po::options_description &options, bool &help,
                                 const po::positional_options_description &positionals)
    {
        po::variables_map flags = parseFlags(argc, argv, options, positionals);
        help = flags.count("help") != 0;
        return flags;
    }

    std::optional<std::string> flagText(const po::variables_map &flags, const char *flag)
    {
        if (!flags.count(flag))
            return std::nullopt;
        return flags[flag].as<std::string>();
    }

    // ---- Formatting ----------------------------------------------------------------------------------------

    std::string formatNumber(double value, int precision)
    {
        std::ostringstream text;
        text.precision(precision);
        text << value;
        return text.str();
    }

    std::string formatFixed(double value, int decimals)
    {
        std::ostringstream text;
        text << std::fixed << std::setprecision(decimals) << value;
        return text.str();
    }

    std::string formatCell(double value, int decimals, const std::string &notANumber, const std::string &infinite)
    {
        if (std::isnan(value))
            return notANumber;
        if (std::isinf(value))
            return infinite;
        return formatFixed(value, decimals);
    }

    std::string join(const std::vector<std::string> &items, const std::string &separator)
    {
        std::string text;
        for (std::size_t i = 0; i < items.size(); ++i)
            text += (i == 0 ? "" : separator) + items[i];
        return text;
    }

    std::string plannerLabel(const std::string &name)
    {
        for (const std::string prefix : {"control_", "geometric_"})
            if (name.rfind(prefix, 0) == 0)
                return name.substr(prefix.size());
        return name;
    }

    std::string slugOf(const std::string &name, const std::string &fallback)
    {
        std::string slug;
        for (unsigned char c : name)
            slug += std::isalnum(c) ? static_cast<char>(std::tolower(c)) : '_';
        return slug.empty() ? fallback : slug;
    }

    double median(std::vector<double> values)
    {
        if (values.empty() || std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
            return std::numeric_limits<double>::quiet_NaN();
        std::sort(values.begin(), values.end());
        const std::size_t n = values.size();
        return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
    }
}  // namespace ompl_dirt::cli
