// Fuzz target `plan_flags`: the command line of ompl_dirt_plan (PlanCommandLine.h), the input split into argv words.
// The contract: parseCommandLine returns or throws cli::UsageError; anything else is a finding.

#include "FuzzCommandLine.h"
#include "PlanCommandLine.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    return ompl_dirt::fuzz::fuzzCommandLine("ompl_dirt_plan", data, size, ompl_dirt::plan_tool::parseCommandLine);
}
