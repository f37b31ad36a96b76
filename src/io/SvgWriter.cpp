#include "ompl_dirt/io/SvgWriter.h"

#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <ompl/base/ScopedState.h>
#include <ompl/control/PlannerData.h>

#include <png.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <locale>
#include <sstream>
#include <stdexcept>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        // Layout (px).
        constexpr double kMargin = 20.0;
        constexpr double kTitleBand = 36.0;
        constexpr double kLegendBand = 34.0;
        constexpr double kTitleFontSize = 15.0;
        constexpr double kLegendFontSize = 12.0;

        // Colours.
        constexpr const char *kObstacleFill = "#5a5a5a";
        constexpr std::uint8_t kBlockedGrey = 0x5a;  ///< a blocked map cell, as kObstacleFill
        constexpr std::uint8_t kUnknownGrey = 0xc8;  ///< an unknown map cell that is free
        constexpr const char *kUnknownFill = "#c8c8c8";
        constexpr const char *kGoalColour = "#2ca02c";
        constexpr const char *kStartColour = "#ff7f0e";
        constexpr const char *kTreeColour = "#5b8cc0";
        constexpr const char *kInactiveColour = "#cccccc";
        constexpr const char *kPathColour = "#d62728";

        Point2 position(const ob::State *state)
        {
            const TreadedState s = TreadedStateSpace::read(state);
            return {s.x, s.y};
        }

        OrientedBox body(const ob::State *state, const Footprint &footprint)
        {
            const TreadedState s = TreadedStateSpace::read(state);
            return {{s.x, s.y}, footprint.length, footprint.width, s.theta};
        }

        bool isFinite(const Point2 &p)
        {
            return std::isfinite(p.x) && std::isfinite(p.y);
        }

        /// The stream the document is built in: classic locale, fixed notation, `decimals` digits.
        std::ostringstream documentStream(int decimals)
        {
            std::ostringstream os;
            os.imbue(std::locale::classic());
            os << std::fixed << std::setprecision(decimals);
            return os;
        }

        /// A pixel-space number with one decimal, independent of the document stream's precision.
        std::string px(double value)
        {
            std::ostringstream os;
            os.imbue(std::locale::classic());
            os << std::fixed << std::setprecision(1) << value;
            return os.str();
        }

        /// "x,y x,y ..." of a polyline, dropping points closer than `minSpacing` to the last one written
        /// (the last point is always kept) and non-finite points.
        void writePoints(std::ostream &os, const std::vector<Point2> &points, double minSpacing)
        {
            bool first = true;
            Point2 last{};
            for (std::size_t i = 0; i < points.size(); ++i)
            {
                const Point2 &p = points[i];
                if (!isFinite(p))
                    continue;
                const bool isLast = i + 1 == points.size();
                if (!first && !isLast && distance(p, last) < minSpacing)
                    continue;
                if (!first)
                    os << ' ';
                os << p.x << ',' << p.y;
                last = p;
                first = false;
            }
        }

        std::size_t finiteCount(const std::vector<Point2> &points)
        {
            return static_cast<std::size_t>(std::count_if(points.begin(), points.end(), isFinite));
        }

        void writePolygon(std::ostream &os, const OrientedBox &box)
        {
            const auto corners = box.corners();
            const std::vector<Point2> points(corners.begin(), corners.end());
            if (finiteCount(points) != points.size())
                return;
            os << "<polygon points=\"";
            writePoints(os, points, 0.0);
            os << "\"/>\n";
        }

        std::string base64(const std::vector<std::uint8_t> &bytes)
        {
            static const char *const digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
            std::string out;
            out.reserve((bytes.size() + 2) / 3 * 4);
            for (std::size_t k = 0; k < bytes.size(); k += 3)
            {
                const std::size_t left = bytes.size() - k;
                const unsigned chunk = (bytes[k] << 16u) | (left > 1 ? bytes[k + 1] << 8u : 0u) |
                                       (left > 2 ? bytes[k + 2] : 0u);
                out += digits[(chunk >> 18) & 63];
                out += digits[(chunk >> 12) & 63];
                out += left > 1 ? digits[(chunk >> 6) & 63] : '=';
                out += left > 2 ? digits[chunk & 63] : '=';
            }
            return out;
        }

        /// The map as a grey + alpha PNG, one pixel a cell: blocked cells dark, unknown free cells light, free cells
        /// transparent. Its rows go from the map's lowest row, since the picture's world group flips y. Empty when
        /// libpng fails.
        std::vector<std::uint8_t> mapPng(const OccupancyGrid &grid)
        {
            std::vector<std::uint8_t> pixels(2 * static_cast<std::size_t>(grid.width()) * grid.height(), 0);
            for (int j = 0; j < grid.height(); ++j)
                for (int i = 0; i < grid.width(); ++i)
                {
                    std::uint8_t *pixel = &pixels[2 * (static_cast<std::size_t>(j) * grid.width() + i)];
                    if (grid.blocked(i, j))
                        pixel[0] = kBlockedGrey;
                    else if (grid.state(i, j) == CellState::Unknown)
                        pixel[0] = kUnknownGrey;
                    else
                        continue;
                    pixel[1] = 255;
                }
            png_image image;
            std::memset(&image, 0, sizeof image);
            image.version = PNG_IMAGE_VERSION;
            image.width = static_cast<png_uint_32>(grid.width());
            image.height = static_cast<png_uint_32>(grid.height());
            image.format = PNG_FORMAT_GA;
            png_alloc_size_t size = 0;
            if (!png_image_write_get_memory_size(image, size, 0, pixels.data(), 0, nullptr))
                return {};
            std::vector<std::uint8_t> png(size);
            if (!png_image_write_to_memory(&image, png.data(), &size, 0, pixels.data(), 0, nullptr))
                return {};
            png.resize(size);
            return png;
        }

        /// The occupancy grid as one embedded image over its extent (m), drawn without smoothing.
        void writeMapImage(std::ostream &os, const OccupancyGrid &grid)
        {
            const std::vector<std::uint8_t> png = mapPng(grid);
            if (png.empty())
                return;
            // The image covers the map's frame; a turned map turns it about the origin (the world group's y points
            // up, so a positive angle turns counter-clockwise as the yaw does).
            const AxisAlignedBounds extent = grid.frameExtent();
            os << "<image id=\"map\" x=\"" << extent.xMin << "\" y=\"" << extent.yMin << "\" width=\""
               << extent.xMax - extent.xMin << "\" height=\"" << extent.yMax - extent.yMin << "\" ";
            if (grid.turned())
                os << "transform=\"rotate(" << grid.yaw() * 180.0 / M_PI << " " << grid.origin().x << " "
                   << grid.origin().y << ")\" ";
            os << "preserveAspectRatio=\"none\" style=\"image-rendering:pixelated\" "
               << "xlink:href=\"data:image/png;base64," << base64(png) << "\"/>\n";
        }

        /// A legend entry: a swatch and a label, and the width both take.
        struct LegendItem
        {
            enum class Swatch
            {
                Box,
                Disc,
                Line
            };
            Swatch swatch;
            std::string colour;
            std::string label;

            double width() const
            {
                // No text metrics in SVG 1.1: estimate sans-serif glyphs as 0.6 em wide.
                return 22.0 + 0.6 * kLegendFontSize * static_cast<double>(label.size()) + 18.0;
            }
        };
    }  // namespace

    /// Text content or attribute value: XML-escaped, and the control characters XML 1.0 forbids replaced.
    std::string escapeXml(const std::string &text)
    {
        std::string out;
        out.reserve(text.size());
        for (const char c : text)
        {
            switch (c)
            {
                case '&':
                    out += "&amp;";
                    break;
                case '<':
                    out += "&lt;";
                    break;
                case '>':
                    out += "&gt;";
                    break;
                case '"':
                    out += "&quot;";
                    break;
                case '\'':
                    out += "&apos;";
                    break;
                default:
                    out += (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) ? '?' : c;
            }
        }
        return out;
    }


    SvgWriter::SvgWriter(const TreadedVehicleProblem &problem)
      : world_(problem.world())
      , footprint_{problem.options().vehicle.bodyLength, problem.options().vehicle.bodyWidth}
      , si_(problem.spaceInformation())
      , title_(problem.world().name)
    {
    }

    void SvgWriter::setTitle(std::string title)
    {
        title_ = std::move(title);
    }

    SvgWriter::Polyline SvgWriter::propagatedTrajectory(const ob::State *from, const oc::Control *control,
                                                         double duration, ob::State *scratchA,
                                                         ob::State *scratchB) const
    {
        Polyline line{position(from)};
        const double dt = si_->getPropagationStepSize();
        const double stepCount = std::floor(duration / dt + 1e-6);
        // A duration no planner of ours produces (non-finite, negative, absurdly long): the caller draws the
        // chord to the child instead of propagating for ever.
        if (!(std::isfinite(stepCount) && stepCount >= 0.0 && stepCount <= 1e5))
            return line;
        const double remainder = duration - stepCount * dt;

        const oc::StatePropagatorPtr &propagator = si_->getStatePropagator();
        si_->copyState(scratchA, from);
        const auto advance = [&](double h) {
            propagator->propagate(scratchA, control, h, scratchB);
            std::swap(scratchA, scratchB);
            line.push_back(position(scratchA));
        };
        for (int i = 0; i < static_cast<int>(stepCount); ++i)
            advance(dt);
        if (remainder > 1e-6 * dt)
            advance(remainder);
        return line;
    }

    void SvgWriter::addTree(const ob::PlannerData &data)
    {
        const std::size_t total = data.numEdges();
        const std::size_t edgeStride = total > kMaxTreeEdges ? (total + kMaxTreeEdges - 1) / kMaxTreeEdges : 1;
        const std::size_t vertexCount = data.numVertices();
        const std::size_t vertexStride =
            vertexCount > kMaxTreeEdges ? (vertexCount + kMaxTreeEdges - 1) / kMaxTreeEdges : 1;
        treeEdgesTotal_ += total;

        ob::ScopedState<> scratchA(si_), scratchB(si_);
        std::vector<unsigned int> children;
        std::size_t edgeIndex = 0;
        for (unsigned int v = 0; v < vertexCount; ++v)
        {
            const ob::PlannerDataVertex &parent = data.getVertex(v);
            if (parent.getTag() != 0 && parent.getState() != nullptr && v % vertexStride == 0)
                inactiveVertices_.push_back(position(parent.getState()));

            data.getEdges(v, children);
            for (const unsigned int w : children)
            {
                if (edgeIndex++ % edgeStride != 0)
                    continue;
                const ob::PlannerDataVertex &child = data.getVertex(w);
                if (parent.getState() == nullptr || child.getState() == nullptr)
                    continue;

                Polyline line;
                const auto *edge = dynamic_cast<const oc::PlannerDataEdgeControl *>(&data.getEdge(v, w));
                if (edge != nullptr && edge->getControl() != nullptr)
                    line = propagatedTrajectory(parent.getState(), edge->getControl(), edge->getDuration(),
                                                scratchA.get(), scratchB.get());
                else
                    line = {position(parent.getState())};
                // End exactly on the stored child: a propagator that disagrees with the planner's shows as a
                // kink rather than as a gap in the tree.
                const Point2 end = position(child.getState());
                if (distance(line.back(), end) > 1e-9)
                    line.push_back(end);

                (child.getTag() != 0 ? inactiveEdges_ : activeEdges_).push_back(std::move(line));
                ++treeEdgesDrawn_;
            }
        }
    }

    void SvgWriter::addPath(const oc::PathControl &path)
    {
        oc::PathControl trajectory(path);
        trajectory.interpolate();

        Polyline line;
        double time = 0.0, nextBody = kFootprintInterval;
        bool lastDrawn = false;
        const std::size_t stateCount = trajectory.getStateCount();
        for (std::size_t i = 0; i < stateCount; ++i)
        {
            const ob::State *state = trajectory.getState(i);
            line.push_back(position(state));
            lastDrawn = false;
            if (i == 0 || i - 1 >= trajectory.getControlCount())
                continue;
            time += trajectory.getControlDuration(i - 1);
            if (time >= nextBody - 1e-9)
            {
                pathBodies_.push_back(body(state, footprint_));
                lastDrawn = true;
                while (nextBody <= time + 1e-9)
                    nextBody += kFootprintInterval;
            }
        }
        if (stateCount > 1 && !lastDrawn)
            pathBodies_.push_back(body(trajectory.getState(stateCount - 1), footprint_));
        pathDuration_ += path.length();
        paths_.push_back(std::move(line));
    }

    void SvgWriter::write(std::ostream &out) const
    {
        const double worldWidth = world_.width(), worldHeight = world_.height();
        const double scale = kWorldPixels / std::max(worldWidth, worldHeight);  // px per m
        const double pixel = 1.0 / scale;                                        // m per px
        // Enough decimals for 0.2 px, so the picture is exact at its size and the file stays small.
        const int decimals = std::clamp(static_cast<int>(std::ceil(std::log10(5.0 * scale))), 0, 9);

        std::vector<LegendItem> legend = {{LegendItem::Swatch::Box, kObstacleFill, "obstacle"},
                                          {LegendItem::Swatch::Disc, kGoalColour, "goal"},
                                          {LegendItem::Swatch::Box, kStartColour, "start"}};
        if (treeEdgesTotal_ > 0)
        {
            std::string label = "tree (" + std::to_string(treeEdgesTotal_) + " edges";
            if (treeEdgesDrawn_ < treeEdgesTotal_)
                label += ", " + std::to_string(treeEdgesDrawn_) + " drawn";
            legend.push_back({LegendItem::Swatch::Line, kTreeColour, label + ")"});
        }
        if (world_.grid && world_.grid->unknownIsFree() && world_.grid->count(CellState::Unknown) > 0)
            legend.push_back({LegendItem::Swatch::Box, kUnknownFill, "unknown (free)"});
        if (!inactiveEdges_.empty() || !inactiveVertices_.empty())
            legend.push_back({LegendItem::Swatch::Line, kInactiveColour, "inactive"});
        if (!paths_.empty())
        {
            std::ostringstream label;
            label.imbue(std::locale::classic());
            label << "solution (" << std::fixed << std::setprecision(1) << pathDuration_ << " s, body every "
                  << kFootprintInterval << " s)";
            legend.push_back({LegendItem::Swatch::Line, kPathColour, label.str()});
        }
        double legendWidth = 0.0;
        for (const LegendItem &item : legend)
            legendWidth += item.width();

        const double canvasWidth = std::ceil(std::max(worldWidth * scale, legendWidth) + 2.0 * kMargin);
        const double canvasHeight = std::ceil(kTitleBand + worldHeight * scale + kLegendBand);
        const double left = 0.5 * (canvasWidth - worldWidth * scale);
        // World (x, y) -> pixel (tx + scale x, ty - scale y): y up.
        const double tx = left - scale * world_.xMin, ty = kTitleBand + scale * world_.yMax;

        std::ostringstream os = documentStream(decimals);
        os << "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
        // SVG 1.1 names an image's data by xlink:href.
        const char *xlink = world_.grid ? " xmlns:xlink=\"http://www.w3.org/1999/xlink\"" : "";
        os << "<svg xmlns=\"http://www.w3.org/2000/svg\"" << xlink << " version=\"1.1\" width=\"" << px(canvasWidth)
           << "\" height=\"" << px(canvasHeight) << "\" viewBox=\"0 0 " << px(canvasWidth) << ' '
           << px(canvasHeight) << "\">\n";
        os << "<title>" << escapeXml(title_) << "</title>\n";
        os << "<rect x=\"0\" y=\"0\" width=\"" << px(canvasWidth) << "\" height=\"" << px(canvasHeight)
           << "\" fill=\"white\"/>\n";
        os << "<text x=\"" << px(kMargin) << "\" y=\"" << px(0.5 * kTitleBand + 0.35 * kTitleFontSize)
           << "\" font-family=\"sans-serif\" font-size=\"" << px(kTitleFontSize) << "\">" << escapeXml(title_)
           << "</text>\n";

        // Everything below is in world coordinates (m); stroke widths are given in px times `pixel`.
        os << "<g transform=\"matrix(" << px(scale) << " 0 0 " << px(-scale) << ' ' << px(tx) << ' ' << px(ty)
           << ")\" stroke-linejoin=\"round\" stroke-linecap=\"round\">\n";
        os << "<rect id=\"bounds\" x=\"" << world_.xMin << "\" y=\"" << world_.yMin << "\" width=\"" << worldWidth
           << "\" height=\"" << worldHeight << "\" fill=\"#fbfbfb\" stroke=\"black\" stroke-width=\""
           << 1.5 * pixel << "\"/>\n";

        if (world_.grid)
            writeMapImage(os, *world_.grid);

        const auto writePolylines = [&](const char *id, const std::vector<Polyline> &lines, const char *colour,
                                        double widthPx, double opacity) {
            if (lines.empty())
                return;
            os << "<g id=\"" << id << "\" fill=\"none\" stroke=\"" << colour << "\" stroke-width=\""
               << widthPx * pixel << "\" stroke-opacity=\"" << px(opacity) << "\">\n";
            for (const Polyline &line : lines)
            {
                if (finiteCount(line) < 2)
                    continue;
                os << "<polyline points=\"";
                writePoints(os, line, pixel);
                os << "\"/>\n";
            }
            os << "</g>\n";
        };

        writePolylines("tree-inactive", inactiveEdges_, kInactiveColour, 0.7, 1.0);
        if (!inactiveVertices_.empty())
        {
            os << "<g id=\"tree-inactive-vertices\" fill=\"" << kInactiveColour << "\" stroke=\"none\">\n";
            for (const Point2 &p : inactiveVertices_)
                if (isFinite(p))
                    os << "<circle cx=\"" << p.x << "\" cy=\"" << p.y << "\" r=\"" << 1.2 * pixel << "\"/>\n";
            os << "</g>\n";
        }
        writePolylines("tree", activeEdges_, kTreeColour, 0.7, 0.8);

        os << "<g id=\"obstacles\" fill=\"" << kObstacleFill << "\" stroke=\"#333333\" stroke-width=\"" << pixel
           << "\">\n";
        for (const OrientedBox &box : world_.obstacles)
            writePolygon(os, box);
        os << "</g>\n";

        os << "<circle id=\"goal\" cx=\"" << world_.goalCentre.x << "\" cy=\"" << world_.goalCentre.y << "\" r=\""
           << world_.goalRadius << "\" fill=\"" << kGoalColour << "\" fill-opacity=\"0.4\" stroke=\""
           << kGoalColour << "\" stroke-width=\"" << 1.5 * pixel << "\"/>\n";

        if (!pathBodies_.empty())
        {
            // Outlines only, faint: at 0.7 m/s a 0.9 m body overlaps the one drawn a second earlier.
            os << "<g id=\"path-bodies\" fill=\"none\" stroke=\"" << kPathColour << "\" stroke-opacity=\"0.55\" "
               << "stroke-width=\"" << 0.6 * pixel << "\">\n";
            for (const OrientedBox &box : pathBodies_)
                writePolygon(os, box);
            os << "</g>\n";
        }
        writePolylines("path", paths_, kPathColour, 2.5, 1.0);

        // The start body, with a tick from its centre to its front edge for the heading.
        const OrientedBox start = world_.startBody(footprint_);
        os << "<g id=\"start\" fill=\"" << kStartColour << "\" fill-opacity=\"0.85\" stroke=\"#8c4500\" "
           << "stroke-width=\"" << pixel << "\">\n";
        writePolygon(os, start);
        const Point2 front{start.centre.x + 0.5 * start.sizeX * std::cos(start.yaw),
                           start.centre.y + 0.5 * start.sizeX * std::sin(start.yaw)};
        os << "<line x1=\"" << start.centre.x << "\" y1=\"" << start.centre.y << "\" x2=\"" << front.x
           << "\" y2=\"" << front.y << "\"/>\n";
        os << "</g>\n";
        os << "</g>\n";

        // Legend, in pixels below the world.
        const double legendY = kTitleBand + worldHeight * scale + 0.5 * kLegendBand;
        double x = kMargin;
        os << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"" << px(kLegendFontSize) << "\">\n";
        for (const LegendItem &item : legend)
        {
            switch (item.swatch)
            {
                case LegendItem::Swatch::Box:
                    os << "<rect x=\"" << px(x) << "\" y=\"" << px(legendY - 6.0)
                       << "\" width=\"16\" height=\"12\" fill=\"" << item.colour << "\"/>\n";
                    break;
                case LegendItem::Swatch::Disc:
                    os << "<circle cx=\"" << px(x + 8.0) << "\" cy=\"" << px(legendY) << "\" r=\"6\" fill=\""
                       << item.colour << "\"/>\n";
                    break;
                case LegendItem::Swatch::Line:
                    os << "<line x1=\"" << px(x) << "\" y1=\"" << px(legendY) << "\" x2=\"" << px(x + 16.0)
                       << "\" y2=\"" << px(legendY) << "\" stroke=\"" << item.colour << "\" stroke-width=\"3\"/>\n";
                    break;
            }
            os << "<text x=\"" << px(x + 22.0) << "\" y=\"" << px(legendY + 0.35 * kLegendFontSize) << "\">"
               << escapeXml(item.label) << "</text>\n";
            x += item.width();
        }
        os << "</g>\n";
        os << "</svg>\n";
        out << os.str();
    }

    void SvgWriter::save(const std::string &path) const
    {
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        if (!file)
            throw std::runtime_error("SvgWriter: cannot open '" + path + "' for writing");
        write(file);
        file.flush();
        if (!file)
            throw std::runtime_error("SvgWriter: writing '" + path + "' failed");
    }
}  // namespace ompl_dirt
