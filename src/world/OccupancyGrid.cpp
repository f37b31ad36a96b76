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
        /// One side of a rectangle from its lowest corner through a middle corner (the leftmost or the rightmost)
        /// to its highest, as x of y: the left side is convex, the larger of the lines through its two edges, and
        /// the right side concave, the smaller; so its extreme over an interval of y is its value at the middle
        /// corner's y clamped to the interval, without a branch. A horizontal edge (an axis-aligned rectangle) is
        /// the constant line through the middle corner, which the other edge's line dominates where it counts.
        class RectangleSide
        {
        public:
            RectangleSide(const Point2 &low, const Point2 &middle, const Point2 &high, bool left)
              : middle_(middle), left_(left)
            {
                lowerSlope_ = middle.y > low.y ? (middle.x - low.x) / (middle.y - low.y) : 0.0;
                upperSlope_ = high.y > middle.y ? (high.x - middle.x) / (high.y - middle.y) : 0.0;
            }

            /// The least x (left side) or the greatest (right side) over y in [yLow, yHigh], an interval within
            /// the rectangle's extent in y.
            double extremeOver(double yLow, double yHigh) const
            {
                const double dy = std::clamp(middle_.y, yLow, yHigh) - middle_.y;
                const double lower = middle_.x + dy * lowerSlope_, upper = middle_.x + dy * upperSlope_;
                return left_ ? std::max(lower, upper) : std::min(lower, upper);
            }

        private:
            Point2 middle_;
            bool left_;
            double lowerSlope_, upperSlope_;
        };

        /// floor and ceil of a v within [-2^30, 2^30], by truncation: without SSE4.1 std::floor is a long sequence.
        int floorToInt(double v)
        {
            const int t = static_cast<int>(v);
            return t - (t > v ? 1 : 0);
        }
        int ceilToInt(double v)
        {
            const int t = static_cast<int>(v);
            return t + (t < v ? 1 : 0);
        }

        /// The cells along one axis whose closed intervals [origin + k cell, origin + (k + 1) cell] meet
        /// [low, high] (finite), clipped to [0, count - 1]; empty when first > last. `perCell` is 1 / cell: a
        /// product instead of a quotient, which may put a bound lying exactly on a cell's edge (to the last bit) one
        /// cell further.
        inline void cellsMeeting(double low, double high, double origin, double perCell, int count, int &first,
                                 int &last)
        {
            const double limit = count + 1.0;
            first = std::max(0, ceilToInt(std::clamp((low - origin) * perCell, -1.0, limit)) - 1);
            last = std::min(count - 1, floorToInt(std::clamp((high - origin) * perCell, -1.0, limit)));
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
                                 std::vector<CellState> cells, bool unknownIsFree, double yaw)
      : width_(width)
      , height_(height)
      , resolution_(resolution)
      , origin_(origin)
      , unknownIsFree_(unknownIsFree)
      , yaw_(yaw)
      , cos_(std::cos(yaw))
      , sin_(std::sin(yaw))
    {
        if (!std::isfinite(yaw))
            throw std::invalid_argument("OccupancyGrid: the yaw must be finite");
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
        data->wordsPerRow = (static_cast<std::size_t>(width) + 63) / 64;
        data->blockedBits.assign(data->wordsPerRow * static_cast<std::size_t>(height), 0);
        for (int j = 0; j < height; ++j)
            for (int i = 0; i < width; ++i)
                if (isBlocked(data->states[index(i, j)]))
                {
                    data->blockedBits[static_cast<std::size_t>(j) * data->wordsPerRow + (i >> 6)] |=
                        std::uint64_t{1} << (i & 63);
                    ++data->blockedCount;
                }
        data_ = std::move(data);
    }

    std::size_t OccupancyGrid::count(CellState state) const
    {
        return static_cast<std::size_t>(std::count(data_->states.begin(), data_->states.end(), state));
    }

    bool OccupancyGrid::anyBlockedInRow(int j, int i0, int i1) const
    {
        const std::uint64_t *row = &data_->blockedBits[static_cast<std::size_t>(j) * data_->wordsPerRow];
        const int w0 = i0 >> 6, w1 = i1 >> 6;
        const std::uint64_t fromI0 = ~std::uint64_t{0} << (i0 & 63);
        const std::uint64_t toI1 = ~std::uint64_t{0} >> (63 - (i1 & 63));
        if (w0 == w1)
            return (row[w0] & fromI0 & toI1) != 0;
        if ((row[w0] & fromI0) != 0 || (row[w1] & toI1) != 0)
            return true;
        for (int w = w0 + 1; w < w1; ++w)
            if (row[w] != 0)
                return true;
        return false;
    }

    AxisAlignedBounds OccupancyGrid::extent() const
    {
        const AxisAlignedBounds frame = frameExtent();
        if (!turned())
            return frame;
        AxisAlignedBounds world{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                                -std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
        for (const Point2 &corner : {Point2{frame.xMin, frame.yMin}, Point2{frame.xMax, frame.yMin},
                                     Point2{frame.xMax, frame.yMax}, Point2{frame.xMin, frame.yMax}})
        {
            const Point2 p = toWorld(corner);
            world = {std::min(world.xMin, p.x), std::min(world.yMin, p.y), std::max(world.xMax, p.x),
                     std::max(world.yMax, p.y)};
        }
        return world;
    }

    bool OccupancyGrid::onGrid(const Point2 &p) const
    {
        const Point2 q = toMapFrame(p);
        const AxisAlignedBounds frame = frameExtent();
        return q.x >= frame.xMin && q.x <= frame.xMax && q.y >= frame.yMin && q.y <= frame.yMax;
    }

    bool OccupancyGrid::blockedAt(const Point2 &world) const
    {
        const Point2 p = toMapFrame(world);
        // On the grid the quotients are >= 0, so truncation is their floor.
        const double i = (p.x - origin_.x) / resolution_, j = (p.y - origin_.y) / resolution_;
        if (!(i >= 0 && j >= 0 && i < width_ && j < height_))
            return false;
        return blocked(static_cast<int>(i), static_cast<int>(j));
    }

    bool OccupancyGrid::touchesBlocked(const OrientedBox &box) const
    {
        return rectangleTouchesBlocked(box.corners());
    }

    bool OccupancyGrid::rectangleTouchesBlocked(const std::array<Point2, 4> &corners) const
    {
        if (!turned())
            return frameRectangleTouchesBlocked(corners);
        return frameRectangleTouchesBlocked({toMapFrame(corners[0]), toMapFrame(corners[1]), toMapFrame(corners[2]),
                                             toMapFrame(corners[3])});
    }

    bool OccupancyGrid::frameRectangleTouchesBlocked(const std::array<Point2, 4> &c) const
    {
        // The corners go round the rectangle, so the lowest and the highest are opposite, and the other two lie on
        // either side between them.
        std::size_t lowest = 0;
        for (std::size_t k = 1; k < c.size(); ++k)
            if (c[k].y < c[lowest].y)
                lowest = k;
        const Point2 &bottom = c[lowest], &top = c[(lowest + 2) % 4];
        const Point2 &one = c[(lowest + 1) % 4], &other = c[(lowest + 3) % 4];
        const bool oneIsLeft = one.x < other.x;
        const RectangleSide left(bottom, oneIsLeft ? one : other, top, true);
        const RectangleSide right(bottom, oneIsLeft ? other : one, top, false);

        const double perCell = 1.0 / resolution_;
        int j0, j1;
        cellsMeeting(bottom.y, top.y, origin_.y, perCell, height_, j0, j1);
        for (int j = j0; j <= j1; ++j)
        {
            // The part of the rectangle within row j spans the sides' extremes over the row's y-interval.
            const double yLow = std::max(origin_.y + j * resolution_, bottom.y);
            const double yHigh = std::min(origin_.y + (j + 1) * resolution_, top.y);
            int i0, i1;
            cellsMeeting(left.extremeOver(yLow, yHigh), right.extremeOver(yLow, yHigh), origin_.x, perCell, width_,
                         i0, i1);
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
