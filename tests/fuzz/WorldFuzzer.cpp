// Fuzz target `world`: the world-file parser, and what a user builds from a world it accepts. The contract: every
// input is either rejected with a WorldFileError (or, by TreadedVehicleProblem, with the ompl::Exception it documents
// for start tread speeds above the vehicle's limit), or becomes a problem whose start state is valid, within memory
// and time limits. An accepted but absurd world that allocates gigabytes or loops is a finding like a crash.

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl_dirt::World world;
    try
    {
        world = ompl_dirt::parseWorldText(std::string(reinterpret_cast<const char *>(data), size), "fuzz");
    }
    catch (const ompl_dirt::WorldFileError &)
    {
        return 0;
    }

    std::unique_ptr<ompl_dirt::TreadedVehicleProblem> problem;
    try
    {
        problem = std::make_unique<ompl_dirt::TreadedVehicleProblem>(world);
    }
    catch (const ompl::Exception &e)
    {
        if (std::string(e.what()).find("start tread speeds exceed") != std::string::npos)
            return 0;
        throw;
    }
    // validateWorld() accepted the start pose, so the planner must accept it too: else every plan fails with an
    // "invalid start state" the world file does not explain.
    const ompl::base::State *start = problem->setup().getProblemDefinition()->getStartState(0);
    const double toGo = problem->heuristic(start);
    if (!problem->spaceInformation()->isValid(start) || !std::isfinite(toGo) || toGo < 0)
    {
        std::cerr << "accepted world '" << world.name << "' has an invalid start state (heuristic " << toGo << ")\n";
        std::abort();
    }
    return 0;
}
