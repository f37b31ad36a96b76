#include "ompl_dirt/learning/ManeuverNetwork.h"

#include <Eigen/Core>

#include <algorithm>
#include <stdexcept>

namespace ompl_dirt
{
    namespace
    {
        using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
        using Vector = Eigen::Matrix<float, Eigen::Dynamic, 1>;

        float clampManeuver(float value, int component)
        {
            const float low = component == 2 ? 0.0f : -1.0f;
            // NaN (from a non-finite input) must not reach the controls or the step count: it becomes the low bound.
            if (!(value == value))
                return low;
            return std::min(std::max(value, low), 1.0f);
        }
    }  // namespace

    ManeuverNetwork::ManeuverNetwork(std::shared_ptr<const ManeuverNetworkModel> model) : model_(std::move(model))
    {
        if (!model_)
            throw std::invalid_argument("ManeuverNetwork: no model");
        model_->validate();
        const ModelConfig &c = model_->config;
        stateMean_ = model_->tensor("input.state_mean").data();
        stateStd_ = model_->tensor("input.state_std").data();
        mapMean_ = model_->tensor("input.map_mean").data();
        mapStd_ = model_->tensor("input.map_std").data();
        outputMean_ = model_->tensor("output.mean").data();
        outputStd_ = model_->tensor("output.std").data();
        state_ = dense("state");

        const int n = static_cast<int>(c.maps.size);
        std::size_t colsSize = 0;
        for (auto [encoder, name] : {std::pair<MapEncoder *, const char *>{&occupancy_, "occupancy"},
                                     std::pair<MapEncoder *, const char *>{&heuristic_, "heuristic"}})
        {
            if (c.architecture == NetworkArchitecture::FC)
                encoder->dense = dense(name);
            else
            {
                encoder->conv1 = conv(std::string(name) + ".conv1", 1, n);
                encoder->conv2 = conv(std::string(name) + ".conv2", static_cast<int>(c.convChannels1),
                                      static_cast<int>(c.convSide(1)));
                encoder->dense = dense(std::string(name) + ".linear");
                colsSize = std::max({colsSize, encoder->conv1.gather.size(), encoder->conv2.gather.size()});
            }
        }
        for (std::uint32_t k = 0; k < c.setSize; ++k)
        {
            hidden_.push_back(dense("head" + std::to_string(k) + ".hidden"));
            output_.push_back(dense("head" + std::to_string(k) + ".output"));
        }

        stateIn_.assign(c.stateFeatures, 0.0f);
        mapIn_.assign(c.mapCells() + 1, 0.0f);  // the last slot stays 0: convolution padding reads it
        cols_.assign(colsSize, 0.0f);
        if (c.architecture == NetworkArchitecture::Conv)
        {
            conv1Out_.assign(static_cast<std::size_t>(occupancy_.conv1.layer.out * occupancy_.conv1.positions) + 1,
                             0.0f);
            conv2Out_.assign(static_cast<std::size_t>(occupancy_.conv2.layer.out * occupancy_.conv2.positions), 0.0f);
        }
        head0In_.assign(c.headInputs(0), 0.0f);
        chainIn_.assign(c.stateEncoderWidth + c.mapEncoderWidth + 3 * c.setSize, 0.0f);
        hiddenOut_.assign(c.headHidden, 0.0f);
        headOut_.assign(3, 0.0f);
        raw_.assign(3 * c.setSize, 0.0f);
    }

    ManeuverNetwork::Dense ManeuverNetwork::dense(const std::string &prefix) const
    {
        const std::vector<TensorSpec> specs = model_->config.tensorSpecs();
        const auto spec = std::find_if(specs.begin(), specs.end(),
                                       [&](const TensorSpec &s) { return s.name == prefix + ".weight"; });
        Dense d;
        d.weight = model_->tensor(prefix + ".weight").data();
        d.bias = model_->tensor(prefix + ".bias").data();
        d.out = static_cast<int>(spec->shape[0]);
        d.in = static_cast<int>(spec->size() / spec->shape[0]);
        return d;
    }

    ManeuverNetwork::Conv ManeuverNetwork::conv(const std::string &prefix, int inChannels, int inSide) const
    {
        Conv c;
        c.layer = dense(prefix);
        const int outSide = (inSide - 1) / 2 + 1;
        c.positions = outSide * outSide;
        const int zeroSlot = inChannels * inSide * inSide;
        c.gather.resize(static_cast<std::size_t>(inChannels * 9 * c.positions));
        for (int ch = 0; ch < inChannels; ++ch)
            for (int ky = 0; ky < 3; ++ky)
                for (int kx = 0; kx < 3; ++kx)
                {
                    const int row = ch * 9 + ky * 3 + kx;
                    for (int oy = 0; oy < outSide; ++oy)
                        for (int ox = 0; ox < outSide; ++ox)
                        {
                            const int iy = 2 * oy - 1 + ky, ix = 2 * ox - 1 + kx;
                            const bool inside = iy >= 0 && iy < inSide && ix >= 0 && ix < inSide;
                            c.gather[static_cast<std::size_t>(row * c.positions + oy * outSide + ox)] =
                                inside ? ch * inSide * inSide + iy * inSide + ix : zeroSlot;
                        }
                }
        return c;
    }

    namespace
    {
        /// out = W in + b, then ReLU if asked.
        template <typename Layer>
        void applyDense(const Layer &d, const float *in, float *out, bool relu)
        {
            Eigen::Map<const RowMatrix> w(d.weight, d.out, d.in);
            Eigen::Map<const Vector> b(d.bias, d.out);
            Eigen::Map<const Vector> x(in, d.in);
            Eigen::Map<Vector> y(out, d.out);
            y.noalias() = w * x;
            if (relu)
                y = (y + b).cwiseMax(0.0f);
            else
                y += b;
        }

        /// out (channels x positions, row-major) = ReLU(W im2col(source) + b).
        template <typename ConvLayer>
        void applyConv(const ConvLayer &c, const float *source, float *cols, float *out)
        {
            const int rows = c.layer.in;
            const std::size_t count = c.gather.size();
            const int *gather = c.gather.data();
            for (std::size_t i = 0; i < count; ++i)
                cols[i] = source[gather[i]];
            Eigen::Map<const RowMatrix> w(c.layer.weight, c.layer.out, rows);
            Eigen::Map<const RowMatrix> x(cols, rows, c.positions);
            Eigen::Map<const Vector> b(c.layer.bias, c.layer.out);
            Eigen::Map<RowMatrix> y(out, c.layer.out, c.positions);
            y.noalias() = w * x;
            y.colwise() += b;
            y = y.cwiseMax(0.0f);
        }
    }  // namespace

    void ManeuverNetwork::encodeMap(const MapEncoder &encoder, const float *map, int channel, float *out)
    {
        const int cells = static_cast<int>(model_->config.mapCells());
        Eigen::Map<const Vector> raw(map, cells);
        Eigen::Map<Vector> standardised(mapIn_.data(), cells);
        standardised = (raw.array() - mapMean_[channel]) / mapStd_[channel];
        if (model_->config.architecture == NetworkArchitecture::FC)
        {
            applyDense(encoder.dense, mapIn_.data(), out, true);
            return;
        }
        applyConv(encoder.conv1, mapIn_.data(), cols_.data(), conv1Out_.data());
        applyConv(encoder.conv2, conv1Out_.data(), cols_.data(), conv2Out_.data());
        applyDense(encoder.dense, conv2Out_.data(), out, true);
    }

    void ManeuverNetwork::forward(const float *state, const float *occupancy, const float *heuristic,
                                  float *maneuvers, std::size_t heads)
    {
        const ModelConfig &c = model_->config;
        if (heads == 0 || heads > c.setSize)
            throw std::invalid_argument("ManeuverNetwork::forward: heads must be in [1, set size]");
        const int f = static_cast<int>(c.stateFeatures);
        Eigen::Map<Vector>(stateIn_.data(), f) =
            (Eigen::Map<const Vector>(state, f).array() - Eigen::Map<const Vector>(stateMean_, f).array()) /
            Eigen::Map<const Vector>(stateStd_, f).array();

        // chainIn_ = [x*, o*, m^0, ...]; head0In_ = [x*, o*, h*].
        const std::size_t wx = c.stateEncoderWidth, wm = c.mapEncoderWidth;
        applyDense(state_, stateIn_.data(), chainIn_.data(), true);
        encodeMap(occupancy_, occupancy, 0, chainIn_.data() + wx);
        encodeMap(heuristic_, heuristic, 1, head0In_.data() + wx + wm);
        std::copy(chainIn_.begin(), chainIn_.begin() + static_cast<long>(wx + wm), head0In_.begin());

        for (std::size_t k = 0; k < heads; ++k)
        {
            applyDense(hidden_[k], k == 0 ? head0In_.data() : chainIn_.data(), hiddenOut_.data(), true);
            applyDense(output_[k], hiddenOut_.data(), headOut_.data(), false);
            for (int j = 0; j < 3; ++j)
            {
                const std::size_t i = 3 * k + static_cast<std::size_t>(j);
                raw_[i] = outputMean_[i] + outputStd_[i] * headOut_[static_cast<std::size_t>(j)];
                maneuvers[i] = clampManeuver(raw_[i], j);
                chainIn_[wx + wm + i] = maneuvers[i];
            }
        }
    }

    namespace
    {
        std::vector<double> referenceDense(const ManeuverNetworkModel &model, const std::string &prefix,
                                           const std::vector<double> &in, bool relu)
        {
            const std::vector<float> &w = model.tensor(prefix + ".weight");
            const std::vector<float> &b = model.tensor(prefix + ".bias");
            const std::size_t outputs = b.size();
            if (w.size() != outputs * in.size())
                throw std::logic_error("referenceForward: " + prefix + " does not fit its input");
            std::vector<double> out(outputs);
            for (std::size_t o = 0; o < outputs; ++o)
            {
                double sum = b[o];
                for (std::size_t i = 0; i < in.size(); ++i)
                    sum += static_cast<double>(w[o * in.size() + i]) * in[i];
                out[o] = relu ? std::max(sum, 0.0) : sum;
            }
            return out;
        }

        /// 3x3, stride 2, zero padding 1, ReLU. `in` is channels x side x side.
        std::vector<double> referenceConv(const ManeuverNetworkModel &model, const std::string &prefix,
                                          const std::vector<double> &in, int inChannels, int side)
        {
            const std::vector<float> &w = model.tensor(prefix + ".weight");
            const std::vector<float> &b = model.tensor(prefix + ".bias");
            const int outChannels = static_cast<int>(b.size());
            const int outSide = (side - 1) / 2 + 1;
            std::vector<double> out(static_cast<std::size_t>(outChannels * outSide * outSide));
            for (int co = 0; co < outChannels; ++co)
                for (int oy = 0; oy < outSide; ++oy)
                    for (int ox = 0; ox < outSide; ++ox)
                    {
                        double sum = b[static_cast<std::size_t>(co)];
                        for (int ci = 0; ci < inChannels; ++ci)
                            for (int ky = 0; ky < 3; ++ky)
                                for (int kx = 0; kx < 3; ++kx)
                                {
                                    const int iy = 2 * oy - 1 + ky, ix = 2 * ox - 1 + kx;
                                    if (iy < 0 || iy >= side || ix < 0 || ix >= side)
                                        continue;
                                    const int wi = ((co * inChannels + ci) * 3 + ky) * 3 + kx;
                                    const int xi = (ci * side + iy) * side + ix;
                                    sum += static_cast<double>(w[static_cast<std::size_t>(wi)]) *
                                           in[static_cast<std::size_t>(xi)];
                                }
                        out[static_cast<std::size_t>((co * outSide + oy) * outSide + ox)] = std::max(sum, 0.0);
                    }
            return out;
        }
    }  // namespace

    void referenceForward(const ManeuverNetworkModel &model, const float *state, const float *occupancy,
                          const float *heuristic, float *maneuvers, float *unclamped)
    {
        model.validate();
        const ModelConfig &c = model.config;

        std::vector<double> s(c.stateFeatures);
        for (std::size_t i = 0; i < s.size(); ++i)
            s[i] = (static_cast<double>(state[i]) - model.tensor("input.state_mean")[i]) /
                   model.tensor("input.state_std")[i];
        const std::vector<double> xStar = referenceDense(model, "state", s, true);

        auto encode = [&](const float *map, int channel, const std::string &name) {
            std::vector<double> m(c.mapCells());
            for (std::size_t i = 0; i < m.size(); ++i)
                m[i] =
                    (static_cast<double>(map[i]) - model.tensor("input.map_mean")[static_cast<std::size_t>(channel)]) /
                    model.tensor("input.map_std")[static_cast<std::size_t>(channel)];
            if (c.architecture == NetworkArchitecture::FC)
                return referenceDense(model, name, m, true);
            const std::vector<double> a = referenceConv(model, name + ".conv1", m, 1, static_cast<int>(c.maps.size));
            const std::vector<double> b = referenceConv(model, name + ".conv2", a, static_cast<int>(c.convChannels1),
                                                        static_cast<int>(c.convSide(1)));
            return referenceDense(model, name + ".linear", b, true);
        };
        const std::vector<double> oStar = encode(occupancy, 0, "occupancy");
        const std::vector<double> hStar = encode(heuristic, 1, "heuristic");

        const std::vector<float> &mean = model.tensor("output.mean"), &stdev = model.tensor("output.std");
        std::vector<double> previous;  // m^0 .. m^{k-1}
        for (std::uint32_t k = 0; k < c.setSize; ++k)
        {
            std::vector<double> in = xStar;
            in.insert(in.end(), oStar.begin(), oStar.end());
            if (k == 0)
                in.insert(in.end(), hStar.begin(), hStar.end());
            else
                in.insert(in.end(), previous.begin(), previous.end());
            const std::string head = "head" + std::to_string(k);
            const std::vector<double> u = referenceDense(model, head + ".output",
                                                         referenceDense(model, head + ".hidden", in, true), false);
            for (int j = 0; j < 3; ++j)
            {
                const std::size_t i = 3 * k + static_cast<std::size_t>(j);
                const double raw = mean[i] + stdev[i] * u[static_cast<std::size_t>(j)];
                const double lo = j == 2 ? 0.0 : -1.0;
                const double m = std::min(std::max(raw, lo), 1.0);
                maneuvers[i] = static_cast<float>(m);
                if (unclamped != nullptr)
                    unclamped[i] = static_cast<float>(raw);
                // The chain carries the clamped float value, exactly as the fast path stores it.
                previous.push_back(static_cast<double>(static_cast<float>(m)));
            }
        }
    }
}  // namespace ompl_dirt
