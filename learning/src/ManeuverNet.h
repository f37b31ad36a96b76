#pragma once

// The maneuver network of docs/learning.md as libtorch modules, and its export to and import from the model file
// (ManeuverNetworkModel) that the planner's Eigen forward (ManeuverNetwork) runs without torch.

#include "ompl_dirt/learning/ModelFile.h"

#include <torch/torch.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace ompl_dirt::training
{
    using torch::Tensor;

    /// F_o or F_h: FC = Linear + ReLU on the flattened map; Conv = two 3x3 stride-2 (padding 1) conv + ReLU, then
    /// Linear + ReLU on the flattened [channels, side, side] features.
    struct MapEncoderImpl : torch::nn::Module
    {
        explicit MapEncoderImpl(const ModelConfig &c);
        /// map: [B, N*N] standardised, row-major cells. Returns [B, mapEncoderWidth].
        Tensor forward(const Tensor &map);

        bool conv_;
        std::int64_t side_;
        torch::nn::Linear linear{nullptr};
        torch::nn::Conv2d conv1{nullptr}, conv2{nullptr};
    };
    TORCH_MODULE(MapEncoder);

    /// F^k: Linear(-> hidden) + ReLU + Linear(-> 3).
    struct HeadImpl : torch::nn::Module
    {
        HeadImpl(std::int64_t inputs, std::int64_t hiddenUnits);
        Tensor forward(const Tensor &x);

        torch::nn::Linear hidden, output;
    };
    TORCH_MODULE(Head);

    /// The paper's computation graph (docs/learning.md): encoders F_x, F_o, F_h, chained heads F^0 .. F^{S-1}.
    /// Inputs are raw; the normalisation buffers standardise them. Head outputs are in normalised output units
    /// z; a maneuver is output_mean + output_std * z.
    struct ManeuverNetImpl : torch::nn::Module
    {
        explicit ManeuverNetImpl(const ModelConfig &c);

        /// [x*, o*] and h* for a batch: state [B, F], occupancy and heuristic [B, N*N], raw.
        std::pair<Tensor, Tensor> encode(const Tensor &s, const Tensor &o, const Tensor &h);
        /// Training: head k sees the curated maneuvers 0 .. k-1 (teacher forcing). maneuvers [B, 3S] in
        /// maneuver units; returns the heads' outputs z [B, 3S] in normalised units.
        Tensor teacherForced(const Tensor &s, const Tensor &o, const Tensor &h, const Tensor &maneuvers);
        /// Inference, as the planner runs it: head k sees the network's own clamped maneuvers 0 .. k-1.
        /// Returns the clamped maneuvers [B, 3S]; `unclamped` (optional) receives them before clamping.
        Tensor infer(const Tensor &s, const Tensor &o, const Tensor &h, Tensor *unclamped = nullptr);
        /// Every tensor in ModelConfig::tensorSpecs() order, so export and import are one loop each.
        std::vector<Tensor> modelTensors();

        ModelConfig config;
        Tensor stateMean, stateStd, mapMean, mapStd, outputMean, outputStd;
        torch::nn::Linear state{nullptr};
        MapEncoder occupancy{nullptr}, heuristic{nullptr};
        std::vector<Head> heads;
    };
    TORCH_MODULE(ManeuverNet);

    /// The network's weights as a model file's tensors; throws std::logic_error if they do not fit its config.
    ManeuverNetworkModel exportModel(ManeuverNet &net);
    /// A network holding the model's weights.
    ManeuverNet importModel(const ManeuverNetworkModel &model);

    /// Runs the Eigen forward of `model` on the batch (s [B, F], o and h [B, N*N]) and returns the largest
    /// |difference| to torch's inference with `net` (clamped maneuvers and unclamped outputs both).
    double eigenTorchDifference(const ManeuverNetworkModel &model, ManeuverNet &net, const Tensor &s, const Tensor &o,
                                const Tensor &h);

    /// Limits torch and OpenBLAS (which ignores torch's setting) to `threads`.
    void setThreads(int threads);
}  // namespace ompl_dirt::training
