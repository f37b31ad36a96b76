#pragma once

// The names of every property this project's planners record for a run or a progress sample, and the database column
// each becomes: the one place they are spelled. Writers (DIRT, DurationSST, SSTWithProgress, SolutionStatistics) take
// the log name from here, the benchmark's report the column. The properties that only the benchmark records (of its
// runs and experiments) are the benchmark's own (benchmarks/experiment/ExperimentProperties.h).
//
// In an ompl::tools::Benchmark log a property is words plus a final type, "first solution iterations INTEGER".
// OMPL 1.5.2's ompl_benchmark_statistics (/usr/bin/ompl_benchmark_statistics, from ompl/ompl
// scripts/ompl_benchmark_statistics.py) makes it a column as follows:
// - a run or progress property: the words joined by '_', the type dropped ('_'.join(field[:-1])):
//   "first_solution_iterations" in the tables runs and progress;
// A name holds no '-', '(', ',' or ';' (OMPL's log format); words are separated by single blanks.

#include <string>
#include <string_view>

namespace ompl_dirt
{
    /// The SQL type that ends a property's name in a benchmark log and becomes its column's type.
    enum class PropertyType
    {
        Integer,
        Real,
        Boolean,
        Text
    };

    /// "INTEGER", "REAL", "BOOLEAN" or "TEXT".
    constexpr const char *propertyTypeName(PropertyType type)
    {
        switch (type)
        {
            case PropertyType::Integer:
                return "INTEGER";
            case PropertyType::Real:
                return "REAL";
            case PropertyType::Boolean:
                return "BOOLEAN";
            case PropertyType::Text:
                break;
        }
        return "TEXT";
    }

    /// A property of one run (a PlannerData property, an entry of Benchmark::RunProperties) or of one progress
    /// sample (Planner::addPlannerProgressProperty()). Plain literal data; copyable.
    class RunProperty
    {
    public:
        /// `words`: the name without its type, single blanks between words ("first solution iterations").
        constexpr RunProperty(std::string_view words, PropertyType type) : words_(words), type_(type) {}

        constexpr std::string_view words() const
        {
            return words_;
        }
        constexpr PropertyType type() const
        {
            return type_;
        }
        /// The name in the log and in OMPL's property maps: "first solution iterations INTEGER".
        std::string logName() const
        {
            return std::string(words_) + " " + propertyTypeName(type_);
        }
        /// The column of the tables runs or progress: "first_solution_iterations".
        std::string column() const
        {
            std::string name(words_);
            for (char &c : name)
                if (c == ' ')
                    c = '_';
            return name;
        }

    private:
        std::string_view words_;
        PropertyType type_;
    };

    /// The properties of the candidate edges of one kind (DirtStatistics::EdgeOutcomes).
    struct EdgeOutcomeProperties
    {
        std::string_view kind;  ///< "informed" or "random", as the report labels them
        RunProperty accepted, collision, pruned, branchAndBound;
    };

    namespace properties
    {
        using Type = PropertyType;

        // ---- Written by ompl::tools::Benchmark itself (read by the benchmark and the report): for every run, and
        // kTime also with every progress sample (the time since the start of the run)
        inline constexpr RunProperty kSolved{"solved", Type::Boolean};  ///< an exact solution at the end
        inline constexpr RunProperty kTime{"time", Type::Real};         ///< wall time of the run (s)

        // ---- SolutionStatistics (DIRT, DurationSST, SSTWithProgress); also a progress property of DIRT
        inline constexpr RunProperty kIterations{"iterations", Type::Integer};
        inline constexpr RunProperty kFirstSolutionIterations{"first solution iterations", Type::Integer};
        inline constexpr RunProperty kFirstSolutionTime{"first solution time", Type::Real};  ///< s
        inline constexpr RunProperty kFirstSolutionCost{"first solution cost", Type::Real};  ///< duration (s)
        inline constexpr RunProperty kBestSolutionIterations{"best solution iterations", Type::Integer};
        inline constexpr RunProperty kBestSolutionTime{"best solution time", Type::Real};  ///< s
        inline constexpr RunProperty kBestSolutionCost{"best solution cost", Type::Real};  ///< duration (s)
        inline constexpr RunProperty kSolutionImprovements{"solution improvements", Type::Integer};

        // ---- The tree (DIRT, DurationSST)
        inline constexpr RunProperty kActiveNodes{"active nodes", Type::Integer};
        inline constexpr RunProperty kInactiveNodes{"inactive nodes", Type::Integer};
        inline constexpr RunProperty kFreedNodes{"freed nodes", Type::Integer};

        // ---- DIRT (DirtStatistics)
        inline constexpr RunProperty kManeuverSets{"maneuver sets", Type::Integer};
        inline constexpr RunProperty kInformedRejections{"informed rejections", Type::Integer};
        inline constexpr RunProperty kRefinementMoves{"refinement moves", Type::Integer};
        inline constexpr RunProperty kRefinementImprovements{"refinement improvements", Type::Integer};
        inline constexpr RunProperty kRefinementEdges{"refinement edges", Type::Integer};
        inline constexpr RunProperty kBoundCutCandidates{"bound cut candidates", Type::Integer};
        /// MiB: the process's peak resident memory (VmHWM) at the end of the solve, the largest over the solve()
        /// calls of the tree; a caller that resets the peak before a run (resetPeakResidentMemory()) gets the run's.
        inline constexpr RunProperty kPeakResidentMemory{"peak resident memory", Type::Real};
        inline constexpr EdgeOutcomeProperties kInformedEdges{"informed",
                                                              {"informed edges accepted", Type::Integer},
                                                              {"informed edges collision", Type::Integer},
                                                              {"informed edges pruned", Type::Integer},
                                                              {"informed edges branch and bound", Type::Integer}};
        inline constexpr EdgeOutcomeProperties kRandomEdges{"random",
                                                            {"random edges accepted", Type::Integer},
                                                            {"random edges collision", Type::Integer},
                                                            {"random edges pruned", Type::Integer},
                                                            {"random edges branch and bound", Type::Integer}};

        // ---- DurationSST
        inline constexpr RunProperty kWitnesses{"witnesses", Type::Integer};
        inline constexpr RunProperty kBranchAndBoundRejected{"branch and bound rejected", Type::Integer};
        inline constexpr RunProperty kDominatedRejected{"dominated rejected", Type::Integer};
        inline constexpr RunProperty kCollisionRejected{"collision rejected", Type::Integer};

        // ---- Progress (DIRT, DurationSST, SSTWithProgress): the current best duration (s), "inf" before one
        inline constexpr RunProperty kBestCost{"best cost", Type::Real};

        /// DIRT's DirtStatistics::planningTime (s): the time inside solve()
        inline constexpr RunProperty kPlanningTime{"planning time", Type::Real};
    }                                                                                     // namespace properties
}  // namespace ompl_dirt
