#pragma once

// One experiment of ompl_dirt_benchmark, run so that a killed benchmark loses at most the run in progress.
// ompl::tools::Benchmark writes its log only at the end, so each planner's runs are a Benchmark of their own and the
// runs are gathered into one CompleteExperiment as they finish (in the next run's pre-run event): after every
// finished run it is written as the valid log "<log>.partial" (temporary file and rename), at the end as "<log>",
// and the partial log is removed. With resume,
// a finished "<log>" is read instead of run, and a "<log>.partial" continued from its first missing run. A log
// written by another command (other runs, budgets, planners, parameters, ...) is refused, not mixed in.

#include "experiment/BenchmarkLog.h"
#include "experiment/BenchmarkPlanners.h"
#include "experiment/RunRecorder.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <ompl/tools/benchmark/Benchmark.h>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    /// What one experiment is, and so what a log must record to be resumed.
    struct ExperimentPlan
    {
        std::string name;                               ///< the experiment's (the world's) name
        std::string log;                                ///< the final log
        std::map<std::string, std::string> properties;  ///< experiment properties by log name, "base seed INTEGER"
        std::string setupNotes;                         ///< appended to the setup the log records
        ompl::tools::Benchmark::Request request;        ///< time and memory per run, runs per planner, progress
        unsigned int firstRun = 0;                      ///< the index of the first run (a shard's), for its seed
        bool resume = false;                            ///< continue the log or partial log found
        /// Experiment properties known once every run has finished (a DIRT experiment's mean planning time, which
        /// the experiment after it records too): `close` sets them just before the final log is written, and a
        /// log to resume is not compared on them.
        std::vector<std::string> closingProperties;
        std::function<void(Experiment &)> close;
    };

    struct ExperimentOutcome
    {
        Experiment data;                  ///< every finished run, also those read from a log
        bool interrupted = false;         ///< `stop` ended it; the partial log holds the runs finished
        std::string interruptedPlanner;   ///< the planner whose run was abandoned
        unsigned int interruptedRun = 0;  ///< and that run's index
    };

    /// Called for every run an experiment finishes (not for those it reads from a log): the planner's name (without
    /// OMPL's "control_"), the run's index and what the Benchmark recorded of it.
    using RunFinished = std::function<void(const std::string &planner, unsigned int run,
                                           const ompl::tools::Benchmark::RunProperties &properties)>;

    /// "<log>.partial": where the finished runs of an experiment wait for the rest.
    std::string partialLogPath(const std::string &log);

    /// The planners of a PlannerSet, run in order `plan.request.runCount` times each on a problem.
    class ResumableExperiment
    {
    public:
        /// Sets the planners up, as ompl::tools::Benchmark does before its first run. With plan.resume, reads the
        /// experiment's log, else its partial log, if there is one: throws cli::UsageError when that is not a log of
        /// this experiment (other runs, budgets, planners, parameters, ...) or cannot be read.
        ResumableExperiment(TreadedVehicleProblem &problem, const PlannerSet &set, ExperimentPlan plan);

        /// The log read by the constructor, empty when none was, and its finished runs.
        const std::string &resumedFrom() const
        {
            return resumedFrom_;
        }
        unsigned long long resumedRuns() const;

        /// Runs the missing runs. Run k of a planner is seeded by `recorder` from k alone, so a resumed run is the
        /// run an uninterrupted experiment makes. `stop` (may be empty) is polled by the planners: when it returns
        /// true the run in progress is abandoned and the outcome says interrupted. `finished` (may be empty) hears of
        /// each run once it is in the partial log. Throws std::runtime_error when a log cannot be written.
        ExperimentOutcome run(RunRecorder &recorder, const std::function<bool()> &stop,
                              const RunFinished &finished = {});

    private:
        TreadedVehicleProblem &problem_;
        const PlannerSet &set_;
        ExperimentPlan plan_;
        std::vector<ompl::tools::Benchmark::PlannerExperiment> planners_;  ///< names, parameters; no runs
        Experiment data_;
        std::string resumedFrom_;
    };
}  // namespace ompl_dirt::benchmark
