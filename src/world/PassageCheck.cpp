#include "ompl_dirt/world/PassageCheck.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ompl_dirt
{
    namespace
    {
        constexpr std::size_t kMaxCells = 16u * 1000u * 1000u;

        /// Cells of `resolution` along a side of `extent`, counted in doubles before any conversion so that no
        /// extent overflows an int. Throws std::invalid_argument for a side that is not > 0 or has more cells than
        /// the whole grid may.
        int cellCount(double extent, double resolution)
        {
            const double cells = std::ceil(extent / resolution);
            if (!(extent > 0) || !std::isfinite(cells))
                throw std::invalid_argument("checkPassage: the world's bounds must have a width and height > 0");
            if (cells > static_cast<double>(kMaxCells))
                throw std::invalid_argument("checkPassage: a grid of more than 16 million cells");
            return static_cast<int>(cells);
        }

        /// The grid of the world's bounds, with a cell blocked when its centre is nearer than `margin` to a box or
        /// to the bounds.
        class InflatedGrid
        {
        public:
            InflatedGrid(const World &world, double resolution, double margin)
                : x0_(world.xMin),
                  y0_(world.yMin),
                  cell_(resolution),
                  nx_(cellCount(world.width(), resolution)),
                  ny_(cellCount(world.height(), resolution))
            {
                if (static_cast<double>(nx_) * ny_ > static_cast<double>(kMaxCells))
                    throw std::invalid_argument("checkPassage: a grid of more than 16 million cells");
                blocked_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
                for (int j = 0; j < ny_; ++j)
                    for (int i = 0; i < nx_; ++i)
                    {
                        const Point2 c = centre(i, j);
                        if (c.x - world.xMin < margin || world.xMax - c.x < margin || c.y - world.yMin < margin ||
                            world.yMax - c.y < margin || !world.inBounds(c))
                            blocked_[index(i, j)] = 1;
                    }
                for (const OrientedBox &box : world.obstacles) block(box, margin);
                if (world.grid)
                    blockNearCells(*world.grid, margin);
            }

            int nx() const
            {
                return nx_;
            }
            int ny() const
            {
                return ny_;
            }
            std::size_t index(int i, int j) const
            {
                return static_cast<std::size_t>(j) * nx_ + i;
            }
            Point2 centre(int i, int j) const
            {
                return {x0_ + (i + 0.5) * cell_, y0_ + (j + 0.5) * cell_};
            }
            bool isFree(int i, int j) const
            {
                return i >= 0 && j >= 0 && i < nx_ && j < ny_ && blocked_[index(i, j)] == 0;
            }
            int column(double x) const
            {
                return clampedCellIndex(x, x0_, cell_, nx_);
            }
            int row(double y) const
            {
                return clampedCellIndex(y, y0_, cell_, ny_);
            }
            std::size_t freeCells() const
            {
                return static_cast<std::size_t>(std::count(blocked_.begin(), blocked_.end(), 0));
            }

        private:
            void block(const OrientedBox &box, double margin)
            {
                const AxisAlignedBounds b = box.boundingBox();
                const int i0 = column(b.xMin - margin), i1 = column(b.xMax + margin);
                const int j0 = row(b.yMin - margin), j1 = row(b.yMax + margin);
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i)
                        if (box.distanceTo(centre(i, j)) < margin) blocked_[index(i, j)] = 1;
            }

            /// Blocks the cells nearer than `margin` to a blocked map cell's square: by the map's distance transform,
            /// which gives the distance to the nearest blocked centre within half a map cell's diagonal, and the exact
            /// distance to the squares where that does not decide.
            void blockNearCells(const OccupancyGrid &map, double margin)
            {
                const std::vector<float> centres = map.blockedCentreDistances();
                const double r = map.resolution(), halfDiagonal = r * std::sqrt(0.5);
                const double reach = margin + 2 * halfDiagonal;
                for (int j = 0; j < ny_; ++j)
                    for (int i = 0; i < nx_; ++i)
                    {
                        // In the map's frame, where its cells are axis-aligned squares.
                        const Point2 c = map.toMapFrame(centre(i, j));
                        const int mi = clampedCellIndex(c.x, map.origin().x, r, map.width());
                        const int mj = clampedCellIndex(c.y, map.origin().y, r, map.height());
                        const Point2 m{map.origin().x + (mi + 0.5) * r, map.origin().y + (mj + 0.5) * r};
                        // The distance to the nearest blocked square is at least this.
                        const double low = centres[static_cast<std::size_t>(mj) * map.width() + mi] -
                                           distance(c, m) - halfDiagonal;
                        if (low >= margin)
                            continue;
                        if (nearBlockedSquare(map, c, margin, reach))
                            blocked_[index(i, j)] = 1;
                    }
            }

            static bool nearBlockedSquare(const OccupancyGrid &map, const Point2 &c, double margin, double reach)
            {
                const double r = map.resolution();
                const int i0 = clampedCellIndex(c.x - reach, map.origin().x, r, map.width());
                const int i1 = clampedCellIndex(c.x + reach, map.origin().x, r, map.width());
                const int j0 = clampedCellIndex(c.y - reach, map.origin().y, r, map.height());
                const int j1 = clampedCellIndex(c.y + reach, map.origin().y, r, map.height());
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i)
                    {
                        if (!map.blocked(i, j))
                            continue;
                        const OrientedBox square{{map.origin().x + (i + 0.5) * r, map.origin().y + (j + 0.5) * r}, r,
                                                 r, 0.0};
                        if (square.distanceTo(c) < margin)
                            return true;
                    }
                return false;
            }

            double x0_, y0_, cell_;
            int nx_, ny_;
            std::vector<char> blocked_;
        };
    }  // namespace

    std::string PassageCheck::describe() const
    {
        std::ostringstream out;
        out.precision(3);
        if (passable)
            out << "passable: a way of " << wayLength << " m";
        else
            out << "blocked: no way";
        out << " on a " << resolution << " m grid inflated by " << margin << " m (" << reachedCells << " of "
            << freeCells << " free cells reached)";
        return out.str();
    }

    PassageCheck checkPassage(const World &world, const Footprint &footprint, double resolution)
    {
        if (!(resolution > 0) || !std::isfinite(resolution))
            throw std::invalid_argument("checkPassage: the resolution must be > 0");
        if (!world.hasStart() || !world.hasGoal())
            throw std::invalid_argument("checkPassage: world '" + world.name + "' has no start or no goal");
        PassageCheck check;
        check.resolution = resolution;
        check.margin = std::hypot(footprint.length / 2, footprint.width / 2) + resolution * std::sqrt(0.5);
        const InflatedGrid grid(world, resolution, check.margin);
        check.freeCells = grid.freeCells();

        const int si = grid.column(world.startX), sj = grid.row(world.startY);
        if (!grid.isFree(si, sj)) return check;
        // Dijkstra over 8 neighbours: the reached cells, and the shortest chain's length to the goal disc.
        std::vector<double> cost(static_cast<std::size_t>(grid.nx()) * grid.ny(),
                                 std::numeric_limits<double>::infinity());
        using Entry = std::pair<double, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        cost[grid.index(si, sj)] = 0;
        open.push({0.0, grid.index(si, sj)});
        while (!open.empty())
        {
            const auto [d, k] = open.top();
            open.pop();
            if (d > cost[k]) continue;
            ++check.reachedCells;
            const int i = static_cast<int>(k % grid.nx()), j = static_cast<int>(k / grid.nx());
            if (!check.passable && distance(grid.centre(i, j), world.goalCentre) <= world.goalRadius)
            {
                check.passable = true;
                check.wayLength = d;  // the first goal cell settled is the nearest; keep counting the reached ones
            }
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    if ((di == 0 && dj == 0) || !grid.isFree(i + di, j + dj)) continue;
                    const double step = (di != 0 && dj != 0 ? std::sqrt(2.0) : 1.0) * resolution;
                    const std::size_t n = grid.index(i + di, j + dj);
                    if (d + step < cost[n])
                    {
                        cost[n] = d + step;
                        open.push({cost[n], n});
                    }
                }
        }
        return check;
    }
}  // namespace ompl_dirt
