#pragma once

// What ompl_dirt_report knows of a benchmark database: per experiment name (world) the runs of each planner.

#include "experiment/ExperimentProperties.h"
#include "ompl_dirt/planner/dirt/DirtStatistics.h"

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace ompl_dirt::report
{
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

    /// One benchmark run. Missing values are NaN, "no solution" is +inf.
    struct Run
    {
        bool solved = false;          ///< exact solution at the end of the run
        double time = kNaN;           ///< wall time of the run (s)
        double duration = kInfinity;  ///< solution duration (s)
        double iterations = kNaN;
        double propagations = kNaN;  ///< propagation steps integrated; NaN when the planner does not log them
        double firstIterations = kNaN, firstTime = kNaN, firstCost = kNaN;
        double bestIterations = kNaN, bestCost = kNaN, bestTime = kNaN;
        std::vector<std::pair<double, double>> progress;         ///< (time, best cost or inf), by time
        std::optional<EdgeOutcomes> informedEdges, randomEdges;  ///< none for planners other than DIRT
    };

    /// A kind of DIRT's candidate edges: its run properties and where a Run keeps it.
    struct EdgeKind
    {
        const EdgeOutcomeProperties *properties;
        std::optional<EdgeOutcomes> Run::*outcomes;
    };
    inline const EdgeKind kEdgeKinds[] = {{&properties::kInformedEdges, &Run::informedEdges},
                                          {&properties::kRandomEdges, &Run::randomEdges}};

    struct PlannerRuns
    {
        std::string name;  ///< without OMPL's "control_" prefix
        std::vector<Run> runs;
    };

    /// All runs of one experiment name (one world; ompl_dirt_benchmark logs DIRT's and the wall-time-budgeted
    /// planners' runs as two experiments of the same name).
    struct Experiment
    {
        std::string name;
        std::vector<PlannerRuns> planners;
        std::vector<std::map<std::string, std::string>> rows;  ///< the experiments table's rows of this name

        PlannerRuns &planner(const std::string &plannerName)
        {
            for (PlannerRuns &p : planners)
                if (p.name == plannerName)
                    return p;
            planners.push_back({plannerName, {}});
            return planners.back();
        }
        /// A column of the experiment rows: the first non-empty value.
        std::string value(const std::string &column) const
        {
            for (const auto &row : rows)
            {
                const auto it = row.find(column);
                if (it != row.end() && !it->second.empty())
                    return it->second;
            }
            return "";
        }
        std::string value(const ExperimentProperty &property) const
        {
            return value(property.column());
        }
    };
}  // namespace ompl_dirt::report
