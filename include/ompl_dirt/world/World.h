#pragma once

#include "ompl_dirt/world/Geometry.h"
#include "ompl_dirt/world/OccupancyGrid.h"

#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// The vehicle's rectangular body, centred on the state's (x, y), long axis along the heading.
    struct Footprint
    {
        double length = 0.9;  ///< along the heading (m)
        double width = 0.6;   ///< across the heading (m)
    };

    /// The heading tolerance of a goal with a heading when none is given (rad): nav2's default yaw goal tolerance.
    constexpr double kDefaultHeadingTolerance = 0.25;

    /// The value of World's start and goal fields that says "not given" (a world loaded from a map has neither).
    constexpr double kUnsetCoordinate = std::numeric_limits<double>::quiet_NaN();

    /// A planar planning problem: workspace bounds, obstacles (boxes, and the blocked cells of an occupancy grid),
    /// start state and goal region (a disc on (x, y), optionally with a heading). A world read from a map has no
    /// start and no goal (startX and goalCentre.x are kUnsetCoordinate) until setStart() and setGoal() or
    /// withStartAndGoal() give them. A plain value type; copy freely (the grid's cells are shared).
    struct World
    {
        std::string name = "unnamed";
        double xMin = -10, yMin = -10, xMax = 30, yMax = 30;  ///< workspace bounds (m)
        std::vector<OrientedBox> obstacles;
        /// Map obstacles beside the boxes (null: none). A world made from a map has the grid's extent as bounds.
        std::shared_ptr<const OccupancyGrid> grid;
        double startX = 0, startY = 0, startTheta = 0;  ///< start pose (m, m, rad); startX NaN: no start
        double startVLeft = 0, startVRight = 0;         ///< start tread speeds (m/s)
        Point2 goalCentre{20, 20};                      ///< goal disc centre (m); x NaN: no goal
        double goalRadius = 0.5;                        ///< goal disc radius (m)
        /// The heading the goal asks for (rad), within goalHeadingTolerance; none: any heading reaches the goal.
        std::optional<double> goalTheta;
        double goalHeadingTolerance = kDefaultHeadingTolerance;  ///< rad, in (0, pi]; used with goalTheta

        bool hasStart() const
        {
            return !std::isnan(startX);
        }
        bool hasGoal() const
        {
            return !std::isnan(goalCentre.x);
        }

        double width() const
        {
            return xMax - xMin;
        }
        double height() const
        {
            return yMax - yMin;
        }
        /// Whether p lies within the bounds and, when the world's map is turned (its bounds then hold the map's
        /// rectangle and the corners around it), on the map.
        bool inBounds(const Point2 &p) const
        {
            return p.x >= xMin && p.x <= xMax && p.y >= yMin && p.y <= yMax &&
                   (!grid || !grid->turned() || grid->onGrid(p));
        }
        /// The body at the start pose.
        OrientedBox startBody(const Footprint &footprint = {}) const
        {
            return {{startX, startY}, footprint.length, footprint.width, startTheta};
        }
    };

    /// The longest side of a world's bounds (m) that validateWorld() accepts: far beyond any world a treaded vehicle
    /// plans in (the shipped ones are 40 m), and small enough that what is built over the bounds stays bounded.
    constexpr double kMaxWorldSide = 1000.0;

    /// A world file that cannot be used. what() is one line: "<source>[:<line>]: <problem>".
    class WorldFileError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// Parses the text world format (docs/world-format.md) and validates the result with `footprint`.
    /// `source` names the input in error messages. Throws WorldFileError.
    World parseWorld(std::istream &input, const std::string &source, const Footprint &footprint = {});
    World parseWorldText(const std::string &text, const std::string &source, const Footprint &footprint = {});
    /// Reads a world file; a path ending in ".yaml" or ".yml" is read as an occupancy-grid map instead, with `maps`
    /// (loadMapWorld(), world/OccupancyMap.h: no start, no goal). The one place that tells a map from a world file.
    World loadWorld(const std::string &path, const Footprint &footprint = {}, const OccupancyMapOptions &maps = {});

    /// Writes `world` in the text format; parseWorld() reads it back exactly (17 significant digits). Each of
    /// `comments` becomes a "# ..." line after the format line (line breaks in it become blanks). Throws
    /// WorldFileError for a world the format cannot hold: one with a grid, or without start or goal.
    void writeWorld(std::ostream &output, const World &world, const std::vector<std::string> &comments = {});
    void saveWorld(const std::string &path, const World &world, const std::vector<std::string> &comments = {});

    /// Semantic checks (bounds, at most kMaxWorldSide a side, sizes, start and goal placement, against the boxes and
    /// the grid's blocked cells). A world without start or goal passes; TreadedVehicleProblem refuses it. Throws
    /// WorldFileError prefixed by `source`.
    void validateWorld(const World &world, const std::string &source, const Footprint &footprint = {});

    /// Changes of a world's start pose and goal, as a command line, a configuration file's [problem] or Python give
    /// them; each field left empty keeps the world's own.
    struct StartAndGoal
    {
        std::optional<double> startX, startY, startTheta;       ///< m, m, rad
        std::optional<double> goalX, goalY, goalRadius;         ///< m
        std::optional<double> goalTheta, goalHeadingTolerance;  ///< rad; a tolerance alone keeps the goal's heading

        /// Whether any field is set.
        bool any() const;
    };

    /// `world` with `changes` made, validated as validateWorld() does (WorldFileError prefixed by `source`). A world
    /// without a goal radius (a map) gets World's default one unless `changes` has one.
    World withStartAndGoal(World world, const StartAndGoal &changes, const std::string &source,
                           const Footprint &footprint = {});

    /// Gives `world` a start state: the pose must be finite, its centre within the bounds and its body (`footprint`)
    /// clear of the boxes and of the grid's blocked cells. Throws WorldFileError prefixed by the world's name, and
    /// leaves the world as it was.
    void setStart(World &world, double x, double y, double theta, double vLeft = 0.0, double vRight = 0.0,
                  const Footprint &footprint = {});
    /// Gives `world` a goal disc: a finite centre within the bounds and outside every box and blocked cell, a radius
    /// > 0. Throws WorldFileError prefixed by the world's name, and leaves the world as it was.
    void setGoal(World &world, const Point2 &centre, double radius);

    /// A world whose obstacles are the blocked cells of `grid`: bounds = the grid's extent (for a turned grid, the
    /// smallest rectangle holding it), no box, no start and no goal. Throws WorldFileError (prefixed by `name`) for a grid longer than kMaxWorldSide a side.
    World gridWorld(const OccupancyGrid &grid, const std::string &name = "map");
    /// The same from an array of cells, as an image or an array library holds a map: `cells` has width x height
    /// values, row-major from the lowest row (index j * width + i is the cell at column i, row j, whose lower-left
    /// corner is origin + (i, j) resolution), each 0 (free), 1 (occupied) or 2 (unknown, blocked unless
    /// `unknownIsFree`). `resolution` is the cell side (m). Throws WorldFileError prefixed by `name` for a wrong
    /// count or value, a resolution that is not finite and > 0, a non-finite origin, more than
    /// OccupancyGrid::kMaxCells cells or more than kMaxWorldSide a side. `yaw` (rad) turns the map about the origin
    /// (OccupancyGrid).
    World gridWorld(const std::vector<std::uint8_t> &cells, int width, int height, double resolution,
                    const Point2 &origin, const std::string &name = "map", bool unknownIsFree = false,
                    double yaw = 0.0);

    /// The evaluation worlds shipped with the library ("Greedy", "Explore"), embedded in it.
    std::vector<std::string> defaultWorldNames();
    /// Case-insensitive lookup; throws WorldFileError for an unknown name.
    World defaultWorld(const std::string &name);
}  // namespace ompl_dirt
