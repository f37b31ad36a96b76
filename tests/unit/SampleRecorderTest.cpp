// SampleRecorder: what the collector writes for one maneuver set, read back through the data-file reader.

#include "ompl_dirt/learning/SampleRecorder.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <unistd.h>
#include <vector>

using namespace ompl_dirt;
namespace fs = std::filesystem;

namespace
{
    class SampleRecorderTest : public ::testing::Test
    {
    protected:
        void SetUp() override
        {
            const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
            dir_ =
                fs::temp_directory_path() / ("ompl_dirt_recorder_" + std::to_string(::getpid()) + "_" + info->name());
            fs::remove_all(dir_);
            fs::create_directories(dir_);
            world_.name = "recorder";
            world_.obstacles.push_back({{6.0, -3.0}, 0.5, 0.5, 0.3});
            header_.maps = {8, 0.5, true};
            header_.setSize = 3;
            header_.minSteps = 2;
            header_.maxSteps = 12;
            header_.maxAcceleration = 0.25;
        }
        void TearDown() override
        {
            fs::remove_all(dir_);
        }
        std::string path() const
        {
            return (dir_ / "samples.ods").string();
        }

        fs::path dir_;
        World world_;
        DatasetHeader header_;
    };

    std::vector<float> slice(const std::vector<float> &all, std::size_t index, std::size_t width)
    {
        return std::vector<float>(all.begin() + static_cast<std::ptrdiff_t>(index * width),
                                  all.begin() + static_cast<std::ptrdiff_t>((index + 1) * width));
    }
}  // namespace

TEST_F(SampleRecorderTest, RecordsFeaturesMapsAndEncodedTargets)
{
    const LocalMapExtractor extractor(world_, header_.maps, 0.7);
    const std::vector<TreadedState> states = {{5.0, -3.0, 0.4, 0.1, -0.2}, {0.0, 2.0, -1.0, 0.5, 0.5}};
    const std::vector<std::vector<TreadManeuver>> sets = {
        {{0.25, -0.1, 12}, {0.0, 0.05, 2}, {-0.25, 0.25, 7}},
        {{0.1, 0.1, 3}, {-0.2, 0.0, 9}, {0.05, -0.05, 11}},
    };
    {
        DatasetWriter writer(path(), header_);
        SampleRecorder recorder(extractor, header_, writer);
        for (std::size_t k = 0; k < states.size(); ++k)
            recorder.record(states[k], sets[k]);
        EXPECT_EQ(recorder.smallSets(), 0u);
        writer.commit();
    }
    const Dataset data = readDatasets({path()});
    ASSERT_EQ(data.header.sampleCount, states.size());
    const std::size_t cells = 64;
    for (std::size_t k = 0; k < states.size(); ++k)
    {
        std::vector<float> features(kStateFeatureCount), occupancy(cells), heuristic(cells);
        extractor.stateFeatures(states[k], features.data());
        extractor.extract(states[k], occupancy.data(), heuristic.data());
        EXPECT_EQ(slice(data.states, k, kStateFeatureCount), features) << "sample " << k;
        EXPECT_EQ(slice(data.occupancy, k, cells), occupancy) << "sample " << k;
        EXPECT_EQ(slice(data.heuristic, k, cells), heuristic) << "sample " << k;
        const ManeuverScale scale{header_.maxAcceleration, header_.minSteps, header_.maxSteps};
        std::vector<float> targets;
        for (const TreadManeuver &m : sets[k])
        {
            const std::array<float, 3> t = encodeTrainingTarget(m, scale);
            targets.insert(targets.end(), t.begin(), t.end());
        }
        EXPECT_EQ(slice(data.maneuvers, k, 9), targets) << "sample " << k;
    }
}

TEST_F(SampleRecorderTest, SetsOfAnotherSizeAreCountedNotWritten)
{
    const LocalMapExtractor extractor(world_, header_.maps, 0.7);
    DatasetWriter writer(path(), header_);
    SampleRecorder recorder(extractor, header_, writer);
    recorder.record({0, 0, 0, 0, 0}, {{0.1, 0.1, 3}});
    recorder.record({0, 0, 0, 0, 0}, {});
    recorder.record({0, 0, 0, 0, 0}, std::vector<TreadManeuver>(4, TreadManeuver{0.1, 0.1, 3}));
    recorder.record({0, 0, 0, 0, 0}, std::vector<TreadManeuver>(3, TreadManeuver{0.1, 0.1, 3}));
    EXPECT_EQ(recorder.smallSets(), 3u);
    EXPECT_EQ(writer.count(), 1u);
}

TEST_F(SampleRecorderTest, MapsMustBeTheDataFilesMaps)
{
    const LocalMapExtractor extractor(world_, LocalMapParameters{8, 0.5, false}, 0.7);
    DatasetWriter writer(path(), header_);
    EXPECT_THROW(SampleRecorder(extractor, header_, writer), std::invalid_argument);
    DatasetHeader other = header_;
    other.maps = {8, 0.5, false};
    other.stateFeatures = 4;
    EXPECT_THROW(SampleRecorder(extractor, other, writer), std::invalid_argument);
}
