#pragma once

#include <limits>
#include <map>
#include <sstream>
#include <string>

namespace ompl_dirt
{
    /// `value` printed with 17 significant digits as the PlannerData property `name` ("words TYPE"), which
    /// OMPL's Benchmark turns into a run column.
    template <typename T>
    void setProperty(std::map<std::string, std::string> &properties, const std::string &name, const T &value)
    {
        std::ostringstream text;
        text.precision(17);
        text << value;
        properties[name] = text.str();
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

        /// Writes the fields as PlannerData properties: "iterations INTEGER", "first solution iterations
        /// INTEGER", "first solution time REAL", ... "solution improvements INTEGER".
        void writeProperties(std::map<std::string, std::string> &properties) const
        {
            setProperty(properties, "iterations INTEGER", iterations);
            setProperty(properties, "first solution iterations INTEGER", firstSolutionIteration);
            setProperty(properties, "first solution time REAL", firstSolutionTime);
            setProperty(properties, "first solution cost REAL", firstSolutionCost);
            setProperty(properties, "best solution iterations INTEGER", bestSolutionIteration);
            setProperty(properties, "best solution time REAL", bestSolutionTime);
            setProperty(properties, "best solution cost REAL", bestSolutionCost);
            setProperty(properties, "solution improvements INTEGER", solutionsFound);
        }
    };
}  // namespace ompl_dirt
