// Fuzz target `dataset`: the data-file readers (readDatasetHeader, readDatasets, mergeDatasets), which read files, so
// each input is written to a scratch file first. The contract: a file is rejected with a DatasetError, or all three
// accept it, agree on its header and count, and a merged copy reads back as the same samples.

#include "ompl_dirt/learning/Dataset.h"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

namespace
{
    namespace fs = std::filesystem;

    /// The scratch files of this process ($TMPDIR or /tmp, named after the pid), removed at exit.
    class ScratchFiles
    {
    public:
        ScratchFiles()
        {
            const fs::path directory = fs::temp_directory_path();
            const std::string stem = "ompl_dirt_fuzz_dataset_" + std::to_string(::getpid());
            input_ = (directory / (stem + ".ods")).string();
            merged_ = (directory / (stem + "_merged.ods")).string();
        }
        ~ScratchFiles()
        {
            std::error_code ignored;
            for (const std::string &path : {input_, merged_, merged_ + ".partial"})
                fs::remove(path, ignored);
        }
        const std::string &input() const
        {
            return input_;
        }
        const std::string &merged() const
        {
            return merged_;
        }

    private:
        std::string input_, merged_;
    };

    [[noreturn]] void finding(const std::string &what)
    {
        std::cerr << what << "\n";
        std::abort();
    }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const ScratchFiles scratch;
    {
        std::ofstream out(scratch.input(), std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
        if (!out.flush())
            finding("cannot write the scratch file " + scratch.input());
    }

    ompl_dirt::Dataset read;
    try
    {
        const ompl_dirt::DatasetHeader header = ompl_dirt::readDatasetHeader(scratch.input());
        read = ompl_dirt::readDatasets({scratch.input()});
        if (!ompl_dirt::datasetHeaderDifference(header, read.header).empty() ||
            header.sampleCount != read.header.sampleCount)
            finding("readDatasetHeader and readDatasets disagree");
    }
    catch (const ompl_dirt::DatasetError &)
    {
        return 0;
    }

    // An accepted file merges without error into a file that reads back as the same samples.
    if (ompl_dirt::mergeDatasets({scratch.input()}, scratch.merged()) != read.header.sampleCount)
        finding("mergeDatasets wrote another number of samples than readDatasets read");
    const ompl_dirt::Dataset merged = ompl_dirt::readDatasets({scratch.merged()});
    if (merged.states != read.states || merged.occupancy != read.occupancy || merged.heuristic != read.heuristic ||
        merged.maneuvers != read.maneuvers)
        finding("the merged copy holds other samples");
    return 0;
}
