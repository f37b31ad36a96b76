#pragma once

#include <limits>
#include <string>

namespace ompl_dirt
{
    /// What happened to the candidate edges of one kind (informed or random maneuvers).
    struct EdgeOutcomes
    {
        unsigned long long branchAndBound = 0;  ///< rejected: g + c + h' exceeded the best cost
        unsigned long long pruned = 0;          ///< rejected: a dominating region swallows the new one
        unsigned long long collision = 0;       ///< rejected: a propagation step was invalid
        unsigned long long accepted = 0;        ///< added to the tree

        unsigned long long tried() const
        {
            return branchAndBound + pruned + collision + accepted;
        }
    };

    /// Per-run statistics of DIRT, cumulative since the last clear(). Times are seconds of solve() calls.
    struct DirtStatistics
    {
        static constexpr double kNone = std::numeric_limits<double>::infinity();

        unsigned long long iterations = 0;
        unsigned long long firstSolutionIteration = 0;  ///< 0 while no solution
        double firstSolutionTime = kNone;
        double firstSolutionCost = kNone;               ///< duration (s)
        unsigned long long bestSolutionIteration = 0;
        double bestSolutionTime = kNone;
        double bestSolutionCost = kNone;                ///< duration (s)
        unsigned long long solutionsFound = 0;          ///< how many times the best solution improved
        double planningTime = 0;                        ///< total time inside solve()

        unsigned long long activeNodes = 0;    ///< in the tree and selectable
        unsigned long long inactiveNodes = 0;  ///< in the tree, dominated, kept for their subtrees
        unsigned long long freedNodes = 0;     ///< removed from the tree (pruned leaves, branch and bound)
        unsigned long long maneuverSets = 0;   ///< maneuver sets asked of the sampler

        EdgeOutcomes informedEdges;  ///< candidates from informed maneuver sets
        EdgeOutcomes randomEdges;    ///< candidates from random maneuvers (random sets and the random tail)

        bool solved() const
        {
            return firstSolutionIteration > 0;
        }
        /// A multi-line human-readable summary.
        std::string summary() const;
    };
}  // namespace ompl_dirt
