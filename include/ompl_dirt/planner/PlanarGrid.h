#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace ompl_dirt
{
    /// Points of the plane with a payload, bucketed in square cells: O(1) insert, removal by a scan of one cell, radius and
    /// nearest queries that touch only nearby cells. A nearest-neighbour structure for planar (Euclidean)
    /// metrics, where OMPL's GNAT would rebuild on removal. Copyable value type.
    template <typename T>
    class PlanarGrid
    {
    public:
        struct Entry
        {
            double x, y;
            T item;
        };

        explicit PlanarGrid(double cellSize = 2.0) : cellSize_(cellSize)
        {
        }

        void clear()
        {
            cells_.clear();
            size_ = 0;
            iMin_ = jMin_ = std::numeric_limits<int>::max();
            iMax_ = jMax_ = std::numeric_limits<int>::min();
        }
        std::size_t size() const
        {
            return size_;
        }
        double cellSize() const
        {
            return cellSize_;
        }

        void add(double x, double y, const T &item)
        {
            const int i = index(x), j = index(y);
            cells_[key(i, j)].push_back({x, y, item});
            ++size_;
            iMin_ = std::min(iMin_, i);
            iMax_ = std::max(iMax_, i);
            jMin_ = std::min(jMin_, j);
            jMax_ = std::max(jMax_, j);
        }

        /// Removes the item stored at (x, y); returns false if it is not there.
        bool remove(double x, double y, const T &item)
        {
            auto it = cells_.find(key(index(x), index(y)));
            if (it == cells_.end())
                return false;
            auto &entries = it->second;
            for (std::size_t k = 0; k < entries.size(); ++k)
                if (entries[k].item == item)
                {
                    entries[k] = entries.back();
                    entries.pop_back();
                    --size_;
                    return true;
                }
            return false;
        }

        /// Calls visit(entry, distance) for every entry within `radius` of (x, y) (inclusive).
        template <typename Visit>
        void forEachWithin(double x, double y, double radius, Visit &&visit) const
        {
            const int i0 = std::max(index(x - radius), iMin_), i1 = std::min(index(x + radius), iMax_);
            const int j0 = std::max(index(y - radius), jMin_), j1 = std::min(index(y + radius), jMax_);
            const double r2 = radius * radius;
            for (int j = j0; j <= j1; ++j)
                for (int i = i0; i <= i1; ++i)
                {
                    auto it = cells_.find(key(i, j));
                    if (it == cells_.end())
                        continue;
                    for (const Entry &e : it->second)
                    {
                        const double dx = e.x - x, dy = e.y - y, d2 = dx * dx + dy * dy;
                        if (d2 <= r2)
                            visit(e, std::sqrt(d2));
                    }
                }
        }

        /// The entry nearest to (x, y); nullptr when empty.
        const Entry *nearest(double x, double y) const
        {
            if (size_ == 0)
                return nullptr;
            const int ci = index(x), cj = index(y);
            const Entry *best = nullptr;
            double best2 = std::numeric_limits<double>::infinity();
            const int maxRing = std::max({std::abs(ci - iMin_), std::abs(ci - iMax_), std::abs(cj - jMin_),
                                          std::abs(cj - jMax_)});
            for (int ring = 0; ring <= maxRing; ++ring)
            {
                // Cells of ring k are at least (k - 1) cells away from (x, y).
                if (best != nullptr && (ring - 1) * cellSize_ > 0 &&
                    ((ring - 1) * cellSize_) * ((ring - 1) * cellSize_) > best2)
                    break;
                for (int j = cj - ring; j <= cj + ring; ++j)
                {
                    if (j < jMin_ || j > jMax_)
                        continue;
                    const bool edgeRow = (j == cj - ring || j == cj + ring);
                    for (int i = ci - ring; i <= ci + ring; i += (edgeRow || ring == 0) ? 1 : 2 * ring)
                    {
                        if (i < iMin_ || i > iMax_)
                            continue;
                        auto it = cells_.find(key(i, j));
                        if (it == cells_.end())
                            continue;
                        for (const Entry &e : it->second)
                        {
                            const double dx = e.x - x, dy = e.y - y, d2 = dx * dx + dy * dy;
                            if (d2 < best2)
                            {
                                best2 = d2;
                                best = &e;
                            }
                        }
                    }
                }
            }
            return best;
        }

        template <typename Visit>
        void forEach(Visit &&visit) const
        {
            for (const auto &cell : cells_)
                for (const Entry &e : cell.second)
                    visit(e);
        }

    private:
        int index(double v) const
        {
            // Clamped in double: a huge or non-finite coordinate must not overflow the int conversion.
            constexpr double kLimit = 1 << 30;
            const double cell = std::floor(v / cellSize_);
            return static_cast<int>(cell > kLimit ? kLimit : cell < -kLimit ? -kLimit : cell == cell ? cell : 0.0);
        }
        static std::uint64_t key(int i, int j)
        {
            return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(i)) << 32) | static_cast<std::uint32_t>(j);
        }

        double cellSize_;
        std::unordered_map<std::uint64_t, std::vector<Entry>> cells_;
        std::size_t size_ = 0;
        int iMin_ = std::numeric_limits<int>::max(), iMax_ = std::numeric_limits<int>::min();
        int jMin_ = std::numeric_limits<int>::max(), jMax_ = std::numeric_limits<int>::min();
    };
}  // namespace ompl_dirt
