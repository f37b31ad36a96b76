#pragma once

#include "ompl_dirt/datastructures/PlanarGrid.h"

#include <ompl/base/StateSpace.h>
// GNAT uses std::cout without including <iostream> in OMPL 1.5.2.
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include <algorithm>
#include <cmath>
#include <array>
#include <deque>
#include <functional>
#include <limits>
#include <iostream>
#include <memory>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace ompl_dirt
{
    /// A metric d(a, b) on states, e.g. DIRT's region metric or SST's selection and pruning distance.
    using RegionMetricFn = std::function<double(const ompl::base::State *, const ompl::base::State *)>;
    /// Planar projection of a state, for a planar (grid-indexed) Euclidean metric.
    using PlanarProjectionFn = std::function<std::array<double, 2>(const ompl::base::State *)>;

    /**
       Nearest-neighbour index over a planner's items (tree nodes, witnesses) in one metric. An Item is a struct
       with a member `state` (an ompl::base::State pointer) and two doubles `px`, `py` that the planar index fills
       with the item's projection when it is added. The index stores pointers: an item must stay where it is, with
       the same state, while it is indexed. Not copyable.
    */
    template <class Item>
    class StateIndex
    {
    public:
        virtual ~StateIndex() = default;
        virtual void add(Item *item) = 0;
        /// Removes `item` if it is indexed.
        virtual void remove(Item *item) = 0;
        /// The nearest item to s; nullptr when empty.
        virtual Item *nearest(const ompl::base::State *s) = 0;
        /// Appends (item, distance) for every item within `radius` of s (inclusive).
        virtual void within(const ompl::base::State *s, double radius, std::vector<std::pair<Item *, double>> &out) = 0;
        virtual std::size_t size() const = 0;
        virtual void clear() = 0;
    };

    /// The item of `neighbours` (a StateIndex::within() answer) at the smallest distance, the first of equals;
    /// nullptr when there is none.
    template <class Item>
    Item *closestOf(const std::vector<std::pair<Item *, double>> &neighbours)
    {
        Item *closest = nullptr;
        double closestDistance = std::numeric_limits<double>::infinity();
        for (const auto &[item, distance] : neighbours)
            if (distance < closestDistance)
            {
                closest = item;
                closestDistance = distance;
            }
        return closest;
    }

    /// Whether an Item keeps its place in the planar grid (a member `gridPlace` of type GridPlace), so that answers
    /// gathered elsewhere can be put into the order within() gives (PlanarStateIndex::sortInVisitOrder()).
    template <class Item, class = void>
    struct KeepsGridPlace : std::false_type
    {
    };
    template <class Item>
    struct KeepsGridPlace<Item, std::void_t<decltype(std::declval<Item &>().gridPlace)>> : std::true_type
    {
    };

    /// Euclidean distance of a planar projection, on a grid of square cells (PlanarGrid): O(1) add and remove.
    template <class Item>
    class PlanarStateIndex : public StateIndex<Item>
    {
    public:
        PlanarStateIndex(PlanarProjectionFn projection, double cellSize)
            : projection_(std::move(projection)), grid_(cellSize)
        {
        }
        void add(Item *item) override
        {
            const auto p = projection_(item->state);
            item->px = p[0];
            item->py = p[1];
            const GridPlace place = grid_.add(item->px, item->py, item);
            if constexpr (KeepsGridPlace<Item>::value)
                item->gridPlace = place;
        }
        void remove(Item *item) override
        {
            if constexpr (KeepsGridPlace<Item>::value)
                grid_.remove(item->px, item->py, item, [](Item *moved, GridPlace place) { moved->gridPlace = place; });
            else
                grid_.remove(item->px, item->py, item);
        }
        /// The nearest item to the point (x, y) within `radius` for which accept(item, squared distance) is true,
        /// with its distance (as within() gives it); {nullptr, inf} when there is none.
        template <typename Accept>
        std::pair<Item *, double> nearestWhere(double x, double y, double radius, Accept &&accept) const
        {
            const auto *entry = grid_.nearestWhere(x, y, radius, [&accept](const auto &e, double d2) { return accept(e.item, d2); });
            if (entry == nullptr)
                return {nullptr, std::numeric_limits<double>::infinity()};
            const double dx = entry->x - x, dy = entry->y - y;
            return {entry->item, std::sqrt(dx * dx + dy * dy)};
        }
        /// The planar projection of s.
        std::array<double, 2> project(const ompl::base::State *s) const
        {
            return projection_(s);
        }
        double cellSize() const
        {
            return grid_.cellSize();
        }
        /// Puts (item, distance) pairs of indexed items into the order within() appends them in, and drops repeats
        /// of an item: the first `ordered` pairs are in that order already (a within() answer), the rest in any.
        void mergeInVisitOrder(std::vector<std::pair<Item *, double>> &items, std::size_t ordered) const
        {
            static_assert(KeepsGridPlace<Item>::value, "the items must keep their grid place");
            if (items.size() <= ordered)
                return;
            keyed_.clear();
            for (const auto &item : items)
                keyed_.push_back({grid_.visitOrder(item.first->px, item.first->py, item.first->gridPlace), item});
            const auto before = [](const Keyed &a, const Keyed &b) { return a.first < b.first; };
            const auto middle = keyed_.begin() + static_cast<std::ptrdiff_t>(ordered);
            std::sort(middle, keyed_.end(), before);
            std::inplace_merge(keyed_.begin(), middle, keyed_.end(), before);
            items.clear();
            for (std::size_t k = 0; k < keyed_.size(); ++k)
                if (k == 0 || keyed_[k].second.first != keyed_[k - 1].second.first)
                    items.push_back(keyed_[k].second);
        }
        Item *nearest(const ompl::base::State *s) override
        {
            const auto p = projection_(s);
            const auto *entry = grid_.nearest(p[0], p[1]);
            return entry == nullptr ? nullptr : entry->item;
        }
        void within(const ompl::base::State *s, double radius, std::vector<std::pair<Item *, double>> &out) override
        {
            const auto p = projection_(s);
            grid_.forEachWithin(p[0], p[1], radius,
                                [&out](const auto &entry, double d) { out.emplace_back(entry.item, d); });
        }
        std::size_t size() const override
        {
            return grid_.size();
        }
        void clear() override
        {
            grid_.clear();
        }

    private:
        using Keyed = std::pair<std::array<std::int64_t, 3>, std::pair<Item *, double>>;

        PlanarProjectionFn projection_;
        PlanarGrid<Item *> grid_;
        mutable std::vector<Keyed> keyed_;  ///< scratch of mergeInVisitOrder()
    };

    /**
       Any metric, in OMPL's GNAT, with lazy removal. GNAT rebuilds itself on removals (every few hundred), which
       made a planner that replaces nodes all the time (SST, DIRT's deactivation) spend most of its time
       rebuilding; and its removal finds an element by a nearest query, which can miss it among elements at
       distance 0. So remove() only marks the element, queries skip marked ones, and the index is rebuilt
       without them once they outnumber the live ones: amortised O(log n) per removal.

       GNAT keeps distances between its elements, so an element's state must not change while GNAT holds it.
       Planners recycle their nodes (and the nodes' states) as soon as they are removed, so the index keeps its
       own copy of every state it holds.
    */
    template <class Item>
    class MetricStateIndex : public StateIndex<Item>
    {
    public:
        MetricStateIndex(RegionMetricFn metric, ompl::base::StateSpacePtr space)
            : metric_(std::move(metric)), space_(std::move(space))
        {
            nn_.setDistanceFunction([this](const Entry *a, const Entry *b) { return metric_(a->state, b->state); });
        }
        ~MetricStateIndex() override
        {
            for (Entry &entry : entries_)
                space_->freeState(entry.state);
        }
        MetricStateIndex(const MetricStateIndex &) = delete;
        MetricStateIndex &operator=(const MetricStateIndex &) = delete;

        void add(Item *item) override
        {
            Entry *entry;
            if (freeEntries_.empty())
            {
                entries_.emplace_back();
                entry = &entries_.back();
                entry->state = space_->allocState();
            }
            else
            {
                entry = freeEntries_.back();
                freeEntries_.pop_back();
            }
            space_->copyState(entry->state, item->state);
            entry->item = item;
            entry->removed = false;
            entryOf_[item] = entry;
            nn_.add(entry);
        }
        void remove(Item *item) override
        {
            const auto it = entryOf_.find(item);
            if (it == entryOf_.end())
                return;  // not indexed: nothing to remove
            it->second->removed = true;
            entryOf_.erase(it);
            ++removed_;
            if (removed_ > std::max<std::size_t>(kMinRemovedBeforeRebuild, entryOf_.size()))
                rebuild();
        }
        Item *nearest(const ompl::base::State *s) override
        {
            if (entryOf_.empty())
                return nullptr;
            query_.state = const_cast<ompl::base::State *>(s);
            // Removed elements are at most as many as live ones: a few doublings find a live one.
            for (std::size_t k = 1;; k *= 2)
            {
                nn_.nearestK(&query_, k, found_);
                for (const Entry *entry : found_)
                    if (!entry->removed)
                        return entry->item;
                if (found_.size() < k)
                    return nullptr;
            }
        }
        void within(const ompl::base::State *s, double radius, std::vector<std::pair<Item *, double>> &out) override
        {
            if (entryOf_.empty())
                return;
            query_.state = const_cast<ompl::base::State *>(s);
            nn_.nearestR(&query_, radius, found_);
            for (const Entry *entry : found_)
                if (!entry->removed)
                    out.emplace_back(entry->item, metric_(s, entry->state));
        }
        std::size_t size() const override
        {
            return entryOf_.size();
        }
        void clear() override
        {
            nn_.clear();
            entryOf_.clear();
            freeEntries_.clear();
            for (Entry &entry : entries_)
                freeEntries_.push_back(&entry);
            removed_ = 0;
        }

    private:
        struct Entry
        {
            ompl::base::State *state = nullptr;  ///< the index's copy of the item's state
            Item *item = nullptr;
            bool removed = false;
        };
        static constexpr std::size_t kMinRemovedBeforeRebuild = 64;

        void rebuild()
        {
            std::vector<Entry *> all, live;
            nn_.list(all);
            live.reserve(entryOf_.size());
            for (Entry *entry : all)
                (entry->removed ? freeEntries_ : live).push_back(entry);
            nn_.clear();
            nn_.add(live);
            removed_ = 0;
        }

        RegionMetricFn metric_;
        ompl::base::StateSpacePtr space_;
        ompl::NearestNeighborsGNATNoThreadSafety<Entry *> nn_;
        std::deque<Entry> entries_;  // stable addresses
        std::vector<Entry *> freeEntries_;
        std::unordered_map<const Item *, Entry *> entryOf_;  ///< the live entries
        std::size_t removed_ = 0;                            ///< marked entries still in nn_
        Entry query_;
        std::vector<Entry *> found_;
    };

    /// The planar index (cells of `cellSize`) when a projection is given, else GNAT with `metric` on states of
    /// `space`.
    template <class Item>
    std::unique_ptr<StateIndex<Item>> makeStateIndex(const PlanarProjectionFn &projection, const RegionMetricFn &metric,
                                                     double cellSize, const ompl::base::StateSpacePtr &space)
    {
        if (projection)
            return std::make_unique<PlanarStateIndex<Item>>(projection, cellSize);
        return std::make_unique<MetricStateIndex<Item>>(metric, space);
    }
}  // namespace ompl_dirt
