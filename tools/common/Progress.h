#pragma once

// Progress of a long tool run on stderr, the same in every tool: a bar redrawn in place when stderr is a
// terminal, one line per finished step when it is not (a log file), or nothing (--quiet).

#include <chrono>
#include <string>

namespace ompl_dirt::cli
{
    /// "2h05m", "3m07s", "42s"; "?" for a negative or non-finite number of seconds.
    std::string formatDuration(double seconds);

    /// Seconds left when `fraction` (0 to 1) of the work took `elapsed` seconds at a steady rate; NaN before any
    /// work is done.
    double remainingSeconds(double elapsed, double fraction);

    /// Not copyable; the destructor ends a drawn bar's line, also when an error unwinds the tool.
    class Progress
    {
    public:
        enum class Mode
        {
            Bar,    ///< one line redrawn in place
            Lines,  ///< one line per finished step
            Silent
        };

        /// Silent when `quiet`, else a Bar on a terminal and Lines otherwise.
        static Mode modeFor(bool quiet);

        /// `redraw`: the bar is drawn at most once per this interval, unless forced.
        explicit Progress(Mode mode, std::chrono::milliseconds redraw = std::chrono::milliseconds(250));
        ~Progress();
        Progress(const Progress &) = delete;
        Progress &operator=(const Progress &) = delete;

        Mode mode() const
        {
            return mode_;
        }

        /// Bar mode: "[####....] <status>" with `fraction` (0 to 1) of the bar filled; throttled unless `force`.
        /// The other modes draw nothing. `status` is only called when the bar is drawn.
        template <class StatusFn>
        void draw(double fraction, StatusFn &&status, bool force = false)
        {
            if (mode_ == Mode::Bar && (force || due()))
                drawBar(fraction, status());
        }

        /// A line that stays: printed in Bar mode (above the bar, which the next draw() redraws) and Lines mode.
        void print(const std::string &line);

        /// Ends the bar's line; call before anything else goes to stdout or stderr.
        void finish();

    private:
        bool due() const;
        void drawBar(double fraction, const std::string &status);

        Mode mode_;
        std::chrono::milliseconds redraw_;
        std::chrono::steady_clock::time_point lastDraw_{};
        bool drawn_ = false;
    };
}  // namespace ompl_dirt::cli
