// ompl_dirt_collect: training data for the learned maneuver sampler. Runs DIRT with the curated sampler on seeded
// random training worlds and records every full maneuver set the curator gives a node, with the state features
// and local maps at that node, into one data file (shard) per world; with --learner, a data-aggregation (DAgger)
// round: DIRT plans with a learned sampler and the curator labels the states it visits. Also merges shards.
// Run with --help.
//
// The path of one sample: main() -> parseCommandLine() -> collect() -> ompl_dirt::collectData()
// (collection/DataCollection.h): per world generateRandomWorld(S, k) -> TreadedVehicleProblem -> DIRT-Curated ->
// the maneuver-set observer -> SampleRecorder (learning/) -> DatasetWriter, committed as DIR/shard_S_k.ods.
// This file parses flags, shows progress and prints the summary.

#include "CollectCommandLine.h"
#include "common/CommandLineSupport.h"
#include "common/Progress.h"
#include "ompl_dirt/collection/DataCollection.h"
#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/ModelFile.h"

#include <ompl/util/Console.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;

namespace
{
    using cli::kExitFailure, cli::kExitInterrupted, cli::kExitOk, cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_collect";
    using ompl_dirt::collect_tool::CommandLine, ompl_dirt::collect_tool::optionsDescription,
        ompl_dirt::collect_tool::parseCommandLine;

    void printHelp(std::ostream &out)
    {
        cli::printUsage(
            out, kProgram, {"--out DIR --worlds A:B [options]", "--merge OUT.ods INPUT..."},
            "Collects training data for the learned maneuver sampler: runs DIRT with the curated sampler on the\n"
            "random training worlds A to B-1 and records every full maneuver set (" +
                std::to_string(ompl_dirt::kCollectedSetSize) + " maneuvers) the curator\n"
            "gives a node, with the state features and local maps there (format: docs/learning.md).\n"
            "Each world is written to its own shard when it is done; worlds whose shard exists are skipped, so\n"
            "an interrupted run resumes where it stopped and disjoint ranges can run in parallel into one DIR.\n"
            "A sweep: N processes (Slurm array tasks) with --shard 1/N ... N/N and one --out DIR, then\n"
            "--merge OUT.ods DIR (scripts/sweep.sh collect does both).\n"
            "Worlds without a valid planning problem are skipped and counted.\n"
            "With --learner MODEL a data-aggregation (DAgger) round: DIRT plans with that learned sampler, and\n"
            "each state it asks the sampler about is recorded with the curator's set for it (docs/learning.md).\n"
            "\n"
            "Progress goes to stderr: a bar on a terminal, else one line per world. A summary goes to stdout.\n",
            optionsDescription(),
            "Exit status: 0 done; 1 failure while collecting or writing; 2 bad command line, path or input file\n"
            "             (one line on stderr); 130 interrupted (the finished shards stay).\n");
    }

    // ---- Formatting and progress -----------------------------------------------------------------------------

    double secondsSince(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    std::string formatMegabytes(std::uintmax_t bytes)
    {
        return cli::formatFixed(static_cast<double>(bytes) / 1e6, 1) + " MB";
    }

    /// 0 for a file that cannot be measured (the figure is for the summary only).
    std::uintmax_t fileBytes(const std::string &path)
    {
        std::error_code error;
        const std::uintmax_t bytes = fs::file_size(path, error);
        return error ? 0 : bytes;
    }

    /// The run's progress on a cli::Progress: the rate and ETA count only the worlds planned by this run, not the
    /// shards found already there.
    class CollectProgress
    {
    public:
        CollectProgress(const ompl_dirt::CollectionOptions &options, cli::Progress::Mode mode)
            : options_(options), worlds_(options.worldsEnd - options.worldsBegin), progress_(mode)
        {
        }

        ompl_dirt::CollectionObserver observer()
        {
            ompl_dirt::CollectionObserver o;
            o.worldStarted = [this](unsigned long long)
            {
                worldStart_ = std::chrono::steady_clock::now();
                worldIterations_ = 0;
            };
            o.planning = [this](unsigned long long iterations, unsigned long long samples)
            {
                worldIterations_ = iterations;
                samples_ = samples;
                progress_.draw(done(), [this] { return status(); });
            };
            o.worldDone = [this](const ompl_dirt::WorldReport &world, const ompl_dirt::CollectionTotals &totals) {
                worldDone(world, totals);
            };
            return o;
        }

        void finish()
        {
            progress_.finish();
        }

    private:
        void worldDone(const ompl_dirt::WorldReport &world, const ompl_dirt::CollectionTotals &totals)
        {
            using Outcome = ompl_dirt::WorldReport::Outcome;
            ++worldsDone_;
            std::ostringstream line;
            line << "world " << world.world << " (" << world.shard << "): ";
            if (world.outcome == Outcome::Present)
                line << "present already, " << world.samples << " samples";
            else if (world.outcome == Outcome::NoProblem)
                line << "skipped, no valid problem: " << world.reason;
            else
            {
                ++worldsPlanned_;
                plannedSeconds_ += secondsSince(worldStart_);
                line << world.samples << " samples, " << world.smallSets << " small sets skipped, " << std::fixed
                     << std::setprecision(1) << world.seconds << " s";
            }
            samplesPresent_ = totals.presentSamples;
            samples_ = totals.samples + totals.presentSamples;
            worldIterations_ = 0;
            if (progress_.mode() == cli::Progress::Mode::Lines)
                progress_.print(line.str() + "; " + status());
            progress_.draw(
                done(), [this] { return status(); }, true);
        }

        /// Fraction of the current world done, by its iterations.
        double worldFraction() const
        {
            return std::min(1.0, static_cast<double>(worldIterations_) / options_.iterations);
        }
        double done() const
        {
            return (static_cast<double>(worldsDone_) + worldFraction()) / static_cast<double>(worlds_);
        }

        /// "12/40 worlds, 23456 samples, 812.3 samples/s, ETA 2m13s"
        std::string status() const
        {
            const double fraction = worldFraction();
            const double seconds = plannedSeconds_ + (worldIterations_ > 0 ? secondsSince(worldStart_) : 0.0);
            const double work = static_cast<double>(worldsPlanned_) + fraction;  // worlds' worth planned
            const double remaining = static_cast<double>(worlds_ - worldsDone_) - fraction;
            double eta = work > 0 ? seconds / work * remaining : std::numeric_limits<double>::quiet_NaN();
            const double rate = seconds > 0 ? static_cast<double>(samples_ - samplesPresent_) / seconds : 0.0;
            if (options_.maxSamples && rate > 0)
            {
                const double bySamples =
                    std::max(0.0, static_cast<double>(*options_.maxSamples) - static_cast<double>(samples_)) / rate;
                eta = std::isnan(eta) ? bySamples : std::min(eta, bySamples);
            }
            std::ostringstream out;
            out << worldsDone_ << "/" << worlds_ << " worlds, " << samples_ << " samples, " << std::fixed
                << std::setprecision(1) << rate << " samples/s, ETA " << cli::formatDuration(eta);
            return out.str();
        }

        const ompl_dirt::CollectionOptions &options_;
        unsigned long long worlds_;
        cli::Progress progress_;
        unsigned long long worldsDone_ = 0, worldsPlanned_ = 0, samples_ = 0, samplesPresent_ = 0;
        unsigned long long worldIterations_ = 0;
        double plannedSeconds_ = 0;
        std::chrono::steady_clock::time_point worldStart_ = std::chrono::steady_clock::now();
    };

    // ---- Collect -------------------------------------------------------------------------------------------

    int collect(const CommandLine &line)
    {
        ompl_dirt::CollectionOptions options = line.collect;
        options.problem = line.problem.resolve(options.problem);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::error_code error;
        if (fs::exists(options.directory, error) && !fs::is_directory(options.directory, error))
            throw UsageError("--out: '" + options.directory + "' exists and is not a directory");
        fs::create_directories(options.directory, error);
        if (error)
            throw UsageError("--out: cannot create directory '" + options.directory + "': " + error.message());

        CollectProgress progress(options, cli::Progress::modeFor(line.quiet));
        // SIGINT or SIGTERM: the current world is abandoned (its partial file removed), finished shards stay.
        cli::catchInterruptions();
        const auto start = std::chrono::steady_clock::now();
        const ompl_dirt::CollectionTotals totals =
            ompl_dirt::collectData(options, progress.observer(), cli::interruptRequested);
        progress.finish();
        if (totals.interruptedIn)
        {
            std::cerr << kProgram << ": interrupted during world " << *totals.interruptedIn
                      << "; its partial shard was removed, the " << totals.collected + totals.present
                      << " complete shards stay in " << options.directory << " (run the same command again to resume)"
                      << std::endl;
            return kExitInterrupted;
        }

        const double seconds = secondsSince(start);
        std::cout << std::fixed << std::setprecision(1);
        std::cout << "worlds:       " << options.worldsBegin << ":" << options.worldsEnd << " seed " << options.seed
                  << (line.shard.sharded() ? " (shard " + line.shard.text() + ")" : std::string()) << ": "
                  << totals.collected << " collected, " << totals.present << " present already, "
                  << totals.noProblem << " skipped (no valid problem)\n"
                  << "samples:      " << totals.samples << " collected, " << totals.presentSamples
                  << " in shards present already; " << totals.smallSets << " sets smaller than "
                  << ompl_dirt::kCollectedSetSize << " skipped\n"
                  << "settings:     " << options.iterations << " DIRT iterations per world, M = " << options.candidates
                  << " candidates, maps " << ompl_dirt::describeLocalMaps(options.maps) << "\n"
                  << "planner:      "
                  << (options.learner ? "DIRT with the " + ompl_dirt::learnedModeName(options.learner->mode) +
                                            " learned sampler of " + options.learner->modelPath +
                                            " (DAgger round: the curator labels the states it visits)"
                                      : std::string("DIRT-Curated"))
                  << "\n"
                  << "time:         " << seconds << " s, "
                  << (seconds > 0 ? static_cast<double>(totals.samples) / seconds : 0.0) << " samples/s\n"
                  << "data:         " << options.directory << " (" << totals.collected + totals.present << " shards, "
                  << formatMegabytes(totals.bytes) << ")\n";
        if (totals.stoppedAfter)
            std::cout << "stopped:      --max-samples " << *options.maxSamples << " reached after world "
                      << *totals.stoppedAfter << "\n";
        std::cout.flush();
        return kExitOk;
    }

    // ---- Merge ---------------------------------------------------------------------------------------------

    int merge(const CommandLine &line)
    {
        cli::requireParentDirectory("merge", line.merge);
        std::error_code error;
        if (fs::is_directory(line.merge, error))
            throw UsageError("--merge: '" + line.merge + "' is a directory");
        const std::vector<std::string> files = ompl_dirt::dataFilesIn(line.inputs, line.merge);
        const auto start = std::chrono::steady_clock::now();
        const std::uint64_t samples = ompl_dirt::mergeDatasets(files, line.merge);
        std::cout << std::fixed << std::setprecision(1) << "merged:       " << files.size() << " files, " << samples
                  << " samples into " << line.merge << " (" << formatMegabytes(fileBytes(line.merge)) << ", "
                  << secondsSince(start) << " s)\n";
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    // A data or model file that cannot be read is the user's to fix, like a bad flag; so is an unwritable output.
    return cli::runReportingErrors<ompl_dirt::DatasetError, ompl_dirt::ModelFileError>(kProgram, kExitFailure, [&] {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return kExitOk;
        }
        return line.merge.empty() ? collect(line) : merge(line);
    });
}
