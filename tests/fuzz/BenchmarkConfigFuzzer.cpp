// Fuzz target `benchmark_config`: an ompl_dirt_benchmark configuration file (BenchmarkConfig.h, IniFile.h), read
// into BenchmarkOptions. The contract: reading returns or throws cli::UsageError; a file it accepts has at least one
// problem with a world and at least one planner of a known kind, and the planner kinds listed once each in order.
// Worlds and planners are not built here (a world names a file, which a fuzzer should not open).

#include "configuration/BenchmarkConfig.h"
#include "configuration/IniFile.h"
#include "common/CommandLineSupport.h"
#include "experiment/BenchmarkPlanners.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace ompl_dirt;
    benchmark::BenchmarkOptions options;
    try
    {
        benchmark_tool::applyBenchmarkConfig(
            benchmark_tool::parseIni(std::string(reinterpret_cast<const char *>(data), size), "fuzz.cfg"), options);
    }
    catch (const cli::UsageError &)
    {
        return 0;
    }
    const std::vector<std::string> kinds = ompl_dirt::plannerKindNames();
    bool sound = !options.problems.empty() && !options.instances.empty();
    for (const benchmark::ProblemSpec &problem : options.problems)
        sound = sound && !problem.world.empty();
    std::vector<std::string> listed;
    for (const benchmark::PlannerInstance &instance : options.instances)
    {
        sound = sound && std::find(kinds.begin(), kinds.end(), instance.kind) != kinds.end();
        if (std::find(listed.begin(), listed.end(), instance.kind) == listed.end())
            listed.push_back(instance.kind);
    }
    if (!sound || listed != options.planners)
    {
        std::cerr << "accepted a configuration without a world or a known planner\n";
        std::abort();
    }
    return 0;
}
