#include "ompl_dirt/learning/SampleRecorder.h"

#include <algorithm>
#include <stdexcept>

namespace ompl_dirt
{
    SampleRecorder::SampleRecorder(const LocalMapExtractor &extractor, const DatasetHeader &header,
                                   DatasetWriter &writer)
        : extractor_(extractor), header_(header), writer_(writer)
    {
        if (extractor.parameters() != header.maps)
            throw std::invalid_argument("SampleRecorder: the extractor's local maps are not the data file's");
        if (header.stateFeatures != kStateFeatureCount)
            throw std::invalid_argument("SampleRecorder: the data file's state feature count is not the extractor's");
        const std::size_t cells = static_cast<std::size_t>(header.maps.size) * header.maps.size;
        sample_.state.resize(header.stateFeatures);
        sample_.occupancy.resize(cells);
        sample_.heuristic.resize(cells);
        sample_.maneuvers.resize(static_cast<std::size_t>(header.setSize) * 3);
    }

    void SampleRecorder::record(const TreadedState &state, const std::vector<TreadManeuver> &set)
    {
        if (set.size() != header_.setSize)
        {
            ++smallSets_;
            return;
        }
        extractor_.stateFeatures(state, sample_.state.data());
        extractor_.extract(state, sample_.occupancy.data(), sample_.heuristic.data());
        const ManeuverScale scale{header_.maxAcceleration, header_.minSteps, header_.maxSteps};
        for (std::size_t m = 0; m < set.size(); ++m)
        {
            const std::array<float, 3> target = encodeTrainingTarget(set[m], scale);
            std::copy(target.begin(), target.end(), sample_.maneuvers.begin() + static_cast<std::ptrdiff_t>(3 * m));
        }
        writer_.append(sample_);
    }
}  // namespace ompl_dirt
