// Fuzz target `conformance_flags`: the command line of ompl_dirt_conformance (ConformanceCommandLine.h), the input
// split into argv words. The contract: parseCommandLine returns or throws cli::UsageError; anything else is a finding.

#include "ConformanceCommandLine.h"
#include "FuzzCommandLine.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace ompl_dirt;
    return fuzz::fuzzCommandLine("ompl_dirt_conformance", data, size, conformance_tool::parseCommandLine);
}
