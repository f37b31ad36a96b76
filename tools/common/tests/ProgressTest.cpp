// The progress display the tools share: duration text, the ETA, and what each mode writes to stderr.

#include "common/Progress.h"

#include <gtest/gtest.h>

#include <cmath>

namespace cli = ompl_dirt::cli;

TEST(Progress, DurationsReadAsHoursMinutesSeconds)
{
    EXPECT_EQ(cli::formatDuration(0), "0s");
    EXPECT_EQ(cli::formatDuration(42.4), "42s");
    EXPECT_EQ(cli::formatDuration(187), "3m07s");
    EXPECT_EQ(cli::formatDuration(7500), "2h05m");
    EXPECT_EQ(cli::formatDuration(-1), "?");
    EXPECT_EQ(cli::formatDuration(std::nan("")), "?");
}

TEST(Progress, RemainingTimeAssumesASteadyRate)
{
    EXPECT_DOUBLE_EQ(cli::remainingSeconds(10, 0.25), 30);
    EXPECT_DOUBLE_EQ(cli::remainingSeconds(10, 1), 0);
    EXPECT_TRUE(std::isnan(cli::remainingSeconds(0, 0)));
}

TEST(Progress, LinesModePrintsLinesAndNoBar)
{
    testing::internal::CaptureStderr();
    {
        cli::Progress progress(cli::Progress::Mode::Lines);
        progress.draw(
            0.5, [] { return std::string("status"); }, true);
        progress.print("world 0: done");
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "world 0: done\n");
}

TEST(Progress, SilentModeWritesNothing)
{
    testing::internal::CaptureStderr();
    {
        cli::Progress progress(cli::Progress::Mode::Silent);
        progress.draw(
            0.5, [] { return std::string("status"); }, true);
        progress.print("line");
    }
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(cli::Progress::modeFor(true), cli::Progress::Mode::Silent);
}

TEST(Progress, BarIsRedrawnInPlaceAndEndedOnce)
{
    testing::internal::CaptureStderr();
    {
        cli::Progress progress(cli::Progress::Mode::Bar, std::chrono::hours(1));
        bool asked = false;
        progress.draw(
            0.5, [] { return std::string("half"); }, true);
        progress.draw(0.75,
                      [&asked]
                      {
                          asked = true;
                          return std::string("throttled");
                      });
        EXPECT_FALSE(asked) << "the status is only made when the bar is drawn";
        progress.print("epoch 1");
        progress.draw(
            1.0, [] { return std::string("all"); }, true);
    }
    const std::string bar = "[" + std::string(12, '#') + std::string(12, '.') + "] half\x1b[K";
    EXPECT_EQ(testing::internal::GetCapturedStderr(),
              "\r" + bar + "\r\x1b[Kepoch 1\n\r[" + std::string(24, '#') + "] all\x1b[K\n");
}
