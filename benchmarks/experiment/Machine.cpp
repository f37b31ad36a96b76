#include "experiment/Machine.h"

#include <ompl/config.h>
#include <ompl/tools/benchmark/MachineSpecs.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <thread>

#ifndef OMPL_DIRT_VERSION
#define OMPL_DIRT_VERSION "unknown"
#endif
#ifndef OMPL_DIRT_BUILD_TYPE
#define OMPL_DIRT_BUILD_TYPE "unknown"
#endif

namespace ompl_dirt::benchmark
{
    namespace
    {
        /// The CPU model in `cpuInfo`, the text of ompl::machine::getCPUInfo() (lscpu's output on Linux), which
        /// OMPL's Benchmark logs as the experiment's "cpuinfo": its "Model name:" line; "" without one.
        std::string cpuModelOf(const std::string &cpuInfo)
        {
            std::istringstream in(cpuInfo);
            std::string line;
            const std::string field = "Model name:";
            while (std::getline(in, line))
                if (line.rfind(field, 0) == 0)
                {
                    const std::size_t start = line.find_first_not_of(" \t", field.size());
                    return start == std::string::npos ? "" : line.substr(start);
                }
            return "";
        }
    }  // namespace

    std::string omplVersion()
    {
        const long version = OMPL_VERSION_VALUE;
        return std::to_string(version / 1000000) + "." + std::to_string((version / 1000) % 1000) + "." +
               std::to_string(version % 1000);
    }

    std::string omplDirtVersion()
    {
        return OMPL_DIRT_VERSION;
    }

    std::string buildType()
    {
        return OMPL_DIRT_BUILD_TYPE;
    }

    std::string machineDescription()
    {
        const std::string cpu = cpuModelOf(ompl::machine::getCPUInfo());
        return "machine: " + (cpu.empty() ? std::string("unknown CPU") : cpu) + ", " +
               std::to_string(std::thread::hardware_concurrency()) + " hardware threads; OMPL " + omplVersion() +
               " (OMPL_VERSION_VALUE " + std::to_string(OMPL_VERSION_VALUE) + "); ompl_dirt " + omplDirtVersion() +
               "; build " + buildType() + "; one planning thread per planner unless it sets threads";
    }

    std::string loadDescription()
    {
        double load[3];
        if (getloadavg(load, 3) != 3)
            return "load average: unknown";
        char text[64];
        std::snprintf(text, sizeof text, "%.2f %.2f %.2f", load[0], load[1], load[2]);
        return "load average: " + std::string(text) + " (1, 5, 15 min)";
    }
}  // namespace ompl_dirt::benchmark
