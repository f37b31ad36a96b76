#include "ompl_dirt/world/WavefrontDistance.h"

#include "ompl_dirt/world/OccupancyGrid.h"
#include "ompl_dirt/world/TimeHeuristic.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>
#include <utility>

namespace ompl_dirt
{
    namespace
    {
        constexpr float kUnreached = std::numeric_limits<float>::infinity();

        double chooseResolution(const World &world, double requested)
        {
            if (!(requested >= 0.0 && std::isfinite(requested)))
                throw std::invalid_argument("wavefront: the resolution must be finite and >= 0");
            if (requested > 0.0)
                return requested;
            if (world.grid)
            {
                // The map's own cells, or a whole number of them a side when it has more than kMaxCells: from the
                // map's corner, so that each cell's centre is a map cell's centre or a corner between map cells.
                const double cells = static_cast<double>(world.width()) * world.height() /
                                     (world.grid->resolution() * world.grid->resolution());
                const double factor = std::ceil(std::sqrt(cells / static_cast<double>(WavefrontDistance::kMaxCells)));
                return world.grid->resolution() * std::max(1.0, factor);
            }
            // The finest cells that keep the grid within kMaxCells.
            const double area = std::max(world.width(), 0.0) * std::max(world.height(), 0.0);
            return std::max(WavefrontDistance::kFinestResolution,
                            std::sqrt(area / static_cast<double>(WavefrontDistance::kMaxCells)) * 1.01);
        }
    }  // namespace

    WavefrontDistance::WavefrontDistance(const World &world, const Point2 &centre, double radius, double resolution,
                                         double clearance)
      : xMin_(world.xMin), yMin_(world.yMin), resolution_(chooseResolution(world, resolution)), centre_(centre),
        radius_(radius), clearance_(clearance)
    {
        const auto started = std::chrono::steady_clock::now();
        if (!(std::isfinite(centre.x) && std::isfinite(centre.y)) || !(radius >= 0.0 && std::isfinite(radius)))
            throw std::invalid_argument("wavefront: the target disc needs a finite centre and a radius >= 0");
        if (!(clearance >= 0.0 && std::isfinite(clearance)))
            throw std::invalid_argument("wavefront: the clearance must be finite and >= 0");
        const double nxCells = std::ceil(world.width() / resolution_), nyCells = std::ceil(world.height() / resolution_);
        if (!(nxCells >= 1 && nyCells >= 1) || nxCells * nyCells > 4.0 * static_cast<double>(kMaxCells))
            throw std::invalid_argument("wavefront: the world's bounds give no grid of a usable size");
        nx_ = static_cast<int>(nxCells);
        ny_ = static_cast<int>(nyCells);
        distances_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), kUnreached);
        std::vector<char> blocked(distances_.size(), 0);
        for (const OrientedBox &box : world.obstacles)
            forEachCellCentreInside(box, xMin_, yMin_, resolution_, nx_, ny_, [&](int i, int j) {
                blocked[static_cast<std::size_t>(j) * nx_ + i] = 1;
            });
        if (world.grid)
            for (int j = 0; j < ny_; ++j)
                for (int i = 0; i < nx_; ++i)
                {
                    // Off a turned map (in the corners of its bounds) the vehicle's centre may not go.
                    const Point2 centre{xMin_ + (i + 0.5) * resolution_, yMin_ + (j + 0.5) * resolution_};
                    if (world.grid->blockedAt(centre) || !world.inBounds(centre))
                        blocked[static_cast<std::size_t>(j) * nx_ + i] = 1;
                }
        // A path point keeps the clearance; the centre of a cell it crosses is at most half a diagonal from it.
        const double reach = clearance_ - 0.5 * std::sqrt(2.0) * resolution_;
        if (reach > 0.0)
            blockNearObstacles(world, reach, blocked);
        blocked_ = static_cast<std::size_t>(std::count(blocked.begin(), blocked.end(), 1));

        // Seeds: the free cells whose centre is in the disc, and the cell holding the centre (a disc smaller than a
        // cell has no centre of a cell inside it).
        using Entry = std::pair<float, std::size_t>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        const auto seed = [&](int i, int j) {
            const std::size_t c = static_cast<std::size_t>(j) * nx_ + i;
            if (!blocked[c] && distances_[c] != 0.0f)
            {
                distances_[c] = 0.0f;
                open.push({0.0f, c});
            }
        };
        // With a clearance, a cell near the disc may be blocked although a path ends in the disc next to it: every
        // free cell that holds a point of the disc (its centre within half a diagonal of the disc) is then a seed, so
        // that the cell where a path ends is one.
        const double seedRadius = reach > 0.0 ? radius + 0.5 * std::sqrt(2.0) * resolution_ : radius;
        const OrientedBox discBox{centre, 2 * seedRadius, 2 * seedRadius, 0.0};
        const AxisAlignedBounds b = discBox.boundingBox();
        const int i0 = clampedCellIndex(b.xMin, xMin_, resolution_, nx_), i1 = clampedCellIndex(b.xMax, xMin_, resolution_, nx_);
        const int j0 = clampedCellIndex(b.yMin, yMin_, resolution_, ny_), j1 = clampedCellIndex(b.yMax, yMin_, resolution_, ny_);
        for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
                if (std::hypot(xMin_ + (i + 0.5) * resolution_ - centre.x, yMin_ + (j + 0.5) * resolution_ - centre.y) <=
                    seedRadius)
                    seed(i, j);
        if (world.inBounds(centre))
            seed(clampedCellIndex(centre.x, xMin_, resolution_, nx_), clampedCellIndex(centre.y, yMin_, resolution_, ny_));

        // Dijkstra over the 8-connected grid; a diagonal step may cut a blocked corner (a shorter grid path only
        // keeps the bound lower).
        const float straight = static_cast<float>(resolution_), diagonal = static_cast<float>(resolution_ * std::sqrt(2.0));
        while (!open.empty())
        {
            const auto [d, c] = open.top();
            open.pop();
            if (d > distances_[c])
                continue;
            ++reached_;
            const int i = static_cast<int>(c % nx_), j = static_cast<int>(c / nx_);
            for (int dj = -1; dj <= 1; ++dj)
                for (int di = -1; di <= 1; ++di)
                {
                    const int ni = i + di, nj = j + dj;
                    if ((di == 0 && dj == 0) || ni < 0 || nj < 0 || ni >= nx_ || nj >= ny_)
                        continue;
                    const std::size_t n = static_cast<std::size_t>(nj) * nx_ + ni;
                    const float next = d + (di != 0 && dj != 0 ? diagonal : straight);
                    if (!blocked[n] && next < distances_[n])
                    {
                        distances_[n] = next;
                        open.push({next, n});
                    }
                }
        }
        buildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    }

    void WavefrontDistance::blockNearObstacles(const World &world, double reach, std::vector<char> &blocked) const
    {
        const auto cellCentre = [this](int i, int j) {
            return Point2{xMin_ + (i + 0.5) * resolution_, yMin_ + (j + 0.5) * resolution_};
        };
        for (const OrientedBox &box : world.obstacles)
        {
            const AxisAlignedBounds b = box.boundingBox();
            const int i0 = clampedCellIndex(b.xMin - reach, xMin_, resolution_, nx_);
            const int i1 = clampedCellIndex(b.xMax + reach, xMin_, resolution_, nx_);
            const int j0 = clampedCellIndex(b.yMin - reach, yMin_, resolution_, ny_);
            const int j1 = clampedCellIndex(b.yMax + reach, yMin_, resolution_, ny_);
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                    if (box.distanceTo(cellCentre(i, j)) < reach)
                        blocked[static_cast<std::size_t>(j) * nx_ + i] = 1;
        }
        const OccupancyGrid *grid = world.grid.get();
        if (grid == nullptr)
            return;
        const std::vector<float> nearest = grid->blockedCentreDistances();
        const AxisAlignedBounds frame = grid->frameExtent();
        for (int j = 0; j < ny_; ++j)
            for (int i = 0; i < nx_; ++i)
            {
                // The map cell holding this cell's centre c, with centre m: the nearest blocked square is at most
                // |c - m| + (m's distance to the nearest blocked centre) from c.
                const Point2 c = cellCentre(i, j);
                const Point2 q = grid->toMapFrame(c);
                const double mi = std::floor((q.x - frame.xMin) / grid->resolution());
                const double mj = std::floor((q.y - frame.yMin) / grid->resolution());
                if (!(mi >= 0 && mj >= 0 && mi < grid->width() && mj < grid->height()))
                    continue;
                const std::size_t m = static_cast<std::size_t>(mj) * grid->width() + static_cast<std::size_t>(mi);
                const Point2 mapCentre = grid->cellCentre(static_cast<int>(mi), static_cast<int>(mj));
                const double upper = ompl_dirt::distance(c, mapCentre) + static_cast<double>(nearest[m]);
                if (upper < reach)
                    blocked[static_cast<std::size_t>(j) * nx_ + i] = 1;
            }
    }

    double WavefrontDistance::distance(double x, double y) const
    {
        const double euclidean = distanceToDisc({x, y}, centre_, radius_);
        if (!(x >= xMin_ && y >= yMin_ && x < xMin_ + nx_ * resolution_ && y < yMin_ + ny_ * resolution_))
            return euclidean;  // off the grid (or NaN): the plain bound
        const std::size_t c = static_cast<std::size_t>(clampedCellIndex(y, yMin_, resolution_, ny_)) * nx_ +
                              static_cast<std::size_t>(clampedCellIndex(x, xMin_, resolution_, nx_));
        const float grid = distances_[c];
        if (!std::isfinite(grid))
            return euclidean;
        return std::max(euclidean, grid / kOctileStretch - kCellSlack * resolution_);
    }
}  // namespace ompl_dirt
