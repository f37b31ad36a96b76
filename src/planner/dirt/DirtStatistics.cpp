#include "ompl_dirt/planner/dirt/DirtStatistics.h"

#include <sstream>
#include <utility>

namespace ompl_dirt
{
    std::string DirtStatistics::summary() const
    {
        std::ostringstream out;
        out << "iterations " << iterations << ", planning time " << planningTime << " s\n";
        if (solved())
            out << "first solution: iteration " << firstSolutionIteration << ", " << firstSolutionTime << " s, cost "
                << firstSolutionCost << " s\nbest solution: iteration " << bestSolutionIteration << ", "
                << bestSolutionTime << " s, cost " << bestSolutionCost << " s (" << solutionsFound
                << " improvements)\n";
        else
            out << "no solution\n";
        out << "nodes: " << activeNodes << " active, " << inactiveNodes << " inactive, " << freedNodes << " freed\n";
        for (const auto &[label, e] : {std::pair<const char *, EdgeOutcomes>{"informed", informedEdges},
                                       std::pair<const char *, EdgeOutcomes>{"random", randomEdges}})
            out << label << " edges: " << e.accepted << " accepted, " << e.collision << " collision, " << e.pruned
                << " pruned, " << e.branchAndBound << " branch-and-bound\n";
        if (refinementMoves > 0 || boundCutCandidates > 0)
            out << "refinement: " << refinementMoves << " moves, " << refinementImprovements << " improvements; "
                << boundCutCandidates << " candidates cut to the bound\n";
        return out.str();
    }
}  // namespace ompl_dirt
