#pragma once

#include "ompl_dirt/datastructures/PlanarGrid.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ompl_dirt
{
    /**
       The items whose discs contain a point, without visiting every item within the largest radius: the items are
       kept by the size of their disc in levels (level k holds radii up to r0 2^k, level 0 those up to r0), each a
       PlanarGrid whose cells are as wide as its largest radius, so a query looks at a few cells of each level. An
       Item has `px`, `py` (its centre), `radius` (its disc's, >= 0) and an int `regionLevel` that the index keeps
       (-1 when not indexed). The index holds pointers: an item stays where it is while indexed, and a change of its
       radius is reported with update(). Copyable value type (of pointers).
    */
    template <class Item>
    class RegionIndex
    {
    public:
        /// The most levels: radii beyond r0 2^(kLevels - 1) share the last.
        static constexpr int kLevels = 16;

        /// `smallestRadius` r0 > 0 (m): the width of the cells of level 0.
        explicit RegionIndex(double smallestRadius) : smallestRadius_(smallestRadius)
        {
            for (int k = 0; k < kLevels; ++k)
                levels_.push_back({PlanarGrid<Item *>(std::ldexp(smallestRadius, k)), 0.0});
        }

        void add(Item *item)
        {
            const int level = levelOf(item->radius);
            levels_[level].grid.add(item->px, item->py, item);
            levels_[level].largestRadius = std::max(levels_[level].largestRadius, item->radius);
            item->regionLevel = level;
        }
        /// Removes `item` if it is indexed.
        void remove(Item *item)
        {
            if (item->regionLevel < 0)
                return;
            levels_[item->regionLevel].grid.remove(item->px, item->py, item);
            item->regionLevel = -1;
        }
        /// After the radius of an indexed item changed.
        void update(Item *item)
        {
            if (item->regionLevel >= 0 && levelOf(item->radius) != item->regionLevel)
            {
                remove(item);
                add(item);
            }
        }
        /// Calls visit(item, distance) for every indexed item whose disc contains (x, y): distance <= radius, the
        /// distance as PlanarGrid computes it. In no particular order.
        template <typename Visit>
        void forEachContaining(double x, double y, Visit &&visit) const
        {
            // The grid compares squared distances: a margin keeps a disc whose boundary passes through (x, y) when
            // the square root of the squared distance rounds onto its radius.
            for (const Level &level : levels_)
                if (level.grid.size() > 0)
                    level.grid.forEachWithin(x, y, withMargin(level.largestRadius), [&visit](const auto &entry, double d) {
                        if (d <= entry.item->radius)
                            visit(entry.item, d);
                    });
        }
        std::size_t size() const
        {
            std::size_t n = 0;
            for (const Level &level : levels_)
                n += level.grid.size();
            return n;
        }
        void clear()
        {
            for (Level &level : levels_)
            {
                level.grid.clear();
                level.largestRadius = 0.0;
            }
        }

        /// `radius` widened by a relative 1e-9 (and 1e-12 m): a query radius that the rounding of squared distances
        /// cannot cut below `radius`.
        static double withMargin(double radius)
        {
            return radius * (1.0 + 1e-9) + 1e-12;
        }

    private:
        struct Level
        {
            PlanarGrid<Item *> grid;
            double largestRadius;  ///< at least the largest radius at this level (regions only shrink)
        };

        int levelOf(double radius) const
        {
            if (!(radius > smallestRadius_))
                return 0;  // also NaN: such a disc contains nothing
            const int k = static_cast<int>(std::ceil(std::log2(radius / smallestRadius_)));
            return std::min(std::max(k, 0), kLevels - 1);
        }

        double smallestRadius_;
        std::vector<Level> levels_;
    };
}  // namespace ompl_dirt
