#include "ompl_dirt/world/OccupancyGrid.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ompl_dirt
{
    namespace
    {
        /// The x-interval [low, high] that the convex polygon `corners` covers within the horizontal strip
        /// y0 <= y <= y1; false when it does not reach the strip. The extremes lie on the parts of the edges
        /// inside the strip, so the edges clipped to it give them.
        bool stripInterval(const std::array<Point2, 4> &corners, double y0, double y1, double &low, double &high)
        {
            low = std::numeric_limits<double>::infinity();
            high = -low;
            for (std::size_t k = 0; k < corners.size(); ++k)
            {
                const Point2 &p = corners[k], &q = corners[(k + 1) % corners.size()];
                if (std::max(p.y, q.y) < y0 || std::min(p.y, q.y) > y1)
                    continue;
                double tLow = 0.0, tHigh = 1.0;
                if (p.y != q.y)
                {
                    const double ta = (y0 - p.y) / (q.y - p.y), tb = (y1 - p.y) / (q.y - p.y);
                    tLow = std::max(0.0, std::min(ta, tb));
                    tHigh = std::min(1.0, std::max(ta, tb));
                }
                for (const double t : {tLow, tHigh})
                {
                    const double x = p.x + t * (q.x - p.x);
                    low = std::min(low, x);
                    high = std::max(high, x);
                }
            }
            return low <= high;
        }

        /// The cells along one axis whose closed intervals [origin + k cell, origin + (k + 1) cell] meet
        /// [low, high], clipped to [0, count - 1] in double so that no conversion overflows; empty when first > last.
        void cellsMeeting(double low, double high, double origin, double cell, int count, int &first, int &last)
        {
            const double a = std::ceil((low - origin) / cell) - 1.0, b = std::floor((high - origin) / cell);
            first = static_cast<int>(std::clamp(a, 0.0, static_cast<double>(count)));
            last = static_cast<int>(std::clamp(b, -1.0, static_cast<double>(count - 1)));
        }

        /// Felzenszwalb and Huttenlocher's squared distance transform of the `n` samples f[0], f[stride], ...
        /// (in cells squared, +infinity for "no site"), in place; v, z and out are scratch of n, n + 1 and n.
        void distanceTransform1d(float *f, std::size_t stride, int n, std::vector<int> &v, std::vector<double> &z,
                                 std::vector<float> &out)
        {
            const double inf = std::numeric_limits<double>::infinity();
            int k = -1;
            for (int q = 0; q < n; ++q)
            {
                const double fq = f[q * stride];
                if (!std::isfinite(fq))
                    continue;
                double s = -inf;
                while (k >= 0)
                {
                    const int p = v[k];
                    s = ((fq + double(q) * q) - (double(f[p * stride]) + double(p) * p)) / (2.0 * (q - p));
                    if (s > z[k])
                        break;
                    --k;
                }
                ++k;
                v[k] = q;
                z[k] = k == 0 ? -inf : s;
                z[k + 1] = inf;
            }
            if (k < 0)
                return;  // no site in this line: it stays +infinity
            int j = 0;
            for (int q = 0; q < n; ++q)
            {
                while (z[j + 1] < q)
                    ++j;
                const double d = double(q) - v[j];
                out[q] = static_cast<float>(d * d + f[v[j] * stride]);
            }
            for (int q = 0; q < n; ++q)
                f[q * stride] = out[q];
        }
    }  // namespace

    OccupancyGrid::OccupancyGrid(int width, int height, double resolution, const Point2 &origin,
                                 std::vector<CellState> cells, bool unknownIsFree)
      : width_(width), height_(height), resolution_(resolution), origin_(origin), unknownIsFree_(unknownIsFree)
    {
        if (width < 1 || height < 1 || static_cast<double>(width) * height > static_cast<double>(kMaxCells))
            throw std::invalid_argument("OccupancyGrid: " + std::to_string(width) + " x " + std::to_string(height) +
                                        " cells; each side >= 1 and at most " + std::to_string(kMaxCells) +
                                        " cells");
        if (!(std::isfinite(resolution) && resolution > 0.0))
            throw std::invalid_argument("OccupancyGrid: the resolution must be finite and > 0");
        if (!(std::isfinite(origin.x) && std::isfinite(origin.y)) ||
            !(std::isfinite(origin.x + width * resolution) && std::isfinite(origin.y + height * resolution)))
            throw std::invalid_argument("OccupancyGrid: the origin and the extent must be finite");
        if (cells.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
            throw std::invalid_argument("OccupancyGrid: " + std::to_string(cells.size()) + " cells given for " +
                                        std::to_string(width) + " x " + std::to_string(height));
        for (const CellState s : cells)
            if (s != CellState::Free && s != CellState::Occupied && s != CellState::Unknown)
                throw std::invalid_argument("OccupancyGrid: a cell value other than 0 (free), 1 (occupied) or 2 "
                                            "(unknown)");
        auto data = std::make_shared<Data>();
        data->states = std::move(cells);
        const std::size_t rowLength = static_cast<std::size_t>(width) + 1;
        data->runs.assign(rowLength * static_cast<std::size_t>(height), 0);
        for (int j = 0; j < height; ++j)
        {
            std::uint32_t *run = &data->runs[static_cast<std::size_t>(j) * rowLength];
            for (int i = 0; i < width; ++i)
                run[i + 1] = run[i] + (isBlocked(data->states[index(i, j)]) ? 1u : 0u);
            data->blockedCount += run[width];
        }
        data_ = std::move(data);
    }

    std::size_t OccupancyGrid::count(CellState state) const
    {
        return static_cast<std::size_t>(std::count(data_->states.begin(), data_->states.end(), state));
    }

    bool OccupancyGrid::anyBlockedInRow(int j, int i0, int i1) const
    {
        const std::uint32_t *run = &data_->runs[static_cast<std::size_t>(j) * (static_cast<std::size_t>(width_) + 1)];
        return run[i1 + 1] != run[i0];
    }

    bool OccupancyGrid::blockedAt(const Point2 &p) const
    {
        const double i = std::floor((p.x - origin_.x) / resolution_), j = std::floor((p.y - origin_.y) / resolution_);
        if (!(i >= 0 && j >= 0 && i < width_ && j < height_))
            return false;
        return blocked(static_cast<int>(i), static_cast<int>(j));
    }

    bool OccupancyGrid::touchesBlocked(const OrientedBox &box) const
    {
        const std::array<Point2, 4> corners = box.corners();
        const AxisAlignedBounds b = box.boundingBox();
        int j0, j1;
        cellsMeeting(b.yMin, b.yMax, origin_.y, resolution_, height_, j0, j1);
        for (int j = j0; j <= j1; ++j)
        {
            const double y0 = origin_.y + j * resolution_;
            double low, high;
            if (!stripInterval(corners, y0, y0 + resolution_, low, high))
                continue;
            int i0, i1;
            cellsMeeting(low, high, origin_.x, resolution_, width_, i0, i1);
            if (i0 <= i1 && anyBlockedInRow(j, i0, i1))
                return true;
        }
        return false;
    }

    std::vector<float> OccupancyGrid::blockedCentreDistances() const
    {
        const float inf = std::numeric_limits<float>::infinity();
        std::vector<float> d(data_->states.size(), inf);
        for (std::size_t c = 0; c < d.size(); ++c)
            if (isBlocked(data_->states[c]))
                d[c] = 0.0f;
        const int longest = std::max(width_, height_);
        std::vector<int> v(longest);
        std::vector<double> z(longest + 1);
        std::vector<float> out(longest);
        for (int i = 0; i < width_; ++i)
            distanceTransform1d(&d[static_cast<std::size_t>(i)], static_cast<std::size_t>(width_), height_, v, z, out);
        for (int j = 0; j < height_; ++j)
            distanceTransform1d(&d[index(0, j)], 1, width_, v, z, out);
        for (float &value : d)
            value = std::sqrt(value) * static_cast<float>(resolution_);
        return d;
    }
}  // namespace ompl_dirt
