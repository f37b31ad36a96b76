#pragma once

#include "ompl_dirt/planner/RunProperties.h"

#include <limits>
#include <map>
#include <sstream>
#include <string>

namespace ompl_dirt
{
    /// `value` printed with 17 significant digits as the PlannerData property `property`, which OMPL's Benchmark
    /// turns into a run column.
    template <typename T>
    void setProperty(std::map<std::string, std::string> &properties, const RunProperty &property, const T &value)
    {
        std::ostringstream text;
        text.precision(17);
        text << value;
        properties[property.logName()] = text.str();
    }

    /// What every planner of this project reports about its solutions, cumulative since the last clear().
    /// Times are seconds inside solve(); costs are solution durations (s).
    struct SolutionStatistics
    {
        static constexpr double kNone = std::numeric_limits<double>::infinity();

        unsigned long long iterations = 0;              ///< planner loop iterations
        unsigned long long firstSolutionIteration = 0;  ///< 0 while no exact solution
        double firstSolutionTime = kNone;
        double firstSolutionCost = kNone;               ///< duration (s)
        unsigned long long bestSolutionIteration = 0;   ///< when the current best solution was found
        double bestSolutionTime = kNone;
        double bestSolutionCost = kNone;                ///< duration (s)
        unsigned long long solutionsFound = 0;          ///< how many times the best solution improved
        double planningTime = 0;                        ///< total time inside solve()

        bool solved() const
        {
            return firstSolutionIteration > 0;
        }

        /// A new best solution of duration `cost`, found in iteration `iteration` (from 1) at `time` s.
        void recordSolution(unsigned long long iteration, double time, double cost)
        {
            if (!solved())
            {
                firstSolutionIteration = iteration;
                firstSolutionTime = time;
                firstSolutionCost = cost;
            }
            ++solutionsFound;
            bestSolutionIteration = iteration;
            bestSolutionTime = time;
            bestSolutionCost = cost;
        }

        /// Writes the fields as PlannerData properties (RunProperties.h): properties::kIterations,
        /// kFirstSolutionIterations, kFirstSolutionTime, ... kSolutionImprovements.
        void writeProperties(std::map<std::string, std::string> &properties) const
        {
            namespace P = ompl_dirt::properties;
            setProperty(properties, P::kIterations, iterations);
            setProperty(properties, P::kFirstSolutionIterations, firstSolutionIteration);
            setProperty(properties, P::kFirstSolutionTime, firstSolutionTime);
            setProperty(properties, P::kFirstSolutionCost, firstSolutionCost);
            setProperty(properties, P::kBestSolutionIterations, bestSolutionIteration);
            setProperty(properties, P::kBestSolutionTime, bestSolutionTime);
            setProperty(properties, P::kBestSolutionCost, bestSolutionCost);
            setProperty(properties, P::kSolutionImprovements, solutionsFound);
        }
    };
}  // namespace ompl_dirt
