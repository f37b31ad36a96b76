#include "ompl_dirt/planner/dirt/DirtStatistics.h"

#include <sstream>

namespace ompl_dirt
{
    namespace
    {
        namespace P = properties;

        template <typename T>
        std::string textOf(const T &value)
        {
            std::ostringstream text;
            text.precision(17);
            text << value;
            return text.str();
        }
    }  // namespace

    const std::vector<DirtStatisticsField> &dirtStatisticsSchema()
    {
        static const std::vector<DirtStatisticsField> schema = {
            {P::kIterations, [](const DirtStatistics &s) { return textOf(s.iterations); }},
            {P::kFirstSolutionIterations, [](const DirtStatistics &s) { return textOf(s.firstSolutionIteration); }},
            {P::kFirstSolutionTime, [](const DirtStatistics &s) { return textOf(s.firstSolutionTime); }},
            {P::kFirstSolutionCost, [](const DirtStatistics &s) { return textOf(s.firstSolutionCost); }},
            {P::kBestSolutionIterations, [](const DirtStatistics &s) { return textOf(s.bestSolutionIteration); }},
            {P::kBestSolutionTime, [](const DirtStatistics &s) { return textOf(s.bestSolutionTime); }},
            {P::kBestSolutionCost, [](const DirtStatistics &s) { return textOf(s.bestSolutionCost); }},
            {P::kSolutionImprovements, [](const DirtStatistics &s) { return textOf(s.solutionsFound); }},
            {P::kPlanningTime, [](const DirtStatistics &s) { return textOf(s.planningTime); }},
            {P::kActiveNodes, [](const DirtStatistics &s) { return textOf(s.activeNodes); }},
            {P::kInactiveNodes, [](const DirtStatistics &s) { return textOf(s.inactiveNodes); }},
            {P::kFreedNodes, [](const DirtStatistics &s) { return textOf(s.freedNodes); }},
            {P::kManeuverSets, [](const DirtStatistics &s) { return textOf(s.maneuverSets); }},
            {P::kInformedRejections, [](const DirtStatistics &s) { return textOf(s.informedRejections); }},
            {P::kRefinementMoves, [](const DirtStatistics &s) { return textOf(s.refinementMoves); }},
            {P::kRefinementImprovements, [](const DirtStatistics &s) { return textOf(s.refinementImprovements); }},
            {P::kRefinementEdges, [](const DirtStatistics &s) { return textOf(s.refinementEdges); }},
            {P::kBoundCutCandidates, [](const DirtStatistics &s) { return textOf(s.boundCutCandidates); }},
            {P::kPeakResidentMemory, [](const DirtStatistics &s) { return textOf(s.peakResidentMemory); }},
            {P::kInformedEdges.accepted, [](const DirtStatistics &s) { return textOf(s.informedEdges.accepted); }},
            {P::kInformedEdges.collision, [](const DirtStatistics &s) { return textOf(s.informedEdges.collision); }},
            {P::kInformedEdges.pruned, [](const DirtStatistics &s) { return textOf(s.informedEdges.pruned); }},
            {P::kInformedEdges.branchAndBound,
             [](const DirtStatistics &s) { return textOf(s.informedEdges.branchAndBound); }},
            {P::kRandomEdges.accepted, [](const DirtStatistics &s) { return textOf(s.randomEdges.accepted); }},
            {P::kRandomEdges.collision, [](const DirtStatistics &s) { return textOf(s.randomEdges.collision); }},
            {P::kRandomEdges.pruned, [](const DirtStatistics &s) { return textOf(s.randomEdges.pruned); }},
            {P::kRandomEdges.branchAndBound,
             [](const DirtStatistics &s) { return textOf(s.randomEdges.branchAndBound); }},
        };
        return schema;
    }

    std::string DirtStatistics::summary() const
    {
        std::ostringstream text;
        for (const DirtStatisticsField &field : dirtStatisticsSchema())
        {
            text << field.property.words() << ": ";
            if (field.property.type() == PropertyType::Real)
                text << std::stod(field.text(*this));  // 6 significant digits: for reading, not for logs
            else
                text << field.text(*this);
            text << "\n";
        }
        return text.str();
    }

    void DirtStatistics::writeProperties(std::map<std::string, std::string> &properties) const
    {
        for (const DirtStatisticsField &field : dirtStatisticsSchema())
            properties[field.property.logName()] = field.text(*this);
    }

    void DirtStatistics::addTreeCounts(const DirtStatistics &other)
    {
        iterations += other.iterations;
        activeNodes += other.activeNodes;
        inactiveNodes += other.inactiveNodes;
        freedNodes += other.freedNodes;
        maneuverSets += other.maneuverSets;
        informedRejections += other.informedRejections;
        refinementMoves += other.refinementMoves;
        refinementImprovements += other.refinementImprovements;
        refinementEdges += other.refinementEdges;
        boundCutCandidates += other.boundCutCandidates;
        informedEdges += other.informedEdges;
        randomEdges += other.randomEdges;
    }
}  // namespace ompl_dirt
