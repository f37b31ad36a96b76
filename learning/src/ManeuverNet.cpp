#include "ManeuverNet.h"

#include "ompl_dirt/learning/ManeuverNetwork.h"

#include <algorithm>
#include <cmath>
#include <dlfcn.h>
#include <memory>
#include <stdexcept>
#include <string>

namespace ompl_dirt::training
{
    MapEncoderImpl::MapEncoderImpl(const ModelConfig &c)
        : conv_(c.architecture == NetworkArchitecture::Conv), side_(c.maps.size)
    {
        if (!conv_)
        {
            linear = register_module("linear", torch::nn::Linear(c.mapCells(), c.mapEncoderWidth));
            return;
        }
        conv1 = register_module(
            "conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(1, c.convChannels1, 3).stride(2).padding(1)));
        conv2 = register_module(
            "conv2",
            torch::nn::Conv2d(torch::nn::Conv2dOptions(c.convChannels1, c.convChannels2, 3).stride(2).padding(1)));
        const std::int64_t s = c.convSide(2);
        linear = register_module("linear", torch::nn::Linear(c.convChannels2 * s * s, c.mapEncoderWidth));
    }

    Tensor MapEncoderImpl::forward(const Tensor &map)
    {
        if (!conv_)
            return torch::relu(linear(map));
        Tensor x = map.view({map.size(0), 1, side_, side_});
        x = torch::relu(conv1(x));
        x = torch::relu(conv2(x));
        return torch::relu(linear(x.flatten(1)));
    }

    HeadImpl::HeadImpl(std::int64_t inputs, std::int64_t hiddenUnits)
        : hidden(register_module("hidden", torch::nn::Linear(inputs, hiddenUnits))),
          output(register_module("output", torch::nn::Linear(hiddenUnits, 3)))
    {
    }

    Tensor HeadImpl::forward(const Tensor &x)
    {
        return output(torch::relu(hidden(x)));
    }

    ManeuverNetImpl::ManeuverNetImpl(const ModelConfig &c) : config(c)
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
            heads.push_back(register_module("head" + std::to_string(k), Head(c.headInputs(k), c.headHidden)));
    }

    std::pair<Tensor, Tensor> ManeuverNetImpl::encode(const Tensor &s, const Tensor &o, const Tensor &h)
    {
        const Tensor x = torch::relu(state((s - stateMean) / stateStd));
        const Tensor oStar = occupancy((o - mapMean[0]) / mapStd[0]);
        const Tensor hStar = heuristic((h - mapMean[1]) / mapStd[1]);
        return {torch::cat({x, oStar}, 1), hStar};
    }

    Tensor ManeuverNetImpl::teacherForced(const Tensor &s, const Tensor &o, const Tensor &h, const Tensor &maneuvers)
    {
        const auto [xo, hStar] = encode(s, o, h);
        std::vector<Tensor> outputs;
        for (std::size_t k = 0; k < heads.size(); ++k)
        {
            const Tensor in = k == 0 ? torch::cat({xo, hStar}, 1)
                                     : torch::cat({xo, maneuvers.narrow(1, 0, static_cast<std::int64_t>(3 * k))}, 1);
            outputs.push_back(heads[k]->forward(in));
        }
        return torch::cat(outputs, 1);
    }

    Tensor ManeuverNetImpl::infer(const Tensor &s, const Tensor &o, const Tensor &h, Tensor *unclamped)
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
            maneuvers.push_back(
                torch::cat({torch::clamp(r.narrow(1, 0, 2), -1.0, 1.0), torch::clamp(r.narrow(1, 2, 1), 0.0, 1.0)}, 1));
        }
        if (unclamped != nullptr)
            *unclamped = torch::cat(raw, 1);
        return torch::cat(maneuvers, 1);
    }

    std::vector<Tensor> ManeuverNetImpl::modelTensors()
    {
        std::vector<Tensor> t = {stateMean,  stateStd,  mapMean,       mapStd,
                                 outputMean, outputStd, state->weight, state->bias};
        for (MapEncoder *e : {&occupancy, &heuristic})
        {
            if ((*e)->conv_)
                t.insert(t.end(), {(*e)->conv1->weight, (*e)->conv1->bias, (*e)->conv2->weight, (*e)->conv2->bias});
            t.insert(t.end(), {(*e)->linear->weight, (*e)->linear->bias});
        }
        for (Head &head : heads)
            t.insert(t.end(), {head->hidden->weight, head->hidden->bias, head->output->weight, head->output->bias});
        return t;
    }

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

    void setThreads(int threads)
    {
        torch::set_num_threads(threads);
        using SetThreads = void (*)(int);
        if (auto *openblas = reinterpret_cast<SetThreads>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads")))
            openblas(threads);
    }
}  // namespace ompl_dirt::training
