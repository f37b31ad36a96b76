#include "ompl_dirt/collection/DataCollection.h"

#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/learning/SampleRecorder.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <stdexcept>

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /// 0 for a file that cannot be measured (the figure is for the summary only).
        std::uintmax_t fileBytes(const std::string &path)
        {
            std::error_code error;
            const std::uintmax_t bytes = fs::file_size(path, error);
            return error ? 0 : bytes;
        }

        /// The header of a shard found present, which must be this run's but for the count.
        DatasetHeader presentShardHeader(const std::string &path, const DatasetHeader &header)
        {
            DatasetHeader present;
            try
            {
                present = readDatasetHeader(path);
            }
            catch (const DatasetError &e)
            {
                throw DatasetError(std::string(e.what()) + " (not written by this tool? move it away to resume)");
            }
            if (!datasetHeaderDifference(present, header).empty())
                throw DatasetError(path + ": a shard made with other settings (" + describeLocalMaps(present.maps) +
                                   ", steps " + std::to_string(present.minSteps) + "-" +
                                   std::to_string(present.maxSteps) + ") than this run's (" +
                                   describeLocalMaps(header.maps) + "); use another --out");
            return present;
        }

        enum class Planned
        {
            Done,
            NoProblem,
            Interrupted
        };

        /// The curated sets a node's maneuvers are recorded from: `set` for DIRT-Curated; in a DAgger round the
        /// curator's own set for the node's state, asked for here (the learner's set only drives the planner).
        class SetLabeller
        {
        public:
            SetLabeller(const TreadedVehicleProblem &problem, const CuratedSamplerOptions &curation, bool relabel)
              : si_(problem.spaceInformation().get())
            {
                if (!relabel)
                    return;
                curator_ = curatedSamplerAllocator(problem, curation)(si_);
                for (unsigned int i = 0; i < kCollectedSetSize; ++i)
                    slots_.push_back({si_->allocControl(), 0});
            }
            ~SetLabeller()
            {
                for (Maneuver &slot : slots_)
                    si_->freeControl(slot.control);
            }
            SetLabeller(const SetLabeller &) = delete;
            SetLabeller &operator=(const SetLabeller &) = delete;

            /// The curated set for `state` as tread accelerations and steps, given the set DIRT got there.
            const std::vector<TreadManeuver> &label(const ob::State *state, const std::vector<Maneuver> &given)
            {
                const Maneuver *members = given.data();
                std::size_t count = given.size();
                if (curator_)
                {
                    count = curator_->sampleManeuverSet(state, slots_);
                    members = slots_.data();
                }
                set_.clear();
                for (std::size_t i = 0; i < count; ++i)
                {
                    const double *u = members[i].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                    set_.push_back({u[0], u[1], members[i].steps});
                }
                return set_;
            }

        private:
            const oc::SpaceInformation *si_;
            ManeuverSamplerPtr curator_;  ///< null for DIRT-Curated
            std::vector<Maneuver> slots_;  ///< kCollectedSetSize preallocated controls for the curator's sets
            std::vector<TreadManeuver> set_;
        };

        /// Plans world `report.world` with DIRT-Curated, or with DIRT and the learner when `learner` is set, and
        /// writes its shard to `path` (committed only if the world finishes); fills the report's samples, small
        /// sets and reason.
        Planned planWorld(const CollectionOptions &options, const DatasetHeader &header,
                          const std::shared_ptr<const ManeuverNetworkModel> &learner, const std::string &path,
                          unsigned long long samplesBefore, const CollectionObserver &observer,
                          const std::function<bool()> &stop, WorldReport &report)
        {
            const unsigned long long k = report.world;
            World world;
            std::unique_ptr<TreadedVehicleProblem> problem;
            try
            {
                world = generateRandomWorld(options.seed, k);
                // Before anything that owns an RNG (goal region, planner, sampler) is built.
                reseedOmpl(static_cast<std::uint32_t>(options.seed * 100003ULL + k));
                problem = std::make_unique<TreadedVehicleProblem>(world, options.problem);
            }
            catch (const std::exception &e)
            {
                report.reason = e.what();
                return Planned::NoProblem;
            }

            const std::shared_ptr<DIRT> dirt = makeDirt(*problem);
            CuratedSamplerOptions curation;
            curation.candidates = options.candidates;
            curation.exploratory = kCollectedSetSize - 1;
            if (learner)
            {
                try
                {
                    dirt->setManeuverSamplerAllocator(
                        learnedSamplerAllocator(*problem, learner, options.learner->mode));
                }
                catch (const ompl::Exception &e)
                {
                    throw ModelFileError(options.learner->modelPath + ": " + e.what());
                }
                dirt->setName("DIRT-" + learnedSamplerLabel(learner->config.architecture, options.learner->mode));
            }
            else
            {
                dirt->setManeuverSamplerAllocator(curatedSamplerAllocator(*problem, curation));
                dirt->setName("DIRT-Curated");
            }
            dirt->setBlossomNumber(kCollectedSetSize);
            dirt->setMaxIterations(options.iterations);

            const LocalMapExtractor extractor(world, options.maps, maxPlanarSpeed(options.problem.vehicle));
            DatasetWriter writer(path, header);
            SampleRecorder recorder(extractor, header, writer);
            SetLabeller labeller(*problem, curation, learner != nullptr);
            dirt->setManeuverSetObserver([&](const ob::State *state, const std::vector<Maneuver> &maneuvers) {
                recorder.record(TreadedStateSpace::read(state), labeller.label(state, maneuvers));
                if (observer.planning)
                    observer.planning(dirt->statistics().iterations, samplesBefore + writer.count());
            });
            problem->setup().setPlanner(dirt);
            problem->setup().solve(ob::PlannerTerminationCondition([&stop] { return stop && stop(); }));
            if (stop && stop())
                return Planned::Interrupted;  // the writer removes its partial file
            writer.commit();
            report.samples = writer.count();
            report.smallSets = recorder.smallSets();
            return Planned::Done;
        }
    }  // namespace

    std::string shardName(std::uint32_t seed, unsigned long long world)
    {
        return "shard_" + std::to_string(seed) + "_" + std::to_string(world) + ".ods";
    }

    DatasetHeader collectionHeader(const CollectionOptions &options)
    {
        DatasetHeader header;
        header.maps = options.maps;
        header.stateFeatures = kStateFeatureCount;
        header.setSize = kCollectedSetSize;
        header.minSteps = options.problem.minControlSteps;
        header.maxSteps = options.problem.maxControlSteps;
        header.propagationStep = options.problem.propagationStep;
        header.maxAcceleration = options.problem.vehicle.maxTreadAcceleration;
        return header;
    }

    CollectionTotals collectData(const CollectionOptions &options, const CollectionObserver &observer,
                                 const std::function<bool()> &stop)
    {
        const DatasetHeader header = collectionHeader(options);
        std::shared_ptr<const ManeuverNetworkModel> learner;
        if (options.learner)
            learner = std::make_shared<const ManeuverNetworkModel>(loadModelFile(options.learner->modelPath));
        CollectionTotals totals;
        for (unsigned long long k = options.worldsBegin; k < options.worldsEnd; ++k)
        {
            const unsigned long long samplesSoFar = totals.samples + totals.presentSamples;
            if (options.maxSamples && samplesSoFar >= *options.maxSamples)
            {
                totals.stoppedAfter = k - 1;
                break;
            }
            WorldReport report;
            report.world = k;
            report.shard = shardName(options.seed, k);
            const std::string path = (fs::path(options.directory) / report.shard).string();
            std::error_code error;
            if (fs::exists(path, error))
            {
                report.outcome = WorldReport::Outcome::Present;
                report.samples = presentShardHeader(path, header).sampleCount;
                ++totals.present;
                totals.presentSamples += report.samples;
                totals.bytes += fileBytes(path);
                if (observer.worldDone)
                    observer.worldDone(report, totals);
                continue;
            }
            if (observer.worldStarted)
                observer.worldStarted(k);
            const Clock::time_point start = Clock::now();
            Planned planned;
            try
            {
                planned = planWorld(options, header, learner, path, samplesSoFar, observer, stop, report);
            }
            catch (const DatasetError &e)
            {
                // Writing failed (disk full, ...): a failure of the run, not of its input.
                throw std::runtime_error(e.what());
            }
            if (planned == Planned::Interrupted)
            {
                totals.interruptedIn = k;
                return totals;
            }
            if (planned == Planned::NoProblem)
            {
                report.outcome = WorldReport::Outcome::NoProblem;
                ++totals.noProblem;
            }
            else
            {
                report.seconds = std::chrono::duration<double>(Clock::now() - start).count();
                ++totals.collected;
                totals.samples += report.samples;
                totals.smallSets += report.smallSets;
                totals.bytes += fileBytes(path);
            }
            if (observer.worldDone)
                observer.worldDone(report, totals);
        }
        return totals;
    }
}  // namespace ompl_dirt
