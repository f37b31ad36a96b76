#pragma once

// Training data for the learned maneuver samplers (docs/learning.md, "Collecting data"): DIRT with the curated
// sampler on seeded random training worlds, every full maneuver set the curator gives a node recorded with the
// state features and local maps there, one data file (shard) per world. A data-aggregation (DAgger) round plans
// with a learned sampler instead and records the curator's set for every state that sampler was asked about.
// A layer above learning/ and planner/: it plans, so it may include both; nothing below includes it.

#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/LearnedManeuverSampler.h"

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

namespace ompl_dirt
{
    /// Maneuvers per recorded set: the paper's sets, the exploit pick and 4 dispersion picks.
    constexpr unsigned int kCollectedSetSize = 5;

    /// The learner of a data-aggregation (DAgger) round: DIRT plans with this learned sampler, so the tree goes
    /// where the learned planner goes, and the curator only labels: at every node DIRT asks the learner for a set,
    /// the curator computes its own set for that state (M candidates) and that set is what is recorded.
    struct CollectionLearner
    {
        std::string modelPath;                ///< a model file; its maps may differ from the recorded ones
        LearnedMode mode = LearnedMode::All;  ///< how much of each set the network gives
    };

    /// What to collect. Every field has its unit and default.
    struct CollectionOptions
    {
        std::string directory;                         ///< DIR of the shards; must exist
        unsigned long long worldsBegin = 0;            ///< first world index
        unsigned long long worldsEnd = 0;              ///< one past the last world index
        std::uint32_t seed = 1;                        ///< S: world k is generateRandomWorld(S, k)
        unsigned int iterations = 3000;                ///< DIRT iterations per world
        unsigned int candidates = 1000;                ///< M: random maneuvers the curator propagates per set
        LocalMapParameters maps;                       ///< size, resolution, frame of the recorded local maps
        std::optional<unsigned long long> maxSamples;  ///< stop after the world in which the range's samples reach it
        ProblemOptions problem;                        ///< the planning problem of every world
        std::optional<CollectionLearner> learner;      ///< set: a DAgger round; unset: DIRT-Curated plans
    };

    /// The fate of one world of the range.
    struct WorldReport
    {
        enum class Outcome
        {
            Collected,  ///< planned now, its shard written
            Present,    ///< its shard was there already (a resumed run)
            NoProblem   ///< the world generator or the problem rejected the world: no shard
        };
        unsigned long long world = 0;
        std::string shard;  ///< file name of its shard, "shard_S_k.ods"
        Outcome outcome = Outcome::Collected;
        unsigned long long samples = 0;    ///< in its shard
        unsigned long long smallSets = 0;  ///< sets skipped for their size (Collected)
        double seconds = 0;                ///< planning and writing time (Collected)
        std::string reason;                ///< why there was no problem (NoProblem)
    };

    /// The whole run so far.
    struct CollectionTotals
    {
        unsigned long long collected = 0, present = 0, noProblem = 0;  ///< worlds
        unsigned long long samples = 0;                                ///< recorded by this run
        unsigned long long presentSamples = 0;                         ///< in the shards found present
        unsigned long long smallSets = 0;                              ///< sets skipped for their size
        std::uintmax_t bytes = 0;                                      ///< of the range's shards
        std::optional<unsigned long long> stoppedAfter;   ///< the world after which maxSamples stopped the run
        std::optional<unsigned long long> interruptedIn;  ///< the world abandoned when `stop` said so
    };

    /// What a caller sees of a run while it goes; every callback may be empty.
    struct CollectionObserver
    {
        /// A world's planning starts.
        std::function<void(unsigned long long world)> worldStarted;
        /// During planning, after each recorded set: DIRT iterations done in the world, samples in all
        /// (this run's and the present shards').
        std::function<void(unsigned long long iterations, unsigned long long samples)> planning;
        /// A world is done, skipped or found present.
        std::function<void(const WorldReport &, const CollectionTotals &)> worldDone;
    };

    /// File name of the shard of world k under seed S: "shard_S_k.ods".
    std::string shardName(std::uint32_t seed, unsigned long long world);

    /// What the data files of `options` record: the map geometry, kCollectedSetSize, and the problem's
    /// maneuver range and scale.
    DatasetHeader collectionHeader(const CollectionOptions &options);

    /// Collects the worlds of `options` in order. A world whose shard exists is counted as present (a shard
    /// under its final name is complete: DatasetWriter commits by renaming). OMPL is reseeded to
    /// (S * 100003 + k) mod 2^32 before world k is planned, so a shard is the same bytes on every run.
    /// `stop` (may be empty) is polled while planning: when it returns true the current world is abandoned, its
    /// partial file removed, and the totals say interruptedIn.
    /// With a learner, its model is loaded and checked against the problem before the first world.
    /// Throws DatasetError for a present shard that cannot be read or was made with other settings,
    /// ModelFileError for a learner model that cannot be read or does not fit the problem, and
    /// std::runtime_error when writing a shard fails.
    CollectionTotals collectData(const CollectionOptions &options, const CollectionObserver &observer = {},
                                 const std::function<bool()> &stop = {});
}  // namespace ompl_dirt
