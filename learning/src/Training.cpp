#include "Training.h"

#include "ManeuverNet.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>

namespace ompl_dirt::training
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        double secondsSince(Clock::time_point start)
        {
            return std::chrono::duration<double>(Clock::now() - start).count();
        }

        std::string format(const char *fmt, double value)
        {
            char buffer[64];
            std::snprintf(buffer, sizeof buffer, fmt, value);
            return buffer;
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
            return torch::from_blob(const_cast<float *>(data.data()),
                                    {rows, static_cast<std::int64_t>(data.size()) / rows}, torch::kFloat32);
        }

        ModelConfig configFor(const DatasetHeader &header, const TrainOptions &options)
        {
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
            return config;
        }

        /// The validation rows first, then the training rows, by our own Fisher-Yates shuffle, so that the split
        /// does not depend on the standard library.
        std::pair<std::vector<std::int64_t>, std::vector<std::int64_t>> split(std::int64_t n,
                                                                              const TrainOptions &options)
        {
            std::vector<std::int64_t> order(static_cast<std::size_t>(n));
            for (std::int64_t i = 0; i < n; ++i)
                order[static_cast<std::size_t>(i)] = i;
            std::mt19937_64 rng(options.seed);
            for (std::size_t i = order.size() - 1; i > 0; --i)
                std::swap(order[i], order[rng() % (i + 1)]);
            const std::size_t validationCount = std::min(
                static_cast<std::size_t>(std::floor(options.validation * static_cast<double>(n))), order.size() - 1);
            return {std::vector<std::int64_t>(order.begin(), order.begin() + static_cast<long>(validationCount)),
                    std::vector<std::int64_t>(order.begin() + static_cast<long>(validationCount), order.end())};
        }

        /// The normalisation buffers from the training rows.
        void normalise(ManeuverNet &net, const Dataset &data, const std::vector<std::int64_t> &trainRows)
        {
            const ModelConfig &config = net->config;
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

        /// The samples as tensors (views of the data set, which must outlive them).
        struct Samples
        {
            Tensor states, occupancy, heuristic, maneuvers;
        };

        /// Losses on the validation rows: teacher-forced, free-running, and free-running per head (summed).
        struct ValidationLoss
        {
            double teacher = 0, free = 0;
            Tensor perHead;
        };

        ValidationLoss validate(ManeuverNet &net, const Samples &d, const Tensor &validationIndex,
                                const std::function<Tensor(const Tensor &)> &normalisedTarget)
        {
            torch::NoGradGuard noGrad;
            net->eval();
            ValidationLoss loss;
            loss.perHead = torch::zeros({static_cast<std::int64_t>(net->config.setSize)}, torch::kFloat64);
            for (std::int64_t from = 0; from < validationIndex.size(0); from += 4096)
            {
                const Tensor idx =
                    validationIndex.narrow(0, from, std::min<std::int64_t>(4096, validationIndex.size(0) - from));
                const Tensor s = d.states.index_select(0, idx), o = d.occupancy.index_select(0, idx),
                             h = d.heuristic.index_select(0, idx), m = d.maneuvers.index_select(0, idx);
                const double w = static_cast<double>(idx.size(0));
                loss.teacher += torch::mse_loss(net->teacherForced(s, o, h, m), normalisedTarget(m)).item<double>() * w;
                const Tensor error = (normalisedTarget(net->infer(s, o, h)) - normalisedTarget(m)).pow(2);
                loss.free += error.mean().item<double>() * w;
                loss.perHead += error.view({error.size(0), -1, 3}).sum(at::IntArrayRef{0, 2}).to(torch::kFloat64) / 3.0;
            }
            const double count = static_cast<double>(validationIndex.size(0));
            loss.teacher /= count;
            loss.free /= count;
            loss.perHead /= count;
            return loss;
        }
    }  // namespace

    TrainResult train(const Dataset &data, const TrainOptions &options, const TrainObserver &observer)
    {
        const auto start = Clock::now();
        const std::int64_t n = static_cast<std::int64_t>(data.header.sampleCount);
        if (n < 2)
            throw std::runtime_error("the data holds " + std::to_string(n) + " samples; training needs at least 2");
        setThreads(options.threads);
        torch::manual_seed(options.seed);
        const ModelConfig config = configFor(data.header, options);
        const auto [validationRows, trainRows] = split(n, options);
        ManeuverNet net(config);
        normalise(net, data, trainRows);

        const Samples d{asTensor(data.states, n), asTensor(data.occupancy, n), asTensor(data.heuristic, n),
                        asTensor(data.maneuvers, n)};
        const Tensor trainIndex = torch::tensor(trainRows, torch::kInt64);
        const Tensor validationIndex = torch::tensor(validationRows, torch::kInt64);
        const Tensor outputMean = net->outputMean.view({1, -1}).clone(),
                     outputStd = net->outputStd.view({1, -1}).clone();
        const auto normalisedTarget = [&](const Tensor &m) { return (m - outputMean) / outputStd; };

        torch::optim::Adam optimiser(net->parameters(), torch::optim::AdamOptions(options.learningRate));
        TrainResult result;
        result.trainSamples = trainRows.size();
        result.validationSamples = validationRows.size();
        const std::int64_t batch = options.batch;
        BatchProgress progress;
        progress.epochs = options.epochs;
        progress.batches = static_cast<std::size_t>((static_cast<std::int64_t>(trainRows.size()) + batch - 1) / batch);
        double bestValidation = std::numeric_limits<double>::infinity();

        for (int epoch = 1; epoch <= options.epochs; ++epoch)
        {
            const auto epochStart = Clock::now();
            net->train();
            const Tensor permutation = trainIndex.index_select(0, torch::randperm(trainIndex.size(0), torch::kInt64));
            double lossSum = 0;
            progress.epoch = epoch;
            for (std::size_t b = 0; b < progress.batches; ++b)
            {
                const std::int64_t from = static_cast<std::int64_t>(b) * batch;
                const Tensor idx = permutation.narrow(0, from, std::min(batch, permutation.size(0) - from));
                const Tensor m = d.maneuvers.index_select(0, idx);
                const Tensor z = net->teacherForced(d.states.index_select(0, idx), d.occupancy.index_select(0, idx),
                                                    d.heuristic.index_select(0, idx), m);
                const Tensor loss = torch::mse_loss(z, normalisedTarget(m));
                optimiser.zero_grad();
                loss.backward();
                optimiser.step();
                lossSum += loss.item<double>() * static_cast<double>(idx.size(0));
                progress.batch = b + 1;
                progress.epochSeconds = secondsSince(epochStart);
                progress.seconds = secondsSince(start);
                progress.fractionOfAll =
                    (epoch - 1 + double(b + 1) / static_cast<double>(progress.batches)) / options.epochs;
                if (observer.batchDone)
                    observer.batchDone(progress);
            }
            result.trainLoss.push_back(lossSum / static_cast<double>(trainRows.size()));

            std::string line = "epoch " + std::to_string(epoch) + "/" + std::to_string(options.epochs) + "  train " +
                               format("%.5f", result.trainLoss.back());
            if (!validationRows.empty())
            {
                const ValidationLoss loss = validate(net, d, validationIndex, normalisedTarget);
                result.validationLoss.push_back(loss.teacher);
                result.freeRunningLoss.push_back(loss.free);
                line += "  validation " + format("%.5f", loss.teacher) + "  (free-running " +
                        format("%.5f", loss.free) + ")";
                if (loss.teacher < bestValidation)
                {
                    bestValidation = loss.teacher;
                    result.model = exportModel(net);
                    result.exportedEpoch = epoch;
                    result.freeRunningHeadLoss.assign(loss.perHead.data_ptr<double>(),
                                                      loss.perHead.data_ptr<double>() + loss.perHead.numel());
                    line += "  *";
                }
            }
            else
            {
                result.model = exportModel(net);
                result.exportedEpoch = epoch;
            }
            line += "  " + format("%.1f", secondsSince(epochStart)) + " s";
            if (observer.line)
                observer.line(line);
        }
        result.seconds = secondsSince(start);
        return result;
    }

    namespace
    {
        /// The planner will run the Eigen forward: it must match torch on the last (at most 256) data samples.
        void checkEigenForward(const TrainResult &result, const Dataset &data, const TrainObserver &observer)
        {
            ManeuverNet net = importModel(result.model);
            const std::int64_t n = static_cast<std::int64_t>(data.header.sampleCount);
            const Tensor idx = torch::arange(n - std::min<std::int64_t>(n, 256), n, torch::kInt64);
            const double diff = eigenTorchDifference(result.model, net, asTensor(data.states, n).index_select(0, idx),
                                                     asTensor(data.occupancy, n).index_select(0, idx),
                                                     asTensor(data.heuristic, n).index_select(0, idx));
            if (diff > 1e-5)
                throw std::runtime_error("the Eigen forward differs from libtorch by " + format("%.3g", diff));
            if (observer.line)
                observer.line("Eigen forward vs libtorch on " + std::to_string(idx.size(0)) +
                              " data samples: max |diff| " + format("%.2g", diff));
        }

        std::string summaryOf(const TrainResult &result, int epochs)
        {
            const std::size_t e = static_cast<std::size_t>(result.exportedEpoch - 1);
            std::ostringstream summary;
            summary << "samples " << result.trainSamples << " train + " << result.validationSamples
                    << " validation; exported epoch " << result.exportedEpoch << " of " << epochs << "; train loss "
                    << result.trainLoss[e];
            if (!result.validationLoss.empty())
                summary << ", validation loss " << result.validationLoss[e] << ", free-running "
                        << result.freeRunningLoss[e];
            if (!result.freeRunningHeadLoss.empty())
            {
                summary << " (per head:";
                for (double loss : result.freeRunningHeadLoss)
                    summary << ' ' << loss;
                summary << ')';
            }
            return summary.str();
        }
    }  // namespace

    TrainResult trainModelFile(const std::vector<std::string> &dataFiles, const std::string &out,
                               const TrainOptions &options, const std::string &provenance,
                               const TrainObserver &observer)
    {
        const Dataset data = readDatasets(dataFiles);
        const DatasetHeader &h = data.header;
        char buffer[256];
        std::snprintf(buffer, sizeof buffer, "%llu samples from %zu file(s): maps %s, sets of %u, steps %u..%u",
                      static_cast<unsigned long long>(h.sampleCount), dataFiles.size(),
                      describeLocalMaps(h.maps).c_str(), h.setSize, h.minSteps, h.maxSteps);
        if (observer.line)
            observer.line(buffer);
        TrainResult result = train(data, options, observer);
        checkEigenForward(result, data, observer);
        result.model.comments.push_back("trained by: " + provenance);
        const std::string summary = summaryOf(result, options.epochs);
        result.model.comments.push_back(summary);
        if (observer.line)
            observer.line(summary);
        saveModelFile(out, result.model);
        return result;
    }
}  // namespace ompl_dirt::training
