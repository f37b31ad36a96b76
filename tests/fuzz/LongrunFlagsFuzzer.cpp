// Fuzz target `longrun_flags`: the command line of ompl_dirt_longrun (LongRunCommandLine.h), the input split into argv
// words. The contract: parseCommandLine returns or throws cli::UsageError; anything else is a finding.

#include "FuzzCommandLine.h"
#include "LongRunCommandLine.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return ompl_dirt::fuzz::fuzzCommandLine("ompl_dirt_longrun", data, size, ompl_dirt::longrun_tool::parseCommandLine);
}
