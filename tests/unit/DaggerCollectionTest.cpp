// A data-aggregation (DAgger) round of collectData: DIRT plans with a learned sampler, and what is recorded at each
// state is the curator's set for it, not the learner's.
#include "ompl_dirt/collection/DataCollection.h"
#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/ManeuverNetwork.h"
#include "ompl_dirt/learning/ModelFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>

namespace fs = std::filesystem;
using namespace ompl_dirt;

namespace
{
    const std::string kShippedFc = std::string(OMPL_DIRT_SOURCE_DIR) + "/models/fc.model";

    /// A fresh directory under the test's temporary directory.
    std::string freshDirectory(const std::string &name)
    {
        const fs::path dir = fs::temp_directory_path() / ("ompl_dirt_dagger_test_" + name);
        fs::remove_all(dir);
        fs::create_directories(dir);
        return dir.string();
    }

    /// One world (seed 4, index 0), small budgets, the shipped FC model's local maps.
    CollectionOptions smallRound(const std::string &directory, bool withLearner)
    {
        CollectionOptions options;
        options.directory = directory;
        options.worldsBegin = 0;
        options.worldsEnd = 1;
        options.seed = 4;
        options.iterations = 300;
        options.candidates = 100;
        options.maps = loadModelFile(kShippedFc).config.maps;
        if (withLearner)
            options.learner = CollectionLearner{kShippedFc, LearnedMode::All};
        return options;
    }

    std::string readBytes(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }

    /// Mean |network prediction - recorded target| over every recorded value.
    double meanGapToNetwork(const Dataset &data, const std::shared_ptr<const ManeuverNetworkModel> &model)
    {
        ManeuverNetwork network(model);
        const std::size_t cells = std::size_t(data.header.maps.size) * data.header.maps.size;
        const std::size_t width = std::size_t(data.header.setSize) * 3;
        std::vector<float> predicted(width);
        double gap = 0;
        for (std::size_t k = 0; k < data.header.sampleCount; ++k)
        {
            network.forward(&data.states[k * data.header.stateFeatures], &data.occupancy[k * cells],
                            &data.heuristic[k * cells], predicted.data(), data.header.setSize);
            for (std::size_t i = 0; i < width; ++i)
                gap += std::fabs(predicted[i] - data.maneuvers[k * width + i]);
        }
        return gap / double(data.header.sampleCount * width);
    }
}  // namespace

TEST(DaggerCollection, RecordsTheCuratorsSetsAtTheLearnersStates)
{
    const auto model = std::make_shared<const ManeuverNetworkModel>(loadModelFile(kShippedFc));
    const std::string learnerDir = freshDirectory("learner");
    const CollectionTotals totals = collectData(smallRound(learnerDir, true));
    ASSERT_EQ(totals.collected, 1u);
    ASSERT_GT(totals.samples, 20u);
    const Dataset dagger = readDatasets({learnerDir + "/" + shardName(4, 0)});

    // Had the learner's own sets been recorded, the network would reproduce every target up to the rounding of
    // the duration to whole steps (at most 1 / 98 of a fraction) and float error. The curator's sets are other
    // maneuvers: the network imitates them with a loss of about 0.4.
    const double gap = meanGapToNetwork(dagger, model);
    EXPECT_GT(gap, 0.05);

    // The learner plans: the states differ from DIRT-Curated's on the same world with the same seed.
    const std::string curatedDir = freshDirectory("curated");
    collectData(smallRound(curatedDir, false));
    const Dataset curated = readDatasets({curatedDir + "/" + shardName(4, 0)});
    EXPECT_NE(dagger.states, curated.states);
    // Both are curated labels, so the network is as far from the one as from the other (within a factor of 2).
    const double curatedGap = meanGapToNetwork(curated, model);
    EXPECT_GT(gap, 0.5 * curatedGap);
    EXPECT_LT(gap, 2.0 * curatedGap);

    // Seeded: the same round again gives the same bytes.
    const std::string againDir = freshDirectory("again");
    collectData(smallRound(againDir, true));
    EXPECT_EQ(readBytes(againDir + "/" + shardName(4, 0)), readBytes(learnerDir + "/" + shardName(4, 0)));
}

TEST(DaggerCollection, LearnerWithOtherMapsThanTheRecordedOnes)
{
    // The learner's maps are the shipped model's (24 cells centred 1.5 m ahead); the round records 12-cell maps
    // centred 0.5 m ahead.
    const std::string dir = freshDirectory("other_maps");
    CollectionOptions options = smallRound(dir, true);
    options.maps.size = 12;
    options.maps.forwardOffset = 0.5;
    options.learner->mode = LearnedMode::Exploit;
    ASSERT_EQ(collectData(options).collected, 1u);
    const DatasetHeader header = readDatasetHeader(dir + "/" + shardName(4, 0));
    EXPECT_EQ(header.maps.size, 12u);
    EXPECT_DOUBLE_EQ(header.maps.forwardOffset, 0.5);
    EXPECT_GT(header.sampleCount, 0u);
}

TEST(DaggerCollection, UnusableLearnerModelsAreRefusedBeforeAnyShard)
{
    const std::string dir = freshDirectory("bad_model");
    CollectionOptions options = smallRound(dir, true);
    options.learner->modelPath = dir + "/missing.model";
    EXPECT_THROW(collectData(options), ModelFileError);

    // A model for another step range does not fit the problem: refused, naming the file, and no shard written.
    ManeuverNetworkModel other = loadModelFile(kShippedFc);
    other.config.maxSteps = 30;
    const std::string otherPath = dir + "/other_steps.model";
    saveModelFile(otherPath, other);
    options.learner->modelPath = otherPath;
    try
    {
        collectData(options);
        ADD_FAILURE() << "a model for 1-30 steps was used on a 1-50 step problem";
    }
    catch (const ModelFileError &e)
    {
        EXPECT_NE(std::string(e.what()).find("other_steps.model"), std::string::npos) << e.what();
    }
    EXPECT_FALSE(fs::exists(dir + "/" + shardName(4, 0)));
    EXPECT_FALSE(fs::exists(dir + "/" + shardName(4, 0) + ".partial"));
}
