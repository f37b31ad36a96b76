// Fuzz target `benchmark_flags`: the command line of ompl_dirt_benchmark (BenchmarkCommandLine.h), the input split
// into argv words. The contract: parseCommandLine returns or throws cli::UsageError; anything else is a finding.

#include "BenchmarkCommandLine.h"
#include "FuzzCommandLine.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace ompl_dirt;
    return fuzz::fuzzCommandLine("ompl_dirt_benchmark", data, size, benchmark_tool::parseCommandLine);
}
