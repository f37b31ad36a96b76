// Model files, the Eigen forward of the maneuver network (against its plain-loop reference), and the learned
// maneuver sampler. The Eigen-vs-libtorch check lives with the training tool (learning/, ctest -L learning).
#include "ompl_dirt/learning/ManeuverNetwork.h"
#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/LearnedManeuverSampler.h"

#include <gtest/gtest.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

// Counts heap allocations while enabled, to show the hot paths allocate nothing. Not under AddressSanitizer,
// which owns malloc itself.
#if defined(__SANITIZE_ADDRESS__)
#define OMPL_DIRT_COUNT_ALLOCATIONS 0
#else
#define OMPL_DIRT_COUNT_ALLOCATIONS 1
namespace
{
    std::atomic<bool> countingAllocations{false};
    std::atomic<long> allocationCount{0};
}  // namespace
extern "C" void *__libc_malloc(std::size_t size);
extern "C" void *malloc(std::size_t size)
{
    if (countingAllocations.load(std::memory_order_relaxed))
        allocationCount.fetch_add(1, std::memory_order_relaxed);
    return __libc_malloc(size);
}
#endif

namespace
{
    /// Allocations made by `f` (0 when allocations cannot be counted).
    template <typename F>
    long allocationsDuring(F &&f)
    {
#if OMPL_DIRT_COUNT_ALLOCATIONS
        allocationCount = 0;
        countingAllocations = true;
        f();
        countingAllocations = false;
        return allocationCount;
#else
        f();
        return 0;
#endif
    }

    ModelConfig config(NetworkArchitecture architecture, std::uint32_t side = 16)
    {
        ModelConfig c;
        c.architecture = architecture;
        c.maps.size = side;
        return c;
    }

    std::string temporaryPath(const std::string &name)
    {
        return (std::filesystem::temp_directory_path() / ("ompl_dirt_network_test_" + name)).string();
    }

    void writeBytes(const std::string &path, const std::string &bytes)
    {
        std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    }

    /// The error loadModelFile() gives for a file holding `bytes` (empty if it loads).
    std::string loadError(const std::string &bytes, const std::string &name)
    {
        const std::string path = temporaryPath(name);
        writeBytes(path, bytes);
        std::string message;
        try
        {
            loadModelFile(path);
        }
        catch (const ModelFileError &e)
        {
            message = e.what();
        }
        std::filesystem::remove(path);
        if (!message.empty())
        {
            EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << "names the file: " << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << "one line: " << message;
        }
        return message;
    }

    std::string replaced(std::string text, const std::string &from, const std::string &to)
    {
        const std::size_t at = text.find(from);
        EXPECT_NE(at, std::string::npos) << from;
        if (at != std::string::npos)
            text.replace(at, from.size(), to);
        return text;
    }

    struct Inputs
    {
        std::vector<float> state, occupancy, heuristic;
    };

    Inputs randomInputs(const ModelConfig &c, std::mt19937 &rng)
    {
        std::uniform_real_distribution<float> unit(-1, 1), h(-4, 4);
        std::bernoulli_distribution occupied(0.3);
        Inputs in;
        for (std::uint32_t i = 0; i < c.stateFeatures; ++i)
            in.state.push_back(unit(rng));
        for (std::uint32_t i = 0; i < c.mapCells(); ++i)
        {
            in.occupancy.push_back(occupied(rng) ? 1.0f : 0.0f);
            in.heuristic.push_back(h(rng));
        }
        return in;
    }
}  // namespace

// ---- Model files ---------------------------------------------------------------------------------------------------

TEST(ModelFileTest, RoundTripKeepsEveryFieldAndWeightExactly)
{
    for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
    {
        ModelConfig c = config(arch, 12);
        c.maps.resolution = 0.3;  // not exact in binary: must survive the text header
        c.maps.robotFrame = false;
        c.minSteps = 3;
        c.maxSteps = 40;
        c.propagationStep = 0.05;
        c.maxAcceleration = 0.35;
        c.headHidden = 40;
        c.convChannels1 = 4;
        c.convChannels2 = 6;
        ManeuverNetworkModel model = randomModel(c, 5);
        model.comments = {"trained by: a test", "second line"};
        const std::string path = temporaryPath("roundtrip.model");
        saveModelFile(path, model);
        const ManeuverNetworkModel loaded = loadModelFile(path);
        std::filesystem::remove(path);

        EXPECT_EQ(loaded.config.architecture, arch);
        EXPECT_EQ(loaded.config.maps, c.maps);
        EXPECT_EQ(loaded.config.minSteps, 3u);
        EXPECT_EQ(loaded.config.maxSteps, 40u);
        EXPECT_EQ(loaded.config.propagationStep, 0.05);
        EXPECT_EQ(loaded.config.maxAcceleration, 0.35);
        EXPECT_EQ(loaded.config.headHidden, 40u);
        if (arch == NetworkArchitecture::Conv)
        {
            EXPECT_EQ(loaded.config.convChannels1, 4u);
            EXPECT_EQ(loaded.config.convChannels2, 6u);
        }
        EXPECT_EQ(loaded.comments, model.comments);
        ASSERT_EQ(loaded.tensors.size(), model.tensors.size());
        for (std::size_t i = 0; i < model.tensors.size(); ++i)
            EXPECT_EQ(0, std::memcmp(loaded.tensors[i].data(), model.tensors[i].data(), 4 * model.tensors[i].size()));
        EXPECT_EQ(serializeModel(loaded), serializeModel(model));
    }
}

TEST(ModelFileTest, DefaultShapesAndSizes)
{
    // FC, N = 16: F_x 5->32, F_o and F_h 256->64, heads (160, 99, 102, 105, 108) -> 128 -> 3.
    const ModelConfig fc = config(NetworkArchitecture::FC);
    EXPECT_EQ(fc.headInputs(0), 160u);
    EXPECT_EQ(fc.headInputs(4), 108u);
    EXPECT_EQ(fc.parameterCount(), 192u + 2 * 16448u + 20995u + 13187u + 13571u + 13955u + 14339u);
    // Conv, N = 16: 16 -> 8 -> 4; 8 and 16 channels; linear 16*4*4 -> 64.
    const ModelConfig conv = config(NetworkArchitecture::Conv);
    EXPECT_EQ(conv.convSide(1), 8u);
    EXPECT_EQ(conv.convSide(2), 4u);
    EXPECT_EQ(conv.parameterCount(), 192u + 2 * (80u + 1168u + 16448u) + 76047u);
    EXPECT_EQ(config(NetworkArchitecture::Conv, 9).convSide(2), 3u);
}

TEST(ModelFileTest, FormatOneFilesLoadWithTheirWindowAndCap)
{
    ManeuverNetworkModel model = randomModel(config(NetworkArchitecture::FC), 1);
    const std::string v2 = serializeModel(model);
    std::string v1 = replaced(v2, "format_version 2\n", "format_version 1\n");
    v1 = replaced(replaced(v1, "map_forward_offset 0\n", ""), "heuristic_cap 20\n", "");
    const ManeuverNetworkModel loaded = parseModel(v1, "format1.model");
    EXPECT_EQ(loaded.config.maps.forwardOffset, 0.0);
    EXPECT_EQ(loaded.config.maps.heuristicCap, 20.0);
    EXPECT_EQ(serializeModel(loaded), v2) << "read as format 2 with format 1's window and cap";

    model.config.maps.forwardOffset = 1.25;
    model.config.maps.heuristicCap = 60;
    const ManeuverNetworkModel ahead = parseModel(serializeModel(model), "ahead.model");
    EXPECT_EQ(ahead.config.maps, model.config.maps);
}

TEST(ModelFileTest, MalformedFilesAreRejectedWithTheirProblem)
{
    const ManeuverNetworkModel model = randomModel(config(NetworkArchitecture::FC), 1);
    const std::string good = serializeModel(model);
    ASSERT_EQ(loadError(good, "good.model"), "");

    EXPECT_NE(loadError("PK\x03\x04 not a model\n", "magic.model").find("bad magic"), std::string::npos);
    EXPECT_NE(loadError(replaced(good, "format_version 2\n", "format_version 3\n"), "version.model")
                  .find("unsupported model format version 3 (this build reads versions 1 and 2)"),
              std::string::npos);
    // Format 2 keys: the window offset at most half the window (16 cells of 0.25 m: 2 m), a cap > 0.
    EXPECT_NE(loadError(replaced(good, "map_forward_offset 0\n", "map_forward_offset 2.5\n"), "offset.model")
                  .find("map_forward_offset 2.5 is not from 0 to half the window"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "heuristic_cap 20\n", "heuristic_cap 0\n"), "cap.model")
                  .find("heuristic_cap is 0, must be finite and > 0"),
              std::string::npos);
    // Format 1 has neither key: given one, it is an unknown key.
    const std::string format1 =
        replaced(replaced(good, "format_version 2\n", "format_version 1\n"), "heuristic_cap 20\n", "");
    EXPECT_NE(loadError(format1, "format1.model").find("unknown header key 'map_forward_offset'"), std::string::npos);
    EXPECT_NE(loadError(good.substr(0, good.size() - 10), "truncated.model").find("truncated"), std::string::npos);
    EXPECT_NE(loadError(good.substr(0, 200), "header.model").find("no 'end_header' line"), std::string::npos);
    EXPECT_NE(loadError(good + "xyz", "trailing.model").find("3 unexpected bytes"), std::string::npos);
    EXPECT_NE(loadError(replaced(good, "tensor head0.hidden.weight 128 160\n", "tensor head0.hidden.weight 128 150\n"),
                        "shape.model")
                  .find("shape mismatch: tensor 'head0.hidden.weight' is [128 x 150]"),
              std::string::npos);
    // A header whose map size disagrees with its tensors (maps 32x32, weights for 16x16).
    EXPECT_NE(loadError(replaced(good, "map_size 16\n", "map_size 32\n"), "mapsize.model")
                  .find("shape mismatch: tensor 'occupancy.weight' is [64 x 256], the header's architecture needs "
                        "[64 x 1024]"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "architecture fc\n", "architecture conv\n"), "arch.model")
                  .find("missing header key 'conv_channels'"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "architecture fc\n", "architecture rnn\n"), "arch2.model")
                  .find("architecture 'rnn'"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "set_size 5\n", ""), "missing.model").find("missing header key 'set_size'"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "set_size 5\n", "set_size 5\ncolour blue\n"), "unknown.model")
                  .find("unknown header key 'colour'"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "map_resolution 0.25\n", "map_resolution -1\n"), "resolution.model")
                  .find("map_resolution"),
              std::string::npos);
    EXPECT_NE(loadError(replaced(good, "max_steps 50\n", "max_steps 0\n"), "steps.model").find("max_steps"),
              std::string::npos);

    // Values: a NaN weight, a zero standard deviation.
    const std::size_t data = good.find("end_header\n") + 11;
    const std::vector<TensorSpec> specs = model.config.tensorSpecs();
    auto offsetOf = [&](const std::string &name) {
        std::size_t offset = data;
        for (const TensorSpec &s : specs)
        {
            if (s.name == name)
                return offset;
            offset += 4 * s.size();
        }
        return std::string::npos;
    };
    std::string nan = good;
    const float quietNan = std::numeric_limits<float>::quiet_NaN();
    std::memcpy(&nan[offsetOf("head2.hidden.weight") + 4 * 7], &quietNan, 4);
    EXPECT_NE(loadError(nan, "nan.model").find("tensor 'head2.hidden.weight' value 7 is NaN"), std::string::npos);
    std::string zeroStd = good;
    const float zero = 0.0f;
    std::memcpy(&zeroStd[offsetOf("input.map_std") + 4], &zero, 4);
    EXPECT_NE(loadError(zeroStd, "std.model").find("'input.map_std' value 1 is 0"), std::string::npos);

    // A file that is not there.
    try
    {
        loadModelFile(temporaryPath("does-not-exist.model"));
        ADD_FAILURE() << "loaded a missing file";
    }
    catch (const ModelFileError &e)
    {
        EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos);
    }
}

// ---- Forward pass --------------------------------------------------------------------------------------------------

TEST(ManeuverNetworkTest, FastForwardEqualsTheReferenceForFcAndConv)
{
    for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
        for (const std::uint32_t side : {16u, 32u, 9u})
        {
            const auto model = std::make_shared<const ManeuverNetworkModel>(
                randomModel(config(arch, side), side + (arch == NetworkArchitecture::Conv ? 100 : 0)));
            ManeuverNetwork network(model);
            std::mt19937 rng(side);
            double worst = 0;
            int clampedValues = 0, values = 0;
            for (int sample = 0; sample < 20; ++sample)
            {
                const Inputs in = randomInputs(model->config, rng);
                std::vector<float> fast(15), reference(15), referenceRaw(15);
                network.forward(in.state.data(), in.occupancy.data(), in.heuristic.data(), fast.data(), 5);
                referenceForward(*model, in.state.data(), in.occupancy.data(), in.heuristic.data(), reference.data(),
                                 referenceRaw.data());
                for (std::size_t i = 0; i < 15; ++i)
                {
                    worst = std::max(worst, double(std::abs(fast[i] - reference[i])));
                    worst = std::max(worst, double(std::abs(network.unclampedOutputs()[i] - referenceRaw[i])));
                    const float lo = i % 3 == 2 ? 0.0f : -1.0f;
                    EXPECT_GE(fast[i], lo);
                    EXPECT_LE(fast[i], 1.0f);
                    clampedValues += referenceRaw[i] != reference[i];
                    ++values;
                }
                // Fewer heads give the same leading maneuvers.
                std::vector<float> first(3);
                network.forward(in.state.data(), in.occupancy.data(), in.heuristic.data(), first.data(), 1);
                EXPECT_EQ(first[0], fast[0]);
                EXPECT_EQ(first[2], fast[2]);
            }
            const std::string label = architectureName(arch) + " N=" + std::to_string(side);
            EXPECT_LE(worst, 1e-5) << label;
            char text[32];
            std::snprintf(text, sizeof text, "%.3g", worst);
            RecordProperty(label + " max abs diff", text);
            EXPECT_LT(clampedValues, values / 2) << label << ": the comparison must not be mostly clamped values";
        }
}

TEST(ManeuverNetworkTest, ForwardAllocatesNothing)
{
#if OMPL_DIRT_COUNT_ALLOCATIONS
    EXPECT_GT(allocationsDuring([] {
                  void *volatile p = std::malloc(64);
                  std::free(p);
              }),
              0)
        << "the counter sees allocations";
#endif
    for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
    {
        ManeuverNetwork network(std::make_shared<const ManeuverNetworkModel>(randomModel(config(arch, 32), 3)));
        std::mt19937 rng(1);
        const Inputs in = randomInputs(network.config(), rng);
        std::vector<float> out(15);
        network.forward(in.state.data(), in.occupancy.data(), in.heuristic.data(), out.data(), 5);
        EXPECT_EQ(allocationsDuring([&] {
                      for (int i = 0; i < 10; ++i)
                          network.forward(in.state.data(), in.occupancy.data(), in.heuristic.data(), out.data(), 5);
                  }),
                  0)
            << architectureName(arch);
    }
}

TEST(ManeuverNetworkTest, RejectsAnInvalidModelAndHeadCount)
{
    ManeuverNetworkModel broken = randomModel(config(NetworkArchitecture::FC), 1);
    broken.tensors[3].pop_back();
    EXPECT_THROW(ManeuverNetwork(std::make_shared<const ManeuverNetworkModel>(broken)), std::invalid_argument);
    ManeuverNetwork network(
        std::make_shared<const ManeuverNetworkModel>(randomModel(config(NetworkArchitecture::FC), 1)));
    std::vector<float> in(256, 0.0f), out(18);
    EXPECT_THROW(network.forward(in.data(), in.data(), in.data(), out.data(), 6), std::invalid_argument);
    EXPECT_THROW(network.forward(in.data(), in.data(), in.data(), out.data(), 0), std::invalid_argument);
}

// ---- The learned sampler -------------------------------------------------------------------------------------------

namespace
{
    /// A learned sampler on Greedy with slots for its sets and a supply of random valid states.
    struct LearnedFixture
    {
        LearnedFixture(NetworkArchitecture arch, LearnedMode mode, std::uint32_t seed = 1)
          : problem(defaultWorld("Greedy"))
          , model(std::make_shared<const ManeuverNetworkModel>(randomModel(config(arch), 11)))
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            sampler = makeSampler(mode, seed);
            for (auto &c : controls)
                c = problem.spaceInformation()->allocControl();
            for (std::size_t k = 0; k < slots.size(); ++k)
                slots[k] = {controls[k], 0};
            state = problem.spaceInformation()->allocState();
        }
        ~LearnedFixture()
        {
            for (auto *c : controls)
                problem.spaceInformation()->freeControl(c);
            problem.spaceInformation()->freeState(state);
        }
        std::unique_ptr<LearnedManeuverSampler> makeSampler(LearnedMode mode, std::uint32_t seed)
        {
            auto s = std::make_unique<LearnedManeuverSampler>(problem.spaceInformation().get(), problem.world(), model,
                                                              mode, maxPlanarSpeed(problem.options().vehicle));
            s->setLocalSeed(seed);
            return s;
        }
        void randomValidState(std::mt19937 &rng)
        {
            const World &w = problem.world();
            std::uniform_real_distribution<double> ux(w.xMin, w.xMax), uy(w.yMin, w.yMax), ut(-M_PI, M_PI),
                uv(-0.7, 0.7);
            do
                TreadedStateSpace::write({ux(rng), uy(rng), ut(rng), uv(rng), uv(rng)}, state);
            while (!problem.spaceInformation()->isValid(state));
        }
        /// The set as (a_l, a_r, steps) triples.
        std::vector<std::array<double, 3>> sample(LearnedManeuverSampler &s)
        {
            const std::size_t count = s.sampleManeuverSet(state, slots);
            std::vector<std::array<double, 3>> out;
            for (std::size_t k = 0; k < count; ++k)
            {
                const double *u = slots[k].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                out.push_back({u[0], u[1], static_cast<double>(slots[k].steps)});
            }
            return out;
        }
        TreadedVehicleProblem problem;
        std::shared_ptr<const ManeuverNetworkModel> model;
        std::unique_ptr<LearnedManeuverSampler> sampler;
        std::array<oc::Control *, 5> controls{};
        std::vector<Maneuver> slots{5};
        ob::State *state = nullptr;
    };

    std::string constructionError(const ManeuverNetworkModel &model, const LearnedSamplerOptions &options = {})
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        try
        {
            LearnedManeuverSampler sampler(problem.spaceInformation().get(), problem.world(),
                                           std::make_shared<const ManeuverNetworkModel>(model), LearnedMode::All,
                                           maxPlanarSpeed(problem.options().vehicle), options);
        }
        catch (const ompl::Exception &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(LearnedSamplerTest, NamesFollowArchitectureAndMode)
{
    EXPECT_EQ(LearnedFixture(NetworkArchitecture::FC, LearnedMode::Exploit).sampler->name(), "FC-Exploit");
    EXPECT_EQ(LearnedFixture(NetworkArchitecture::FC, LearnedMode::All).sampler->name(), "FC-All");
    EXPECT_EQ(LearnedFixture(NetworkArchitecture::Conv, LearnedMode::Exploit).sampler->name(), "Conv-Exploit");
    EXPECT_EQ(LearnedFixture(NetworkArchitecture::Conv, LearnedMode::All).sampler->name(), "Conv-All");
    EXPECT_TRUE(LearnedFixture(NetworkArchitecture::FC, LearnedMode::All).sampler->informed());
}

TEST(LearnedSamplerTest, RejectsAModelThatDoesNotFitTheProblem)
{
    ModelConfig c = config(NetworkArchitecture::FC);
    EXPECT_EQ(constructionError(randomModel(c, 1)), "");

    ModelConfig steps = c;
    steps.maxSteps = 40;
    EXPECT_NE(
        constructionError(randomModel(steps, 1)).find("trained for 1..40 steps per maneuver, the problem uses 1..50"),
        std::string::npos);
    ModelConfig dt = c;
    dt.propagationStep = 0.05;
    EXPECT_NE(constructionError(randomModel(dt, 1)).find("propagation step is 0.05 s, the problem's is 0.1 s"),
              std::string::npos);
    ModelConfig acceleration = c;
    acceleration.maxAcceleration = 0.3;
    EXPECT_NE(constructionError(randomModel(acceleration, 1)).find("acceleration scale is +-0.3"), std::string::npos);
    ModelConfig features = c;
    features.stateFeatures = kStateFeatureCount + 1;
    EXPECT_NE(constructionError(randomModel(features, 1)).find("state features"), std::string::npos);

    LearnedSamplerOptions required;
    required.requiredMaps = LocalMapParameters{32, 0.125, true};
    EXPECT_NE(constructionError(randomModel(c, 1), required)
                  .find("its local maps are 16x16 cells of 0.25 m, robot frame, required are 32x32 cells of 0.125 m"),
              std::string::npos);
    required.requiredMaps = c.maps;
    EXPECT_EQ(constructionError(randomModel(c, 1), required), "");

    // The allocator checks at once, before any planner asks for a sampler.
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    EXPECT_THROW(learnedSamplerAllocator(problem, std::make_shared<const ManeuverNetworkModel>(randomModel(steps, 1)),
                                         LearnedMode::All),
                 ompl::Exception);

    // A shared extractor must have the model's map parameters.
    const auto otherMaps = std::make_shared<const LocalMapExtractor>(problem.world(), LocalMapParameters{16, 0.5, true},
                                                                     maxPlanarSpeed(problem.options().vehicle));
    try
    {
        LearnedManeuverSampler sampler(problem.spaceInformation().get(), otherMaps,
                                       std::make_shared<const ManeuverNetworkModel>(randomModel(c, 1)),
                                       LearnedMode::All);
        ADD_FAILURE() << "accepted an extractor with other map parameters";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("its local maps are 16x16 cells of 0.25 m, robot frame, the extractor's "
                                             "are 16x16 cells of 0.5 m"),
                  std::string::npos)
            << e.what();
    }
}

TEST(LearnedSamplerTest, AllocatorSharesOneExtractorAndTheModel)
{
    TreadedVehicleProblem problem(defaultWorld("Explore"));
    const auto model = std::make_shared<const ManeuverNetworkModel>(randomModel(config(NetworkArchitecture::Conv), 2));
    const ManeuverSamplerAllocator allocate = learnedSamplerAllocator(problem, model, LearnedMode::Exploit);
    const auto a = std::dynamic_pointer_cast<LearnedManeuverSampler>(allocate(problem.spaceInformation().get()));
    const auto b = std::dynamic_pointer_cast<LearnedManeuverSampler>(allocate(problem.spaceInformation().get()));
    ASSERT_TRUE(a && b);
    EXPECT_EQ(&a->localMaps(), &b->localMaps());
    EXPECT_EQ(&a->model(), model.get());
    EXPECT_EQ(a->name(), "Conv-Exploit");
}

TEST(LearnedSamplerTest, SetsLieInTheBoundsAndTheStepRange)
{
    for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
        for (const LearnedMode mode : {LearnedMode::Exploit, LearnedMode::All})
        {
            LearnedFixture f(arch, mode);
            std::mt19937 rng(3);
            std::set<unsigned int> distinctSteps;
            for (int i = 0; i < 100; ++i)
            {
                f.randomValidState(rng);
                const auto set = f.sample(*f.sampler);
                ASSERT_EQ(set.size(), 5u);
                for (const auto &m : set)
                {
                    EXPECT_GE(m[0], -0.2);
                    EXPECT_LE(m[0], 0.2);
                    EXPECT_GE(m[1], -0.2);
                    EXPECT_LE(m[1], 0.2);
                    EXPECT_GE(m[2], 1);
                    EXPECT_LE(m[2], 50);
                }
                distinctSteps.insert(static_cast<unsigned int>(set[0][2]));
            }
            EXPECT_GT(distinctSteps.size(), 3u) << "the network's duration depends on the state";
        }
}

TEST(LearnedSamplerTest, ExploitPredictsTheFirstMemberAndDrawsTheRestAtRandom)
{
    LearnedFixture f(NetworkArchitecture::FC, LearnedMode::Exploit, 9);
    std::mt19937 rng(5);
    f.randomValidState(rng);
    const auto first = f.sample(*f.sampler);
    double sum = 0, sumSq = 0;
    int count = 0;
    for (int call = 0; call < 200; ++call)
    {
        const auto again = f.sample(*f.sampler);
        EXPECT_EQ(again[0], first[0]) << "member 0 is the network's, a function of the state";
        for (std::size_t k = 1; k < 5; ++k)
        {
            sum += again[k][0];
            sumSq += again[k][0] * again[k][0];
            ++count;
        }
        if (call == 0)
        {
            for (std::size_t k = 1; k < 5; ++k)
                EXPECT_NE(again[k], first[k]) << "member " << k << " is drawn anew";
        }
    }
    // Uniform in [-0.2, 0.2]: mean 0, standard deviation 0.2 / sqrt(3).
    const double mean = sum / count, sd = std::sqrt(sumSq / count - mean * mean);
    EXPECT_NEAR(mean, 0.0, 0.02);
    EXPECT_NEAR(sd, 0.2 / std::sqrt(3.0), 0.015);

    // The same seed gives the same sets; All mode is a function of the state alone.
    LearnedFixture g(NetworkArchitecture::FC, LearnedMode::Exploit, 9);
    auto other = g.makeSampler(LearnedMode::Exploit, 9);
    TreadedStateSpace::write(TreadedStateSpace::read(f.state), g.state);
    EXPECT_EQ(g.sample(*g.sampler), g.sample(*other));
    auto all = g.makeSampler(LearnedMode::All, 1), all2 = g.makeSampler(LearnedMode::All, 2);
    const auto a = g.sample(*all);
    EXPECT_EQ(a, g.sample(*all2));
    EXPECT_EQ(a[0], first[0]) << "both modes share the network's u^0";
}

TEST(LearnedSamplerTest, FewerOrMoreSlotsThanTheSetSize)
{
    LearnedFixture f(NetworkArchitecture::Conv, LearnedMode::All);
    std::mt19937 rng(2);
    f.randomValidState(rng);
    const auto full = f.sample(*f.sampler);
    std::vector<Maneuver> three(f.slots.begin(), f.slots.begin() + 3);
    ASSERT_EQ(f.sampler->sampleManeuverSet(f.state, three), 3u);
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(three[k].steps, static_cast<unsigned int>(full[k][2]));
    // Seven slots: five from the network, two random.
    std::vector<oc::Control *> extra = {f.problem.spaceInformation()->allocControl(),
                                        f.problem.spaceInformation()->allocControl()};
    std::vector<Maneuver> seven = f.slots;
    seven.push_back({extra[0], 0});
    seven.push_back({extra[1], 0});
    ASSERT_EQ(f.sampler->sampleManeuverSet(f.state, seven), 7u);
    for (std::size_t k = 5; k < 7; ++k)
        EXPECT_GE(seven[k].steps, 1u);
    for (auto *c : extra)
        f.problem.spaceInformation()->freeControl(c);
}

TEST(LearnedSamplerTest, ASetAllocatesNothing)
{
    for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
        for (const LearnedMode mode : {LearnedMode::Exploit, LearnedMode::All})
        {
            LearnedFixture f(arch, mode);
            std::mt19937 rng(4);
            f.randomValidState(rng);
            f.sampler->sampleManeuverSet(f.state, f.slots);
            EXPECT_EQ(allocationsDuring([&] {
                          for (int i = 0; i < 10; ++i)
                              f.sampler->sampleManeuverSet(f.state, f.slots);
                      }),
                      0)
                << f.sampler->name();
        }
}

TEST(LearnedSamplerTest, SetsThatHandRollOutsAllocateNothing)
{
    // The screened sampler and the curator keep their roll-outs in buffers made with them.
    for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
    {
        LearnedFixture f(arch, LearnedMode::All);
        LearnedSamplerOptions screened;
        screened.collisionScreen = true;
        f.sampler = std::make_unique<LearnedManeuverSampler>(f.problem.spaceInformation().get(), f.problem.world(),
                                                             f.model, LearnedMode::All,
                                                             maxPlanarSpeed(f.problem.options().vehicle), screened);
        CuratedSamplerOptions options;
        options.candidates = 100;
        const ManeuverSamplerPtr curated =
            curatedSamplerAllocator(f.problem, options)(f.problem.spaceInformation().get());
        std::mt19937 rng(4);
        f.randomValidState(rng);
        for (ManeuverSampler *sampler : {static_cast<ManeuverSampler *>(f.sampler.get()), curated.get()})
        {
            sampler->sampleManeuverSet(f.state, f.slots);
            std::size_t handed = 0;
            EXPECT_EQ(allocationsDuring([&] {
                          for (int i = 0; i < 10; ++i)
                          {
                              const std::size_t count = sampler->sampleManeuverSet(f.state, f.slots);
                              for (std::size_t k = 0; k < count; ++k)
                                  handed += f.slots[k].rollout != nullptr ? 1 : 0;
                          }
                      }),
                      0)
                << sampler->name();
            EXPECT_GT(handed, 0u) << sampler->name();
        }
    }
}

TEST(LearnedSamplerTest, DirtWithRandomWeightsSolvesGreedy)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    for (const std::string sampler : {"fc-all", "conv-exploit"})
    {
        int solved = 0;
        for (std::uint32_t seed = 1; seed <= 3; ++seed)
        {
            reseedOmpl(seed);
            TreadedVehicleProblem problem(defaultWorld("Greedy"));
            auto dirt = makeDirt(problem);
            const bool fc = sampler.rfind("fc", 0) == 0;
            const auto model = std::make_shared<const ManeuverNetworkModel>(
                randomModel(config(fc ? NetworkArchitecture::FC : NetworkArchitecture::Conv), seed));
            dirt->registerManeuverSampler(
                sampler, learnedSamplerAllocator(problem, model, fc ? LearnedMode::All : LearnedMode::Exploit));
            dirt->setManeuverSamplerName(sampler);
            dirt->setMaxIterations(50000);
            problem.setup().setPlanner(dirt);
            problem.setup().setup();
            const auto status =
                problem.setup().solve(ob::exactSolnPlannerTerminationCondition(problem.setup().getProblemDefinition()));
            if (status == ob::PlannerStatus::EXACT_SOLUTION)
            {
                ++solved;
                EXPECT_TRUE(problem.setup().getSolutionPath().check());
            }
            EXPECT_EQ(dirt->maneuverSampler()->name(), fc ? "FC-All" : "Conv-Exploit");
            EXPECT_GT(dirt->statistics().informedEdges.accepted, 0u);
        }
        EXPECT_EQ(solved, 3) << sampler;
    }
}
