#include "experiment/Interruption.h"

#include <csignal>

namespace ompl_dirt::benchmark
{
    namespace
    {
        volatile std::sig_atomic_t interrupted = 0;

        extern "C" void onInterrupt(int)
        {
            interrupted = 1;
        }
    }  // namespace

    void catchInterruptions()
    {
        std::signal(SIGINT, onInterrupt);
        std::signal(SIGTERM, onInterrupt);
    }

    bool interruptRequested()
    {
        return interrupted != 0;
    }
}  // namespace ompl_dirt::benchmark
