#include "experiment/RunRecorder.h"

#include "common/CommandLineSupport.h"
#include "experiment/BenchmarkPlanners.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/planner/ProcessMemory.h"
#include "experiment/ExperimentProperties.h"
#include "ompl_dirt/problem/Seeding.h"

#include <ompl/control/PathControl.h>

#include <malloc.h>

#include <cmath>
#include <limits>
#include <string>

namespace ompl_dirt::benchmark
{
    using cli::formatNumber;
    namespace ob = ompl::base;
    namespace oc = ompl::control;
    namespace ot = ompl::tools;
    namespace P = properties;

    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
    }

    void RunRecorder::attach(ot::Benchmark &benchmark, std::uint32_t firstRun,
                             const std::set<const ob::Planner *> &stopsAtFirstSolution,
                             const std::function<void()> &beforeEachRun)
    {
        stopsAtFirstSolution_ = stopsAtFirstSolution;
        nextRun_ = firstRun;
        benchmark.setPreRunEvent([this, beforeEachRun](const ob::PlannerPtr &) {
            if (beforeEachRun)
                beforeEachRun();
            runSeed_ = baseSeed_ * 1000U + nextRun_++;
            reseedOmpl(runSeed_);
            propagations_.reset();
            // DIRT's "peak resident memory" is the process's peak at the end of its solve: from here on, the run's
            // own (the heap trimmed first, so that what earlier runs freed does not count).
            malloc_trim(0);
            resetPeakResidentMemory();
        });
        benchmark.setPostRunEvent(
            [this](const ob::PlannerPtr &planner, ot::Benchmark::RunProperties &run) { record(*planner, run); });
    }

    void RunRecorder::record(const ob::Planner &planner, ot::Benchmark::RunProperties &run)
    {
        const ob::ProblemDefinitionPtr &pdef = problem_.setup().getProblemDefinition();
        double duration = kInfinity;
        if (pdef->hasExactSolution())
            duration = pdef->getSolutionPath()->as<oc::PathControl>()->length();
        run[P::kSolutionDuration.logName()] = formatNumber(duration, 17);
        run[P::kRunSeed.logName()] = std::to_string(runSeed_);
        const auto *counter = dynamic_cast<const BudgetedPlanner *>(&planner);
        run[P::kPropagations.logName()] =
            std::to_string(counter != nullptr ? counter->propagationsAtReturn() : propagations_.count());

        if (const auto *dirt = dynamic_cast<const DIRT *>(counter != nullptr ? &counter->planner() : &planner))
            run[P::kPlanningTime.logName()] = formatNumber(dirt->statistics().planningTime, 17);
        if (counter != nullptr && run.count(P::kIterations.logName()) == 0)
            run[P::kIterations.logName()] = std::to_string(counter->loopIterations());
        if (counter != nullptr && stopsAtFirstSolution_.count(&planner) != 0)
        {
            // Its first solution ends the run, so the run's time and the loop count are the first solution's.
            const bool solved = std::isfinite(duration);
            const std::string iterations = solved ? std::to_string(counter->loopIterations()) : "0";
            const std::string time = solved ? run[P::kTime.logName()] : "inf";
            const std::string cost = formatNumber(duration, 17);
            run[P::kFirstSolutionIterations.logName()] = iterations;
            run[P::kFirstSolutionTime.logName()] = time;
            run[P::kFirstSolutionCost.logName()] = cost;
            run[P::kBestSolutionIterations.logName()] = iterations;
            run[P::kBestSolutionTime.logName()] = time;
            run[P::kBestSolutionCost.logName()] = cost;
        }
    }
}  // namespace ompl_dirt::benchmark
