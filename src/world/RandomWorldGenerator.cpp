#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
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

        /// The Hard family needs room for its trap and wall between start and goal.
        double minStartGoalDistance(const RandomWorldOptions &o)
        {
            return o.family == WorldFamily::Hard ? std::max(o.minStartGoalDistance, 20.0) : o.minStartGoalDistance;
        }

        /// A box of `length` along the direction `yaw` and `thickness` across it, centred at `centre`.
        OrientedBox wall(const Point2 &centre, double length, double thickness, double yaw)
        {
            return {centre, length, thickness, yaw};
        }

        /// The Hard family's structures on the way from start to goal: a U-shaped trap of 0.5 m walls (inner width
        /// 3-5 m, depth 2.5-4 m) a third to a half of the way, its mouth facing the start, so that driving straight
        /// at the goal ends in it; and a wall across the whole workspace two thirds to four fifths of the way with
        /// one gap of 1.5-2 m, within 8 m of the straight line and inside the bounds. None when no place on the
        /// wall's line inside the bounds fits the gap.
        struct HardStructures
        {
            std::vector<OrientedBox> boxes;
            Point2 gap;  ///< the centre of the wall's gap, which the scattered boxes keep clear of
        };

        std::optional<HardStructures> hardStructures(PortableRng &rng, const Point2 &start, const Point2 &goal,
                                                     const RandomWorldOptions &o)
        {
            const double length = distance(start, goal);
            const Point2 u{(goal.x - start.x) / length, (goal.y - start.y) / length}, n{-u.y, u.x};
            const double yaw = std::atan2(u.y, u.x);
            const auto along = [&](double s, double t) {
                return Point2{start.x + u.x * s + n.x * t, start.y + u.y * s + n.y * t};
            };
            constexpr double kThickness = 0.5;
            std::vector<OrientedBox> boxes;

            const double back = rng.uniform(0.35, 0.5) * length, width = rng.uniform(3.0, 5.0);
            const double depth = rng.uniform(2.5, 4.0);
            boxes.push_back(wall(along(back, 0), width + 2 * kThickness, kThickness, yaw + M_PI_2));
            for (const double side : {-1.0, 1.0})
                boxes.push_back(wall(along(back - depth / 2, side * (width + kThickness) / 2), depth, kThickness, yaw));

            const double across = rng.uniform(0.65, 0.8) * length, gap = rng.uniform(1.5, 2.0);
            // The gap within 8 m of the straight line, on the part of the wall's line inside the bounds, its edges at
            // least a metre from them; no such part: the attempt fails.
            double lowest = -8.0, highest = 8.0;
            const Point2 foot = along(across, 0);
            const auto keepInside = [&](double p, double d, double lo, double hi) {
                const double margin = gap / 2 + 1.0;
                if (std::abs(d) < 1e-12)
                {
                    if (p < lo + margin || p > hi - margin) highest = lowest - 1;  // parallel and outside
                    return;
                }
                const double t0 = (lo + margin - p) / d, t1 = (hi - margin - p) / d;
                lowest = std::max(lowest, std::min(t0, t1));
                highest = std::min(highest, std::max(t0, t1));
            };
            keepInside(foot.x, n.x, o.xMin, o.xMax);
            keepInside(foot.y, n.y, o.yMin, o.yMax);
            if (!(lowest < highest)) return std::nullopt;
            const double offset = rng.uniform(lowest, highest);
            // Each piece runs from the gap to a diagonal of the bounds beyond it: past them, as the gap is inside.
            const double piece = std::hypot(o.xMax - o.xMin, o.yMax - o.yMin);
            boxes.push_back(wall(along(across, offset - (gap + piece) / 2), piece, kThickness, yaw + M_PI_2));
            boxes.push_back(wall(along(across, offset + (gap + piece) / 2), piece, kThickness, yaw + M_PI_2));
            return HardStructures{boxes, along(across, offset)};
        }
    }  // namespace

    double measureCoverage(const World &world, double resolution)
    {
        CoverageRaster raster(world.xMin, world.yMin, world.xMax, world.yMax, resolution);
        for (const OrientedBox &box : world.obstacles)
            raster.add(box);
        return raster.coverage();
    }

    namespace
    {
        void checkOptions(const RandomWorldOptions &o)
        {
            if (!(o.xMax > o.xMin) || !(o.yMax > o.yMin) || !(o.coverage >= 0 && o.coverage < 0.9) ||
                !(o.minSide > 0 && o.maxSide >= o.minSide) || !(o.clearance >= 0) || !(o.goalRadius > 0) ||
                !(o.rasterResolution > 0) || !(o.passageResolution > 0) || o.maxWorldAttempts < 1 ||
                !(o.footprint.length > 0 && o.footprint.width > 0))
                throw std::invalid_argument("generateRandomWorld: inconsistent RandomWorldOptions");
            const double spanX = o.xMax - o.xMin - 2 * o.clearance, spanY = o.yMax - o.yMin - 2 * o.clearance;
            if (spanX <= 0 || spanY <= 0 || std::hypot(spanX, spanY) < minStartGoalDistance(o))
                throw std::invalid_argument("generateRandomWorld: bounds too small for the start-goal distance");
        }

        /// One attempt: start, goal and boxes from `rng`; false when the Hard family's structures do not fit.
        bool drawWorld(PortableRng &rng, const RandomWorldOptions &o, World &world, double &coverage)
        {
            const auto samplePoint = [&]
            {
                return Point2{rng.uniform(o.xMin + o.clearance, o.xMax - o.clearance),
                              rng.uniform(o.yMin + o.clearance, o.yMax - o.clearance)};
            };
            const Point2 start = samplePoint();
            Point2 goal = samplePoint();
            for (int attempt = 0; distance(start, goal) < minStartGoalDistance(o); ++attempt)
            {
                if (attempt == o.maxBoxAttempts)
                    throw std::runtime_error("generateRandomWorld: no goal " + std::to_string(minStartGoalDistance(o)) +
                                             " m from the start found");
                goal = samplePoint();
            }
            world.startX = start.x;
            world.startY = start.y;
            world.startTheta = rng.uniform(-M_PI, M_PI);
            world.goalCentre = goal;
            world.obstacles.clear();

            CoverageRaster raster(o.xMin, o.yMin, o.xMax, o.yMax, o.rasterResolution);
            std::vector<Point2> keepClear = {start, goal};
            const auto clear = [&](const OrientedBox &box)
            {
                return std::all_of(keepClear.begin(), keepClear.end(),
                                   [&](const Point2 &p) { return box.distanceTo(p) >= o.clearance; });
            };
            if (o.family == WorldFamily::Hard)
            {
                const std::optional<HardStructures> structures = hardStructures(rng, start, goal, o);
                if (!structures) return false;
                for (const OrientedBox &box : structures->boxes)
                {
                    if (!clear(box)) return false;
                    world.obstacles.push_back(box);
                    raster.add(box);
                }
                keepClear.push_back(structures->gap);  // a narrow gap, not a closed one
            }
            int attempts = 0;
            while (raster.coverage() < o.coverage)
            {
                if (++attempts > o.maxBoxAttempts)
                    throw std::runtime_error("generateRandomWorld: coverage " + std::to_string(o.coverage) +
                                             " not reached after " + std::to_string(o.maxBoxAttempts) + " boxes");
                OrientedBox box{{rng.uniform(o.xMin, o.xMax), rng.uniform(o.yMin, o.yMax)},
                                rng.uniform(o.minSide, o.maxSide),
                                rng.uniform(o.minSide, o.maxSide),
                                rng.uniform(-M_PI_2, M_PI_2)};
                if (!clear(box)) continue;
                world.obstacles.push_back(box);
                raster.add(box);
            }
            coverage = raster.coverage();
            return true;
        }

        /// The seed of an attempt's stream: attempt 0 is `base` itself; the others hash (base, attempt), so that no
        /// redraw's stream is an earlier one shifted by a few draws (splitmix64 seeds one increment apart are).
        std::uint64_t attemptSeed(std::uint64_t base, int attempt)
        {
            if (attempt == 0) return base;
            PortableRng hash(base ^ (static_cast<std::uint64_t>(attempt) * 0xD6E8FEB86659FD93ull));
            hash.next();
            return hash.next();
        }

        std::string familyName(WorldFamily family)
        {
            return family == WorldFamily::Hard ? "hard" : "scattered";
        }
    }  // namespace

    std::vector<std::string> GeneratedWorld::comments(std::uint64_t seed, std::uint64_t index) const
    {
        std::ostringstream coverageText;
        coverageText.precision(4);
        coverageText << "coverage " << coverage << " of the workspace";
        std::vector<std::string> lines = {"generated: family " + family + ", seed " + std::to_string(seed) +
                                              ", index " + std::to_string(index) + ", attempt " +
                                              std::to_string(attempt),
                                          coverageText.str()};
        if (passage) lines.push_back("passage check: " + passage->describe());
        return lines;
    }

    GeneratedWorld generateWorld(std::uint64_t seed, std::uint64_t index, const RandomWorldOptions &options)
    {
        const RandomWorldOptions &o = options;
        checkOptions(o);
        const bool needsWay = o.requirePassage || o.family == WorldFamily::Hard;
        PortableRng seeder(seed);
        // Attempt 0 of the Scattered family is the spec's world k of seed s; the Hard family has streams of its own.
        const std::uint64_t base = (seeder.next() ^ (index * 0xD1B54A32D192ED03ull + 0x8CB92BA72F3D8DD7ull)) ^
                                   (o.family == WorldFamily::Hard ? 0xA0761D6478BD642Full : 0ull);
        GeneratedWorld result;
        result.family = familyName(o.family);
        World &world = result.world;
        const std::string prefix = o.family == WorldFamily::Hard ? "hard_" : needsWay ? "solvable_" : "random_";
        world.name = prefix + std::to_string(seed) + "_" + std::to_string(index);
        world.xMin = o.xMin;
        world.yMin = o.yMin;
        world.xMax = o.xMax;
        world.yMax = o.yMax;
        world.goalRadius = o.goalRadius;
        for (result.attempt = 0; result.attempt < o.maxWorldAttempts; ++result.attempt)
        {
            PortableRng rng(attemptSeed(base, result.attempt));
            if (!drawWorld(rng, o, world, result.coverage)) continue;
            if (!needsWay) return result;
            result.passage = checkPassage(world, o.footprint, o.passageResolution);
            if (result.passage->passable) return result;
        }
        throw std::runtime_error(std::string("generateRandomWorld: no world with a way through for the footprint") +
                                 (o.family == WorldFamily::Hard
                                      ? " (and the trap and the wall clear of start and goal)"
                                      : "") +
                                 " in " + std::to_string(o.maxWorldAttempts) + " attempts (" + world.name + ")");
    }

    World generateRandomWorld(std::uint64_t seed, std::uint64_t index, const RandomWorldOptions &options)
    {
        return generateWorld(seed, index, options).world;
    }
}  // namespace ompl_dirt
