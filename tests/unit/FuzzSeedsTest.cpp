// The fuzzers' binary seeds (tests/fuzz/corpus/model/, tests/fuzz/corpus/dataset/) are what the library writes for a
// tiny network and a tiny data set, so that the fuzzers start from valid files of the current format. After a format
// change, OMPL_DIRT_UPDATE_FUZZ_SEEDS=1 makes this test write them anew. The map target's seeds
// (tests/fuzz/corpus/map/) are written by hand; this test checks that the reader accepts them.

#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/world/OccupancyMap.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

using namespace ompl_dirt;

namespace
{
    const std::string kCorpus = std::string(OMPL_DIRT_SOURCE_DIR) + "/tests/fuzz/corpus/";

    std::string readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    }

    /// Expects the seed file `seed` to hold `bytes`; writes it instead when asked to.
    void expectSeed(const std::string &seed, const std::string &bytes)
    {
        if (std::getenv("OMPL_DIRT_UPDATE_FUZZ_SEEDS") != nullptr)
        {
            std::ofstream(seed, std::ios::binary | std::ios::trunc) << bytes;
            return;
        }
        EXPECT_EQ(readBytes(seed), bytes) << seed << " is not what the library writes now "
                                          << "(OMPL_DIRT_UPDATE_FUZZ_SEEDS=1 rewrites it)";
    }

    /// A network of a few hundred bytes: small enough for libFuzzer to mutate quickly.
    ModelConfig tinyConfig(NetworkArchitecture architecture)
    {
        ModelConfig config;
        config.architecture = architecture;
        config.maps.size = 3;
        config.setSize = 2;
        config.stateEncoderWidth = 2;
        config.mapEncoderWidth = 2;
        config.headHidden = 2;
        config.convChannels1 = 1;
        config.convChannels2 = 1;
        return config;
    }
}  // namespace

TEST(FuzzSeeds, TinyModelsAreWhatTheLibraryWrites)
{
    expectSeed(kCorpus + "model/tiny_fc.model", serializeModel(randomModel(tinyConfig(NetworkArchitecture::FC), 1)));
    expectSeed(kCorpus + "model/tiny_conv.model",
               serializeModel(randomModel(tinyConfig(NetworkArchitecture::Conv), 2)));
}

TEST(FuzzSeeds, TinyDataFileIsWhatTheLibraryWrites)
{
    DatasetHeader header;
    header.maps.size = 2;
    header.setSize = 2;
    TrainingSample sample;
    sample.state = {0.5f, -0.25f, 1.0f, 0.0f, 2.0f};
    sample.occupancy = {0, 1, 0, 0};
    sample.heuristic = {1.5f, 2.0f, 1.0f, 0.5f};
    sample.maneuvers = {0.5f, -0.5f, 0.25f, 1.0f, 1.0f, 0.0f};
    const std::string path = testing::TempDir() + "ompl_dirt_fuzz_seed_" + std::to_string(::getpid()) + ".ods";
    DatasetWriter writer(path, header);
    writer.append(sample);
    sample.maneuvers = {-1.0f, 0.0f, 1.0f, 0.0f, 0.5f, 0.5f};
    writer.append(sample);
    writer.commit();
    const std::string bytes = readBytes(path);
    std::filesystem::remove(path);
    expectSeed(kCorpus + "dataset/tiny.ods", bytes);
}

TEST(FuzzSeeds, MapSeedsAreMapsTheReaderAccepts)
{
    // Each seed of the map target is YAML, a NUL byte and an image: a fuzzer starting from rejected inputs would
    // spend its runs on the first error message.
    std::size_t seeds = 0;
    for (const auto &entry : std::filesystem::directory_iterator(kCorpus + "map"))
    {
        const std::string bytes = readBytes(entry.path().string());
        const std::size_t separator = bytes.find('\0');
        ASSERT_NE(separator, std::string::npos) << entry.path();
        EXPECT_NO_THROW(parseOccupancyMap(bytes.substr(0, separator), bytes.substr(separator + 1),
                                          entry.path().string()))
            << entry.path();
        ++seeds;
    }
    EXPECT_GE(seeds, 4u);
}
