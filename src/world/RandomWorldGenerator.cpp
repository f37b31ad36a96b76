#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace ompl_dirt
{
    namespace
    {
        /// splitmix64: a small, portable, well-mixed generator.
        class PortableRng
        {
        public:
            explicit PortableRng(std::uint64_t seed) : state_(seed)
            {
            }
            std::uint64_t next()
            {
                std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
                z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
                z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
                return z ^ (z >> 31);
            }
            double uniform(double lo, double hi)
            {
                return lo + (hi - lo) * (static_cast<double>(next() >> 11) * 0x1.0p-53);
            }

        private:
            std::uint64_t state_;
        };

        /// Boolean raster of the workspace; marks cells whose centre lies inside a box.
        class CoverageRaster
        {
        public:
            CoverageRaster(double xMin, double yMin, double xMax, double yMax, double resolution)
              : xMin_(xMin)
              , yMin_(yMin)
              , resolution_(resolution)
              , nx_(std::max(1, static_cast<int>(std::ceil((xMax - xMin) / resolution))))
              , ny_(std::max(1, static_cast<int>(std::ceil((yMax - yMin) / resolution))))
              , cells_(static_cast<std::size_t>(nx_) * ny_, 0)
            {
            }

            void add(const OrientedBox &box)
            {
                forEachCellCentreInside(box, xMin_, yMin_, resolution_, nx_, ny_, [this](int i, int j) {
                    auto &cell = cells_[static_cast<std::size_t>(j) * nx_ + i];
                    if (!cell)
                    {
                        cell = 1;
                        ++covered_;
                    }
                });
            }

            double coverage() const
            {
                return static_cast<double>(covered_) / static_cast<double>(cells_.size());
            }

        private:
            double xMin_, yMin_, resolution_;
            int nx_, ny_;
            std::vector<char> cells_;
            std::size_t covered_ = 0;
        };
    }  // namespace

    double measureCoverage(const World &world, double resolution)
    {
        CoverageRaster raster(world.xMin, world.yMin, world.xMax, world.yMax, resolution);
        for (const OrientedBox &box : world.obstacles)
            raster.add(box);
        return raster.coverage();
    }

    World generateRandomWorld(std::uint64_t seed, std::uint64_t index, const RandomWorldOptions &options)
    {
        const RandomWorldOptions &o = options;
        if (!(o.xMax > o.xMin) || !(o.yMax > o.yMin) || !(o.coverage >= 0 && o.coverage < 0.9) ||
            !(o.minSide > 0 && o.maxSide >= o.minSide) || !(o.clearance >= 0) || !(o.goalRadius > 0) ||
            !(o.rasterResolution > 0))
            throw std::invalid_argument("generateRandomWorld: inconsistent RandomWorldOptions");
        const double spanX = o.xMax - o.xMin - 2 * o.clearance, spanY = o.yMax - o.yMin - 2 * o.clearance;
        if (spanX <= 0 || spanY <= 0 || std::hypot(spanX, spanY) < o.minStartGoalDistance)
            throw std::invalid_argument("generateRandomWorld: bounds too small for the start-goal distance");

        PortableRng seeder(seed);
        PortableRng rng(seeder.next() ^ (index * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull));
        World world;
        world.name = "random_" + std::to_string(seed) + "_" + std::to_string(index);
        world.xMin = o.xMin;
        world.yMin = o.yMin;
        world.xMax = o.xMax;
        world.yMax = o.yMax;
        world.goalRadius = o.goalRadius;

        const auto samplePoint = [&] {
            return Point2{rng.uniform(o.xMin + o.clearance, o.xMax - o.clearance),
                          rng.uniform(o.yMin + o.clearance, o.yMax - o.clearance)};
        };
        Point2 start = samplePoint(), goal = samplePoint();
        for (int attempt = 0; distance(start, goal) < o.minStartGoalDistance; ++attempt)
        {
            if (attempt == o.maxBoxAttempts)
                throw std::runtime_error("generateRandomWorld: no goal " + std::to_string(o.minStartGoalDistance) +
                                         " m from the start found");
            goal = samplePoint();
        }
        world.startX = start.x;
        world.startY = start.y;
        world.startTheta = rng.uniform(-M_PI, M_PI);
        world.goalCentre = goal;

        CoverageRaster raster(o.xMin, o.yMin, o.xMax, o.yMax, o.rasterResolution);
        int attempts = 0;
        while (raster.coverage() < o.coverage)
        {
            if (++attempts > o.maxBoxAttempts)
                throw std::runtime_error("generateRandomWorld: coverage " + std::to_string(o.coverage) +
                                         " not reached after " + std::to_string(o.maxBoxAttempts) + " boxes");
            OrientedBox box{{rng.uniform(o.xMin, o.xMax), rng.uniform(o.yMin, o.yMax)},
                            rng.uniform(o.minSide, o.maxSide), rng.uniform(o.minSide, o.maxSide),
                            rng.uniform(-M_PI_2, M_PI_2)};
            if (box.distanceTo(start) < o.clearance || box.distanceTo(goal) < o.clearance)
                continue;
            world.obstacles.push_back(box);
            raster.add(box);
        }
        return world;
    }
}  // namespace ompl_dirt
