#pragma once

// The properties that only ompl_dirt_benchmark records: of its runs (beside the planners' own, RunProperties.h) and
// of its experiments (Benchmark::addExperimentParameter()). OMPL 1.5.2's ompl_benchmark_statistics makes an
// experiment property a column of the table experiments by joining its words with nothing, '-' replaced by '_', the
// type dropped (''.join(nameAndType[:-1]).replace('-', '_')): "iteration budget INTEGER" -> iterationbudget.

#include "ompl_dirt/planner/RunProperties.h"

#include <string>

namespace ompl_dirt
{
    /// A property of an experiment (Benchmark::addExperimentParameter(words, type, value)): words and a type as a
    /// run property has them, but not one (its column is made otherwise). Plain literal data; copyable.
    class ExperimentProperty : private RunProperty
    {
    public:
        using RunProperty::RunProperty;
        /// "iteration budget INTEGER", as the log holds it.
        using RunProperty::logName;

        /// The name as addExperimentParameter() takes it: "iteration budget".
        std::string name() const
        {
            return std::string(words());
        }
        /// Its type as addExperimentParameter() takes it: "INTEGER".
        const char *typeName() const
        {
            return propertyTypeName(type());
        }
        /// The column of the table experiments: "iterationbudget".
        std::string column() const
        {
            std::string name;
            for (char c : words())
                if (c != ' ')
                    name += c == '-' ? '_' : c;
            return name;
        }
    };

    namespace properties
    {
        // ---- Per run (RunRecorder)
        inline constexpr RunProperty kSolutionDuration{"solution duration", Type::Real};  ///< s; inf unsolved
        inline constexpr RunProperty kRunSeed{"run seed", Type::Integer};
        inline constexpr RunProperty kPropagations{"propagations", Type::Integer};  ///< propagation steps

        // ---- Per experiment (experimentProperties())
        inline constexpr ExperimentProperty kBaseSeed{"base seed", Type::Integer};
        inline constexpr ExperimentProperty kWorldSource{"world source", Type::Text};
        inline constexpr ExperimentProperty kIntegrator{"integrator", Type::Text};
        inline constexpr ExperimentProperty kPropagationStep{"propagation step", Type::Real};  ///< s
        inline constexpr ExperimentProperty kMinSteps{"min steps", Type::Integer};
        inline constexpr ExperimentProperty kMaxSteps{"max steps", Type::Integer};
        inline constexpr ExperimentProperty kBuildType{"build type", Type::Text};
        inline constexpr ExperimentProperty kOmplVersion{"ompl version", Type::Text};
        inline constexpr ExperimentProperty kOmplDirtVersion{"ompl_dirt version", Type::Text};
        /// Only with a configuration file: the configuration file as given (its text is in the experiment's setup).
        inline constexpr ExperimentProperty kConfigurationFile{"configuration file", Type::Text};
        inline constexpr ExperimentProperty kPlannerParameters{"planner parameters", Type::Text};
        inline constexpr ExperimentProperty kIterationBudget{"iteration budget", Type::Integer};
        inline constexpr ExperimentProperty kTimeBudget{"time budget", Type::Real};           ///< s
        inline constexpr ExperimentProperty kWallTimeBudget{"wall time budget", Type::Real};  ///< s
        inline constexpr ExperimentProperty kTimeFactor{"time factor", Type::Real};
        inline constexpr ExperimentProperty kMeanDirtTime{"mean dirt time", Type::Real};  ///< s
        /// Only in a shard's logs (--shard K/N): "K/N", and the index of its first run.
        inline constexpr ExperimentProperty kShard{"shard", Type::Text};
        inline constexpr ExperimentProperty kShardFirstRun{"shard first run", Type::Integer};
    }  // namespace properties
}  // namespace ompl_dirt
