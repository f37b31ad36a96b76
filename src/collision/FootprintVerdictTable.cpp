#include "ompl_dirt/collision/FootprintVerdictTable.h"

#include <cmath>

namespace ompl_dirt
{
    namespace
    {
        /// floor of a v within [-2^30, 2^30], by truncation.
        int floorToInt(double v)
        {
            const int t = static_cast<int>(v);
            return t - (t > v ? 1 : 0);
        }

        /// The parts per cell side as powers of two, finest first: the finer, the fewer poses are left to the exact
        /// test.
        constexpr int kSubdivisionShifts[] = {1, 0};
        /// How far rounding may move a body point in the exact test and in finding a pose's set (m, rad): far beyond
        /// it, far below anything a planner resolves.
        constexpr double kRoundingMargin = 1e-6, kHeadingMargin = 1e-9;
        /// Beyond this heading (rad) the sector of a heading is not worth its rounding.
        constexpr double kMaxHeading = 1e3;
    }  // namespace

    FootprintVerdictTable::FootprintVerdictTable(std::shared_ptr<const OccupancyGrid> grid, const Footprint &footprint,
                                                 const std::function<Verdict(int, int)> &cellVerdict)
      : grid_(std::move(grid)), footprint_(footprint)
    {
        const std::size_t cells = static_cast<std::size_t>(grid_->width()) * static_cast<std::size_t>(grid_->height());
        // The coarsest layout's share of kMaxBytes: past it the scan stops, and there is no table.
        const std::size_t mostCovered = kMaxBytes / (kSectors / kSectorsPerWord * sizeof(std::uint64_t));
        blocks_.assign(cells, kFreeBlock);
        for (int j = 0; j < grid_->height() && coveredCells_ <= mostCovered; ++j)
            for (int i = 0; i < grid_->width(); ++i)
            {
                const Verdict verdict = cellVerdict(i, j);
                std::uint32_t &block = blocks_[static_cast<std::size_t>(j) * grid_->width() + i];
                if (verdict == Verdict::Blocked)
                    block = kBlockedBlock;
                else if (verdict == Verdict::Exact)
                    block = static_cast<std::uint32_t>(kFirstCellBlock + coveredCells_++);
            }
        if (coveredCells_ > mostCovered)
        {
            std::vector<std::uint32_t>().swap(blocks_);
            coveredCells_ = 0;
            return;
        }
        for (const int shift : kSubdivisionShifts)
        {
            const std::size_t wordsPerBlock = (std::size_t{1} << (2 * shift)) * (kSectors / kSectorsPerWord);
            if (coveredCells_ * wordsPerBlock * sizeof(std::uint64_t) <= kMaxBytes)
            {
                subdivisionShift_ = shift;
                subdivisions_ = 1 << shift;
                words_ = std::vector<std::atomic<std::uint64_t>>((kFirstCellBlock + coveredCells_) * wordsPerBlock);
                // Every set of the first block is Free, of the second Blocked: the cells decided whole point there.
                for (std::size_t w = 0; w < kFirstCellBlock * wordsPerBlock; ++w)
                    words_[w].store(w < wordsPerBlock ? 0x5555555555555555ULL : 0xAAAAAAAAAAAAAAAAULL,
                                    std::memory_order_relaxed);
                break;
            }
        }
        partSide_ = grid_->resolution() / subdivisions_;
        perPart_ = subdivisions_ / grid_->resolution();
        const double circumradius = 0.5 * std::hypot(footprint.length, footprint.width);
        slack_ = partSide_ * std::sqrt(0.5) + circumradius * (M_PI / kSectors + kHeadingMargin) + kRoundingMargin;
        refinedSlack_ = partSide_ / kRefinedParts * std::sqrt(0.5) +
                        circumradius * (M_PI / (kSectors * kRefinedSectors) + kHeadingMargin) + kRoundingMargin;
        refinedKeys_ = std::vector<std::atomic<std::uint64_t>>(std::size_t{1} << kRefinedSlotBits);
        refinedWords_ = std::vector<std::atomic<std::uint64_t>>(refinedKeys_.size() * kRefinedWords);
    }

    FootprintVerdictTable::Verdict FootprintVerdictTable::verdict(double x, double y, double theta) const
    {
        if (subdivisions_ == 0 || !(std::abs(theta) <= kMaxHeading))
            return Verdict::Exact;
        // In the refined sets' quarters of a part and sixteenths of a sector: scaling by powers of two is exact, so
        // the coarse set of a pose is the floor of these divided by 4 and by 16.
        const Point2 p = grid_->toMapFrame({x, y});
        const double perQuarter = kRefinedParts * perPart_;
        const double u = (p.x - grid_->origin().x) * perQuarter, v = (p.y - grid_->origin().y) * perQuarter;
        if (!(u >= 0.0 && v >= 0.0 && u < grid_->width() * double(kRefinedParts * subdivisions_) &&
              v < grid_->height() * double(kRefinedParts * subdivisions_)))
            return Verdict::Exact;
        const int a4 = static_cast<int>(u), b4 = static_cast<int>(v);
        const int a = a4 >> 2, b = b4 >> 2;
        const int i = a >> subdivisionShift_, j = b >> subdivisionShift_;
        const std::size_t block = blocks_[static_cast<std::size_t>(j) * grid_->width() + i];
        // Sectors are powers of two: the low bits of the turn's floor are its sector, for negative turns too.
        const int sixteenth = floorToInt(theta * (kRefinedSectors * kSectors / (2.0 * M_PI)));
        const int sector = (sixteenth >> 4) & (kSectors - 1);
        const int part = ((b - (j << subdivisionShift_)) << subdivisionShift_) + (a - (i << subdivisionShift_));
        const std::size_t set = ((block << (2 * subdivisionShift_)) + part) * kSectors + sector;
        const int shift = 2 * static_cast<int>(set % kSectorsPerWord);
        std::atomic<std::uint64_t> &word = words_[set / kSectorsPerWord];
        auto known = static_cast<Verdict>((word.load(std::memory_order_relaxed) >> shift) & 3u);
        if (known == Verdict{})
        {
            known = decide({a + 0.5, b + 0.5}, partSide_, sector + 0.5, kSectors, slack_);
            word.fetch_or(static_cast<std::uint64_t>(known) << shift, std::memory_order_relaxed);
        }
        if (known != Verdict::Exact)
            return known;
        return refinedVerdict(set, a4, b4, (sector << 4) + (sixteenth & 15));
    }

    FootprintVerdictTable::Verdict FootprintVerdictTable::refinedVerdict(std::size_t set, int a4, int b4,
                                                                         int sixteenth) const
    {
        // Open addressing, linear probing: a slot is claimed once (from 0 to the set's key) and kept.
        const std::uint64_t key = set + 1;
        std::size_t slot = (key * 0x9E3779B97F4A7C15ULL) >> (64 - kRefinedSlotBits);
        for (int probe = 0; probe < kMaxProbes; ++probe, slot = (slot + 1) & ((std::size_t{1} << kRefinedSlotBits) - 1))
        {
            std::uint64_t held = refinedKeys_[slot].load(std::memory_order_relaxed);
            if (held == 0 && refinedKeys_[slot].compare_exchange_strong(held, key, std::memory_order_relaxed))
                held = key;
            if (held != key)
                continue;
            const int child = ((b4 & 3) * kRefinedParts + (a4 & 3)) * kRefinedSectors + (sixteenth & 15);
            const int shift = 2 * (child % kSectorsPerWord);
            std::atomic<std::uint64_t> &word = refinedWords_[slot * kRefinedWords + child / kSectorsPerWord];
            auto known = static_cast<Verdict>((word.load(std::memory_order_relaxed) >> shift) & 3u);
            if (known == Verdict{})
            {
                known = decide({(a4 + 0.5) / kRefinedParts, (b4 + 0.5) / kRefinedParts}, partSide_, sixteenth + 0.5,
                               kSectors * kRefinedSectors, refinedSlack_);
                word.fetch_or(static_cast<std::uint64_t>(known) << shift, std::memory_order_relaxed);
            }
            return known;
        }
        return Verdict::Exact;
    }

    FootprintVerdictTable::Verdict FootprintVerdictTable::decide(const Point2 &part, double side, double turn,
                                                                 int sectors, double slack) const
    {
        const Point2 centre =
            grid_->toWorld({grid_->origin().x + part.x * side, grid_->origin().y + part.y * side});
        const double heading = turn * (2.0 * M_PI / sectors);
        const OrientedBox grown{centre, footprint_.length + 2.0 * slack, footprint_.width + 2.0 * slack, heading};
        if (!grid_->touchesBlocked(grown))
            return Verdict::Free;
        const OrientedBox shrunk{centre, footprint_.length - 2.0 * slack, footprint_.width - 2.0 * slack, heading};
        if (shrunk.sizeX > 0.0 && shrunk.sizeY > 0.0 && grid_->touchesBlocked(shrunk))
            return Verdict::Blocked;
        return Verdict::Exact;
    }
}  // namespace ompl_dirt
