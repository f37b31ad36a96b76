#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace ompl_dirt
{
    /// Where a PlanarGrid entry is: its place in its cell's list, or in the overflow list. With the cell of its
    /// point this gives the order forEachWithin() visits it in (PlanarGrid::visitOrder()).
    struct GridPlace
    {
        bool overflow = false;
        std::uint32_t slot = 0;
    };

    /**
       Points of the plane with a payload, bucketed in square cells: O(1) insert, removal by a scan of one cell,
       radius and nearest queries that touch only nearby cells. A nearest-neighbour structure for planar
       (Euclidean) metrics, where OMPL's GNAT would rebuild on removal. Copyable value type.

       The cells are a dense array over the rectangle of cells the points have reached so far, grown when a point
       lands outside it: a planner queries the grid several times per iteration, and an array index costs a
       fraction of a hash lookup, which matters most for a nearest query far from every point (it scans rings of
       empty cells). A point that would grow the array beyond kMaxCells cells (a far outlier) goes to a short
       overflow list that every query also scans, so no input can make the grid allocate without bound.
    */
    template <typename T>
    class PlanarGrid
    {
    public:
        struct Entry
        {
            double x, y;
            T item;
        };

        /// The most cells the dense array may have (1 << 20 cells of an empty std::vector: 24 MiB).
        static constexpr std::int64_t kMaxCells = std::int64_t(1) << 20;

        explicit PlanarGrid(double cellSize = 2.0) : cellSize_(cellSize)
        {
        }

        void clear()
        {
            cells_.clear();
            overflow_.clear();
            size_ = 0;
            i0_ = j0_ = 0;
            ni_ = nj_ = 0;
        }
        std::size_t size() const
        {
            return size_;
        }
        double cellSize() const
        {
            return cellSize_;
        }

        /// Adds `item` at (x, y) and returns its place.
        GridPlace add(double x, double y, const T &item)
        {
            const int i = index(x), j = index(y);
            ++size_;
            if (!inside(i, j) && !grow(i, j))
            {
                overflow_.push_back({x, y, item});
                return {true, static_cast<std::uint32_t>(overflow_.size() - 1)};
            }
            std::vector<Entry> &entries = cell(i, j);
            entries.push_back({x, y, item});
            return {false, static_cast<std::uint32_t>(entries.size() - 1)};
        }

        /// Removes the item stored at (x, y); returns false if it is not there.
        bool remove(double x, double y, const T &item)
        {
            return remove(x, y, item, [](const T &, GridPlace) {});
        }
        /// remove(), and moved(other, place) for the entry that took the removed one's place in its list, if any.
        template <typename Moved>
        bool remove(double x, double y, const T &item, Moved &&moved)
        {
            const int i = index(x), j = index(y);
            const bool inArray = inside(i, j);
            if (removeFrom(inArray ? cell(i, j) : overflow_, item, !inArray, moved))
                return true;
            return inArray && removeFrom(overflow_, item, true, moved);  // added when the array could not grow
        }

        /// The key of the order forEachWithin() visits entries in, for the entry at (x, y) with `place`: the
        /// cell's row, its column, the place in the cell; the overflow list after every cell.
        std::array<std::int64_t, 3> visitOrder(double x, double y, GridPlace place) const
        {
            if (place.overflow)
                return {std::numeric_limits<std::int64_t>::max(), 0, place.slot};
            return {index(y), index(x), place.slot};
        }

        /// Calls visit(entry, distance) for every entry within `radius` of (x, y) (inclusive), cell by cell (rows
        /// of cells from the lowest, each from the left), in each cell in its order. `visit` must not change the
        /// grid.
        template <typename Visit>
        void forEachWithin(double x, double y, double radius, Visit &&visit) const
        {
            const double r2 = radius * radius;
            if (ni_ > 0)
            {
                const int i0 = std::max(index(x - radius), i0_), i1 = std::min(index(x + radius), i0_ + ni_ - 1);
                const int j0 = std::max(index(y - radius), j0_), j1 = std::min(index(y + radius), j0_ + nj_ - 1);
                for (int j = j0; j <= j1; ++j)
                    for (int i = i0; i <= i1; ++i)
                        visitWithin(cell(i, j), x, y, r2, visit);
            }
            visitWithin(overflow_, x, y, r2, visit);
        }

        /// The entry nearest to (x, y); nullptr when empty.
        const Entry *nearest(double x, double y) const
        {
            return nearestWhere(x, y, std::numeric_limits<double>::infinity(), [](const Entry &, double) { return true; });
        }

        /// The entry nearest to (x, y) among those within `radius` (inclusive, squared distances compared as
        /// forEachWithin() compares them) for which accept(entry, squared distance) is true; nullptr when none is.
        /// Only the cells up to the nearest accepted entry are looked at.
        template <typename Accept>
        const Entry *nearestWhere(double x, double y, double radius, Accept &&accept) const
        {
            if (size_ == 0)
                return nullptr;
            const Entry *best = nullptr;
            const double r2 = radius * radius;
            double best2 = std::numeric_limits<double>::infinity();
            const auto consider = [&](const Entry &e) {
                const double dx = e.x - x, dy = e.y - y, d2 = dx * dx + dy * dy;
                if (d2 < best2 && d2 <= r2 && accept(e, d2))
                {
                    best2 = d2;
                    best = &e;
                }
            };
            if (ni_ > 0)
            {
                // 64-bit: a clamped coordinate and an array grown past the clamp can differ by more than an int.
                using Wide = std::int64_t;
                const Wide ci = index(x), cj = index(y);
                const Wide i0 = i0_, j0 = j0_, iMax = i0 + ni_ - 1, jMax = j0 + nj_ - 1;
                const Wide maxRing = std::max({std::abs(ci - i0), std::abs(ci - iMax), std::abs(cj - j0),
                                               std::abs(cj - jMax)});
                // Rings nearer than the array's rectangle are empty: start at the first one that reaches it.
                const Wide minRing = std::max({Wide(0), i0 - ci, ci - iMax, j0 - cj, cj - jMax});
                for (Wide ring = minRing; ring <= maxRing; ++ring)
                {
                    // Cells of ring k are at least (k - 1) cells away from (x, y).
                    const double gap = static_cast<double>(ring - 1) * cellSize_;
                    if (gap > 0 && gap * gap > std::min(best2, r2))
                        break;
                    const Wide iLo = std::max(ci - ring, i0), iHi = std::min(ci + ring, iMax);
                    for (Wide j = std::max(cj - ring, j0); j <= std::min(cj + ring, jMax); ++j)
                    {
                        const int jj = static_cast<int>(j);
                        if (ring == 0 || j == cj - ring || j == cj + ring)
                        {
                            for (Wide i = iLo; i <= iHi; ++i)
                                for (const Entry &e : cell(static_cast<int>(i), jj))
                                    consider(e);
                            continue;
                        }
                        for (const Wide i : {ci - ring, ci + ring})  // the ring's two side columns
                            if (i >= i0 && i <= iMax)
                                for (const Entry &e : cell(static_cast<int>(i), jj))
                                    consider(e);
                    }
                }
            }
            for (const Entry &e : overflow_)
                consider(e);
            return best;
        }

        template <typename Visit>
        void forEach(Visit &&visit) const
        {
            for (const auto &entries : cells_)
                for (const Entry &e : entries)
                    visit(e);
            for (const Entry &e : overflow_)
                visit(e);
        }

    private:
        /// forEachWithin() on one list of entries. Which entries of a cell are inside the radius is as good as
        /// random, so a branch per entry is mispredicted about as often as not, and a long run (whose cells fill
        /// up) spends most of its queries there: the entries inside are picked without a branch first, a block at
        /// a time, and visited after. The same entries in the same order, with the same distances.
        template <typename Visit>
        static void visitWithin(const std::vector<Entry> &entries, double x, double y, double r2, Visit &visit)
        {
            constexpr std::size_t kBlock = 256;
            std::uint32_t inside[kBlock];
            double squared[kBlock];
            for (std::size_t start = 0; start < entries.size(); start += kBlock)
            {
                const std::size_t end = std::min(entries.size(), start + kBlock);
                std::size_t count = 0;
                for (std::size_t k = start; k < end; ++k)
                {
                    const double dx = entries[k].x - x, dy = entries[k].y - y, d2 = dx * dx + dy * dy;
                    inside[count] = static_cast<std::uint32_t>(k - start);
                    squared[count] = d2;
                    count += d2 <= r2 ? 1 : 0;  // false for NaN, as the comparison was before
                }
                for (std::size_t n = 0; n < count; ++n)
                    visit(entries[start + inside[n]], std::sqrt(squared[n]));
            }
        }

        int index(double v) const
        {
            // Clamped in double: a huge or non-finite coordinate must not overflow the int conversion.
            constexpr double kLimit = 1 << 30;
            const double cell = std::floor(v / cellSize_);
            return static_cast<int>(cell > kLimit ? kLimit : cell < -kLimit ? -kLimit : cell == cell ? cell : 0.0);
        }
        bool inside(int i, int j) const
        {
            return i >= i0_ && i < i0_ + ni_ && j >= j0_ && j < j0_ + nj_;
        }
        std::vector<Entry> &cell(int i, int j)
        {
            return cells_[static_cast<std::size_t>(j - j0_) * ni_ + (i - i0_)];
        }
        const std::vector<Entry> &cell(int i, int j) const
        {
            return cells_[static_cast<std::size_t>(j - j0_) * ni_ + (i - i0_)];
        }

        /// Grows the array to hold cell (i, j), with a margin so that growing is rare; false when that would
        /// exceed kMaxCells (the array stays as it is).
        bool grow(int i, int j)
        {
            std::int64_t lo_i = i, hi_i = i, lo_j = j, hi_j = j;
            if (ni_ > 0)
            {
                lo_i = std::min<std::int64_t>(lo_i, i0_);
                hi_i = std::max<std::int64_t>(hi_i, i0_ + ni_ - 1);
                lo_j = std::min<std::int64_t>(lo_j, j0_);
                hi_j = std::max<std::int64_t>(hi_j, j0_ + nj_ - 1);
            }
            const auto cells = [](std::int64_t a, std::int64_t b, std::int64_t c, std::int64_t d) {
                return (b - a + 1) * (d - c + 1);
            };
            if (cells(lo_i, hi_i, lo_j, hi_j) > kMaxCells)
                return false;
            // A margin of half the extent on the side that grew, if it fits.
            const std::int64_t mi = (hi_i - lo_i + 1) / 2, mj = (hi_j - lo_j + 1) / 2;
            std::int64_t a = lo_i, b = hi_i, c = lo_j, d = hi_j;
            if (ni_ > 0)
            {
                a = (i < i0_) ? lo_i - mi : lo_i;
                b = (i >= i0_ + ni_) ? hi_i + mi : hi_i;
                c = (j < j0_) ? lo_j - mj : lo_j;
                d = (j >= j0_ + nj_) ? hi_j + mj : hi_j;
                if (cells(a, b, c, d) > kMaxCells)
                {
                    a = lo_i, b = hi_i, c = lo_j, d = hi_j;
                }
            }
            std::vector<std::vector<Entry>> grown(static_cast<std::size_t>(cells(a, b, c, d)));
            const int ni = static_cast<int>(b - a + 1);
            for (int jj = j0_; jj < j0_ + nj_; ++jj)
                for (int ii = i0_; ii < i0_ + ni_; ++ii)
                    grown[static_cast<std::size_t>(jj - c) * ni + (ii - a)] = std::move(cell(ii, jj));
            cells_ = std::move(grown);
            i0_ = static_cast<int>(a);
            j0_ = static_cast<int>(c);
            ni_ = ni;
            nj_ = static_cast<int>(d - c + 1);
            return true;
        }

        template <typename Moved>
        bool removeFrom(std::vector<Entry> &entries, const T &item, bool overflow, Moved &moved)
        {
            for (std::size_t k = 0; k < entries.size(); ++k)
                if (entries[k].item == item)
                {
                    entries[k] = entries.back();
                    entries.pop_back();
                    --size_;
                    if (k < entries.size())
                        moved(entries[k].item, GridPlace{overflow, static_cast<std::uint32_t>(k)});
                    return true;
                }
            return false;
        }

        double cellSize_;
        std::vector<std::vector<Entry>> cells_;  ///< row-major, ni_ x nj_ cells from cell (i0_, j0_)
        std::vector<Entry> overflow_;            ///< points whose cell the array could not grow to
        std::size_t size_ = 0;
        int i0_ = 0, j0_ = 0;
        int ni_ = 0, nj_ = 0;
    };
}  // namespace ompl_dirt
