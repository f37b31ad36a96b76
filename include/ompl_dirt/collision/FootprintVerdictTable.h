#pragma once

#include "ompl_dirt/world/OccupancyGrid.h"
#include "ompl_dirt/world/World.h"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace ompl_dirt
{
    /**
       The grid's verdict on the vehicle's body for every pose of a small set: the centre within one part of a map
       cell (the cell cut into subdivisions() x subdivisions() equal squares, in the map's frame) and the heading
       within one of sectors() equal sectors of the turn. Free: no body of the set touches a blocked cell; Blocked:
       every one does; Exact: the set holds both, and the pose needs the exact test.

       The caller decides whole cells where it can (every pose centred in them Free, or every one Blocked: from a
       distance transform) and leaves the others, the cells near walls, to the table. There a set's verdict comes
       from the exact rectangle test (OccupancyGrid::touchesBlocked()) on two rectangles at the set's middle pose:
       the body grown by a slack on every side holds every body of the set, and the body shrunk by it lies in every
       one, where the slack is the farthest a body point moves from the middle pose (half the part's diagonal, plus
       the circumscribed radius times half the sector) and 1e-6 m more for rounding. So Free and Blocked never
       disagree with the exact test of a pose of the set. A set left Exact is cut once more, in 4 x 4 parts and 16
       sectors, with the same tests.

       A verdict is decided the first time a pose of its set is asked about (two exact tests, about 0.5 us) and kept:
       the table decided at once would take seconds for a map's millions of sets, and a search visits few of them.
       Memory: 4 bytes a cell (the cells' blocks), 64 bytes a cell near walls at the finest layout, and 4.5 MiB of
       refined sets; when the cells near walls would take more than kMaxBytes, a coarser layout (16 bytes a cell),
       and beyond that no table (every pose Exact).

       Thread-safe: verdicts are kept in relaxed atomic words, and two threads that decide the same verdict at once
       decide it alike. Neither copied nor moved (it holds atomics).
    */
    class FootprintVerdictTable
    {
    public:
        enum class Verdict : std::uint8_t
        {
            Free = 1,
            Blocked = 2,
            Exact = 3
        };

        /// The most bytes the verdicts of the cells near walls may take (32 MiB: the depot's take 1.1 MiB).
        static constexpr std::size_t kMaxBytes = std::size_t{32} << 20;

        /// @param grid the map (kept alive by the table)
        /// @param footprint the body, centred on the pose, its length along the heading (m)
        /// @param cellVerdict cellVerdict(i, j): Free or Blocked when that holds for every pose centred in cell
        ///        (i, j), else Exact (the table then decides its sets)
        FootprintVerdictTable(std::shared_ptr<const OccupancyGrid> grid, const Footprint &footprint,
                              const std::function<Verdict(int, int)> &cellVerdict);
        FootprintVerdictTable(const FootprintVerdictTable &) = delete;
        FootprintVerdictTable &operator=(const FootprintVerdictTable &) = delete;

        /// The verdict on the body at the world pose (x, y, theta) (m, m, rad). Exact off the grid, for a heading
        /// beyond +-1000 rad and without a table.
        Verdict verdict(double x, double y, double theta) const;

        /// The table's layout: parts per cell side (0: no table), heading sectors, and the cells it decides by set.
        int subdivisions() const
        {
            return subdivisions_;
        }
        int sectors() const
        {
            return kSectors;
        }
        std::size_t coveredCells() const
        {
            return coveredCells_;
        }
        /// The bytes the coarse verdicts take (their words), beside the cells' blocks and the refined sets.
        std::size_t verdictBytes() const
        {
            return words_.size() * sizeof(std::uint64_t);
        }

    private:
        static constexpr int kSectors = 64;
        static constexpr int kSectorsPerWord = 32;
        /// The blocks of the cells decided whole (every set Free, or Blocked), then one per covered cell.
        static constexpr std::uint32_t kFreeBlock = 0, kBlockedBlock = 1, kFirstCellBlock = 2;
        /// A coarse set left Exact is cut in 4 x 4 parts and 16 sectors, whose 256 verdicts take kRefinedWords words
        /// of one of 2^kRefinedSlotBits slots (4.5 MiB), found in at most kMaxProbes; past that its poses stay
        /// Exact.
        static constexpr int kRefinedParts = 4;
        static constexpr int kRefinedSectors = 16;
        static constexpr int kRefinedWords = kRefinedParts * kRefinedParts * kRefinedSectors / kSectorsPerWord;
        static constexpr int kRefinedSlotBits = 16;
        static constexpr int kMaxProbes = 16;

        /// The verdict of the set whose centres lie in the square of side `side` (m) whose middle is `part` sides
        /// from the map's origin in its frame, and whose headings lie within pi / sectors of turn 2 pi / sectors;
        /// every body point of the set lies within `slack` (m) of the middle pose's.
        Verdict decide(const Point2 &part, double side, double turn, int sectors, double slack) const;
        /// The verdict of the refined set of coarse set `set`: the quarters (a4, b4) of the map's parts, and the
        /// sixteenth `sixteenth` of a sector from heading 0.
        Verdict refinedVerdict(std::size_t set, int a4, int b4, int sixteenth) const;

        std::shared_ptr<const OccupancyGrid> grid_;
        Footprint footprint_;
        int subdivisions_ = 0, subdivisionShift_ = 0;
        double perPart_ = 0.0, partSide_ = 0.0, slack_ = 0.0, refinedSlack_ = 0.0;
        std::size_t coveredCells_ = 0;
        /// Per cell (row-major like the cells), its block of verdict words.
        std::vector<std::uint32_t> blocks_;
        /// Per block, per part, kSectors two-bit verdicts (0: not decided yet).
        mutable std::vector<std::atomic<std::uint64_t>> words_;
        /// The refined sets' slots: the coarse set's number + 1 (0: free slot), and its 256 two-bit verdicts.
        mutable std::vector<std::atomic<std::uint64_t>> refinedKeys_, refinedWords_;
    };
}  // namespace ompl_dirt
