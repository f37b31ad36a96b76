#include "RunStatistics.h"

#include "common/CommandLineSupport.h"

#include <algorithm>
#include <cmath>

namespace ompl_dirt::report
{
    namespace
    {
        /// Mean of the values a solved run has; NaN if none has one.
        template <class Value>
        double meanOverSolved(const PlannerRuns &planner, Value value)
        {
            double sum = 0;
            std::size_t count = 0;
            for (const Run &run : planner.runs)
            {
                const double v = run.solved ? value(run) : kNaN;
                if (std::isfinite(v))
                {
                    sum += v;
                    ++count;
                }
            }
            return count == 0 ? kNaN : sum / static_cast<double>(count);
        }

        /// Median over all runs, a run without a solution counting +inf; NaN if some solved run lacks the value.
        template <class Value>
        double medianOverRuns(const PlannerRuns &planner, Value value)
        {
            std::vector<double> values;
            for (const Run &run : planner.runs)
                values.push_back(run.solved ? value(run) : kInfinity);
            return cli::median(values);
        }

        /// A per-run count over all run time: the total of `count` over the runs that have it and a time, divided by
        /// their total time, so that long runs weigh as much as their share of the time; NaN when no run has both.
        double ratePerSecond(const PlannerRuns &planner, double Run::*count)
        {
            double total = 0, seconds = 0;
            for (const Run &run : planner.runs)
                if (std::isfinite(run.*count) && std::isfinite(run.time))
                {
                    total += run.*count;
                    seconds += run.time;
                }
            return seconds > 0 ? total / seconds : kNaN;
        }

        /// What firstSolutionTime() and firstSolutionCost() read: the planner's own record `recorded`, else the time
        /// (`time`) or the cost of the first progress sample with a finite cost.
        double firstSolutionValue(const Run &run, double recorded, bool time)
        {
            if (!run.solved)
                return kInfinity;
            if (std::isfinite(recorded))
                return recorded;
            for (const auto &[t, cost] : run.progress)
                if (std::isfinite(cost))
                    return time ? t : cost;
            return kNaN;
        }
    }  // namespace

    double firstSolutionTime(const Run &run)
    {
        return firstSolutionValue(run, run.firstTime, true);
    }

    double firstSolutionCost(const Run &run)
    {
        return firstSolutionValue(run, run.firstCost, false);
    }

    Summary summarise(const PlannerRuns &planner)
    {
        Summary s;
        s.runs = planner.runs.size();
        for (const Run &run : planner.runs)
            s.solved += run.solved ? 1 : 0;
        const auto firstIterations = [](const Run &r) { return r.firstIterations > 0 ? r.firstIterations : kNaN; };
        const auto finalIterations = [](const Run &r) { return r.bestIterations > 0 ? r.bestIterations : kNaN; };
        const auto finalCost = [](const Run &r) { return r.duration; };
        s.firstIterations = meanOverSolved(planner, firstIterations);
        s.firstCost = meanOverSolved(planner, firstSolutionCost);
        s.finalIterations = meanOverSolved(planner, finalIterations);
        s.finalCost = meanOverSolved(planner, finalCost);
        s.medianFirstTime = medianOverRuns(planner, firstSolutionTime);
        s.medianFirstIterations = medianOverRuns(planner, firstIterations);
        s.medianFirstCost = medianOverRuns(planner, firstSolutionCost);
        s.medianFinalCost = medianOverRuns(planner, finalCost);
        s.iterationsPerSecond = ratePerSecond(planner, &Run::iterations);
        s.propagationsPerSecond = ratePerSecond(planner, &Run::propagations);
        return s;
    }

    std::optional<EdgeOutcomes> totalEdgeOutcomes(const PlannerRuns &planner, const EdgeKind &kind)
    {
        std::optional<EdgeOutcomes> total;
        for (const Run &run : planner.runs)
        {
            const std::optional<EdgeOutcomes> &outcomes = run.*kind.outcomes;
            if (!outcomes)
                continue;
            if (!total)
                total.emplace();
            *total += *outcomes;
        }
        return total;
    }

    std::vector<double> costOverTime(const Run &run, const std::vector<double> &times)
    {
        std::vector<std::pair<double, double>> events = run.progress;
        if (run.solved && std::isfinite(run.firstTime) && std::isfinite(run.firstCost))
            events.emplace_back(run.firstTime, run.firstCost);
        if (run.solved && std::isfinite(run.bestTime) && std::isfinite(run.bestCost))
            events.emplace_back(run.bestTime, run.bestCost);
        if (run.solved && std::isfinite(run.time) && std::isfinite(run.duration))
            events.emplace_back(run.time, run.duration);
        // Stable, so that of events at one time the end of the run, added last, wins.
        std::stable_sort(events.begin(), events.end(), [](const auto &a, const auto &b) { return a.first < b.first; });
        std::vector<double> values;
        std::size_t next = 0;
        double current = kInfinity;
        for (double t : times)
        {
            while (next < events.size() && events[next].first <= t)
                current = events[next++].second;
            values.push_back(current);
        }
        return values;
    }

    double longestRunTime(const Experiment &experiment)
    {
        double longest = 0;
        for (const PlannerRuns &planner : experiment.planners)
            for (const Run &run : planner.runs)
                if (std::isfinite(run.time))
                    longest = std::max(longest, run.time);
        return longest;
    }

}  // namespace ompl_dirt::report
