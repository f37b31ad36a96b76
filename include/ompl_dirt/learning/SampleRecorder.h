#pragma once

#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/learning/TrainingTargets.h"

#include <vector>

namespace ompl_dirt
{
    /// Turns the maneuver sets the curator gives nodes into training samples (docs/learning.md): the state
    /// features and local maps at the node and the set's target triples, appended to a data file. Sets of another
    /// size than the header's are counted and skipped. The sample buffers are allocated once, at construction.
    /// Holds references: the extractor, header and writer must outlive it. Not copyable.
    class SampleRecorder
    {
    public:
        /// `extractor`'s map parameters must be header.maps and header.stateFeatures kStateFeatureCount (throws
        /// std::invalid_argument otherwise).
        SampleRecorder(const LocalMapExtractor &extractor, const DatasetHeader &header, DatasetWriter &writer);
        SampleRecorder(const SampleRecorder &) = delete;
        SampleRecorder &operator=(const SampleRecorder &) = delete;

        /// Records `set`, given to a node at `state`, or counts it in smallSets() when it does not have
        /// header.setSize maneuvers. Throws DatasetError when the writer fails.
        void record(const TreadedState &state, const std::vector<TreadManeuver> &set);

        /// Sets skipped so far for their size.
        unsigned long long smallSets() const
        {
            return smallSets_;
        }

    private:
        const LocalMapExtractor &extractor_;
        const DatasetHeader &header_;
        DatasetWriter &writer_;
        TrainingSample sample_;
        unsigned long long smallSets_ = 0;
    };
}  // namespace ompl_dirt
