#pragma once

#include "ompl_dirt/world/World.h"

#include <cstdint>

namespace ompl_dirt
{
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
    };

    /// World `index` of seed `seed`: always the same world for the same (seed, index, options),
    /// on any platform (the generator does not use std distributions).
    /// Throws std::invalid_argument for inconsistent options, std::runtime_error if coverage is unreachable.
    World generateRandomWorld(std::uint64_t seed, std::uint64_t index, const RandomWorldOptions &options = {});

    /// Fraction of the workspace covered by the world's boxes, measured on a raster of cell size `resolution`.
    double measureCoverage(const World &world, double resolution = 0.1);
}  // namespace ompl_dirt
