#pragma once

#include "ompl_dirt/world/PassageCheck.h"
#include "ompl_dirt/world/World.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// What a generated world is made of (docs/worlds.md).
    enum class WorldFamily
    {
        Scattered,  ///< random boxes only: the training worlds of the spec
        Hard,       ///< a U-shaped trap on the way whose mouth faces the start, a wall with one narrow gap, boxes
    };

    /// Options for random training worlds (docs/worlds.md). Defaults follow the spec.
    struct RandomWorldOptions
    {
        double xMin = -10, yMin = -10, xMax = 30, yMax = 30;  ///< workspace bounds (m)
        double coverage = 1.0 / 3.0;      ///< fraction of the workspace area covered by boxes
        double minSide = 0.5;             ///< smallest box side (m)
        double maxSide = 4.0;             ///< largest box side (m)
        double minStartGoalDistance = 10.0;  ///< start and goal at least this far apart (m)
        double clearance = 1.5;           ///< every obstacle at least this far from start and goal (m)
        double goalRadius = 0.5;          ///< goal disc radius (m)
        double rasterResolution = 0.1;    ///< cell size (m) of the raster that measures coverage
        int maxBoxAttempts = 200000;      ///< give up (throw) after this many rejected boxes

        WorldFamily family = WorldFamily::Scattered;
        /// Guarantee a way through (checkPassage() with `footprint`): a world without one is drawn again from the
        /// next attempt's stream, up to maxWorldAttempts. The Hard family always requires it.
        bool requirePassage = false;
        /// The vehicle the way must fit.
        Footprint footprint;
        /// The passage grid's cell side (m).
        double passageResolution = 0.1;
        /// Give up (throw) after this many worlds without a way.
        int maxWorldAttempts = 100;
    };

    /// A generated world and how it was made.
    struct GeneratedWorld
    {
        World world;
        double coverage = 0;                  ///< measured on the generator's raster
        int attempt = 0;                      ///< the attempt that gave it (0: the first)
        std::optional<PassageCheck> passage;  ///< with requirePassage or the Hard family
        std::string family;                   ///< "scattered" or "hard"

        /// Comment lines for its world file: generator, seed, index and attempt; coverage; the passage check.
        std::vector<std::string> comments(std::uint64_t seed, std::uint64_t index) const;
    };

    /// World `index` of seed `seed`: always the same world for the same (seed, index, options),
    /// on any platform (the generator does not use std distributions). Attempt 0 of the Scattered family is the
    /// world of the spec whatever requirePassage says, so a world that has a way keeps it. Names: random_S_k,
    /// solvable_S_k (Scattered with requirePassage), hard_S_k.
    /// Throws std::invalid_argument for inconsistent options, std::runtime_error if coverage is unreachable or no
    /// attempt has a way through.
    GeneratedWorld generateWorld(std::uint64_t seed, std::uint64_t index, const RandomWorldOptions &options = {});

    /// generateWorld(seed, index, options).world.
    World generateRandomWorld(std::uint64_t seed, std::uint64_t index, const RandomWorldOptions &options = {});

    /// Fraction of the workspace covered by the world's boxes, measured on a raster of cell size `resolution`.
    double measureCoverage(const World &world, double resolution = 0.1);
}  // namespace ompl_dirt
