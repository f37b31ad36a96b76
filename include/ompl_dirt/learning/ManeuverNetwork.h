#pragma once

#include "ompl_dirt/learning/ModelFile.h"

#include <cstddef>
#include <memory>
#include <vector>

namespace ompl_dirt
{
    /// @anchor ManeuverNetwork
    /// The planner-side forward pass of a maneuver network, in float32 with Eigen: the immutable model (shared)
    /// plus this object's preallocated work buffers, so forward() allocates nothing. The computation is the one
    /// docs/learning.md ("Model files") defines and referenceForward() spells out with plain loops:
    ///   x* = ReLU(F_x(standardised state)), o* = F_o(standardised o_local), h* = F_h(standardised h_local);
    ///   u^0 = F^0([x*, o*, h*]), u^k = F^k([x*, o*, m^0 .. m^{k-1}]) for k >= 1, each F^k = Linear-ReLU-Linear;
    ///   m^k = clamp(output.mean_k + output.std_k * u^k) to [-1, 1] x [-1, 1] x [0, 1].
    /// Conv encoders run as im2col + matrix products.
    /// Copyable (a copy shares the model and owns new buffers); not thread-safe: one per thread.
    class ManeuverNetwork
    {
    public:
        /// `model` must be valid (loadModelFile() guarantees it); throws std::invalid_argument otherwise.
        explicit ManeuverNetwork(std::shared_ptr<const ManeuverNetworkModel> model);

        const ManeuverNetworkModel &model() const
        {
            return *model_;
        }
        const ModelConfig &config() const
        {
            return model_->config;
        }

        /// Predicts the first `heads` maneuvers of the set (1 .. setSize; Exploit mode needs only the first).
        /// @param state      stateFeatures raw state features (LocalMapExtractor::stateFeatures)
        /// @param occupancy  N*N raw o_local, row-major
        /// @param heuristic  N*N raw h_local (s), row-major
        /// @param maneuvers  out: heads x 3 values (a_left / a_max, a_right / a_max in [-1, 1], duration fraction
        ///                   in [0, 1])
        void forward(const float *state, const float *occupancy, const float *heuristic, float *maneuvers,
                     std::size_t heads);

        /// The denormalised outputs of the last forward() before clamping (heads x 3), for tests.
        const float *unclampedOutputs() const
        {
            return raw_.data();
        }

    private:
        struct Dense
        {
            const float *weight = nullptr;  ///< out x in, row-major
            const float *bias = nullptr;    ///< out
            int out = 0, in = 0;
        };
        struct Conv
        {
            Dense layer;  ///< weight out_channels x (in_channels * 9)
            std::vector<int> gather;  ///< (in_channels * 9) x positions source indices; padding -> a zero slot
            int positions = 0;
        };
        struct MapEncoder
        {
            Dense dense;       ///< FC: the layer; Conv: the linear layer after the convolutions
            Conv conv1, conv2; ///< Conv only
        };

        Dense dense(const std::string &prefix) const;
        Conv conv(const std::string &prefix, int inChannels, int inSide) const;
        /// Standardises `map` with channel `channel` and encodes it into `out` (mapEncoderWidth values).
        void encodeMap(const MapEncoder &encoder, const float *map, int channel, float *out);

        std::shared_ptr<const ManeuverNetworkModel> model_;
        const float *stateMean_, *stateStd_, *mapMean_, *mapStd_, *outputMean_, *outputStd_;
        Dense state_;
        MapEncoder occupancy_, heuristic_;
        std::vector<Dense> hidden_, output_;  ///< per head

        // Work buffers, sized at construction.
        std::vector<float> stateIn_;  ///< standardised state
        std::vector<float> mapIn_;    ///< standardised map, N*N + a zero slot for the convolution padding
        std::vector<float> cols_;     ///< im2col matrix (the larger of the two convolutions)
        std::vector<float> conv1Out_; ///< C1 x positions + a zero slot
        std::vector<float> conv2Out_; ///< C2 x positions
        std::vector<float> head0In_;  ///< [x*, o*, h*]
        std::vector<float> chainIn_;  ///< [x*, o*, m^0, m^1, ...]
        std::vector<float> hiddenOut_; ///< a head's hidden layer
        std::vector<float> headOut_;  ///< a head's 3 outputs
        std::vector<float> raw_;      ///< setSize x 3, before clamping
    };

    /// The same function as ManeuverNetwork::forward() for all setSize heads, written as plain loops with
    /// double accumulation (direct convolution, explicit concatenation): slow, allocating, and easy to check
    /// by eye. Used by tests to validate the fast path.
    /// @param maneuvers out: setSize x 3 (clamped)
    /// @param unclamped out, optional: setSize x 3 before clamping
    void referenceForward(const ManeuverNetworkModel &model, const float *state, const float *occupancy,
                          const float *heuristic, float *maneuvers, float *unclamped = nullptr);
}  // namespace ompl_dirt
