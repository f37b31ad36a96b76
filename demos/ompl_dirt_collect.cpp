// ompl_dirt_collect: training data for the learned maneuver sampler. Runs DIRT with the curated sampler on seeded
// random training worlds and records every full maneuver set the curator gives a node, with the state features
// and local maps at that node, into one data file (shard) per world. Also merges shards. Run with --help.
//
// The path of one sample through this file: main() -> parseCommandLine() -> collect() -> collectWorld(k):
// generateRandomWorld(S, k) -> TreadedVehicleProblem -> makeDirt() with curatedSamplerAllocator(M) -> DIRT::solve()
// -> the maneuver-set observer -> SampleRecorder::record(): LocalMapExtractor and normalisation -> DatasetWriter,
// committed as DIR/shard_S_k.ods when the world is done.

#include "common/CommandLineSupport.h"
#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <boost/program_options.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace fs = std::filesystem;
namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;

namespace
{
    using cli::kExitFailure, cli::kExitOk, cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_collect";
    constexpr int kExitInterrupted = 130;
    constexpr unsigned int kSetSize = 5;  // the paper's sets: exploit + 4 dispersion picks
    constexpr unsigned long long kDefaultSeed = 1, kDefaultIterations = 3000, kDefaultCandidates = 1000;

    /// Set by SIGINT/SIGTERM: the current world is abandoned (its partial file removed), finished shards stay.
    volatile std::sig_atomic_t interrupted = 0;
    extern "C" void onInterrupt(int)
    {
        interrupted = 1;
    }

    // ---- Command line --------------------------------------------------------------------------------------

    struct CommandLine
    {
        bool help = false;
        std::string out;                          ///< directory of the shards
        unsigned long long worldsBegin = 0, worldsEnd = 0;  ///< world indices [begin, end)
        std::uint32_t seed = kDefaultSeed;        ///< S: world k is generateRandomWorld(S, k)
        unsigned int iterations = kDefaultIterations;  ///< DIRT iterations per world
        unsigned int candidates = kDefaultCandidates;  ///< M of the curator
        ompl_dirt::LocalMapParameters maps;       ///< size, resolution, frame
        std::optional<unsigned long long> maxSamples;  ///< stop after the world that reaches it
        std::string merge;                        ///< output file of --merge; collecting when empty
        std::vector<std::string> inputs;          ///< --merge inputs: files or directories of shards
        bool quiet = false;                       ///< no progress output
    };

    /// "A:B" with A < B.
    void parseWorldRange(const std::string &value, CommandLine &line)
    {
        const std::size_t colon = value.find(':');
        if (colon == std::string::npos)
            cli::badValue("worlds", value, "a range A:B of world indices (e.g. 0:100)");
        constexpr unsigned long long kMaxIndex = std::numeric_limits<std::uint32_t>::max();
        line.worldsBegin = cli::parseInteger("worlds", value.substr(0, colon), 0, kMaxIndex);
        line.worldsEnd = cli::parseInteger("worlds", value.substr(colon + 1), 0, kMaxIndex + 1);
        if (line.worldsBegin >= line.worldsEnd)
            throw UsageError("--worlds: empty range '" + value + "' (A:B holds the worlds A to B - 1, so A < B)");
    }

    po::options_description optionsDescription()
    {
        const ompl_dirt::LocalMapParameters maps;
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag.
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
            ("max-samples", po::value<std::string>()->value_name("N"),
             "stop after the world in which the samples in DIR's shards of the range reach N (whole worlds only, "
             "so a shard always holds its entire world)")
            ("merge", po::value<std::string>()->value_name("OUT.ods"),
             "merge the data files given as arguments (files, or directories whose *.ods files are taken in name "
             "order) into OUT.ods instead of collecting")
            ("quiet", po::bool_switch(), "no progress output")
            ("help", "print this help and exit");
        return options;
    }

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " --out DIR --worlds A:B [options]\n"
            << "       " << kProgram << " --merge OUT.ods INPUT...\n"
            << "\n"
            << "Collects training data for the learned maneuver sampler: runs DIRT with the curated sampler on the\n"
            << "random training worlds A to B-1 and records every full maneuver set (" << kSetSize
            << " maneuvers) the curator\n"
            << "gives a node, with the state features and local maps there (format: docs/learning.md).\n"
            << "Each world is written to its own shard when it is done; worlds whose shard exists are skipped, so\n"
            << "an interrupted run resumes where it stopped and disjoint ranges can run in parallel into one DIR.\n"
            << "Worlds without a valid planning problem are skipped and counted.\n"
            << "\n"
            << "Progress goes to stderr: a bar on a terminal, else one line per world. A summary goes to stdout.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 done; 1 failure while collecting or writing; 2 bad command line, path or input file\n"
            << "             (one line on stderr); 130 interrupted (the finished shards stay).\n";
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        po::options_description all = optionsDescription();
        all.add_options()("input", po::value<std::vector<std::string>>());
        po::positional_options_description positionals;
        positionals.add("input", -1);
        const po::variables_map vm = cli::parseFlags(argc, argv, all, positionals);
        if (vm.count("help"))
        {
            line.help = true;
            return line;
        }
        const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };
        line.quiet = vm["quiet"].as<bool>();
        if (vm.count("input"))
            line.inputs = vm["input"].as<std::vector<std::string>>();

        if (const auto merge = text("merge"))
        {
            line.merge = cli::requireNonEmpty("merge", *merge, "file name");
            for (const char *flag : {"out", "worlds", "seed", "iterations", "candidates", "map-size", "map-resolution",
                                     "max-samples"})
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
        line.out = *out;
        const auto worlds = text("worlds");
        if (!worlds)
            throw UsageError("--worlds A:B is required (see --help)");
        parseWorldRange(*worlds, line);
        if (const auto seed = text("seed"))
            line.seed = static_cast<std::uint32_t>(
                cli::parseInteger("seed", *seed, 0, std::numeric_limits<std::uint32_t>::max()));
        if (const auto iterations = text("iterations"))
            line.iterations = static_cast<unsigned int>(cli::parseInteger("iterations", *iterations, 1, 1000000000));
        if (const auto candidates = text("candidates"))
            line.candidates = static_cast<unsigned int>(cli::parseInteger("candidates", *candidates, 1, 1000000));
        if (const auto size = text("map-size"))
            line.maps.size = static_cast<std::uint32_t>(cli::parseInteger("map-size", *size, 1, 256));
        if (const auto resolution = text("map-resolution"))
            line.maps.resolution = cli::parsePositiveNumber("map-resolution", *resolution, 100.0);
        line.maps.robotFrame = !vm["world-frame"].as<bool>();
        if (const auto maxSamples = text("max-samples"))
            line.maxSamples = cli::parseInteger("max-samples", *maxSamples, 1, std::numeric_limits<long long>::max());
        return line;
    }

    // ---- Formatting ----------------------------------------------------------------------------------------

    std::string formatDuration(double seconds)
    {
        if (!std::isfinite(seconds) || seconds < 0)
            return "?";
        const long long s = std::llround(seconds);
        std::ostringstream out;
        if (s >= 3600)
            out << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s / 60) % 60 << "m";
        else if (s >= 60)
            out << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
        else
            out << s << "s";
        return out.str();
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

    std::string shardName(std::uint32_t seed, unsigned long long world)
    {
        return "shard_" + std::to_string(seed) + "_" + std::to_string(world) + ".ods";
    }

    std::string describeMaps(const ompl_dirt::LocalMapParameters &maps)
    {
        std::ostringstream out;
        out << maps.size << "x" << maps.size << " cells of " << maps.resolution << " m, "
            << (maps.robotFrame ? "robot" : "world") << " frame";
        return out.str();
    }

    // ---- Progress ------------------------------------------------------------------------------------------

    using Clock = std::chrono::steady_clock;

    double secondsSince(Clock::time_point start)
    {
        return std::chrono::duration<double>(Clock::now() - start).count();
    }

    /// Progress on stderr: a bar redrawn in place (a terminal), one line per world (a log), or nothing.
    /// The rate and ETA count only the worlds planned by this run, not the shards found already there.
    class Progress
    {
    public:
        enum class Mode
        {
            Bar,
            Lines,
            Silent
        };

        Progress(Mode mode, unsigned long long worlds, unsigned int iterationsPerWorld,
                 std::optional<unsigned long long> maxSamples)
          : mode_(mode), worlds_(worlds), iterationsPerWorld_(iterationsPerWorld), maxSamples_(maxSamples)
        {
        }
        /// Ends the bar's line, also when an error unwinds the run.
        ~Progress()
        {
            finish();
        }

        /// Samples found in shards already present: counted, but not part of this run's rate.
        void addPresentSamples(unsigned long long samples)
        {
            samplesPresent_ += samples;
        }

        void worldStarted()
        {
            worldStart_ = Clock::now();
            worldIterations_ = 0;
        }

        /// During a world: iterations done in it, samples in all (redrawn at most 4 times a second).
        void update(unsigned long long worldIterations, unsigned long long samples)
        {
            if (mode_ != Mode::Bar)
                return;
            worldIterations_ = worldIterations;
            samples_ = samples;
            if (Clock::now() - lastDraw_ >= std::chrono::milliseconds(250))
                draw();
        }

        /// A world is done (`planned`: by this run; else skipped or present already); `line` describes it.
        void worldDone(bool planned, unsigned long long samples, const std::string &line)
        {
            ++worldsDone_;
            if (planned)
            {
                ++worldsPlanned_;
                plannedSeconds_ += secondsSince(worldStart_);
            }
            samples_ = samples;
            worldIterations_ = 0;
            if (mode_ == Mode::Lines)
                std::cerr << line << "; " << status() << std::endl;
            else if (mode_ == Mode::Bar)
                draw();
        }

        /// Before anything else goes to stderr or stdout: ends the bar's line.
        void finish()
        {
            if (mode_ == Mode::Bar && drawn_)
                std::cerr << "\n" << std::flush;
            drawn_ = false;
        }

    private:
        /// Fraction of the current world done, by its iterations.
        double worldFraction() const
        {
            return std::min(1.0, static_cast<double>(worldIterations_) / iterationsPerWorld_);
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
            if (maxSamples_ && rate > 0)
            {
                const double bySamples =
                    std::max(0.0, static_cast<double>(*maxSamples_) - static_cast<double>(samples_)) / rate;
                eta = std::isnan(eta) ? bySamples : std::min(eta, bySamples);
            }
            std::ostringstream out;
            out << worldsDone_ << "/" << worlds_ << " worlds, " << samples_ << " samples, " << std::fixed
                << std::setprecision(1) << rate << " samples/s, ETA " << formatDuration(eta);
            return out.str();
        }

        void draw()
        {
            constexpr int kWidth = 24;
            const double done = (static_cast<double>(worldsDone_) + worldFraction()) / static_cast<double>(worlds_);
            const int filled = std::clamp(static_cast<int>(std::floor(done * kWidth)), 0, kWidth);
            // "\x1b[K" erases what a longer previous line left.
            std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << status()
                      << "\x1b[K" << std::flush;
            lastDraw_ = Clock::now();
            drawn_ = true;
        }

        Mode mode_;
        unsigned long long worlds_;
        unsigned int iterationsPerWorld_;
        std::optional<unsigned long long> maxSamples_;
        unsigned long long worldsDone_ = 0, worldsPlanned_ = 0, samples_ = 0, samplesPresent_ = 0;
        unsigned long long worldIterations_ = 0;
        double plannedSeconds_ = 0;
        Clock::time_point worldStart_ = Clock::now(), lastDraw_{};
        bool drawn_ = false;
    };

    // ---- Collection ----------------------------------------------------------------------------------------

    /// What the data files of this run record: the map geometry and the problem's maneuver range and scale.
    ompl_dirt::DatasetHeader datasetHeader(const CommandLine &line, const ompl_dirt::ProblemOptions &problem)
    {
        ompl_dirt::DatasetHeader header;
        header.maps = line.maps;
        header.stateFeatures = ompl_dirt::kStateFeatureCount;
        header.setSize = kSetSize;
        header.minSteps = problem.minControlSteps;
        header.maxSteps = problem.maxControlSteps;
        header.propagationStep = problem.propagationStep;
        header.maxAcceleration = problem.vehicle.maxTreadAcceleration;
        return header;
    }

    bool sameRecipe(const ompl_dirt::DatasetHeader &a, const ompl_dirt::DatasetHeader &b)
    {
        return a.maps == b.maps && a.stateFeatures == b.stateFeatures && a.setSize == b.setSize &&
               a.minSteps == b.minSteps && a.maxSteps == b.maxSteps && a.propagationStep == b.propagationStep &&
               a.maxAcceleration == b.maxAcceleration;
    }

    /// Turns a maneuver set given to a node into a TrainingSample and appends it. Buffers are allocated once.
    class SampleRecorder
    {
    public:
        SampleRecorder(const ompl_dirt::LocalMapExtractor &extractor, const ompl_dirt::DatasetHeader &header,
                       ompl_dirt::DatasetWriter &writer)
          : extractor_(extractor), header_(header), writer_(writer)
        {
            const std::size_t cells = static_cast<std::size_t>(header.maps.size) * header.maps.size;
            sample_.state.resize(header.stateFeatures);
            sample_.occupancy.resize(cells);
            sample_.heuristic.resize(cells);
            sample_.maneuvers.resize(static_cast<std::size_t>(header.setSize) * 3);
        }

        void record(const ob::State *state, const std::vector<ompl_dirt::Maneuver> &set)
        {
            if (set.size() != header_.setSize)
            {
                ++smallSets_;
                return;
            }
            const ompl_dirt::TreadedState s = ompl_dirt::TreadedStateSpace::read(state);
            extractor_.stateFeatures(s, sample_.state.data());
            extractor_.extract(s, sample_.occupancy.data(), sample_.heuristic.data());
            const double stepSpan = static_cast<double>(header_.maxSteps - header_.minSteps);
            for (std::size_t m = 0; m < set.size(); ++m)
            {
                const double *u = set[m].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                float *out = sample_.maneuvers.data() + 3 * m;
                out[0] = static_cast<float>(u[0] / header_.maxAcceleration);
                out[1] = static_cast<float>(u[1] / header_.maxAcceleration);
                out[2] = stepSpan > 0 ? static_cast<float>((set[m].steps - header_.minSteps) / stepSpan) : 0.0f;
            }
            writer_.append(sample_);
        }

        unsigned long long smallSets() const
        {
            return smallSets_;
        }

    private:
        const ompl_dirt::LocalMapExtractor &extractor_;
        const ompl_dirt::DatasetHeader &header_;
        ompl_dirt::DatasetWriter &writer_;
        ompl_dirt::TrainingSample sample_;
        unsigned long long smallSets_ = 0;
    };

    struct WorldResult
    {
        enum class Outcome
        {
            Collected,
            NoProblem,    ///< the world generator or the problem rejected the world
            Interrupted
        } outcome = Outcome::Collected;
        unsigned long long samples = 0, smallSets = 0;
        std::string reason;  ///< for NoProblem

        static WorldResult of(Outcome outcome, std::string reason = {})
        {
            WorldResult result;
            result.outcome = outcome;
            result.reason = std::move(reason);
            return result;
        }
    };

    /// Plans world k with DIRT-Curated and writes its shard to `path` (committed only if the world finishes).
    WorldResult collectWorld(const CommandLine &line, unsigned long long k, const std::string &path,
                             const ompl_dirt::DatasetHeader &header, Progress &progress,
                             unsigned long long samplesBefore)
    {
        ompl_dirt::World world;
        try
        {
            world = ompl_dirt::generateRandomWorld(line.seed, k);
        }
        catch (const std::exception &e)
        {
            return WorldResult::of(WorldResult::Outcome::NoProblem, e.what());
        }
        // Before anything that owns an RNG (goal region, planner, sampler) is built.
        ompl_dirt::reseedOmpl(static_cast<std::uint32_t>(line.seed * 100003ULL + k));
        std::unique_ptr<ompl_dirt::TreadedVehicleProblem> problem;
        try
        {
            problem = std::make_unique<ompl_dirt::TreadedVehicleProblem>(world);
        }
        catch (const std::exception &e)
        {
            return WorldResult::of(WorldResult::Outcome::NoProblem, e.what());
        }

        const std::shared_ptr<ompl_dirt::DIRT> dirt = ompl_dirt::makeDirt(*problem);
        ompl_dirt::CuratedSamplerOptions curation;
        curation.candidates = line.candidates;
        curation.exploratory = kSetSize - 1;
        dirt->setManeuverSamplerAllocator(ompl_dirt::curatedSamplerAllocator(*problem, curation));
        dirt->setName("DIRT-Curated");
        dirt->setBlossomNumber(kSetSize);
        dirt->setMaxIterations(line.iterations);

        const ompl_dirt::LocalMapExtractor extractor(world, line.maps, problem->options().vehicle.maxTreadSpeed);
        ompl_dirt::DatasetWriter writer(path, header);
        SampleRecorder recorder(extractor, header, writer);
        dirt->setManeuverSetObserver([&](const ob::State *state, const std::vector<ompl_dirt::Maneuver> &set) {
            recorder.record(state, set);
            progress.update(dirt->statistics().iterations, samplesBefore + writer.count());
        });
        problem->setup().setPlanner(dirt);
        problem->setup().solve(ob::PlannerTerminationCondition([] { return interrupted != 0; }));
        if (interrupted)
            return WorldResult::of(WorldResult::Outcome::Interrupted);  // the writer removes its partial file
        writer.commit();
        WorldResult result;
        result.samples = writer.count();
        result.smallSets = recorder.smallSets();
        return result;
    }

    struct Totals
    {
        unsigned long long collected = 0, present = 0, noProblem = 0;  ///< worlds
        unsigned long long samples = 0, presentSamples = 0, smallSets = 0;
        std::uintmax_t bytes = 0;  ///< of the range's shards
        std::optional<unsigned long long> stoppedAfter;  ///< world after which --max-samples stopped the run
    };

    int collect(const CommandLine &line)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::error_code error;
        if (fs::exists(line.out, error) && !fs::is_directory(line.out, error))
            throw UsageError("--out: '" + line.out + "' exists and is not a directory");
        fs::create_directories(line.out, error);
        if (error)
            throw UsageError("--out: cannot create directory '" + line.out + "': " + error.message());

        const ompl_dirt::ProblemOptions problemOptions;
        const ompl_dirt::DatasetHeader header = datasetHeader(line, problemOptions);
        const unsigned long long worlds = line.worldsEnd - line.worldsBegin;
        const Progress::Mode mode = line.quiet                      ? Progress::Mode::Silent
                                    : ::isatty(STDERR_FILENO) != 0 ? Progress::Mode::Bar
                                                                   : Progress::Mode::Lines;
        Progress progress(mode, worlds, line.iterations, line.maxSamples);
        std::signal(SIGINT, onInterrupt);
        std::signal(SIGTERM, onInterrupt);

        Totals totals;
        const Clock::time_point start = Clock::now();
        for (unsigned long long k = line.worldsBegin; k < line.worldsEnd; ++k)
        {
            const unsigned long long total = totals.samples + totals.presentSamples;
            if (line.maxSamples && total >= *line.maxSamples)
            {
                totals.stoppedAfter = k - 1;
                break;
            }
            const std::string name = shardName(line.seed, k);
            const std::string path = (fs::path(line.out) / name).string();
            const std::string label = "world " + std::to_string(k) + " (" + name + ")";
            if (fs::exists(path, error))
            {
                // Resuming: a shard under its final name is complete (DatasetWriter commits by renaming).
                ompl_dirt::DatasetHeader present;
                try
                {
                    present = ompl_dirt::readDatasetHeader(path);
                }
                catch (const ompl_dirt::DatasetError &e)
                {
                    throw UsageError(std::string(e.what()) + " (not written by this tool? move it away to resume)");
                }
                if (!sameRecipe(present, header))
                    throw UsageError(path + ": a shard made with other settings (" + describeMaps(present.maps) +
                                     ", steps " + std::to_string(present.minSteps) + "-" +
                                     std::to_string(present.maxSteps) + ") than this run's (" +
                                     describeMaps(header.maps) + "); use another --out");
                ++totals.present;
                totals.presentSamples += present.sampleCount;
                totals.bytes += fileBytes(path);
                progress.addPresentSamples(present.sampleCount);
                progress.worldDone(false, totals.samples + totals.presentSamples,
                                   label + ": present already, " + std::to_string(present.sampleCount) + " samples");
                continue;
            }
            progress.worldStarted();
            const Clock::time_point worldStart = Clock::now();
            WorldResult result;
            try
            {
                result = collectWorld(line, k, path, header, progress, total);
            }
            catch (const ompl_dirt::DatasetError &e)
            {
                // Writing failed (disk full, ...): a failure of the run, not of the command line.
                throw std::runtime_error(e.what());
            }
            if (result.outcome == WorldResult::Outcome::Interrupted)
            {
                progress.finish();
                std::cerr << kProgram << ": interrupted during world " << k << "; its partial shard was removed, the "
                          << totals.collected + totals.present << " complete shards stay in " << line.out
                          << " (run the same command again to resume)" << std::endl;
                return kExitInterrupted;
            }
            if (result.outcome == WorldResult::Outcome::NoProblem)
            {
                ++totals.noProblem;
                progress.worldDone(false, total, label + ": skipped, no valid problem: " + result.reason);
                continue;
            }
            ++totals.collected;
            totals.samples += result.samples;
            totals.smallSets += result.smallSets;
            totals.bytes += fileBytes(path);
            std::ostringstream text;
            text << label << ": " << result.samples << " samples, " << result.smallSets << " small sets skipped, "
                 << std::fixed << std::setprecision(1) << secondsSince(worldStart) << " s";
            progress.worldDone(true, totals.samples + totals.presentSamples, text.str());
        }
        progress.finish();

        const double seconds = secondsSince(start);
        std::cout << std::fixed << std::setprecision(1);
        std::cout << "worlds:       " << line.worldsBegin << ":" << line.worldsEnd << " seed " << line.seed << ": "
                  << totals.collected << " collected, " << totals.present << " present already, " << totals.noProblem
                  << " skipped (no valid problem)\n"
                  << "samples:      " << totals.samples << " collected, " << totals.presentSamples
                  << " in shards present already; " << totals.smallSets << " sets smaller than " << kSetSize
                  << " skipped\n"
                  << "settings:     " << line.iterations << " DIRT iterations per world, M = " << line.candidates
                  << " candidates, maps " << describeMaps(line.maps) << "\n"
                  << "time:         " << seconds << " s, "
                  << (seconds > 0 ? static_cast<double>(totals.samples) / seconds : 0.0) << " samples/s\n"
                  << "data:         " << line.out << " (" << totals.collected + totals.present << " shards, "
                  << formatMegabytes(totals.bytes) << ")\n";
        if (totals.stoppedAfter)
            std::cout << "stopped:      --max-samples " << *line.maxSamples << " reached after world "
                      << *totals.stoppedAfter << "\n";
        std::cout.flush();
        return kExitOk;
    }

    // ---- Merge ---------------------------------------------------------------------------------------------

    /// The data files named by `inputs`: files as given, directories as their *.ods files in name order.
    /// `output` itself is never taken from a directory.
    std::vector<std::string> expandInputs(const std::vector<std::string> &inputs, const std::string &output)
    {
        std::vector<std::string> files;
        std::error_code error;
        for (const std::string &input : inputs)
        {
            if (!fs::is_directory(input, error))
            {
                files.push_back(input);  // missing or unreadable files are reported by the reader
                continue;
            }
            std::vector<std::string> found;
            for (const fs::directory_entry &entry : fs::directory_iterator(input, error))
            {
                std::error_code ignored;  // equivalent() fails when `output` does not exist yet: not the same
                if (entry.path().extension() == ".ods" && entry.is_regular_file(ignored) &&
                    !fs::equivalent(entry.path(), output, ignored))
                    found.push_back(entry.path().string());
            }
            if (error)
                throw UsageError(input + ": cannot list the directory: " + error.message());
            if (found.empty())
                throw UsageError(input + ": a directory without .ods data files");
            std::sort(found.begin(), found.end());
            files.insert(files.end(), found.begin(), found.end());
        }
        return files;
    }

    int merge(const CommandLine &line)
    {
        cli::requireParentDirectory("merge", line.merge);
        std::error_code error;
        if (fs::is_directory(line.merge, error))
            throw UsageError("--merge: '" + line.merge + "' is a directory");
        const std::vector<std::string> files = expandInputs(line.inputs, line.merge);
        const Clock::time_point start = Clock::now();
        const std::uint64_t samples = ompl_dirt::mergeDatasets(files, line.merge);
        std::cout << std::fixed << std::setprecision(1) << "merged:       " << files.size() << " files, " << samples
                  << " samples into " << line.merge << " (" << formatMegabytes(fileBytes(line.merge))
                  << ", " << secondsSince(start) << " s)\n";
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    // A data file that cannot be read is the user's to fix, like a bad flag; so is an unwritable output.
    return cli::runReportingErrors<ompl_dirt::DatasetError>(kProgram, kExitFailure, [&] {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return kExitOk;
        }
        return line.merge.empty() ? collect(line) : merge(line);
    });
}
