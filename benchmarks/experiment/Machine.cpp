#include "experiment/Machine.h"

#include <ompl/config.h>

#include <fstream>
#include <thread>

#ifndef OMPL_DIRT_VERSION
#define OMPL_DIRT_VERSION "unknown"
#endif
#ifndef OMPL_DIRT_BUILD_TYPE
#define OMPL_DIRT_BUILD_TYPE "unknown"
#endif

namespace ompl_dirt::benchmark
{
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

    std::string cpuModel()
    {
        std::ifstream cpuinfo("/proc/cpuinfo");
        std::string text;
        while (std::getline(cpuinfo, text))
            if (text.rfind("model name", 0) == 0)
            {
                const std::size_t colon = text.find(':');
                if (colon != std::string::npos)
                {
                    std::string model = text.substr(colon + 1);
                    model.erase(0, model.find_first_not_of(" \t"));
                    return model;
                }
            }
        return "unknown CPU";
    }

    std::string machineDescription()
    {
        return "machine: " + cpuModel() + ", " + std::to_string(std::thread::hardware_concurrency()) +
               " hardware threads; OMPL " + omplVersion() + " (OMPL_VERSION_VALUE " +
               std::to_string(OMPL_VERSION_VALUE) + "); ompl_dirt " + omplDirtVersion() + "; build " + buildType() +
               "; planning is single-threaded";
    }

    std::string loadDescription()
    {
        std::ifstream loadavg("/proc/loadavg");
        std::string one, five, fifteen;
        if (!(loadavg >> one >> five >> fifteen))
            return "load average: unknown";
        return "load average: " + one + " " + five + " " + fifteen + " (1, 5, 15 min)";
    }
}  // namespace ompl_dirt::benchmark
