#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_dirt
{
    /// @anchor SvgLinePlot
    /// @par Short description
    /// A minimal self-contained SVG 1.1 line plot of 800 x 460 px: a title, axes with "nice" ticks (1, 2 or 5
    /// times a power of ten; on a log x axis the powers of ten and their doubles and fives), an optional
    /// log-scale x axis, one polyline per series (broken where a value is not finite) over an optional shaded
    /// band, a legend and caption lines beside the plot. ompl_dirt_report draws its best-cost and success plots
    /// with it.
    ///
    /// Numbers are written with two decimals, with a decimal point whatever the global locale. Copies its data;
    /// copyable and movable.
    class SvgLinePlot
    {
    public:
        // Layout (px): the picture, and the plot area inside it, whose top left corner is (kLeft, kTop).
        static constexpr double kWidth = 800, kHeight = 460, kLeft = 70, kTop = 40, kPlotWidth = 560, kPlotHeight = 360;

        struct Series
        {
            std::string name;
            std::vector<std::pair<double, double>> points;  ///< (x, y); a non-finite y breaks the line
            /// Empty, or (low, high) at each point's x: a band in the series' colour, broken where low is not
            /// finite; a high of +inf runs off the top of the plot.
            std::vector<std::pair<double, double>> band;
        };

        /// `logX`: a log-scale x axis (points with x <= 0 are left out).
        SvgLinePlot(std::string title, std::string xLabel, std::string yLabel, bool logX);

        /// Series are drawn in the order added, each in the next of eight colours.
        void add(Series series);
        /// Fixes the y range (e.g. [0, 1] for rates); else it fits the data and the ticks.
        void setYRange(double low, double high);
        /// Lines of text under the legend, e.g. what the lines and bands are.
        void setCaption(std::vector<std::string> lines);

        /// The whole document (UTF-8).
        std::string render() const;
        /// Writes render() to `path`. Throws std::runtime_error "cannot write '<path>'" when it cannot.
        void save(const std::string &path) const;

    private:
        std::vector<double> xTicks(double low, double high) const;

        std::string title_, xLabel_, yLabel_;
        bool logX_;
        std::optional<std::pair<double, double>> yRange_;
        std::vector<std::string> caption_;
        std::vector<Series> series_;
    };
}  // namespace ompl_dirt
