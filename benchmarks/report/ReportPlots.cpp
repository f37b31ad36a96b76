#include "ReportPlots.h"

#include "RunStatistics.h"
#include "common/CommandLineSupport.h"
#include "ompl_dirt/io/SvgLinePlot.h"

#include <algorithm>
#include <cmath>

namespace ompl_dirt::report
{
    namespace
    {
        constexpr int kGridPoints = 200;  // time grid of the plots
    }                                     // namespace

    std::vector<double> timeGrid(const Experiment &experiment)
    {
        double earliest = kInfinity, latest = 0;
        for (const PlannerRuns &planner : experiment.planners)
            for (const Run &run : planner.runs)
            {
                if (std::isfinite(run.time))
                    latest = std::max(latest, run.time);
                const double first = firstSolutionTime(run);
                if (std::isfinite(first) && first > 0)
                    earliest = std::min(earliest, first);
                for (const auto &[t, cost] : run.progress)
                {
                    latest = std::max(latest, t);
                    if (t > 0)
                        earliest = std::min(earliest, t);
                }
            }
        if (!(latest > 0))
            latest = 1;
        double start = std::isfinite(earliest) ? std::pow(10.0, std::floor(std::log10(earliest))) : latest / 1000;
        start = std::min(std::max(start, latest * 1e-5), latest / 10);
        std::vector<double> grid;
        for (int i = 0; i < kGridPoints; ++i)
            grid.push_back(start * std::pow(latest / start, static_cast<double>(i) / (kGridPoints - 1)));
        return grid;
    }

    void plotBestCost(const Experiment &experiment, const std::vector<double> &grid, const std::string &path)
    {
        SvgLinePlot plot(experiment.name + ": best solution duration over time (median over runs)", "time (s)",
                         "solution duration (s)", true);
        // Quartiles over all runs, like the median, rather than over the solved ones: a band of the few early
        // solvers would look as settled as one of all runs.
        plot.setCaption({"line: median of the runs", "band: 25-75 % of the runs", "(a run without a solution",
                         "yet counts as infinite)"});
        for (const PlannerRuns &planner : experiment.planners)
        {
            std::vector<std::vector<double>> perRun;
            for (const Run &run : planner.runs)
                perRun.push_back(costOverTime(run, grid));
            SvgLinePlot::Series series{planner.name, {}, {}};
            for (std::size_t i = 0; i < grid.size(); ++i)
            {
                std::vector<double> atT;
                for (const auto &values : perRun)
                    atT.push_back(values[i]);
                series.points.emplace_back(grid[i], cli::median(atT));
                series.band.emplace_back(quantile(atT, 0.25), quantile(atT, 0.75));
            }
            plot.add(series);
        }
        plot.save(path);
    }

    void plotSuccess(const Experiment &experiment, const std::vector<double> &grid, const std::string &path)
    {
        SvgLinePlot plot(experiment.name + ": runs with a solution", "time (s)", "fraction of runs solved", true);
        plot.setYRange(0, 1);
        for (const PlannerRuns &planner : experiment.planners)
        {
            SvgLinePlot::Series series{planner.name, {}, {}};
            for (double t : grid)
            {
                std::size_t solved = 0;
                for (const Run &run : planner.runs)
                    solved += firstSolutionTime(run) <= t ? 1 : 0;
                series.points.emplace_back(
                    t, planner.runs.empty() ? kNaN
                                            : static_cast<double>(solved) / static_cast<double>(planner.runs.size()));
            }
            plot.add(series);
        }
        plot.save(path);
    }
}  // namespace ompl_dirt::report
