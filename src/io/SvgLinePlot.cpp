#include "ompl_dirt/io/SvgLinePlot.h"

#include "ompl_dirt/io/SvgWriter.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <tuple>

namespace ompl_dirt
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        constexpr const char *kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                            "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

        std::string xml(const std::string &text)
        {
            return escapeXml(text);
        }

        std::string tickLabel(double v)
        {
            std::ostringstream text;
            text.imbue(std::locale::classic());
            text << std::setprecision(4) << v;
            return text.str();
        }

        /// 1, 2 or 5 times a power of ten, about six ticks over [low, high].
        std::vector<double> niceTicks(double low, double high)
        {
            if (!std::isfinite(low) || !std::isfinite(high))
                return {};
            // A range below the numbers' own resolution (two costs a rounding error apart) is treated as a point:
            // a step that small would not advance t below.
            if (!(high - low > 1e-9 * std::max({1.0, std::fabs(low), std::fabs(high)})))
            {
                const double pad = std::max(1.0, std::fabs(low) * 0.1);
                low -= pad;
                high += pad;
            }
            const double rough = (high - low) / 6;
            const double power = std::pow(10.0, std::floor(std::log10(rough)));
            double step = power;
            for (double m : {1.0, 2.0, 5.0, 10.0})
                if (m * power >= rough)
                {
                    step = m * power;
                    break;
                }
            std::vector<double> ticks;
            const double first = std::floor(low / step) * step, last = std::ceil(high / step) * step;
            for (int k = 0; k <= 20 && first + k * step <= last + step * 1e-9; ++k)
            {
                const double t = first + k * step;
                ticks.push_back(std::fabs(t) < step * 1e-9 ? 0.0 : t);
            }
            return ticks;
        }
    }  // namespace

    SvgLinePlot::SvgLinePlot(std::string title, std::string xLabel, std::string yLabel, bool logX)
        : title_(std::move(title)), xLabel_(std::move(xLabel)), yLabel_(std::move(yLabel)), logX_(logX)
    {
    }

    void SvgLinePlot::add(Series series)
    {
        series_.push_back(std::move(series));
    }

    void SvgLinePlot::setYRange(double low, double high)
    {
        yRange_ = {low, high};
    }

    void SvgLinePlot::setCaption(std::vector<std::string> lines)
    {
        caption_ = std::move(lines);
    }

    void SvgLinePlot::save(const std::string &path) const
    {
        std::ofstream out(path);
        out << render();
        if (!(out << std::flush))
            throw std::runtime_error("cannot write '" + path + "'");
    }

    std::string SvgLinePlot::render() const
    {
        double xMin = kInfinity, xMax = -kInfinity, yMin = kInfinity, yMax = -kInfinity;
        const auto fitY = [&](double y)
        {
            if (std::isfinite(y))
            {
                yMin = std::min(yMin, y);
                yMax = std::max(yMax, y);
            }
        };
        for (const Series &s : series_)
            for (std::size_t k = 0; k < s.points.size(); ++k)
            {
                const auto [x, y] = s.points[k];
                if (!std::isfinite(x) || (logX_ && x <= 0))
                    continue;
                xMin = std::min(xMin, x);
                xMax = std::max(xMax, x);
                fitY(y);
                if (k < s.band.size())
                {
                    fitY(s.band[k].first);
                    fitY(s.band[k].second);
                }
            }
        if (!(xMin < xMax))
        {
            xMin = logX_ ? 1e-3 : 0;
            xMax = 1;
        }
        if (yRange_)
            std::tie(yMin, yMax) = *yRange_;
        else if (!(yMin <= yMax))
        {
            yMin = 0;
            yMax = 1;
        }
        const std::vector<double> yTicks = niceTicks(yMin, yMax);
        if (!yRange_)
        {
            yMin = std::min(yMin, yTicks.front());
            yMax = std::max(yMax, yTicks.back());
            if (yMin == yMax)
                yMax = yMin + 1;
        }
        const double lx0 = logX_ ? std::log10(xMin) : xMin, lx1 = logX_ ? std::log10(xMax) : xMax;
        const auto px = [&](double x)
        {
            const double v = logX_ ? std::log10(x) : x;
            return kLeft + (v - lx0) / (lx1 - lx0) * kPlotWidth;
        };
        const auto py = [&](double y) { return kTop + (yMax - y) / (yMax - yMin) * kPlotHeight; };

        std::ostringstream svg;
        svg.imbue(std::locale::classic());
        svg << std::fixed << std::setprecision(2);
        svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
            << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
            << "\" viewBox=\"0 0 " << kWidth << " " << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
            << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
            << "<text x=\"" << kLeft + kPlotWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
            << xml(title_) << "</text>\n";
        // grid and ticks
        for (double y : yTicks)
        {
            if (y < yMin - 1e-12 || y > yMax + 1e-12)
                continue;
            svg << "<line x1=\"" << kLeft << "\" y1=\"" << py(y) << "\" x2=\"" << kLeft + kPlotWidth << "\" y2=\""
                << py(y) << "\" stroke=\"#e0e0e0\"/>\n"
                << "<text x=\"" << kLeft - 6 << "\" y=\"" << py(y) + 4 << "\" text-anchor=\"end\">" << tickLabel(y)
                << "</text>\n";
        }
        // On a log axis of many decades only the powers of ten are labelled, so that labels do not collide.
        const bool labelAll = !logX_ || std::log10(xMax / xMin) <= 3;
        for (double x : xTicks(xMin, xMax))
        {
            svg << "<line x1=\"" << px(x) << "\" y1=\"" << kTop << "\" x2=\"" << px(x) << "\" y2=\""
                << kTop + kPlotHeight << "\" stroke=\"#e0e0e0\"/>\n";
            const double mantissa = logX_ ? x / std::pow(10.0, std::floor(std::log10(x) + 1e-9)) : 1;
            if (labelAll || std::fabs(mantissa - 1) < 1e-6)
                svg << "<text x=\"" << px(x) << "\" y=\"" << kTop + kPlotHeight + 16 << "\" text-anchor=\"middle\">"
                    << tickLabel(x) << "</text>\n";
        }
        svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotWidth << "\" height=\""
            << kPlotHeight << "\" fill=\"none\" stroke=\"black\"/>\n"
            << "<text x=\"" << kLeft + kPlotWidth / 2 << "\" y=\"" << kHeight - 12 << "\" text-anchor=\"middle\">"
            << xml(xLabel_) << (logX_ ? " (log scale)" : "") << "</text>\n"
            << "<text transform=\"translate(18," << kTop + kPlotHeight / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
            << xml(yLabel_) << "</text>\n";
        const auto colourOf = [](std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; };
        const auto inX = [&](double x) { return std::isfinite(x) && !(logX_ && x <= 0) && x >= xMin && x <= xMax; };
        // The bands first, so that no band hides another series' line.
        for (std::size_t i = 0; i < series_.size(); ++i)
        {
            const Series &s = series_[i];
            std::vector<std::pair<double, std::pair<double, double>>> stretch;  // (x, (low, high)) on screen
            const auto flush = [&]
            {
                if (stretch.size() >= 2)
                {
                    svg << "<polygon fill=\"" << colourOf(i) << "\" fill-opacity=\"0.15\" stroke=\"none\" points=\"";
                    for (const auto &[x, range] : stretch)
                        svg << x << "," << range.second << " ";
                    for (auto it = stretch.rbegin(); it != stretch.rend(); ++it)
                        svg << it->first << "," << it->second.first << " ";
                    svg << "\"/>\n";
                }
                stretch.clear();
            };
            for (std::size_t k = 0; k < s.points.size() && k < s.band.size(); ++k)
            {
                const double x = s.points[k].first;
                const auto [low, high] = s.band[k];
                if (!inX(x) || !std::isfinite(low) || std::isnan(high))
                {
                    flush();
                    continue;
                }
                stretch.push_back({px(x), {py(std::clamp(low, yMin, yMax)), py(std::clamp(high, yMin, yMax))}});
            }
            flush();
        }
        for (std::size_t i = 0; i < series_.size(); ++i)
        {
            const char *colour = colourOf(i);
            std::string points;
            const auto flush = [&]
            {
                if (!points.empty())
                    svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\"" << points
                        << "\"/>\n";
                points.clear();
            };
            for (const auto &[x, y] : series_[i].points)
            {
                if (!inX(x) || !std::isfinite(y))
                {
                    flush();
                    continue;
                }
                std::ostringstream p;
                p << std::fixed << std::setprecision(2) << px(x) << "," << py(std::clamp(y, yMin, yMax)) << " ";
                points += p.str();
            }
            flush();
            const double ly = kTop + 10 + 20.0 * static_cast<double>(i);
            if (!series_[i].band.empty())
                svg << "<rect x=\"" << kLeft + kPlotWidth + 15 << "\" y=\"" << ly - 6 << "\" width=\"25\" "
                    << "height=\"12\" fill=\"" << colour << "\" fill-opacity=\"0.15\"/>\n";
            svg << "<line x1=\"" << kLeft + kPlotWidth + 15 << "\" y1=\"" << ly << "\" x2=\"" << kLeft + kPlotWidth + 40
                << "\" y2=\"" << ly << "\" stroke=\"" << colour << "\" stroke-width=\"2\"/>\n"
                << "<text x=\"" << kLeft + kPlotWidth + 46 << "\" y=\"" << ly + 4 << "\">" << xml(series_[i].name)
                << "</text>\n";
        }
        for (std::size_t k = 0; k < caption_.size(); ++k)
            svg << "<text x=\"" << kLeft + kPlotWidth + 15 << "\" y=\""
                << kTop + 34 + 20.0 * static_cast<double>(series_.size()) + 15.0 * static_cast<double>(k)
                << "\" font-size=\"11\" fill=\"#555555\">" << xml(caption_[k]) << "</text>\n";
        svg << "</svg>\n";
        return svg.str();
    }

    std::vector<double> SvgLinePlot::xTicks(double low, double high) const
    {
        if (!logX_)
        {
            std::vector<double> ticks;
            for (double t : niceTicks(low, high))
                if (t >= low && t <= high)
                    ticks.push_back(t);
            return ticks;
        }
        std::vector<double> ticks;
        const int first = static_cast<int>(std::floor(std::log10(low)));
        const int last = static_cast<int>(std::ceil(std::log10(high)));
        for (int e = first; e <= last; ++e)
            for (double m : {1.0, 2.0, 5.0})
            {
                const double t = m * std::pow(10.0, e);
                if (t >= low * (1 - 1e-9) && t <= high * (1 + 1e-9))
                    ticks.push_back(t);
            }
        return ticks;
    }
}  // namespace ompl_dirt
