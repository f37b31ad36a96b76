#pragma once

// Whether a world has a way through for the treaded vehicle: a search on a grid inflated by the footprint. A cell is
// free when its centre is at least the footprint's circumscribed radius plus half a cell diagonal from every box and
// from the bounds (exactly that far counts as free); the vehicle can then turn in place on a free cell centre and
// drive straight to a free neighbour (of 8) without touching a box, so a chain of free cells from the start to the
// goal disc is a collision-free way.
//
// What it assumes: the vehicle can turn in place (the treaded vehicle can when its instantaneous centre of rotation
// has no longitudinal offset, icrLongitudinal = 0, as in the spec) and can stop at each cell centre (it starts at
// rest, or slowly enough to stop before leaving its cell). The check is conservative: a world it calls blocked may
// still have a way through that needs less room.

#include <cstddef>
#include <string>

#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    struct PassageCheck
    {
        bool passable = false;         ///< a chain of free cells joins the start to a cell in the goal disc
        double resolution = 0;         ///< the grid's cell side (m)
        double margin = 0;             ///< required distance of a free cell centre from every box and the bounds (m)
        std::size_t freeCells = 0;     ///< free cells of the grid
        std::size_t reachedCells = 0;  ///< free cells reachable from the start
        double wayLength = 0;          ///< length of the shortest chain found (m); 0 when not passable

        /// "passable: a way of 31.4 m on a 0.1 m grid inflated by 0.61 m (12034 of 98212 free cells reached)".
        std::string describe() const;
    };

    /// Searches `world` (Dijkstra over 8 neighbours, which also gives the shortest chain's length) for a way of
    /// free cells from the cell of the start position to any cell whose centre lies in the goal disc. A cell is free
    /// when its centre is at least the margin from every box, every blocked cell of the world's occupancy grid and
    /// the bounds. Throws std::invalid_argument for resolution <= 0, bounds without width or height, a grid of more
    /// than 16 million cells, or a world without start or goal.
    PassageCheck checkPassage(const World &world, const Footprint &footprint = {}, double resolution = 0.1);
}  // namespace ompl_dirt
