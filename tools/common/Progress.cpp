#include "common/Progress.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <unistd.h>

namespace ompl_dirt::cli
{
    std::string formatDuration(double seconds)
    {
        if (!std::isfinite(seconds) || seconds < 0)
            return "?";
        const long long s = std::llround(seconds);
        std::ostringstream out;
        if (s >= 3600)
            out << s / 3600 << "h" << std::setw(2) << std::setfill('0') << (s / 60) % 60 << "m";
        else if (s >= 60)
            out << s / 60 << "m" << std::setw(2) << std::setfill('0') << s % 60 << "s";
        else
            out << s << "s";
        return out.str();
    }

    double remainingSeconds(double elapsed, double fraction)
    {
        if (!(fraction > 0))
            return std::numeric_limits<double>::quiet_NaN();
        return elapsed / fraction * (1 - fraction);
    }

    Progress::Mode Progress::modeFor(bool quiet)
    {
        if (quiet)
            return Mode::Silent;
        return ::isatty(STDERR_FILENO) != 0 ? Mode::Bar : Mode::Lines;
    }

    Progress::Progress(Mode mode, std::chrono::milliseconds redraw) : mode_(mode), redraw_(redraw) {}

    Progress::~Progress()
    {
        finish();
    }

    void Progress::print(const std::string &line)
    {
        if (mode_ == Mode::Silent)
            return;
        if (drawn_)
            std::cerr << "\r\x1b[K";  // the line replaces the bar, which the next draw() puts below it
        drawn_ = false;
        std::cerr << line << std::endl;
    }

    void Progress::finish()
    {
        if (mode_ == Mode::Bar && drawn_)
            std::cerr << "\n" << std::flush;
        drawn_ = false;
    }

    bool Progress::due() const
    {
        return std::chrono::steady_clock::now() - lastDraw_ >= redraw_;
    }

    void Progress::drawBar(double fraction, const std::string &status)
    {
        constexpr int kWidth = 24;
        const int filled = std::clamp(static_cast<int>(std::floor(fraction * kWidth)), 0, kWidth);
        // "\x1b[K" erases what a longer previous line left.
        std::cerr << "\r[" << std::string(filled, '#') << std::string(kWidth - filled, '.') << "] " << status
                  << "\x1b[K" << std::flush;
        lastDraw_ = std::chrono::steady_clock::now();
        drawn_ = true;
    }
}  // namespace ompl_dirt::cli
