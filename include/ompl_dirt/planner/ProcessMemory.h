#pragma once

// The resident memory of this process, as Linux reports it in /proc/self/status: what DIRT records as its peak
// memory and what ompl_dirt_longrun reports per run.

#include <optional>

namespace ompl_dirt
{
    /// The peak resident set size of this process (VmHWM), in MiB: the largest since the process started or since
    /// the last resetPeakResidentMemory(). nullopt where /proc/self/status has no VmHWM (not Linux).
    std::optional<double> peakResidentMemoryMiB();

    /// The current resident set size (VmRSS), in MiB; nullopt where /proc/self/status has none.
    std::optional<double> residentMemoryMiB();

    /// Sets the peak (VmHWM) back to the current resident size, by writing "5" to /proc/self/clear_refs, so that
    /// a later peakResidentMemoryMiB() is the peak since now. It affects the whole process (every thread's later
    /// reading). False when the kernel does not allow it (then the peak stays the one since the process started).
    bool resetPeakResidentMemory();
}  // namespace ompl_dirt
