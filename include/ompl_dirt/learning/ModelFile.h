#pragma once

#include "ompl_dirt/learning/LocalMaps.h"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// How F_o and F_h encode the local maps (the paper's two variants).
    enum class NetworkArchitecture
    {
        FC,   ///< one fully connected layer + ReLU on the flattened N x N map
        Conv  ///< two 3x3 stride-2 convolutions (padding 1) + ReLU, then a fully connected layer + ReLU
    };

    /// "FC" or "Conv" (the sampler names use it).
    std::string architectureName(NetworkArchitecture architecture);

    /// Name and shape of one tensor of a model, outermost dimension first (PyTorch's order); stored row-major.
    struct TensorSpec
    {
        std::string name;
        std::vector<std::uint32_t> shape;

        /// Number of float32 values (product of the dimensions).
        std::size_t size() const;
    };

    /// Everything a model file records besides the weights: architecture, layer widths, the map geometry and
    /// the scaling between network outputs and maneuvers. Together these fix every tensor's shape
    /// (tensorSpecs()). Plain value type; defaults give the network docs/learning.md describes.
    struct ModelConfig
    {
        NetworkArchitecture architecture = NetworkArchitecture::FC;
        LocalMapParameters maps;                          ///< geometry of o_local and h_local (N x N)
        std::uint32_t stateFeatures = kStateFeatureCount; ///< inputs of F_x
        std::uint32_t setSize = 5;                        ///< heads F^0 .. F^{setSize-1}, one maneuver each
        std::uint32_t minSteps = 1;                       ///< duration fraction 0 maps to this many steps
        std::uint32_t maxSteps = 50;                      ///< duration fraction 1 maps to this many steps
        double propagationStep = 0.1;                     ///< s per step (the data's; the sampler checks it)
        double maxAcceleration = 0.2;                     ///< m/s^2: an output of 1 is this tread acceleration
        std::uint32_t stateEncoderWidth = 32;             ///< outputs of F_x (x*)
        std::uint32_t mapEncoderWidth = 64;               ///< outputs of F_o and of F_h (o*, h*)
        std::uint32_t headHidden = 128;                   ///< hidden ReLU units of each head F^k
        std::uint32_t convChannels1 = 8;                  ///< Conv only: channels of the first convolution
        std::uint32_t convChannels2 = 16;                 ///< Conv only: channels of the second convolution

        /// Throws std::invalid_argument naming the first field out of range.
        void validate() const;

        /// N * N.
        std::uint32_t mapCells() const
        {
            return maps.size * maps.size;
        }
        /// Side of the feature map after the first (layer 1) or second (layer 2) stride-2 convolution:
        /// floor((n - 1) / 2) + 1 of the previous side.
        std::uint32_t convSide(int layer) const;
        /// Inputs of head k: stateEncoderWidth + 2 mapEncoderWidth for k = 0 (x*, o*, h*), else
        /// stateEncoderWidth + mapEncoderWidth + 3k (x*, o*, the k maneuvers already predicted).
        std::uint32_t headInputs(std::uint32_t k) const;
        /// Every tensor of the model in file order (docs/learning.md lists them).
        std::vector<TensorSpec> tensorSpecs() const;
        /// Trainable weights and biases (the normalisation tensors excluded).
        std::size_t parameterCount() const;
    };

    /// @anchor ManeuverNetworkModel
    /// An immutable-by-convention network: its configuration and its float32 tensors in tensorSpecs() order.
    /// The normalisation is part of the model: inputs are standardised with the input.* tensors, outputs are
    /// output.mean + output.std * (network output). Copyable and movable.
    struct ManeuverNetworkModel
    {
        /// The format written; format 1 files (no map_forward_offset and heuristic_cap keys) are read too.
        static constexpr std::uint32_t kFormatVersion = 2;

        ModelConfig config;
        std::vector<std::vector<float>> tensors;  ///< tensors[i] has config.tensorSpecs()[i].size() values
        std::vector<std::string> comments;        ///< free text kept in the file (provenance), one line each

        ManeuverNetworkModel() = default;
        /// Zero weights and identity normalisation (mean 0, std 1) for `config` (validated).
        explicit ManeuverNetworkModel(const ModelConfig &config);

        /// The tensor called `name`; throws std::out_of_range for an unknown name.
        const std::vector<float> &tensor(const std::string &name) const;
        std::vector<float> &tensor(const std::string &name);

        /// Throws std::invalid_argument: config out of range, a tensor of the wrong size, a non-finite value, a
        /// non-positive standard deviation, or a comment with a line break.
        void validate() const;
    };

    /// A model file that cannot be used: what() is one line "<path>: <problem>".
    class ModelFileError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// The file format of docs/learning.md ("Model files"): a text header, then the tensors as raw
    /// little-endian float32. `source` names the data in error messages.
    std::string serializeModel(const ManeuverNetworkModel &model);
    ManeuverNetworkModel parseModel(const std::string &bytes, const std::string &source);

    /// Validates and writes `model` to `path`; throws ModelFileError if it is invalid or cannot be written.
    void saveModelFile(const std::string &path, const ManeuverNetworkModel &model);
    /// Reads and validates a model file (magic, version, every header field, tensor names and shapes against
    /// the architecture, the file length, finite values); throws ModelFileError naming the file.
    ManeuverNetworkModel loadModelFile(const std::string &path);

    /// A model with random weights, uniform in +-1/sqrt(fan_in) like PyTorch's default initialisation, and a
    /// random but valid normalisation; for tests and benchmarks. Same (config, seed), same model.
    ManeuverNetworkModel randomModel(const ModelConfig &config, std::uint32_t seed);
}  // namespace ompl_dirt
