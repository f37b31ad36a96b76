#pragma once

// SIGINT and SIGTERM as a request to stop: the benchmark abandons the run in progress, keeps the partial logs of
// the finished runs and exits with kExitInterrupted, instead of dying with all its runs unsaved.

namespace ompl_dirt::benchmark
{
    /// The exit code of an interrupted benchmark, as a shell reports a process ended by SIGINT.
    constexpr int kExitInterrupted = 130;

    /// From now on SIGINT and SIGTERM set the flag that interruptRequested() reads instead of ending the process.
    void catchInterruptions();

    /// Whether SIGINT or SIGTERM arrived since catchInterruptions(). Safe to poll from any thread.
    bool interruptRequested();
}  // namespace ompl_dirt::benchmark
