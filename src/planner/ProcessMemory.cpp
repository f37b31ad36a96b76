#include "ompl_dirt/planner/ProcessMemory.h"

#include <fstream>
#include <sstream>
#include <string>

namespace ompl_dirt
{
    namespace
    {
        /// The value of the line "<field>:   1234 kB" of /proc/self/status, in MiB.
        std::optional<double> statusFieldMiB(const std::string &field)
        {
            std::ifstream status("/proc/self/status");
            const std::string prefix = field + ":";
            std::string line;
            while (std::getline(status, line))
                if (line.compare(0, prefix.size(), prefix) == 0)
                {
                    std::istringstream value(line.substr(prefix.size()));
                    double kib = 0.0;
                    std::string unit;
                    if (value >> kib >> unit && unit == "kB")
                        return kib / 1024.0;
                    return std::nullopt;
                }
            return std::nullopt;
        }
    }  // namespace

    std::optional<double> peakResidentMemoryMiB()
    {
        return statusFieldMiB("VmHWM");
    }

    std::optional<double> residentMemoryMiB()
    {
        return statusFieldMiB("VmRSS");
    }

    bool resetPeakResidentMemory()
    {
        std::ofstream clearRefs("/proc/self/clear_refs");
        clearRefs << "5";
        clearRefs.flush();
        return static_cast<bool>(clearRefs);
    }
}  // namespace ompl_dirt
