#pragma once

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/Geometry.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>

#include <cstddef>
#include <iosfwd>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// Text made safe for XML text content and attribute values: & < > " ' escaped, and the control characters
    /// XML 1.0 forbids replaced.
    std::string escapeXml(const std::string &text);

    /// @anchor SvgWriter
    /// @par Short description
    /// Draws a treaded-vehicle problem and what a control planner made of it as one SVG 1.1 picture, about
    /// 800 px on its longer side: the world bounds, the occupancy grid's map as an embedded PNG image (one pixel a
    /// cell, a few kB for a building), the (rotated) obstacle boxes, the start body, the goal
    /// disc, any number of search trees and solution paths, a title line above and a legend line below.
    /// Geometry is written in world coordinates (m) inside one group whose transform scales and flips y, so
    /// y points up in the picture as in the world.
    ///
    /// Tree and path are re-propagated with the problem's StatePropagator in steps of the propagation
    /// step, so curved maneuvers are drawn as the curves the vehicle really drives, not as chords.
    ///
    /// Copies the world and the footprint and shares the problem's SpaceInformation (for propagation):
    /// the writer never refers to the problem itself after construction. addTree() and addPath() extract
    /// everything they draw at once, so the planner may be cleared or destroyed afterwards.
    /// Copyable and movable (plain data plus a shared SpaceInformation).
    class SvgWriter
    {
    public:
        /// Tree edges drawn per addTree() call at most. A 60 s SST run holds hundreds of thousands of
        /// edges; all of them would make a picture of hundreds of MB that no viewer opens. Beyond the cap an
        /// evenly spaced subset (every k-th edge in PlannerData order) is drawn and the legend says so.
        static constexpr std::size_t kMaxTreeEdges = 20000;
        /// Time between two body footprints drawn along a solution path (s).
        static constexpr double kFootprintInterval = 1.0;
        /// Size of the picture's longer world side (px).
        static constexpr double kWorldPixels = 800.0;
        /// PlannerData vertex tag of an inactive vertex (e.g. a node pruned by SST/DIRT but still kept in the
        /// tree because it has children). Tag 0 is an ordinary active vertex; any non-zero tag is drawn as
        /// inactive, in light grey, together with the edge that leads into it.
        static constexpr int kInactiveVertexTag = 1;

        explicit SvgWriter(const TreadedVehicleProblem &problem);

        /// Adds the tree of a control planner. Pass an ompl::control::PlannerData so that the edges carry
        /// their control and duration (ompl::control::PlannerDataEdgeControl); an edge without a control
        /// is drawn as a straight segment between its two vertices. Edges are directed parent -> child, as
        /// OMPL's control planners store them.
        void addTree(const ompl::base::PlannerData &data);

        /// Adds a solution path: its trajectory interpolated at the propagation step
        /// (PathControl::interpolate() on a copy), drawn in a strong colour, with the body footprint every
        /// kFootprintInterval seconds and at the end.
        void addPath(const ompl::control::PathControl &path);

        /// One line drawn above the world. The default is the world's name.
        void setTitle(std::string title);

        /// Writes the whole document (UTF-8, decimal points regardless of the stream's locale).
        void write(std::ostream &out) const;
        /// Writes the document to `path`. Throws std::runtime_error naming `path` when the file cannot be
        /// written.
        void save(const std::string &path) const;

        /// Edges added by addTree() calls, in total and drawn (after the per-tree cap).
        std::size_t treeEdgeCount() const
        {
            return treeEdgesTotal_;
        }
        std::size_t drawnTreeEdgeCount() const
        {
            return treeEdgesDrawn_;
        }

    private:
        /// A trajectory in world coordinates (m).
        using Polyline = std::vector<Point2>;

        /// Positions along `duration` seconds of `control` from `from`, one per propagation step (the last one
        /// possibly shorter), starting with `from`'s own position.
        Polyline propagatedTrajectory(const ompl::base::State *from, const ompl::control::Control *control,
                                      double duration, ompl::base::State *scratchA,
                                      ompl::base::State *scratchB) const;

        World world_;
        Footprint footprint_;
        ompl::control::SpaceInformationPtr si_;
        std::string title_;

        std::vector<Polyline> activeEdges_;    ///< tree edges into active vertices
        std::vector<Polyline> inactiveEdges_;  ///< tree edges into inactive vertices (tag != 0)
        std::vector<Point2> inactiveVertices_;
        std::size_t treeEdgesTotal_ = 0, treeEdgesDrawn_ = 0;

        std::vector<Polyline> paths_;
        std::vector<OrientedBox> pathBodies_;  ///< footprints along the paths
        double pathDuration_ = 0.0;            ///< sum of the added paths' durations (s), for the legend
    };
}  // namespace ompl_dirt
