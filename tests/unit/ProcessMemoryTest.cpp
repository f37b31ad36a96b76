#include "ompl_dirt/planner/ProcessMemory.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

using namespace ompl_dirt;

// Linux's /proc/self/status: the current and the peak resident size, in MiB.
TEST(ProcessMemoryTest, PeakIsAtLeastTheCurrentResidentSize)
{
    const auto current = residentMemoryMiB();
    const auto peak = peakResidentMemoryMiB();
    ASSERT_TRUE(current.has_value());
    ASSERT_TRUE(peak.has_value());
    EXPECT_GT(*current, 0.0);
    EXPECT_GE(*peak, *current);
}

TEST(ProcessMemoryTest, PeakFollowsMemoryTouchedAndResetsToTheCurrentSize)
{
    constexpr std::size_t kBytes = std::size_t(64) << 20;
    {
        // 64 MiB written page by page are resident at once: the peak rises by about that much.
        const double before = residentMemoryMiB().value();
        std::unique_ptr<char[]> block(new char[kBytes]);
        std::memset(block.get(), 1, kBytes);
        const double during = residentMemoryMiB().value();
        EXPECT_GT(during - before, 60.0);
        EXPECT_GE(peakResidentMemoryMiB().value(), during);
    }
    // Freed (a block this large goes back to the system at once): after a reset the peak is near the current size.
    if (!resetPeakResidentMemory())
        GTEST_SKIP() << "this kernel does not let the process reset its peak (/proc/self/clear_refs)";
    EXPECT_LT(peakResidentMemoryMiB().value(), residentMemoryMiB().value() + 16.0);
}
