#pragma once

#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "ompl_dirt/world/World.h"

#include <cstdint>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// The window offset (m) and heuristic cap (s) of format 1 data and model files, which did not record them:
    /// readers of those files set these, whatever the defaults below become.
    constexpr double kFormat1ForwardOffset = 0.0;
    constexpr double kFormat1HeuristicCap = 20.0;

    /// Geometry of the local maps o_local and h_local (recorded in data files and model files).
    struct LocalMapParameters
    {
        std::uint32_t size = 16;   ///< N: the maps are N x N cells
        double resolution = 0.25;  ///< cell size (m); the window spans size x resolution (4 m by default)
        bool robotFrame = true;    ///< window rotated with the heading (x forward, y left), else world-aligned
        /// The window's centre lies this far ahead of the robot along its heading (m), so that it can cover where
        /// a maneuver goes rather than where the robot has been. From 0 to half the window's side, so that the
        /// robot stays in it. Format 1 data and model files have 0.
        double forwardOffset = kFormat1ForwardOffset;
        /// State feature 4 is min(h(robot), heuristicCap) / heuristicCap (s). Format 1 files have 20 s.
        double heuristicCap = kFormat1HeuristicCap;

        /// Throws std::invalid_argument for size 0 or > 256, a non-positive resolution, a forward offset that is not
        /// from 0 to half the window, or a heuristic cap that is not > 0 and at most 1e6 s.
        void validate() const;
        bool operator==(const LocalMapParameters &o) const
        {
            return size == o.size && resolution == o.resolution && robotFrame == o.robotFrame &&
                   forwardOffset == o.forwardOffset && heuristicCap == o.heuristicCap;
        }
        bool operator!=(const LocalMapParameters &o) const
        {
            return !(*this == o);
        }
    };

    /// "16x16 cells of 0.25 m, robot frame", with ", centred 1.5 m ahead" and ", heuristic feature capped at 60 s"
    /// where they differ from format 1's values.
    std::string describeLocalMaps(const LocalMapParameters &maps);

    /// Number of state features the networks see (see stateFeatures()).
    constexpr std::size_t kStateFeatureCount = 5;

    /// Extracts the local maps around a state. The world is rasterised once at construction (no FCL call per
    /// cell); extract() only reads the raster and allocates nothing. Immutable after construction.
    ///
    /// Cell (i, j), i = row (0 .. N-1), j = column, sits at the window offset
    ///   forward = (i + 0.5 - N/2) * resolution, left = (j + 0.5 - N/2) * resolution
    /// from the window's centre, along the heading (robotFrame) or along world x and y (world-aligned). The centre
    /// lies forwardOffset ahead of the robot position along its heading.
    /// Points outside the world's bounds count as occupied.
    class LocalMapExtractor
    {
    public:
        /// @param topSpeed v (m/s) of the time heuristic h(p) = timeToGoalDisc(p, goal centre, goal radius, v)
        ///                 (world/TimeHeuristic.h), the planner's: maxPlanarSpeed(vehicle). The tread-speed state
        ///                 features are scaled by it too (equal to the top tread speed without side slip).
        /// @param rasterResolution cell size (m) of the world raster used for occupancy lookups
        LocalMapExtractor(const World &world, const LocalMapParameters &parameters, double topSpeed,
                          double rasterResolution = 0.05);

        const LocalMapParameters &parameters() const
        {
            return parameters_;
        }

        /// The centre of `state`'s window: its position moved forwardOffset along its heading, in either frame.
        Point2 windowCentre(const TreadedState &state) const;

        /// occupancy[N*N]: 1 where the cell centre lies in an obstacle (a box, or where the raster cell's centre lies
        /// in a blocked cell of the world's occupancy grid) or out of bounds, else 0.
        /// heuristic[N*N]: h(cell centre) - h(robot position), in seconds (the local shape of the heuristic).
        /// Row-major, cell (i, j) at index i * N + j.
        void extract(const TreadedState &state, float *occupancy, float *heuristic) const;

        /// The state features x_c, kStateFeatureCount values: v_left / v_max, v_right / v_max, cos and sin of
        /// the goal bearing in the robot frame, and min(h(robot), heuristicCap) / heuristicCap.
        void stateFeatures(const TreadedState &state, float *features) const;

    private:
        bool occupiedAt(double x, double y) const;
        double heuristicAt(double x, double y) const;

        World world_;
        LocalMapParameters parameters_;
        double topSpeed_;
        double rasterResolution_;
        int rasterWidth_ = 0, rasterHeight_ = 0;
        std::vector<std::uint8_t> raster_;
    };
}  // namespace ompl_dirt
