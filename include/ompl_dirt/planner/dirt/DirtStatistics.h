#pragma once

#include "ompl_dirt/planner/SolutionStatistics.h"

#include <map>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// What happened to the candidate edges of one kind (informed or random maneuvers).
    struct EdgeOutcomes
    {
        unsigned long long branchAndBound = 0;  ///< rejected: g + c + h' exceeded the best cost
        unsigned long long pruned = 0;          ///< rejected: a dominating region swallows the new one
        unsigned long long collision = 0;       ///< rejected: a step was invalid, or the end state out of bounds
        unsigned long long accepted = 0;        ///< added to the tree

        unsigned long long tried() const
        {
            return branchAndBound + pruned + collision + accepted;
        }
        EdgeOutcomes &operator+=(const EdgeOutcomes &other)
        {
            branchAndBound += other.branchAndBound;
            pruned += other.pruned;
            collision += other.collision;
            accepted += other.accepted;
            return *this;
        }
    };

    /// Per-run statistics of DIRT, cumulative since the last clear(): the solution statistics every planner of
    /// this project reports, plus the tree and the fate of the candidate edges.
    struct DirtStatistics : SolutionStatistics
    {
        unsigned long long activeNodes = 0;    ///< in the tree and selectable
        unsigned long long inactiveNodes = 0;  ///< in the tree, dominated, kept for their subtrees
        unsigned long long freedNodes = 0;     ///< removed from the tree (pruned leaves, branch and bound)
        unsigned long long maneuverSets = 0;   ///< maneuver sets asked of the sampler
        unsigned long long informedRejections = 0;  ///< selection targets drawn outside the informed set, redrawn
        unsigned long long refinementMoves = 0;         ///< iterations that refined the best path
        unsigned long long refinementImprovements = 0;  ///< of those, the ones that found a cheaper path
        unsigned long long refinementEdges = 0;         ///< edges those spliced into the tree (one node each)
        unsigned long long boundCutCandidates = 0;      ///< candidates over the bound cut to a prefix within it
        /// The process's peak resident memory (MiB, peakResidentMemoryMiB()) at the end of each solve(), the
        /// largest; 0 where the system does not report it.
        double peakResidentMemory = 0.0;

        EdgeOutcomes informedEdges;  ///< candidates from informed maneuver sets
        EdgeOutcomes randomEdges;    ///< candidates from random maneuvers (random sets and the random tail)

        /// Adds the counts of another tree (iterations, nodes, maneuver sets, redrawn targets, refinement, edges);
        /// the solution record and the peak memory stay this one's.
        void addTreeCounts(const DirtStatistics &other);
        /// Every field of dirtStatisticsSchema() as "<words>: <value>", one line each, in the schema's order (reals
        /// with 6 significant digits).
        std::string summary() const;
        /// Every field of dirtStatisticsSchema() as a PlannerData property (its logName(), the value with 17
        /// significant digits): what DIRT::getPlannerData() publishes.
        void writeProperties(std::map<std::string, std::string> &properties) const;
    };

    /// One statistic of DIRT under its one name: the PlannerData property and benchmark log entry
    /// (property.logName()), the database column and the key of Python's stats dictionary (property.column()), and
    /// the words summary() prints (property.words()).
    struct DirtStatisticsField
    {
        RunProperty property;
        /// The value, an integer for Type::Integer properties, with 17 significant digits.
        std::string (*text)(const DirtStatistics &);
    };

    /// DIRT's statistics, in the order summary() prints them: the solution statistics, the planning time, the tree,
    /// the maneuver sets and redrawn targets, refinement, the peak memory, and the candidate edges of each kind.
    const std::vector<DirtStatisticsField> &dirtStatisticsSchema();
}  // namespace ompl_dirt
