#pragma once

#include "ompl_dirt/world/Geometry.h"

#include <iosfwd>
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

    /// A planar planning problem: workspace bounds, box obstacles, start state and goal region (a disc on (x, y),
    /// optionally with a heading). A plain value type; copy freely.
    struct World
    {
        std::string name = "unnamed";
        double xMin = -10, yMin = -10, xMax = 30, yMax = 30;  ///< workspace bounds (m)
        std::vector<OrientedBox> obstacles;
        double startX = 0, startY = 0, startTheta = 0;  ///< start pose (m, m, rad)
        double startVLeft = 0, startVRight = 0;         ///< start tread speeds (m/s)
        Point2 goalCentre{20, 20};                      ///< goal disc centre (m)
        double goalRadius = 0.5;                        ///< goal disc radius (m)
        /// The heading the goal asks for (rad), within goalHeadingTolerance; none: any heading reaches the goal.
        std::optional<double> goalTheta;
        double goalHeadingTolerance = kDefaultHeadingTolerance;  ///< rad, in (0, pi]; used with goalTheta

        double width() const
        {
            return xMax - xMin;
        }
        double height() const
        {
            return yMax - yMin;
        }
        bool inBounds(const Point2 &p) const
        {
            return p.x >= xMin && p.x <= xMax && p.y >= yMin && p.y <= yMax;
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
    World loadWorld(const std::string &path, const Footprint &footprint = {});

    /// Writes `world` in the text format; parseWorld() reads it back exactly (17 significant digits). Each of
    /// `comments` becomes a "# ..." line after the format line (line breaks in it become blanks).
    void writeWorld(std::ostream &output, const World &world, const std::vector<std::string> &comments = {});
    void saveWorld(const std::string &path, const World &world, const std::vector<std::string> &comments = {});

    /// Semantic checks (bounds, at most kMaxWorldSide a side, sizes, start and goal placement). Throws WorldFileError
    /// prefixed by `source`.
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

    /// `world` with `changes` made, validated as validateWorld() does (WorldFileError prefixed by `source`).
    World withStartAndGoal(World world, const StartAndGoal &changes, const std::string &source,
                           const Footprint &footprint = {});

    /// The evaluation worlds shipped with the library ("Greedy", "Explore"), embedded in it.
    std::vector<std::string> defaultWorldNames();
    /// Case-insensitive lookup; throws WorldFileError for an unknown name.
    World defaultWorld(const std::string &name);
}  // namespace ompl_dirt
