// Fuzz target `vehicle`: the vehicle-file parser. The contract: every input is either rejected with a
// VehicleFileError or gives options that ProblemOptions::validate() accepts and a problem can be built from.

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/problem/VehicleFile.h"
#include "ompl_dirt/world/World.h"

#include <ompl/util/Console.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl_dirt::ProblemOptions options;
    try
    {
        options = ompl_dirt::parseVehicleFile(std::string(reinterpret_cast<const char *>(data), size), "fuzz");
    }
    catch (const ompl_dirt::VehicleFileError &)
    {
        return 0;
    }
    options.validate();  // throws, and so fails the run, for options the parser should have refused
    ompl_dirt::World open;
    open.obstacles.clear();
    try
    {
        ompl_dirt::TreadedVehicleProblem problem(open, options);
    }
    catch (const ompl::Exception &)
    {
        // A footprint too large for the world's start is the world's to refuse, not the vehicle file's.
    }
    return 0;
}
