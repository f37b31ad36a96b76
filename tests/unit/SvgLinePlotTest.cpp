#include "ompl_dirt/io/SvgLinePlot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

using ompl_dirt::SvgLinePlot;

namespace
{
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    constexpr double kInfinity = std::numeric_limits<double>::infinity();

    std::size_t count(const std::string &text, const std::string &what)
    {
        std::size_t n = 0;
        for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size()))
            ++n;
        return n;
    }

    /// The points attribute of the k-th polyline (from 0).
    std::string polylinePoints(const std::string &svg, std::size_t k)
    {
        std::size_t at = 0;
        for (std::size_t i = 0; i <= k; ++i)
            at = svg.find("<polyline", i == 0 ? 0 : at + 1);
        const std::size_t begin = svg.find("points=\"", at) + 8;
        return svg.substr(begin, svg.find('"', begin) - begin);
    }
}  // namespace

TEST(SvgLinePlotTest, DrawsOneLineAndOneLegendEntryPerSeries)
{
    SvgLinePlot plot("Title & more", "x label", "y label", false);
    plot.add({"first", {{0, 1}, {1, 2}, {2, 3}}, {}});
    plot.add({"second <b>", {{0, 3}, {1, 2}, {2, 1}}, {}});
    const std::string svg = plot.render();
    EXPECT_EQ(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg ", 0), 0u);
    EXPECT_NE(svg.find("width=\"800.00\" height=\"460.00\""), std::string::npos);
    EXPECT_EQ(count(svg, "<polyline"), 2u);
    EXPECT_EQ(count(svg, "<polygon"), 0u);
    EXPECT_EQ(count(svg, "stroke-width=\"2\"/>"), 2u);  // the legend's line per series
    EXPECT_NE(svg.find(">Title &amp; more</text>"), std::string::npos);
    EXPECT_NE(svg.find(">x label</text>"), std::string::npos);
    EXPECT_NE(svg.find("rotate(-90)\" text-anchor=\"middle\">y label</text>"), std::string::npos);
    EXPECT_NE(svg.find(">second &lt;b&gt;</text>"), std::string::npos);
    // Two colours, in order.
    EXPECT_NE(svg.find("stroke=\"#1f77b4\" stroke-width=\"2\" points="), std::string::npos);
    EXPECT_NE(svg.find("stroke=\"#d62728\" stroke-width=\"2\" points="), std::string::npos);
    EXPECT_EQ(svg.substr(svg.size() - 7), "</svg>\n");
}

TEST(SvgLinePlotTest, MapsDataToThePlotArea)
{
    SvgLinePlot plot("t", "x", "y", false);
    plot.setYRange(0, 1);
    plot.add({"s", {{0, 0}, {5, 0.5}, {10, 1}}, {}});
    const std::string svg = plot.render();
    // x from 0 to 10 spans kLeft to kLeft + kPlotWidth, y from 1 to 0 spans kTop to kTop + kPlotHeight.
    EXPECT_EQ(polylinePoints(svg, 0), "70.00,400.00 350.00,220.00 630.00,40.00 ");
    EXPECT_EQ(SvgLinePlot::kLeft + SvgLinePlot::kPlotWidth, 630);
    EXPECT_EQ(SvgLinePlot::kTop + SvgLinePlot::kPlotHeight, 400);
    // Ticks of the fixed y range: 0, 0.2, ..., 1, each a grid line and a label.
    for (const char *label : {">0</text>", ">0.2</text>", ">0.4</text>", ">0.6</text>", ">0.8</text>", ">1</text>"})
        EXPECT_NE(svg.find(label), std::string::npos) << label;
    EXPECT_NE(svg.find("<text x=\"64.00\" y=\"404.00\" text-anchor=\"end\">0</text>"), std::string::npos);
    EXPECT_NE(svg.find("<text x=\"64.00\" y=\"44.00\" text-anchor=\"end\">1</text>"), std::string::npos);
    // x ticks 0, 2, ..., 10 under the plot.
    EXPECT_NE(svg.find("<text x=\"70.00\" y=\"416.00\" text-anchor=\"middle\">0</text>"), std::string::npos);
    EXPECT_NE(svg.find("<text x=\"630.00\" y=\"416.00\" text-anchor=\"middle\">10</text>"), std::string::npos);
}

TEST(SvgLinePlotTest, FitsTheYRangeToNiceTicks)
{
    SvgLinePlot plot("t", "x", "y", false);
    plot.add({"s", {{0, 1.5}, {1, 8.5}}, {}});
    const std::string svg = plot.render();
    // y from 1.5 to 8.5 widens to the ticks 0 ... 10 (step 2): 10 is at the top, 0 at the bottom.
    EXPECT_EQ(polylinePoints(svg, 0), "70.00,346.00 630.00,94.00 ");
    EXPECT_EQ(count(svg, "text-anchor=\"end\">"), 6u);
}

TEST(SvgLinePlotTest, ANonFiniteValueBreaksTheLine)
{
    SvgLinePlot plot("t", "x", "y", false);
    plot.setYRange(0, 1);
    plot.add({"s", {{0, 0}, {1, 1}, {2, kNaN}, {3, 0}, {4, kInfinity}, {5, 1}}, {}});
    const std::string svg = plot.render();
    EXPECT_EQ(count(svg, "<polyline"), 3u);
    EXPECT_EQ(polylinePoints(svg, 0), "70.00,400.00 182.00,40.00 ");
    EXPECT_EQ(polylinePoints(svg, 1), "406.00,400.00 ");
    EXPECT_EQ(polylinePoints(svg, 2), "630.00,40.00 ");
}

TEST(SvgLinePlotTest, DrawsBandsBeneathTheLinesAndCaptionLines)
{
    SvgLinePlot plot("t", "x", "y", false);
    plot.setYRange(0, 1);
    plot.setCaption({"line: median", "band: quartiles"});
    // The band is broken where its low end is not finite; a high end of +inf is clamped to the top.
    plot.add({"s",
              {{0, 0.5}, {1, 0.5}, {2, 0.5}, {3, 0.5}, {4, 0.5}},
              {{0.25, 0.75}, {0.25, kInfinity}, {kNaN, 1}, {0, 1}, {0, 1}}});
    plot.add({"no band", {{0, 0.1}, {4, 0.1}}, {}});
    const std::string svg = plot.render();
    EXPECT_EQ(count(svg, "<polygon"), 2u);
    EXPECT_NE(svg.find("fill-opacity=\"0.15\" stroke=\"none\" points=\"70.00,130.00 210.00,40.00 210.00,310.00 "
                       "70.00,310.00 \""),
              std::string::npos);
    EXPECT_NE(svg.find("points=\"490.00,40.00 630.00,40.00 630.00,400.00 490.00,400.00 \""), std::string::npos);
    EXPECT_LT(svg.find("<polygon"), svg.find("<polyline"));
    EXPECT_EQ(count(svg, "<rect x=\"645.00\""), 1u);  // the legend's band swatch, for the series with a band only
    EXPECT_NE(svg.find("fill=\"#555555\">line: median</text>"), std::string::npos);
    EXPECT_NE(svg.find("fill=\"#555555\">band: quartiles</text>"), std::string::npos);
}

TEST(SvgLinePlotTest, LogScaleMapsDecadesEquallyAndLeavesOutNonPositiveX)
{
    SvgLinePlot plot("t", "time", "y", true);
    plot.setYRange(0, 1);
    plot.add({"s", {{0, 0}, {0.01, 0}, {0.1, 0.5}, {1, 1}}, {}});
    const std::string svg = plot.render();
    EXPECT_EQ(polylinePoints(svg, 0), "70.00,400.00 350.00,220.00 630.00,40.00 ");
    EXPECT_NE(svg.find(">time (log scale)</text>"), std::string::npos);
    // Two decades: 1, 2 and 5 of each are labelled.
    for (const char *label : {">0.01</text>", ">0.02</text>", ">0.05</text>", ">0.1</text>", ">0.5</text>"})
        EXPECT_NE(svg.find(label), std::string::npos) << label;
}

TEST(SvgLinePlotTest, ManyDecadesLabelOnlyPowersOfTen)
{
    SvgLinePlot plot("t", "time", "y", true);
    plot.add({"s", {{1e-3, 1}, {10, 2}}, {}});
    const std::string svg = plot.render();
    EXPECT_NE(svg.find(">0.001</text>"), std::string::npos);
    EXPECT_NE(svg.find(">10</text>"), std::string::npos);
    EXPECT_EQ(svg.find(">0.002</text>"), std::string::npos);
    EXPECT_EQ(svg.find(">5</text>"), std::string::npos);
    // Vertical grid lines at 1, 2 and 5 of each decade, labelled or not: 3 per decade for 4 decades, and 10.
    EXPECT_EQ(count(svg, "\" y2=\"400.00\" stroke=\"#e0e0e0\"/>") - count(svg, "y1=\"400.00\" x2=\"630.00\""), 13u);
}

TEST(SvgLinePlotTest, SaveNamesAFileItCannotWrite)
{
    SvgLinePlot plot("t", "x", "y", false);
    try
    {
        plot.save("/no/such/directory/plot.svg");
        FAIL() << "expected an exception";
    }
    catch (const std::runtime_error &e)
    {
        EXPECT_STREQ(e.what(), "cannot write '/no/such/directory/plot.svg'");
    }
}
