// The libtorch side of the learning pipeline: the torch network against the planner's Eigen forward (random and
// trained networks, FC and Conv), the model-file round trip through torch, and training (the loss falls, a seed
// fixes the model file). Built and run only with the training tool (OMPL_DIRT_BUILD_TRAINING).

#include "ManeuverNet.h"
#include "Training.h"

#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>
#include <unistd.h>
#include <vector>

using namespace ompl_dirt;
using namespace ompl_dirt::training;

namespace
{
    /// Random raw inputs like the real ones: state features in [-1, 1], binary occupancy, heuristic in [-4, 4] s.
    std::array<Tensor, 3> randomInputs(const ModelConfig &c, std::int64_t count)
    {
        const std::int64_t cells = c.mapCells();
        return {torch::rand({count, c.stateFeatures}) * 2 - 1, (torch::rand({count, cells}) < 0.3).to(torch::kFloat32),
                torch::rand({count, cells}) * 8 - 4};
    }

    std::vector<float> values(const Tensor &t)
    {
        const Tensor c = t.contiguous();
        return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    }

    /// A synthetic data set whose curated sets are a smooth function of the inputs (so it can be learned).
    Dataset syntheticDataset(std::uint32_t mapSize, std::int64_t count)
    {
        torch::manual_seed(0);
        Dataset d;
        d.header.maps.size = mapSize;
        d.header.sampleCount = static_cast<std::uint64_t>(count);
        ModelConfig c;
        c.maps = d.header.maps;
        auto [s, o, h] = randomInputs(c, count);
        const Tensor ramp = h.mean(1, true);
        std::vector<Tensor> set;
        for (std::uint32_t k = 0; k < d.header.setSize; ++k)
        {
            const Tensor a = torch::tanh(s.narrow(1, k % 5, 1) + 0.5 * ramp);
            const Tensor b = torch::tanh(s.narrow(1, (k + 1) % 5, 1) - o.mean(1, true));
            const Tensor f = torch::sigmoid(s.narrow(1, (k + 2) % 5, 1) * 2);
            set.insert(set.end(), {a, b, f});
        }
        d.states = values(s);
        d.occupancy = values(o);
        d.heuristic = values(h);
        d.maneuvers = values(torch::cat(set, 1));
        return d;
    }

    class RandomNetworkTest : public ::testing::TestWithParam<std::tuple<NetworkArchitecture, std::uint32_t>>
    {
    };

    class TrainingTest : public ::testing::TestWithParam<NetworkArchitecture>
    {
    protected:
        static void SetUpTestSuite()
        {
            setThreads(1);
            data_ = new Dataset(syntheticDataset(12, 3000));
        }
        static void TearDownTestSuite()
        {
            delete data_;
            data_ = nullptr;
        }
        TrainOptions options() const
        {
            TrainOptions o;
            o.architecture = GetParam();
            o.epochs = 4;
            o.batch = 128;
            o.seed = 7;
            return o;
        }
        static Dataset *data_;
    };
    Dataset *TrainingTest::data_ = nullptr;

    std::string label(NetworkArchitecture arch)
    {
        return architectureName(arch);
    }
}  // namespace

TEST_P(RandomNetworkTest, EigenForwardMatchesTorchThroughAModelFile)
{
    setThreads(1);
    const auto [arch, side] = GetParam();
    torch::manual_seed(side * 10 + (arch == NetworkArchitecture::Conv));
    ModelConfig c;
    c.architecture = arch;
    c.maps.size = side;
    ManeuverNet net(c);
    {
        torch::NoGradGuard noGrad;
        net->stateMean.uniform_(-0.5, 0.5);
        net->stateStd.uniform_(0.5, 2.0);
        net->mapMean.uniform_(-0.5, 0.5);
        net->mapStd.uniform_(0.5, 2.0);
        net->outputMean.uniform_(-0.2, 0.2);
        net->outputStd.uniform_(0.2, 0.5);
    }
    const std::string path =
        (std::filesystem::temp_directory_path() / ("ompl_dirt_training_test_" + std::to_string(::getpid()) + ".model"))
            .string();
    saveModelFile(path, exportModel(net));
    const ManeuverNetworkModel loaded = loadModelFile(path);
    std::remove(path.c_str());
    auto [s, o, h] = randomInputs(c, 64);
    EXPECT_LE(eigenTorchDifference(loaded, net, s, o, h), 1e-5) << label(arch) << " N=" << side;
    ManeuverNet reimported = importModel(loaded);
    EXPECT_LE(eigenTorchDifference(loaded, reimported, s, o, h), 1e-5) << "the import reproduces the network";
}

INSTANTIATE_TEST_SUITE_P(Architectures, RandomNetworkTest,
                         ::testing::Combine(::testing::Values(NetworkArchitecture::FC, NetworkArchitecture::Conv),
                                            ::testing::Values(16u, 32u, 9u)),
                         [](const auto &info)
                         { return label(std::get<0>(info.param)) + "_N" + std::to_string(std::get<1>(info.param)); });

TEST_P(TrainingTest, LossFallsAndValidationIsReportedPerEpoch)
{
    const TrainResult a = train(*data_, options());
    EXPECT_LT(a.trainLoss.back(), 0.7 * a.trainLoss.front()) << a.trainLoss.front() << " -> " << a.trainLoss.back();
    EXPECT_EQ(a.validationLoss.size(), 4u);
    EXPECT_EQ(a.validationSamples, 300u) << "a validation split of 10%";
    ManeuverNet net = importModel(a.model);
    auto [s, o, h] = randomInputs(a.model.config, 64);
    EXPECT_LE(eigenTorchDifference(a.model, net, s, o, h), 1e-5) << "the trained model, Eigen vs libtorch";
}

TEST_P(TrainingTest, ASeedFixesTheModelFile)
{
    TrainOptions o = options();
    const std::string a = serializeModel(train(*data_, o).model);
    EXPECT_EQ(serializeModel(train(*data_, o).model), a) << "same seed, same model file";
    o.seed = 8;
    EXPECT_NE(serializeModel(train(*data_, o).model), a) << "another seed, another model";
}

TEST_P(TrainingTest, ObserverSeesEveryBatchAndEpoch)
{
    TrainOptions o = options();
    o.epochs = 2;
    std::size_t batches = 0, lines = 0;
    double lastFraction = 0;
    TrainObserver observer;
    observer.batchDone = [&](const BatchProgress &p)
    {
        ++batches;
        EXPECT_GE(p.fractionOfAll, lastFraction);
        lastFraction = p.fractionOfAll;
    };
    observer.line = [&](const std::string &line)
    {
        ++lines;
        EXPECT_EQ(line.rfind("epoch " + std::to_string(lines) + "/2  train ", 0), 0u) << line;
    };
    train(*data_, o, observer);
    EXPECT_EQ(batches, 2u * ((2700 + 127) / 128));
    EXPECT_EQ(lines, 2u);
    EXPECT_DOUBLE_EQ(lastFraction, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Architectures, TrainingTest,
                         ::testing::Values(NetworkArchitecture::FC, NetworkArchitecture::Conv),
                         [](const auto &info) { return label(info.param); });

TEST(Training, TooFewSamplesIsAnError)
{
    Dataset d = syntheticDataset(4, 1);
    EXPECT_THROW(train(d, TrainOptions{}), std::runtime_error);
}
