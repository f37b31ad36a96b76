#pragma once

// What every command-line tool of ompl_dirt does the same way: a bad command line is one line on stderr and exit
// code 2, flag values are parsed by the tool (not by program_options) so that each bad value gets a message naming
// its flag, and the tables the tools print format numbers alike. The flags of a planning problem are in
// ProblemArguments.h.

#include "ompl_dirt/session/PlanError.h"

#include <boost/program_options.hpp>

#include <exception>
#include <functional>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace ompl_dirt::cli
{
    /// Exit codes of all tools; kExitInterrupted, as a shell reports a process ended by SIGINT, for a tool that
    /// stopped its work at catchInterruptions()' request (ompl_dirt_collect, ompl_dirt_benchmark).
    constexpr int kExitOk = 0, kExitFailure = 1, kExitUsage = 2, kExitInterrupted = 130;

    /// A command line or input file the user has to fix: runReportingErrors() exits with kExitUsage.
    class UsageError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    // ---- Errors and main() ---------------------------------------------------------------------------------

    /// Prints "<program>: error: <message>" on stderr, line breaks in `message` replaced by blanks: the tools
    /// promise one line. What the tool has written to stdout goes out first.
    void printError(const std::string &program, const std::string &message);

    /// The body of main(): runs `work` and returns its exit code. An exception ends the tool with printError() and
    /// kExitUsage for a UsageError, a PlanError (as "--<option>: <detail>") or an exception of one of the types
    /// `UserErrors` (e.g. an unreadable data file), and with `otherErrorExitCode` for any other.
    template <class... UserErrors>
    int runReportingErrors(const std::string &program, int otherErrorExitCode, const std::function<int()> &work)
    {
        try
        {
            return work();
        }
        catch (const UsageError &e)
        {
            printError(program, e.what());
            return kExitUsage;
        }
        catch (const PlanError &e)
        {
            printError(program, "--" + std::string(e.what()));
            return kExitUsage;
        }
        catch (const std::exception &e)
        {
            printError(program, e.what());
            const bool userError = (false || ... || (dynamic_cast<const UserErrors *>(&e) != nullptr));
            return userError ? kExitUsage : otherErrorExitCode;
        }
        catch (...)
        {
            printError(program, "unexpected error");
            return otherErrorExitCode;
        }
    }

    /// Prints a tool's --help: "Usage: <program> <synopsis>" (the further synopses on the lines under it), a blank
    /// line, `about` (whole lines), a blank line, the flags, and after a blank line `exitStatus` unless it is empty.
    void printUsage(std::ostream &out, const std::string &program, const std::vector<std::string> &synopses,
                    const std::string &about, const boost::program_options::options_description &options,
                    const std::string &exitStatus = "");

    /// The main() of a tool that checks what it can before its work: `check` (the command line and what it names;
    /// true when it asks for --help) ends the tool with kExitUsage on any error, as the user's to fix; then
    /// `printHelp` writes the help to stdout, or `work` runs, an error of it ending the tool with kExitFailure.
    int runCheckedTool(const std::string &program, const std::function<bool()> &check,
                       const std::function<void(std::ostream &)> &printHelp, const std::function<int()> &work);

    /// From now on SIGINT and SIGTERM set the flag that interruptRequested() reads instead of ending the process, so
    /// that a long tool can stop where it can resume, keeping what it finished.
    void catchInterruptions();

    /// Whether SIGINT or SIGTERM arrived since catchInterruptions(). Safe to poll from any thread.
    bool interruptRequested();

    // ---- Flag values -----------------------------------------------------------------------------------------

    /// What `check` returns; a PlanError it throws becomes the UsageError "--<option>: <detail>". For the library's
    /// checks of a command line's values (a planner, a sampler, --param), so that a parser throws only UsageError.
    template <class Check>
    decltype(auto) flagChecked(Check check)
    {
        try
        {
            return check();
        }
        catch (const PlanError &e)
        {
            throw UsageError("--" + std::string(e.what()));
        }
    }

    /// Throws UsageError "--<flag>: '<value>' is not <expected>".
    [[noreturn]] void badValue(const std::string &flag, const std::string &value, const std::string &expected);

    /// `message` without its leading "--<flag>: " (the form of the flag checks' errors), unchanged without one: for
    /// an error about a value that came from elsewhere, e.g. a line of a configuration file, which names its place.
    std::string withoutFlag(const std::string &message, const std::string &flag);

    /// Digits only (no sign, no blanks), from `min` to `max`; else badValue(): "an integer from <min> to <max>".
    unsigned long long parseInteger(const std::string &flag, const std::string &value, unsigned long long min,
                                    unsigned long long max);

    /// "A:B", the world indices A to B - 1 of a --worlds flag, with A < B <= 2^32; else a UsageError naming `flag`.
    std::pair<unsigned long long, unsigned long long> parseWorldRange(const std::string &flag, const std::string &value);

    /// A number > 0 and <= `max` that is all of `value`; else badValue(): "<what> > 0 and <= <max>".
    double parsePositiveNumber(const std::string &flag, const std::string &value, double max,
                               const std::string &what = "a number");

    /// A number from `min` to `max` that is all of `value`; else badValue(): "a number from <min> to <max>".
    double parseNumberInRange(const std::string &flag, const std::string &value, double min, double max);

    /// The comma-separated names of `text` ("a,b"), each one of `known`: UsageError "--<flag>: unknown <what>
    /// '<name>' (expected a comma-separated list of <known>)" or "--<flag>: '<name>' is listed twice".
    std::vector<std::string> parseNameList(const std::string &flag, const std::string &text,
                                           const std::vector<std::string> &known, const std::string &what);

    /// `value` unless it is empty; then throws UsageError "--<flag>: empty <what>" (what: "file name", ...).
    const std::string &requireNonEmpty(const std::string &flag, const std::string &value, const std::string &what);

    /// Throws UsageError "--<flag>: directory '<parent>' does not exist" unless the directory the file `path` is to
    /// be written into exists: an output path fails before the work, not after it.
    void requireParentDirectory(const std::string &flag, const std::string &path);

    /// requireParentDirectory() for each of `outputs`, a flag and the file it names (empty names left out), and a
    /// UsageError "--<flag>: '<path>' is also the file of --<other flag>" when two name the same file, which the
    /// later one would overwrite.
    void requireOutputFiles(const std::vector<std::pair<std::string, std::string>> &outputs);

    /// Writes the file `path` with `write`, which returns false when it could not write it all; throws
    /// std::runtime_error "cannot write <what> '<path>'" when the file cannot be opened or written.
    void writeOutputFile(const std::string &path, const std::string &what,
                         const std::function<bool(std::ostream &)> &write);

    // ---- boost::program_options ------------------------------------------------------------------------------

    /// The flags of the command line. Arguments without a flag go to `positionals`, by default nowhere, so they
    /// are rejected. A syntax error (unknown flag, missing value, ...) is a UsageError ending in " (see --help)".
    boost::program_options::variables_map parseFlags(
        int argc, char **argv, const boost::program_options::options_description &options,
        const boost::program_options::positional_options_description &positionals = {});

    /// parseFlags() for a tool's parseCommandLine(): `help` tells whether the command line asks for --help, when the
    /// caller reads nothing else of it.
    boost::program_options::variables_map parseFlags(
        int argc, char **argv, const boost::program_options::options_description &options, bool &help,
        const boost::program_options::positional_options_description &positionals = {});

    /// A tool's parseCommandLine(): a default CommandLine (a struct with a member `help`) and, unless the command
    /// line asks for --help, `read(flags, line)`, which sets the rest of it from the flags (parseFlags()).
    template <class CommandLine, class Read>
    CommandLine readCommandLine(int argc, char **argv, const boost::program_options::options_description &options,
                                Read read)
    {
        CommandLine line;
        const boost::program_options::variables_map flags = parseFlags(argc, argv, options, line.help);
        if (!line.help)
            read(flags, line);
        return line;
    }

    /// The text of a flag declared as po::value<std::string>(); nullopt when the command line lacks it.
    std::optional<std::string> flagText(const boost::program_options::variables_map &flags, const char *flag);

    // ---- Formatting ----------------------------------------------------------------------------------------

    /// `value` as an ostream writes it with `precision` significant digits (6 is the stream's default).
    std::string formatNumber(double value, int precision = 6);

    /// `value` with `decimals` digits after the point. NaN and infinities are the caller's to spell.
    std::string formatFixed(double value, int decimals);

    /// formatFixed() for a table cell: `notANumber` for NaN ("n/a", "N/A"), `infinite` for an infinity ("none", "∞").
    std::string formatCell(double value, int decimals, const std::string &notANumber, const std::string &infinite);

    std::string join(const std::vector<std::string> &items, const std::string &separator = ", ");

    /// A planner's name without OMPL's "control_" or "geometric_" prefix, which benchmark logs add.
    std::string plannerLabel(const std::string &name);

    /// `name` as part of a file name: letters and digits in lower case, anything else as '_'; `fallback` for "".
    std::string slugOf(const std::string &name, const std::string &fallback);

    /// The median; NaN when `values` is empty or holds a NaN.
    double median(std::vector<double> values);
}  // namespace ompl_dirt::cli
