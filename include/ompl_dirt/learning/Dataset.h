#pragma once

#include "ompl_dirt/learning/LocalMaps.h"

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// One training example: what the curator chose from a state (docs/learning.md).
    struct TrainingSample
    {
        std::vector<float> state;      ///< kStateFeatureCount state features (LocalMapExtractor::stateFeatures)
        std::vector<float> occupancy;  ///< N*N, row-major
        std::vector<float> heuristic;  ///< N*N, row-major
        /// setSize maneuvers, exploit first, each (a_left / a_max, a_right / a_max, duration fraction) with the
        /// duration fraction (steps - min_steps) / (max_steps - min_steps) in [0, 1].
        std::vector<float> maneuvers;
    };

    /// What every data file records about how its samples were made; readers check it.
    struct DatasetHeader
    {
        /// The format written. Version 1 files (no window offset, heuristic feature cap 20 s) are read too, with
        /// those values; formatVersion then says 1.
        static constexpr std::uint32_t kFormatVersion = 2;
        std::uint32_t formatVersion = kFormatVersion;
        LocalMapParameters maps;
        std::uint32_t stateFeatures = kStateFeatureCount;
        std::uint32_t setSize = 5;        ///< maneuvers per sample (N + 1)
        std::uint32_t minSteps = 1, maxSteps = 50;
        double propagationStep = 0.1;     ///< s
        double maxAcceleration = 0.2;     ///< m/s^2, the control scale
        std::uint64_t sampleCount = 0;
    };

    /// The first field other than the format version and the sample count in which `a` and `b` differ, described
    /// ("map size 16 vs 32"), or an empty string when data files with these headers can be read together.
    std::string datasetHeaderDifference(const DatasetHeader &a, const DatasetHeader &b);

    /// A data file that cannot be used: what() is one line "<path>: <problem>".
    class DatasetError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Samples in flat arrays, sample k at offset k * width of each array. Movable, copyable.
    struct Dataset
    {
        DatasetHeader header;       ///< sampleCount = number of samples held
        std::vector<float> states;     ///< sampleCount x stateFeatures
        std::vector<float> occupancy;  ///< sampleCount x N*N
        std::vector<float> heuristic;  ///< sampleCount x N*N
        std::vector<float> maneuvers;  ///< sampleCount x setSize*3
    };

    /// Streams samples into `path` (docs/learning.md). Samples go to "<path>.partial"; commit() writes the final
    /// count and renames it to `path`, so an interrupted run never leaves a truncated file under the final
    /// name. Destroying an uncommitted writer removes the partial file. Move-only.
    class DatasetWriter
    {
    public:
        DatasetWriter(const std::string &path, const DatasetHeader &header);
        ~DatasetWriter();
        DatasetWriter(DatasetWriter &&) noexcept;
        DatasetWriter &operator=(DatasetWriter &&) noexcept;
        DatasetWriter(const DatasetWriter &) = delete;
        DatasetWriter &operator=(const DatasetWriter &) = delete;

        /// Throws DatasetError if the sample's sizes do not match the header.
        void append(const TrainingSample &sample);
        std::uint64_t count() const;
        void commit();

    private:
        struct Impl;
        std::unique_ptr<Impl> impl_;
    };

    /// Reads and concatenates data files; all must agree on every header field but the count.
    /// Throws DatasetError naming the file for a missing, truncated, foreign or mismatching file.
    Dataset readDatasets(const std::vector<std::string> &paths);
    /// Only the header (cheap), for tools.
    DatasetHeader readDatasetHeader(const std::string &path);

    /// Streams the samples of `inputs` (which must agree as for readDatasets) in order into one new file
    /// `output` through a DatasetWriter, holding one sample in memory at a time. Returns the samples written.
    /// Throws DatasetError; `output` is then left as it was.
    std::uint64_t mergeDatasets(const std::vector<std::string> &inputs, const std::string &output);

    /// The data files named by `inputs`: files as given (a missing one is left for the reader to report),
    /// directories as their *.ods files in name order. `output`, a file about to be written, is never taken from a
    /// directory. Throws DatasetError for a directory that cannot be listed or holds no .ods file.
    std::vector<std::string> dataFilesIn(const std::vector<std::string> &inputs, const std::string &output);
}  // namespace ompl_dirt
