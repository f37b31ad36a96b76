#include "ompl_dirt/learning/LocalMaps.h"

#include "ompl_dirt/world/TimeHeuristic.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ompl_dirt
{
    namespace
    {
        constexpr std::uint32_t kMaxMapSize = 256;
        /// A raster beyond this many cells (256 MB) is a configuration mistake, not a world.
        constexpr double kMaxRasterCells = 256.0 * 1024.0 * 1024.0;
        /// A heuristic cap beyond this (s) is a mistake: the feature would be 0 everywhere.
        constexpr double kMaxHeuristicCap = 1e6;
    }  // namespace

    void LocalMapParameters::validate() const
    {
        if (size == 0 || size > kMaxMapSize)
            throw std::invalid_argument("LocalMapParameters: size must be 1 to " + std::to_string(kMaxMapSize) +
                                        ", got " + std::to_string(size));
        if (!(std::isfinite(resolution) && resolution > 0.0))
            throw std::invalid_argument("LocalMapParameters: resolution must be finite and > 0, got " +
                                        std::to_string(resolution));
        if (!(forwardOffset >= 0.0 && forwardOffset <= 0.5 * size * resolution))
            throw std::invalid_argument("LocalMapParameters: the forward offset must be 0 to half the window (" +
                                        std::to_string(0.5 * size * resolution) + " m), got " +
                                        std::to_string(forwardOffset));
        if (!(heuristicCap > 0.0 && heuristicCap <= kMaxHeuristicCap))
            throw std::invalid_argument("LocalMapParameters: the heuristic cap must be > 0 and at most 1e6 s, got " +
                                        std::to_string(heuristicCap));
    }

    std::string describeLocalMaps(const LocalMapParameters &maps)
    {
        std::ostringstream out;
        out << maps.size << "x" << maps.size << " cells of " << maps.resolution << " m, "
            << (maps.robotFrame ? "robot" : "world") << " frame";
        if (maps.forwardOffset != kFormat1ForwardOffset) out << ", centred " << maps.forwardOffset << " m ahead";
        if (maps.heuristicCap != kFormat1HeuristicCap)
            out << ", heuristic feature capped at " << maps.heuristicCap << " s";
        return out.str();
    }

    LocalMapExtractor::LocalMapExtractor(const World &world, const LocalMapParameters &parameters, double topSpeed,
                                         double rasterResolution)
      : world_(world), parameters_(parameters), topSpeed_(topSpeed), rasterResolution_(rasterResolution)
    {
        parameters_.validate();
        if (!(std::isfinite(topSpeed) && topSpeed > 0.0))
            throw std::invalid_argument("LocalMapExtractor: topSpeed must be finite and > 0");
        if (!(std::isfinite(rasterResolution) && rasterResolution > 0.0))
            throw std::invalid_argument("LocalMapExtractor: rasterResolution must be finite and > 0");
        if (!(world.width() > 0.0 && world.height() > 0.0 && std::isfinite(world.width()) &&
              std::isfinite(world.height())))
            throw std::invalid_argument("LocalMapExtractor: the world's bounds are empty or not finite");
        const double cellsX = std::ceil(world.width() / rasterResolution);
        const double cellsY = std::ceil(world.height() / rasterResolution);
        if (cellsX * cellsY > kMaxRasterCells)
            throw std::invalid_argument("LocalMapExtractor: a raster of " + std::to_string(rasterResolution) +
                                        " m over the world's bounds has too many cells");
        rasterWidth_ = std::max(1, static_cast<int>(cellsX));
        rasterHeight_ = std::max(1, static_cast<int>(cellsY));
        raster_.assign(static_cast<std::size_t>(rasterWidth_) * static_cast<std::size_t>(rasterHeight_), 0);

        for (const OrientedBox &box : world_.obstacles)
            forEachCellCentreInside(box, world_.xMin, world_.yMin, rasterResolution_, rasterWidth_, rasterHeight_,
                                    [this](int i, int j) {
                                        raster_[static_cast<std::size_t>(j) * rasterWidth_ + i] = 1;
                                    });
        if (world_.grid)
            for (int j = 0; j < rasterHeight_; ++j)
                for (int i = 0; i < rasterWidth_; ++i)
                {
                    // Off a turned map counts as out of bounds, which occupiedAt() reads as occupied.
                    const Point2 centre{world_.xMin + (i + 0.5) * rasterResolution_,
                                        world_.yMin + (j + 0.5) * rasterResolution_};
                    if (world_.grid->blockedAt(centre) || !world_.inBounds(centre))
                        raster_[static_cast<std::size_t>(j) * rasterWidth_ + i] = 1;
                }
    }

    bool LocalMapExtractor::occupiedAt(double x, double y) const
    {
        // Negated so that NaN counts as out of bounds.
        if (!(x >= world_.xMin && x <= world_.xMax && y >= world_.yMin && y <= world_.yMax))
            return true;
        // The raster cell containing the point is the one whose centre is nearest; x == xMax falls one past.
        // A product, not a quotient: 1 / resolution is hoisted out of extract()'s loop once this is inlined.
        const double perMetre = 1.0 / rasterResolution_;
        const int i = std::min(static_cast<int>((x - world_.xMin) * perMetre), rasterWidth_ - 1);
        const int j = std::min(static_cast<int>((y - world_.yMin) * perMetre), rasterHeight_ - 1);
        return raster_[static_cast<std::size_t>(j) * rasterWidth_ + i] != 0;
    }

    double LocalMapExtractor::heuristicAt(double x, double y) const
    {
        return timeToGoalDisc({x, y}, world_.goalCentre, world_.goalRadius, topSpeed_);
    }

    Point2 LocalMapExtractor::windowCentre(const TreadedState &state) const
    {
        const double offset = parameters_.forwardOffset;
        if (offset == 0.0) return {state.x, state.y};  // exactly the position, whatever the heading
        return {state.x + offset * std::cos(state.theta), state.y + offset * std::sin(state.theta)};
    }

    void LocalMapExtractor::extract(const TreadedState &state, float *occupancy, float *heuristic) const
    {
        const std::uint32_t n = parameters_.size;
        const double resolution = parameters_.resolution;
        const double c = parameters_.robotFrame ? std::cos(state.theta) : 1.0;
        const double s = parameters_.robotFrame ? std::sin(state.theta) : 0.0;
        const double h0 = heuristicAt(state.x, state.y);
        const double half = 0.5 * static_cast<double>(n);
        const Point2 centre = windowCentre(state);
        for (std::uint32_t i = 0; i < n; ++i)
        {
            const double forward = (static_cast<double>(i) + 0.5 - half) * resolution;
            const double rowX = centre.x + c * forward, rowY = centre.y + s * forward;
            float *occupancyRow = occupancy + static_cast<std::size_t>(i) * n;
            float *heuristicRow = heuristic + static_cast<std::size_t>(i) * n;
            for (std::uint32_t j = 0; j < n; ++j)
            {
                const double left = (static_cast<double>(j) + 0.5 - half) * resolution;
                const double x = rowX - s * left, y = rowY + c * left;
                occupancyRow[j] = occupiedAt(x, y) ? 1.0f : 0.0f;
                heuristicRow[j] = static_cast<float>(heuristicAt(x, y) - h0);
            }
        }
    }

    void LocalMapExtractor::stateFeatures(const TreadedState &state, float *features) const
    {
        const double dx = world_.goalCentre.x - state.x, dy = world_.goalCentre.y - state.y;
        const double d = std::sqrt(dx * dx + dy * dy);
        // The bearing is undefined at the goal centre itself; "straight ahead" is as good as any direction.
        double bearingCos = 1.0, bearingSin = 0.0;
        if (d > 0.0)
        {
            const double c = std::cos(state.theta), s = std::sin(state.theta);
            bearingCos = (c * dx + s * dy) / d;
            bearingSin = (-s * dx + c * dy) / d;
        }
        features[0] = static_cast<float>(state.vLeft / topSpeed_);
        features[1] = static_cast<float>(state.vRight / topSpeed_);
        features[2] = static_cast<float>(bearingCos);
        features[3] = static_cast<float>(bearingSin);
        const double cap = parameters_.heuristicCap;
        features[4] = static_cast<float>(std::min(heuristicAt(state.x, state.y), cap) / cap);
    }
}  // namespace ompl_dirt
