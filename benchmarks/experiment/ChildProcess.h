#pragma once

// A measurement in a process of its own, so that what one run leaves behind (memory the allocator keeps, the
// process's peak resident size) does not count in the next.

#include <functional>
#include <string>

namespace ompl_dirt::benchmark
{
    /// Runs `work` in a child process (fork(), no exec) and returns the text it returned. The child starts with a
    /// copy of this process and ends with `work`, so its peak resident memory is this process's at the call plus
    /// what `work` needs. Flush buffered output before calling: the child would write a copy of it. Throws
    /// std::runtime_error with the message of what `work` threw, or saying how the child ended when it died
    /// (a signal) or exited without an answer.
    std::string runInChildProcess(const std::function<std::string()> &work);
}  // namespace ompl_dirt::benchmark
