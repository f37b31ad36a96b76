// ompl_dirt_train: trains the maneuver network of docs/learning.md on curated data files with libtorch and
// exports a model file that the planner's Eigen forward (ManeuverNetwork) runs without torch.
//
//   ompl_dirt_train --data FILE... --arch fc|conv --out MODEL [--epochs 30] [--batch 256] [--lr 1e-3]
//                   [--hidden 128] [--validation 0.1] [--seed 1] [--threads 1]
//   ompl_dirt_train --self-test
//
// The file reads top-down: the torch modules (the paper's architecture), their export to and import from
// ManeuverNetworkModel, training, the self-test, and main().
#include "common/CommandLineSupport.h"
#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/ManeuverNetwork.h"
#include "ompl_dirt/learning/ModelFile.h"

#include <torch/torch.h>

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
    using namespace ompl_dirt;
    using torch::Tensor;

    // ---- The network ---------------------------------------------------------------------------------------------

    /// F_o or F_h: FC = Linear + ReLU on the flattened map; Conv = two 3x3 stride-2 (padding 1) conv + ReLU, then
    /// Linear + ReLU on the flattened [channels, side, side] features.
    struct MapEncoderImpl : torch::nn::Module
    {
        explicit MapEncoderImpl(const ModelConfig &c)
          : conv_(c.architecture == NetworkArchitecture::Conv), side_(c.maps.size)
        {
            if (!conv_)
            {
                linear = register_module("linear", torch::nn::Linear(c.mapCells(), c.mapEncoderWidth));
                return;
            }
            conv1 = register_module(
                "conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(1, c.convChannels1, 3).stride(2).padding(1)));
            conv2 = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(c.convChannels1,
                                                                                        c.convChannels2, 3)
                                                                   .stride(2)
                                                                   .padding(1)));
            const std::int64_t s = c.convSide(2);
            linear = register_module("linear", torch::nn::Linear(c.convChannels2 * s * s, c.mapEncoderWidth));
        }

        /// map: [B, N*N] standardised, row-major cells. Returns [B, mapEncoderWidth].
        Tensor forward(const Tensor &map)
        {
            if (!conv_)
                return torch::relu(linear(map));
            Tensor x = map.view({map.size(0), 1, side_, side_});
            x = torch::relu(conv1(x));
            x = torch::relu(conv2(x));
            return torch::relu(linear(x.flatten(1)));
        }

        bool conv_;
        std::int64_t side_;
        torch::nn::Linear linear{nullptr};
        torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
    };
    TORCH_MODULE(MapEncoder);

    /// F^k: Linear(-> hidden) + ReLU + Linear(-> 3).
    struct HeadImpl : torch::nn::Module
    {
        HeadImpl(std::int64_t inputs, std::int64_t hiddenUnits)
          : hidden(register_module("hidden", torch::nn::Linear(inputs, hiddenUnits)))
          , output(register_module("output", torch::nn::Linear(hiddenUnits, 3)))
        {
        }
        Tensor forward(const Tensor &x)
        {
            return output(torch::relu(hidden(x)));
        }
        torch::nn::Linear hidden, output;
    };
    TORCH_MODULE(Head);

    /// The paper's computation graph (docs/learning.md): encoders F_x, F_o, F_h, chained heads F^0 .. F^{S-1}.
    /// Inputs are raw; the normalisation buffers standardise them. Head outputs are in normalised output units
    /// z; a maneuver is output_mean + output_std * z.
    struct ManeuverNetImpl : torch::nn::Module
    {
        explicit ManeuverNetImpl(const ModelConfig &c) : config(c)
        {
            config.validate();
            stateMean = register_buffer("state_mean", torch::zeros({c.stateFeatures}));
            stateStd = register_buffer("state_std", torch::ones({c.stateFeatures}));
            mapMean = register_buffer("map_mean", torch::zeros({2}));
            mapStd = register_buffer("map_std", torch::ones({2}));
            outputMean = register_buffer("output_mean", torch::zeros({c.setSize, 3}));
            outputStd = register_buffer("output_std", torch::ones({c.setSize, 3}));
            state = register_module("state", torch::nn::Linear(c.stateFeatures, c.stateEncoderWidth));
            occupancy = register_module("occupancy", MapEncoder(c));
            heuristic = register_module("heuristic", MapEncoder(c));
            for (std::uint32_t k = 0; k < c.setSize; ++k)
                heads.push_back(
                    register_module("head" + std::to_string(k), Head(c.headInputs(k), c.headHidden)));
        }

        /// [x*, o*] and h* for a batch: state [B, F], occupancy and heuristic [B, N*N], raw.
        std::pair<Tensor, Tensor> encode(const Tensor &s, const Tensor &o, const Tensor &h)
        {
            const Tensor x = torch::relu(state((s - stateMean) / stateStd));
            const Tensor oStar = occupancy((o - mapMean[0]) / mapStd[0]);
            const Tensor hStar = heuristic((h - mapMean[1]) / mapStd[1]);
            return {torch::cat({x, oStar}, 1), hStar};
        }

        /// Training: head k sees the curated maneuvers 0 .. k-1 (teacher forcing). maneuvers [B, 3S] in
        /// maneuver units; returns the heads' outputs z [B, 3S] in normalised units.
        Tensor teacherForced(const Tensor &s, const Tensor &o, const Tensor &h, const Tensor &maneuvers)
        {
            const auto [xo, hStar] = encode(s, o, h);
            std::vector<Tensor> outputs;
            for (std::size_t k = 0; k < heads.size(); ++k)
            {
                const Tensor in = k == 0
                                      ? torch::cat({xo, hStar}, 1)
                                      : torch::cat({xo, maneuvers.narrow(1, 0, static_cast<std::int64_t>(3 * k))}, 1);
                outputs.push_back(heads[k]->forward(in));
            }
            return torch::cat(outputs, 1);
        }

        /// Inference, as the planner runs it: head k sees the network's own clamped maneuvers 0 .. k-1.
        /// Returns the clamped maneuvers [B, 3S]; `unclamped` (optional) receives them before clamping.
        Tensor infer(const Tensor &s, const Tensor &o, const Tensor &h, Tensor *unclamped = nullptr)
        {
            const auto [xo, hStar] = encode(s, o, h);
            std::vector<Tensor> maneuvers, raw;
            for (std::size_t k = 0; k < heads.size(); ++k)
            {
                std::vector<Tensor> in;
                in.push_back(xo);
                if (k == 0)
                    in.push_back(hStar);
                else
                    in.insert(in.end(), maneuvers.begin(), maneuvers.end());
                const Tensor z = heads[k]->forward(torch::cat(in, 1));
                const std::int64_t row = static_cast<std::int64_t>(k);
                const Tensor r = outputMean[row] + outputStd[row] * z;
                raw.push_back(r);
                maneuvers.push_back(torch::cat(
                    {torch::clamp(r.narrow(1, 0, 2), -1.0, 1.0), torch::clamp(r.narrow(1, 2, 1), 0.0, 1.0)}, 1));
            }
            if (unclamped != nullptr)
                *unclamped = torch::cat(raw, 1);
            return torch::cat(maneuvers, 1);
        }

        /// Every tensor in ModelConfig::tensorSpecs() order, so export and import are one loop each.
        std::vector<Tensor> modelTensors()
        {
            std::vector<Tensor> t = {stateMean, stateStd, mapMean, mapStd, outputMean, outputStd,
                                     state->weight, state->bias};
            for (MapEncoder *e : {&occupancy, &heuristic})
            {
                if ((*e)->conv_)
                    t.insert(t.end(), {(*e)->conv1->weight, (*e)->conv1->bias, (*e)->conv2->weight,
                                       (*e)->conv2->bias});
                t.insert(t.end(), {(*e)->linear->weight, (*e)->linear->bias});
            }
            for (Head &head : heads)
                t.insert(t.end(), {head->hidden->weight, head->hidden->bias, head->output->weight, head->output->bias});
            return t;
        }

        ModelConfig config;
        Tensor stateMean, stateStd, mapMean, mapStd, outputMean, outputStd;
        torch::nn::Linear state{nullptr};
        MapEncoder occupancy{nullptr}, heuristic{nullptr};
        std::vector<Head> heads;
    };
    TORCH_MODULE(ManeuverNet);

    ManeuverNetworkModel exportModel(ManeuverNet &net)
    {
        ManeuverNetworkModel model(net->config);
        const std::vector<TensorSpec> specs = net->config.tensorSpecs();
        const std::vector<Tensor> tensors = net->modelTensors();
        if (tensors.size() != specs.size())
            throw std::logic_error("exportModel: the network has " + std::to_string(tensors.size()) +
                                   " tensors, the model file " + std::to_string(specs.size()));
        for (std::size_t i = 0; i < specs.size(); ++i)
        {
            const Tensor t = tensors[i].detach().to(torch::kFloat32).contiguous();
            const std::vector<std::int64_t> shape(specs[i].shape.begin(), specs[i].shape.end());
            if (t.sizes().vec() != shape)
                throw std::logic_error("exportModel: tensor " + specs[i].name + " has the wrong shape");
            std::copy(t.data_ptr<float>(), t.data_ptr<float>() + t.numel(), model.tensors[i].begin());
        }
        model.validate();
        return model;
    }

    ManeuverNet importModel(const ManeuverNetworkModel &model)
    {
        ManeuverNet net(model.config);
        torch::NoGradGuard noGrad;
        const std::vector<Tensor> tensors = net->modelTensors();
        for (std::size_t i = 0; i < tensors.size(); ++i)
        {
            Tensor t = tensors[i];
            t.copy_(torch::from_blob(const_cast<float *>(model.tensors[i].data()), t.sizes(), torch::kFloat32));
        }
        return net;
    }

    /// Runs the Eigen forward on `count` samples and returns the largest |difference| to torch's inference
    /// (clamped maneuvers and unclamped outputs both).
    double eigenTorchDifference(const ManeuverNetworkModel &model, ManeuverNet &net, const Tensor &s, const Tensor &o,
                                const Tensor &h)
    {
        torch::NoGradGuard noGrad;
        net->eval();
        Tensor unclamped;
        const Tensor expected = net->infer(s, o, h, &unclamped).contiguous();
        unclamped = unclamped.contiguous();
        ManeuverNetwork eigen(std::make_shared<const ManeuverNetworkModel>(model));
        const std::int64_t n = s.size(0), setValues = expected.size(1);
        const Tensor sc = s.contiguous(), oc = o.contiguous(), hc = h.contiguous();
        const auto clamped = expected.accessor<float, 2>(), raw = unclamped.accessor<float, 2>();
        std::vector<float> out(static_cast<std::size_t>(setValues));
        double worst = 0;
        for (std::int64_t i = 0; i < n; ++i)
        {
            eigen.forward(sc[i].data_ptr<float>(), oc[i].data_ptr<float>(), hc[i].data_ptr<float>(), out.data(),
                          model.config.setSize);
            for (std::int64_t j = 0; j < setValues; ++j)
            {
                worst = std::max(worst, std::abs(double(out[static_cast<std::size_t>(j)]) - clamped[i][j]));
                worst = std::max(worst, std::abs(double(eigen.unclampedOutputs()[j]) - raw[i][j]));
            }
        }
        return worst;
    }

    // ---- Training ------------------------------------------------------------------------------------------------

    struct TrainOptions
    {
        NetworkArchitecture architecture = NetworkArchitecture::FC;
        int epochs = 30;
        int batch = 256;
        double learningRate = 1e-3;
        std::uint32_t hidden = 128;
        double validation = 0.1;
        std::uint64_t seed = 1;
        int threads = 1;
        bool progress = true;  ///< progress bar and per-epoch lines on stderr
    };

    struct TrainResult
    {
        ManeuverNetworkModel model;  ///< the weights of the epoch with the best validation loss (else the last)
        std::vector<double> trainLoss, validationLoss, freeRunningLoss;  ///< per epoch; empty validation if none
        std::vector<double> freeRunningHeadLoss;  ///< of the exported epoch, per head (validation split)
        int exportedEpoch = 0;
        std::size_t trainSamples = 0, validationSamples = 0;
        double seconds = 0;
    };

    /// A one-line progress bar on stderr, redrawn at most 10 times a second; only on a terminal.
    class ProgressBar
    {
    public:
        explicit ProgressBar(bool enabled) : enabled_(enabled && isatty(STDERR_FILENO) != 0)
        {
        }
        void update(int epoch, int epochs, std::size_t done, std::size_t total, double elapsed, double totalElapsed,
                    double fractionOfAll)
        {
            if (!enabled_)
                return;
            const auto now = std::chrono::steady_clock::now();
            if (done != total && now - last_ < std::chrono::milliseconds(100))
                return;
            last_ = now;
            const int width = 30, filled = static_cast<int>(width * done / std::max<std::size_t>(total, 1));
            const double rate = elapsed > 0 ? done / elapsed : 0;
            const double eta = fractionOfAll > 0 ? totalElapsed * (1 - fractionOfAll) / fractionOfAll : 0;
            std::fprintf(stderr, "\repoch %d/%d [%s%s] %3d%% %7.0f batches/s  ETA %d:%02d ", epoch, epochs,
                         std::string(static_cast<std::size_t>(filled), '#').c_str(),
                         std::string(static_cast<std::size_t>(width - filled), '-').c_str(),
                         static_cast<int>(100 * done / std::max<std::size_t>(total, 1)), rate,
                         static_cast<int>(eta) / 60, static_cast<int>(eta) % 60);
            std::fflush(stderr);
        }
        void clear()
        {
            if (enabled_)
                std::fprintf(stderr, "\r%80s\r", "");
        }

    private:
        bool enabled_;
        std::chrono::steady_clock::time_point last_{};
    };

    /// Limits torch and OpenBLAS (which ignores torch's setting) to `threads`.
    void setThreads(int threads)
    {
        torch::set_num_threads(threads);
        using SetThreads = void (*)(int);
        if (auto *openblas = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
            openblas(threads);
    }

    /// Mean and standard deviation over the given rows of a row-major [rows x width] array, per column
    /// (perColumn) or over all values. A standard deviation below 1e-6 becomes 1 (a constant input or target).
    std::pair<std::vector<float>, std::vector<float>> moments(const std::vector<float> &data, std::size_t width,
                                                              const std::vector<std::int64_t> &rows, bool perColumn)
    {
        const std::size_t groups = perColumn ? width : 1;
        std::vector<double> sum(groups, 0.0), sumSq(groups, 0.0);
        for (std::int64_t r : rows)
            for (std::size_t j = 0; j < width; ++j)
            {
                const double v = data[static_cast<std::size_t>(r) * width + j];
                sum[perColumn ? j : 0] += v;
                sumSq[perColumn ? j : 0] += v * v;
            }
        std::vector<float> mean(groups), stdev(groups);
        const double count = static_cast<double>(rows.size()) * (perColumn ? 1.0 : static_cast<double>(width));
        for (std::size_t g = 0; g < groups; ++g)
        {
            const double m = sum[g] / count;
            const double s = std::sqrt(std::max(0.0, sumSq[g] / count - m * m));
            mean[g] = static_cast<float>(m);
            stdev[g] = s < 1e-6 ? 1.0f : static_cast<float>(s);
        }
        return {mean, stdev};
    }

    Tensor asTensor(const std::vector<float> &data, std::int64_t rows)
    {
        return torch::from_blob(const_cast<float *>(data.data()), {rows, static_cast<std::int64_t>(data.size()) / rows},
                                torch::kFloat32);
    }

    /// Trains on `data` (docs/learning.md, "Training"): split, normalise from the training split, Adam on the MSE
    /// of the teacher-forced heads in normalised output units; deterministic for a seed with one thread.
    TrainResult train(const Dataset &data, const TrainOptions &options)
    {
        const auto start = std::chrono::steady_clock::now();
        const DatasetHeader &header = data.header;
        const std::int64_t n = static_cast<std::int64_t>(header.sampleCount);
        if (n < 2)
            throw std::runtime_error("the data holds " + std::to_string(n) + " samples; training needs at least 2");
        setThreads(options.threads);
        torch::manual_seed(options.seed);

        ModelConfig config;
        config.architecture = options.architecture;
        config.maps = header.maps;
        config.stateFeatures = header.stateFeatures;
        config.setSize = header.setSize;
        config.minSteps = header.minSteps;
        config.maxSteps = header.maxSteps;
        config.propagationStep = header.propagationStep;
        config.maxAcceleration = header.maxAcceleration;
        config.headHidden = options.hidden;
        config.validate();

        // Split with our own Fisher-Yates shuffle, so the split does not depend on the standard library.
        std::vector<std::int64_t> order(static_cast<std::size_t>(n));
        for (std::int64_t i = 0; i < n; ++i)
            order[static_cast<std::size_t>(i)] = i;
        std::mt19937_64 rng(options.seed);
        for (std::size_t i = order.size() - 1; i > 0; --i)
            std::swap(order[i], order[rng() % (i + 1)]);
        const std::size_t validationCount =
            std::min(static_cast<std::size_t>(std::floor(options.validation * static_cast<double>(n))),
                     order.size() - 1);
        const std::vector<std::int64_t> validationRows(order.begin(),
                                                       order.begin() + static_cast<long>(validationCount));
        const std::vector<std::int64_t> trainRows(order.begin() + static_cast<long>(validationCount), order.end());

        ManeuverNet net(config);
        {
            torch::NoGradGuard noGrad;
            const std::size_t cells = config.mapCells(), setValues = 3 * config.setSize;
            auto [sm, ss] = moments(data.states, config.stateFeatures, trainRows, true);
            auto [om, os] = moments(data.occupancy, cells, trainRows, false);
            auto [hm, hs] = moments(data.heuristic, cells, trainRows, false);
            auto [mm, ms] = moments(data.maneuvers, setValues, trainRows, true);
            net->stateMean.copy_(torch::tensor(sm));
            net->stateStd.copy_(torch::tensor(ss));
            net->mapMean.copy_(torch::tensor(std::vector<float>{om[0], hm[0]}));
            net->mapStd.copy_(torch::tensor(std::vector<float>{os[0], hs[0]}));
            net->outputMean.copy_(torch::tensor(mm).view({config.setSize, 3}));
            net->outputStd.copy_(torch::tensor(ms).view({config.setSize, 3}));
        }

        const Tensor states = asTensor(data.states, n), occupancy = asTensor(data.occupancy, n),
                     heuristic = asTensor(data.heuristic, n), maneuvers = asTensor(data.maneuvers, n);
        const Tensor trainIndex = torch::tensor(trainRows, torch::kInt64);
        const Tensor validationIndex = torch::tensor(validationRows, torch::kInt64);
        const Tensor outputMean = net->outputMean.view({1, -1}).clone(),
                     outputStd = net->outputStd.view({1, -1}).clone();
        auto normalisedTarget = [&](const Tensor &m) { return (m - outputMean) / outputStd; };

        torch::optim::Adam optimiser(net->parameters(), torch::optim::AdamOptions(options.learningRate));
        TrainResult result;
        result.trainSamples = trainRows.size();
        result.validationSamples = validationRows.size();
        const std::int64_t batch = options.batch;
        const std::size_t batchesPerEpoch =
            static_cast<std::size_t>((static_cast<std::int64_t>(trainRows.size()) + batch - 1) / batch);
        ProgressBar bar(options.progress);
        double bestValidation = std::numeric_limits<double>::infinity();

        for (int epoch = 1; epoch <= options.epochs; ++epoch)
        {
            const auto epochStart = std::chrono::steady_clock::now();
            net->train();
            const Tensor permutation = trainIndex.index_select(0, torch::randperm(trainIndex.size(0), torch::kInt64));
            double lossSum = 0;
            for (std::size_t b = 0; b < batchesPerEpoch; ++b)
            {
                const std::int64_t from = static_cast<std::int64_t>(b) * batch;
                const Tensor idx = permutation.narrow(0, from, std::min(batch, permutation.size(0) - from));
                const Tensor m = maneuvers.index_select(0, idx);
                const Tensor z = net->teacherForced(states.index_select(0, idx), occupancy.index_select(0, idx),
                                                    heuristic.index_select(0, idx), m);
                const Tensor loss = torch::mse_loss(z, normalisedTarget(m));
                optimiser.zero_grad();
                loss.backward();
                optimiser.step();
                lossSum += loss.item<double>() * static_cast<double>(idx.size(0));
                const double elapsed =
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - epochStart).count();
                const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
                bar.update(epoch, options.epochs, b + 1, batchesPerEpoch, elapsed, total,
                           (epoch - 1 + double(b + 1) / batchesPerEpoch) / options.epochs);
            }
            result.trainLoss.push_back(lossSum / static_cast<double>(trainRows.size()));

            std::string line = "epoch " + std::to_string(epoch) + "/" + std::to_string(options.epochs);
            char buffer[160];
            std::snprintf(buffer, sizeof buffer, "  train %.5f", result.trainLoss.back());
            line += buffer;
            if (!validationRows.empty())
            {
                torch::NoGradGuard noGrad;
                net->eval();
                double teacher = 0, free = 0;
                Tensor perHead = torch::zeros({static_cast<std::int64_t>(config.setSize)}, torch::kFloat64);
                for (std::int64_t from = 0; from < validationIndex.size(0); from += 4096)
                {
                    const Tensor idx =
                        validationIndex.narrow(0, from, std::min<std::int64_t>(4096, validationIndex.size(0) - from));
                    const Tensor s = states.index_select(0, idx), o = occupancy.index_select(0, idx),
                                 h = heuristic.index_select(0, idx), m = maneuvers.index_select(0, idx);
                    const double w = static_cast<double>(idx.size(0));
                    teacher += torch::mse_loss(net->teacherForced(s, o, h, m), normalisedTarget(m)).item<double>() * w;
                    const Tensor error = (normalisedTarget(net->infer(s, o, h)) - normalisedTarget(m)).pow(2);
                    free += error.mean().item<double>() * w;
                    perHead += error.view({error.size(0), -1, 3}).sum(at::IntArrayRef{0, 2}).to(torch::kFloat64) / 3.0;
                }
                result.validationLoss.push_back(teacher / static_cast<double>(validationRows.size()));
                result.freeRunningLoss.push_back(free / static_cast<double>(validationRows.size()));
                std::snprintf(buffer, sizeof buffer, "  validation %.5f  (free-running %.5f)",
                              result.validationLoss.back(), result.freeRunningLoss.back());
                line += buffer;
                if (result.validationLoss.back() < bestValidation)
                {
                    bestValidation = result.validationLoss.back();
                    result.model = exportModel(net);
                    result.exportedEpoch = epoch;
                    perHead /= static_cast<double>(validationRows.size());
                    result.freeRunningHeadLoss.assign(perHead.data_ptr<double>(),
                                                      perHead.data_ptr<double>() + perHead.numel());
                    line += "  *";
                }
            }
            else
            {
                result.model = exportModel(net);
                result.exportedEpoch = epoch;
            }
            std::snprintf(buffer, sizeof buffer, "  %.1f s",
                          std::chrono::duration<double>(std::chrono::steady_clock::now() - epochStart).count());
            line += buffer;
            if (options.progress)
            {
                bar.clear();
                std::fprintf(stderr, "%s\n", line.c_str());
            }
        }
        result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return result;
    }

    // ---- Self-test -----------------------------------------------------------------------------------------------

    bool check(bool ok, const std::string &what)
    {
        std::printf("%s: %s\n", ok ? "ok  " : "FAIL", what.c_str());
        return ok;
    }

    std::string format(const char *fmt, double value)
    {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, fmt, value);
        return buffer;
    }

    /// Random raw inputs like the real ones: state features in [-1, 1], binary occupancy, heuristic in [-4, 4] s.
    std::array<Tensor, 3> randomInputs(const ModelConfig &c, std::int64_t count)
    {
        const std::int64_t cells = c.mapCells();
        return {torch::rand({count, c.stateFeatures}) * 2 - 1, (torch::rand({count, cells}) < 0.3).to(torch::kFloat32),
                torch::rand({count, cells}) * 8 - 4};
    }

    /// A synthetic data set whose curated sets are a smooth function of the inputs (so it can be learned).
    Dataset syntheticDataset(std::uint32_t mapSize, std::int64_t count)
    {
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
        const Tensor m = torch::cat(set, 1).contiguous();
        auto copy = [](const Tensor &t) {
            const Tensor c = t.contiguous();
            return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
        };
        d.states = copy(s);
        d.occupancy = copy(o);
        d.heuristic = copy(h);
        d.maneuvers = copy(m);
        return d;
    }

    int selfTest()
    {
        setThreads(1);
        bool ok = true;
        const std::string dir = std::filesystem::temp_directory_path().string();

        // 1. Random torch networks, exported through a model file, against the Eigen forward.
        for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
            for (const std::uint32_t side : {16u, 32u, 9u})
            {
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
                const std::string path = dir + "/ompl_dirt_train_self_test_" + std::to_string(::getpid()) + ".model";
                saveModelFile(path, exportModel(net));
                const ManeuverNetworkModel loaded = loadModelFile(path);
                std::remove(path.c_str());
                auto [s, o, h] = randomInputs(c, 64);
                const std::string label = architectureName(arch) + " N=" + std::to_string(side);
                const double diff = eigenTorchDifference(loaded, net, s, o, h);
                ok &= check(diff <= 1e-5, label + ": Eigen forward vs libtorch on 64 random inputs, max |diff| " +
                                              format("%.2g", diff) + " <= 1e-5");
                ManeuverNet reimported = importModel(loaded);
                ok &= check(eigenTorchDifference(loaded, reimported, s, o, h) <= 1e-5,
                            label + ": model file -> torch import reproduces the network");
            }

        // 2. Training on a synthetic data set: the loss falls, a seed fixes the result, the export matches torch.
        const Dataset data = syntheticDataset(12, 3000);
        for (const NetworkArchitecture arch : {NetworkArchitecture::FC, NetworkArchitecture::Conv})
        {
            TrainOptions options;
            options.architecture = arch;
            options.epochs = 4;
            options.batch = 128;
            options.seed = 7;
            options.progress = false;
            const TrainResult a = train(data, options);
            const std::string label = architectureName(arch) + " training";
            ok &= check(a.trainLoss.back() < 0.7 * a.trainLoss.front(),
                        label + ": training loss " + format("%.4f", a.trainLoss.front()) + " -> " +
                            format("%.4f", a.trainLoss.back()));
            ok &= check(a.validationLoss.size() == 4 && a.validationSamples == 300,
                        label + ": validation split of 10% reported per epoch");
            const TrainResult b = train(data, options);
            ok &= check(serializeModel(a.model) == serializeModel(b.model), label + ": same seed, same model file");
            options.seed = 8;
            const TrainResult other = train(data, options);
            ok &=
                check(serializeModel(a.model) != serializeModel(other.model), label + ": another seed, another model");
            ManeuverNet net = importModel(a.model);
            auto [s, o, h] = randomInputs(a.model.config, 64);
            const double diff = eigenTorchDifference(a.model, net, s, o, h);
            ok &= check(diff <= 1e-5, label + ": trained model, Eigen vs libtorch max |diff| " + format("%.2g", diff));
        }
        std::printf("%s\n", ok ? "self-test passed" : "self-test FAILED");
        return ok ? 0 : 1;
    }

    // ---- Command line ----------------------------------------------------------------------------------------------

    using cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_train";

    const char *kUsage =
        "usage: ompl_dirt_train --data FILE... --arch fc|conv --out MODEL [--epochs 30] [--batch 256] [--lr 1e-3]\n"
        "                       [--hidden 128] [--validation 0.1] [--seed 1] [--threads 1]\n"
        "       ompl_dirt_train --self-test\n"
        "Trains the maneuver network on curated data files (ompl_dirt_collect) and writes a model file for the\n"
        "learned samplers. See docs/learning.md.\n"
        "Exit status: 0 done; 1 failure while training or writing; 2 bad command line or data file.\n";

    struct CommandLine
    {
        std::vector<std::string> data;
        std::string out;
        TrainOptions train;
        bool archGiven = false, selfTest = false, help = false;
    };

    long long integerArgument(const std::string &flag, const std::string &text, long long lo, long long hi)
    {
        char *end = nullptr;
        errno = 0;
        const long long v = std::strtoll(text.c_str(), &end, 10);
        if (text.empty() || *end != '\0' || errno != 0 || v < lo || v > hi)
            throw UsageError(flag + " needs an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) +
                             "], got '" + text + "'");
        return v;
    }

    double realArgument(const std::string &flag, const std::string &text, double lo, double hi, bool openHigh)
    {
        char *end = nullptr;
        const double v = std::strtod(text.c_str(), &end);
        if (text.empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi || (openHigh && v >= hi))
            throw UsageError(flag + " needs a number in [" + format("%g", lo) + ", " + format("%g", hi) +
                             (openHigh ? ")" : "]") + ", got '" + text + "'");
        return v;
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine cl;
        std::vector<std::string> args(argv + 1, argv + argc);
        for (std::size_t i = 0; i < args.size(); ++i)
        {
            const std::string &flag = args[i];
            auto value = [&]() -> std::string {
                if (i + 1 >= args.size() || args[i + 1].compare(0, 2, "--") == 0)
                    throw UsageError(flag + " needs a value");
                return args[++i];
            };
            if (flag == "--help" || flag == "-h")
                cl.help = true;
            else if (flag == "--self-test")
                cl.selfTest = true;
            else if (flag == "--data")
            {
                cl.data.push_back(value());
                while (i + 1 < args.size() && args[i + 1].compare(0, 2, "--") != 0)
                    cl.data.push_back(args[++i]);
            }
            else if (flag == "--arch")
            {
                const std::string arch = value();
                if (arch != "fc" && arch != "conv")
                    throw UsageError("--arch must be fc or conv, got '" + arch + "'");
                cl.train.architecture = arch == "fc" ? NetworkArchitecture::FC : NetworkArchitecture::Conv;
                cl.archGiven = true;
            }
            else if (flag == "--out")
                cl.out = value();
            else if (flag == "--epochs")
                cl.train.epochs = static_cast<int>(integerArgument(flag, value(), 1, 100000));
            else if (flag == "--batch")
                cl.train.batch = static_cast<int>(integerArgument(flag, value(), 1, 1 << 20));
            else if (flag == "--lr")
                cl.train.learningRate = realArgument(flag, value(), 1e-12, 10, false);
            else if (flag == "--hidden")
                cl.train.hidden = static_cast<std::uint32_t>(integerArgument(flag, value(), 1, 16384));
            else if (flag == "--validation")
                cl.train.validation = realArgument(flag, value(), 0, 1, true);
            else if (flag == "--seed")
                cl.train.seed = static_cast<std::uint64_t>(
                    integerArgument(flag, value(), 0, std::numeric_limits<std::int64_t>::max()));
            else if (flag == "--threads")
                cl.train.threads = static_cast<int>(integerArgument(flag, value(), 1, 256));
            else
                throw UsageError("unknown argument '" + flag + "' (see --help)");
        }
        if (cl.help || cl.selfTest)
            return cl;
        if (cl.data.empty())
            throw UsageError("--data needs at least one data file");
        if (!cl.archGiven)
            throw UsageError("--arch fc|conv is required");
        if (cl.out.empty())
            throw UsageError("--out MODEL is required");
        return cl;
    }

    /// The command line for the model's provenance comment; a --data list of more than 4 files is shortened to its
    /// count, first and last file.
    std::string commandText(int argc, char **argv)
    {
        std::string text = "ompl_dirt_train";
        for (int i = 1; i < argc; ++i)
        {
            text += std::string(" ") + argv[i];
            if (std::string(argv[i]) != "--data")
                continue;
            int end = i + 1;
            while (end < argc && std::string(argv[end]).compare(0, 2, "--") != 0)
                ++end;
            if (end - i - 1 > 4)
            {
                text += " <" + std::to_string(end - i - 1) + " files: " + argv[i + 1] + " ... " + argv[end - 1] + ">";
                i = end - 1;
            }
        }
        return text;
    }

    /// Trains on the data files of `cl` and writes the model file; `commandLine` goes into its provenance comment.
    void trainAndSave(const CommandLine &cl, const std::string &commandLine)
    {
        // Input problems are usage errors (exit 2), found before any training time is spent.
        Dataset data;
        try
        {
            const std::filesystem::path out = std::filesystem::absolute(cl.out);
            if (access(out.parent_path().c_str(), W_OK) != 0 || std::filesystem::is_directory(out))
                throw UsageError("--out " + cl.out + ": cannot write a file there");
            data = readDatasets(cl.data);
        }
        catch (const DatasetError &e)
        {
            throw UsageError(e.what());
        }
        const DatasetHeader &h = data.header;
        std::fprintf(stderr, "%llu samples from %zu file(s): maps %ux%u at %g m (%s frame), sets of %u, steps %u..%u\n",
                     static_cast<unsigned long long>(h.sampleCount), cl.data.size(), h.maps.size, h.maps.size,
                     h.maps.resolution, h.maps.robotFrame ? "robot" : "world", h.setSize, h.minSteps, h.maxSteps);
        TrainResult result = train(data, cl.train);

        // The planner will run the Eigen forward: check it against torch on held-out inputs before saving.
        {
            ManeuverNet net = importModel(result.model);
            const std::int64_t n = static_cast<std::int64_t>(h.sampleCount);
            const Tensor idx = torch::arange(n - std::min<std::int64_t>(n, 256), n, torch::kInt64);
            const double diff =
                eigenTorchDifference(result.model, net, asTensor(data.states, n).index_select(0, idx),
                                     asTensor(data.occupancy, n).index_select(0, idx),
                                     asTensor(data.heuristic, n).index_select(0, idx));
            if (diff > 1e-5)
                throw std::runtime_error("the Eigen forward differs from libtorch by " + format("%.3g", diff));
            std::fprintf(stderr, "Eigen forward vs libtorch on %lld data samples: max |diff| %.2g\n",
                         static_cast<long long>(idx.size(0)), diff);
        }

        result.model.comments.push_back("trained by: " + commandLine);
        std::ostringstream summary;
        summary << "samples " << result.trainSamples << " train + " << result.validationSamples
                << " validation; exported epoch " << result.exportedEpoch << " of " << cl.train.epochs
                << "; train loss " << result.trainLoss[static_cast<std::size_t>(result.exportedEpoch - 1)];
        if (!result.validationLoss.empty())
            summary << ", validation loss " << result.validationLoss[static_cast<std::size_t>(result.exportedEpoch - 1)]
                    << ", free-running " << result.freeRunningLoss[static_cast<std::size_t>(result.exportedEpoch - 1)];
        if (!result.freeRunningHeadLoss.empty())
        {
            summary << " (per head:";
            for (double loss : result.freeRunningHeadLoss)
                summary << ' ' << loss;
            summary << ')';
        }
        result.model.comments.push_back(summary.str());
        std::fprintf(stderr, "%s\n", summary.str().c_str());
        saveModelFile(cl.out, result.model);
        std::printf("wrote %s: %s, %zu parameters, epoch %d, %.1f s\n", cl.out.c_str(),
                    architectureName(result.model.config.architecture).c_str(),
                    result.model.config.parameterCount(), result.exportedEpoch, result.seconds);
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runReportingErrors(kProgram, cli::kExitFailure, [&] {
        const CommandLine cl = parseCommandLine(argc, argv);
        if (cl.help)
        {
            std::fputs(kUsage, stdout);
            return cli::kExitOk;
        }
        if (cl.selfTest)
            return selfTest();
        trainAndSave(cl, commandText(argc, argv));
        return cli::kExitOk;
    });
}
