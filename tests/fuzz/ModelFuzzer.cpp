// Fuzz target `model`: the model-file parser (parseModel, the bytes loadModelFile reads) and one forward pass of the
// network on every model it accepts. The contract: an input is rejected with a ModelFileError, or it is a model the
// network runs, giving maneuvers within [-1, 1] x [-1, 1] x [0, 1].

#include "ompl_dirt/learning/ManeuverNetwork.h"
#include "ompl_dirt/learning/ModelFile.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    std::shared_ptr<const ompl_dirt::ManeuverNetworkModel> model;
    try
    {
        model = std::make_shared<const ompl_dirt::ManeuverNetworkModel>(
            ompl_dirt::parseModel(std::string(reinterpret_cast<const char *>(data), size), "fuzz"));
    }
    catch (const ompl_dirt::ModelFileError &)
    {
        return 0;
    }

    ompl_dirt::ManeuverNetwork network(model);
    const ompl_dirt::ModelConfig &config = model->config;
    // Inputs like the local maps': a free and an occupied half, a heuristic growing with the cell index.
    const std::vector<float> state(config.stateFeatures, 0.5f);
    std::vector<float> occupancy(config.mapCells()), heuristic(config.mapCells());
    for (std::size_t i = 0; i < occupancy.size(); ++i)
    {
        occupancy[i] = i < occupancy.size() / 2 ? 0.0f : 1.0f;
        heuristic[i] = 0.1f * static_cast<float>(i);
    }
    std::vector<float> maneuvers(3 * config.setSize);
    network.forward(state.data(), occupancy.data(), heuristic.data(), maneuvers.data(), config.setSize);
    for (std::size_t i = 0; i < maneuvers.size(); ++i)
    {
        const float low = i % 3 == 2 ? 0.0f : -1.0f;
        if (!(maneuvers[i] >= low && maneuvers[i] <= 1.0f))
        {
            std::cerr << "maneuver value " << i << " is " << maneuvers[i] << ", outside [" << low << ", 1]\n";
            std::abort();
        }
    }
    return 0;
}
