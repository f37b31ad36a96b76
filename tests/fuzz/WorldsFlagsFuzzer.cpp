// Fuzz target `worlds_flags`: the command line of ompl_dirt_worlds (WorldsCommandLine.h), the input split into argv
// words. The contract: parseCommandLine returns or throws cli::UsageError; anything else is a finding.

#include <cstddef>
#include <cstdint>

#include "FuzzCommandLine.h"
#include "WorldsCommandLine.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return ompl_dirt::fuzz::fuzzCommandLine("ompl_dirt_worlds", data, size, ompl_dirt::worlds_tool::parseCommandLine);
}
