#pragma once

#include "ompl_dirt/world/OccupancyGrid.h"
#include "ompl_dirt/world/World.h"

#include <cstddef>
#include <string>

namespace ompl_dirt
{
    /// The largest YAML text (1 MiB) and image file (256 MiB) a map may have: a map's YAML is a few lines, and the
    /// largest image of OccupancyGrid::kMaxCells cells, 16-bit RGBA and uncompressed, stays below this.
    constexpr std::size_t kMaxMapYamlBytes = std::size_t{1} << 20;
    constexpr std::size_t kMaxMapImageBytes = std::size_t{1} << 28;

    /**
       Reads a map in the ROS map_server format (docs/world-format.md, "Occupancy-grid maps"): the YAML file at
       `yamlPath` with the keys image, resolution, origin, negate, occupied_thresh, free_thresh and mode, and the
       image it names (relative to the YAML file's folder): PGM (P2 or P5, 8 or 16 bits) or PNG (grey, grey +
       alpha, RGB, RGBA, palette; 8 or 16 bits). Image row 0 is the top of the map: the grid's highest row. The
       origin's yaw turns the map about the origin, as map_server's origin pose does (OccupancyGrid::yaw()).
       A key it does not know is ignored with one OMPL_WARN naming the file and the key, as map_server ignores it.
       Throws WorldFileError "<file>: <key or problem>" for every malformed input (a required key missing, a value
       that is not valid), and for an image beyond OccupancyGrid::kMaxCells cells or kMaxMapImageBytes.
    */
    OccupancyGrid loadOccupancyMap(const std::string &yamlPath, const OccupancyMapOptions &options = {});

    /// The same on a map in memory: `yamlText` is the YAML file's text, `imageBytes` the bytes of the image it names
    /// (the `image` key must still be a non-empty string; it is not opened). `source` names the YAML file in
    /// messages, `imageSource` the image.
    OccupancyGrid parseOccupancyMap(const std::string &yamlText, const std::string &imageBytes,
                                    const std::string &source, const OccupancyMapOptions &options = {},
                                    const std::string &imageSource = "image");

    /// gridWorld() of loadOccupancyMap(), named after the YAML file's stem: bounds = the map's extent, no start and
    /// no goal (setStart() and setGoal() give them).
    World loadMapWorld(const std::string &yamlPath, const OccupancyMapOptions &options = {});
}  // namespace ompl_dirt
