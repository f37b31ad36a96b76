#include "MarkdownReport.h"

#include "RunStatistics.h"
#include "common/CommandLineSupport.h"
#include "experiment/Machine.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace ompl_dirt::report
{
    namespace
    {
        namespace P = properties;

        std::string fixed(double value, int decimals)
        {
            return cli::formatCell(value, decimals, "N/A", "∞");
        }

        /// Three significant digits, never in exponent notation.
        std::string significant(double value)
        {
            if (!std::isfinite(value) || value == 0)
                return fixed(value, 0);
            const int magnitude = static_cast<int>(std::floor(std::log10(std::fabs(value))));
            return fixed(value, std::max(0, 2 - magnitude));
        }

        std::string markdownText(std::string text)
        {
            std::string escaped;
            for (char c : text)
            {
                if (c == '|' || c == '*' || c == '_' || c == '`')
                    escaped += '\\';
                escaped += c == '\n' ? ' ' : c;
            }
            return escaped;
        }

        /// "30", the runs each planner has: the rows' run count would be one shard's when the database was made from
        /// the logs of ompl_dirt_benchmark --shard.
        std::string runsPerPlanner(const Experiment &experiment)
        {
            if (experiment.planners.empty())
                return experiment.value("runcount");
            std::size_t fewest = experiment.planners.front().runs.size(), most = fewest;
            for (const PlannerRuns &p : experiment.planners)
            {
                fewest = std::min(fewest, p.runs.size());
                most = std::max(most, p.runs.size());
            }
            return fewest == most ? std::to_string(most) : std::to_string(fewest) + "–" + std::to_string(most);
        }

        /// How many shards' logs (ompl_dirt_benchmark --shard) the experiment's rows come from; 0 when none is a
        /// shard's.
        std::size_t shardCount(const Experiment &experiment)
        {
            std::set<std::string> shards;
            for (const auto &row : experiment.rows)
                if (const auto it = row.find(P::kShard.column()); it != row.end() && !it->second.empty())
                    shards.insert(it->second);
            return shards.size();
        }

        /// "Host vm (AMD EPYC)"; the logs of shards that ran on several machines name each: "Hosts node1, node2".
        std::string hostsText(const Experiment &experiment, const std::string &cpu)
        {
            std::vector<std::string> hosts;
            for (const auto &row : experiment.rows)
            {
                const auto it = row.find("hostname");
                if (it != row.end() && std::find(hosts.begin(), hosts.end(), it->second) == hosts.end())
                    hosts.push_back(it->second);
            }
            if (hosts.size() > 1)
                return "Hosts " + cli::join(hosts);
            return "Host " + experiment.value("hostname") + (cpu.empty() ? "" : " (" + cpu + ")");
        }

        std::string describeExperiment(const Experiment &experiment)
        {
            std::ostringstream out;
            const std::string iterations = experiment.value(P::kIterationBudget);
            const std::string budget = experiment.value(P::kWallTimeBudget);
            const std::string factor = experiment.value(P::kTimeFactor);
            std::vector<std::string> dirt, timed;
            for (const PlannerRuns &p : experiment.planners)
                (p.name.rfind("DIRT", 0) == 0 ? dirt : timed).push_back(p.name);
            out << "Runs per planner: " << runsPerPlanner(experiment) << ".";
            if (const std::size_t shards = shardCount(experiment); shards > 0)
                out << " Merged from the logs of " << shards << " shard" << (shards == 1 ? "" : "s")
                    << " (ompl_dirt_benchmark --shard).";
            if (!dirt.empty() && !iterations.empty())
                out << " " << cli::join(dirt) << ": " << iterations << " iterations per run.";
            if (!timed.empty() && !budget.empty())
            {
                out << " " << cli::join(timed) << ": " << significant(std::stod(budget)) << " s of wall time per run";
                // With --budget the log holds a factor and a mean DIRT time too, but the budget is not their product.
                const std::string mean = experiment.value(P::kMeanDirtTime);
                if (!factor.empty() && !mean.empty() && std::isfinite(std::stod(mean)) &&
                    std::abs(std::stod(budget) - std::stod(factor) * std::stod(mean)) <= 1e-5 * std::stod(budget))
                    out << " (" << factor << " × the mean DIRT planning time)";
                else if (!factor.empty())
                    out << " (fixed)";
                out << ".";
            }
            if (!experiment.value(P::kBaseSeed).empty())
                out << " Seeds " << experiment.value(P::kBaseSeed) << "×1000+k for run k.";
            if (!experiment.value(P::kIntegrator).empty())
                out << " Integrator " << experiment.value(P::kIntegrator) << ", maneuvers of "
                    << experiment.value(P::kMinSteps) << "–" << experiment.value(P::kMaxSteps) << " steps of "
                    << experiment.value(P::kPropagationStep) << " s.";
            const std::string cpu = benchmark::cpuModelOf(experiment.value("cpuinfo"));
            const std::string ompl = experiment.value(P::kOmplVersion);
            out << " " << hostsText(experiment, cpu) << ", "
                << (ompl.empty() ? experiment.value("version") : "OMPL " + ompl);
            if (!experiment.value(P::kBuildType).empty())
                out << ", " << experiment.value(P::kBuildType) << " build";
            out << ", " << experiment.value("date") << ".";
            return markdownText(out.str());
        }

        /// The third table: per DIRT planner and edge kind, what became of the candidate edges over all runs. Empty
        /// when no planner of the experiment reports them.
        std::string maneuverOutcomesTable(const Experiment &experiment)
        {
            std::ostringstream rows;
            for (const PlannerRuns &planner : experiment.planners)
                for (const EdgeKind &kind : kEdgeKinds)
                {
                    const std::optional<EdgeOutcomes> total = totalEdgeOutcomes(planner, kind);
                    if (!total)
                        continue;
                    const double collisionFraction = total->tried() == 0 ? kNaN
                                                                         : static_cast<double>(total->collision) /
                                                                               static_cast<double>(total->tried());
                    rows << "| " << markdownText(planner.name) << " | " << kind.properties->kind << " | "
                         << total->accepted << " | " << total->collision << " | " << total->pruned << " | "
                         << total->branchAndBound << " | " << fixed(collisionFraction, 3) << " |\n";
                }
            if (rows.str().empty())
                return "";
            return "\nManeuver outcomes (DIRT's candidate edges, summed over the runs):\n\n"
                   "| Planner | Edges | Accepted | Collision | Pruned | Branch and bound | Collision fraction |\n"
                   "|---|---|---:|---:|---:|---:|---:|\n" +
                   rows.str() +
                   "\nInformed edges are the informed members of a node's maneuver set (curated and learned samplers), "
                   "random edges uniform random maneuvers (the random sampler's sets, a set's random members, and the "
                   "random tail once a set is used up). Accepted: added to the tree; collision: a propagation step was "
                   "invalid or the end state left the state space's bounds; pruned: a dominating region swallowed the "
                   "new "
                   "one; branch and bound: it could not beat the "
                   "best solution any more. Collision fraction: the fraction of the tried edges (all four) that "
                   "collided; N/A when none was tried.\n";
        }

        /// The times of the best-cost table: 1-3-10 steps, those up to the experiment's longest run (a little
        /// beyond, as a 10 s budget gives runs of 10.00x s), at least the first.
        std::vector<double> tableTimes(const Experiment &experiment)
        {
            constexpr double kTimes[] = {0.01, 0.03, 0.1, 0.3, 1, 3, 10, 30, 100};
            constexpr double kTolerance = 0.01;
            const double longest = longestRunTime(experiment);
            std::vector<double> times;
            for (double t : kTimes)
                if (times.empty() || t <= longest * (1 + kTolerance))
                    times.push_back(t);
            return times;
        }

        /// The best cost over time: per planner and time t, the cost of the solutions the runs hold at t as "mean /
        /// median (solved/runs)", the median as in the medians table (∞ for an unsolved run).
        std::string costOverTimeTable(const Experiment &experiment)
        {
            const std::vector<double> times = tableTimes(experiment);
            std::ostringstream md;
            md << "\nBest cost over time: the duration (s) of the solution each run holds at time t, as mean / median "
                  "(solved/runs):\n\n"
               << "| Planner |";
            for (double t : times)
                md << " " << cli::formatNumber(t) << " s |";
            md << "\n|---|";
            for (std::size_t i = 0; i < times.size(); ++i)
                md << "---:|";
            md << "\n";
            const std::string none = "—";
            for (const PlannerRuns &planner : experiment.planners)
            {
                std::vector<std::vector<double>> perRun;
                for (const Run &run : planner.runs)
                    perRun.push_back(costOverTime(run, times));
                md << "| " << markdownText(planner.name) << " |";
                for (std::size_t i = 0; i < times.size(); ++i)
                {
                    std::vector<double> atT;
                    double sum = 0;
                    std::size_t solved = 0;
                    for (const std::vector<double> &costs : perRun)
                    {
                        atT.push_back(costs[i]);
                        if (std::isfinite(costs[i]))
                        {
                            sum += costs[i];
                            ++solved;
                        }
                    }
                    const double median = cli::median(atT);
                    md << " " << (solved == 0 ? none : fixed(sum / static_cast<double>(solved), 2)) << " / "
                       << (std::isfinite(median) ? fixed(median, 2) : none) << " (" << solved << "/" << atT.size()
                       << ") |";
                }
                md << "\n";
            }
            md << "\nMean: over the runs with an exact solution by t. Median: over all runs, a run without one "
                  "counting as ∞ (— unless more than half have one). Solved: the runs with a solution by t, of all "
                  "runs. A run's "
                  "best cost at t is the duration of the solution it holds at t, from its progress samples (every "
                  "0.01 s unless `ompl_dirt_benchmark --progress-interval` set another period) and its exactly timed "
                  "first and final solutions; a run that stopped before t counts with the solution it ended with, the "
                  "one FinalSolnCost averages.";
            const double longest = longestRunTime(experiment);
            if (longest > 0)
                md << " Times up to the longest run (" << significant(longest) << " s).";
            md << "\n";
            return md.str();
        }

        /// The collision fraction of a planner's edges of `kind` over its runs, NaN when none was tried.
        double collisionFraction(const PlannerRuns &planner, const EdgeKind &kind)
        {
            const std::optional<EdgeOutcomes> total = totalEdgeOutcomes(planner, kind);
            if (!total || total->tried() == 0)
                return kNaN;
            return static_cast<double>(total->collision) / static_cast<double>(total->tried());
        }

        /// With more than one experiment (a suite of worlds): each planner's runs of all experiments pooled, the
        /// figures a suite is judged by.
        std::string suiteTable(const std::vector<Experiment> &experiments)
        {
            std::vector<PlannerRuns> pooled;
            std::vector<std::size_t> experimentsOf;
            for (const Experiment &experiment : experiments)
                for (const PlannerRuns &planner : experiment.planners)
                {
                    auto it = std::find_if(pooled.begin(), pooled.end(),
                                           [&](const PlannerRuns &p) { return p.name == planner.name; });
                    if (it == pooled.end())
                    {
                        pooled.push_back({planner.name, {}});
                        experimentsOf.push_back(0);
                        it = pooled.end() - 1;
                    }
                    it->runs.insert(it->runs.end(), planner.runs.begin(), planner.runs.end());
                    ++experimentsOf[static_cast<std::size_t>(it - pooled.begin())];
                }
            std::ostringstream md;
            md << "\n## All " << experiments.size() << " experiments\n\n"
               << "| Planner | experiments | NumSolns | FirstSolnIters | FirstSolnCost | FinalSolnCost | median time "
                  "to first solution (s) | median iterations to first solution | informed collision fraction | "
                  "random collision fraction |\n|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
            for (std::size_t p = 0; p < pooled.size(); ++p)
            {
                const Summary s = summarise(pooled[p]);
                md << "| " << markdownText(pooled[p].name) << " | " << experimentsOf[p] << " | " << s.solved << "/"
                   << s.runs << " | " << fixed(s.firstIterations, 0) << " | " << fixed(s.firstCost, 2) << " | "
                   << fixed(s.finalCost, 2) << " | " << significant(s.medianFirstTime) << " | "
                   << fixed(s.medianFirstIterations, 0) << " | "
                   << fixed(collisionFraction(pooled[p], kEdgeKinds[0]), 3) << " | "
                   << fixed(collisionFraction(pooled[p], kEdgeKinds[1]), 3) << " |\n";
            }
            md << "\nEvery planner's runs of all experiments together: NumSolns of all runs; FirstSolnIters, "
                  "FirstSolnCost and FinalSolnCost means over the solved runs (of different worlds, so they weigh "
                  "the worlds each planner solved); the medians over all runs, an unsolved run counting as ∞; the "
                  "collision fractions of the informed and the random candidate edges, as in the maneuver outcomes "
                  "below (N/A when none was tried).\n";
            return md.str();
        }
    }  // namespace

    std::string markdownFor(const std::vector<Experiment> &experiments)
    {
        std::ostringstream md;
        md << "# DIRT benchmark report\n";
        if (experiments.size() > 1)
            md << suiteTable(experiments);
        for (std::size_t e = 0; e < experiments.size(); ++e)
        {
            const Experiment &experiment = experiments[e];
            md << "\n## " << markdownText(experiment.name) << "\n\n";
            std::vector<Summary> summaries;
            for (const PlannerRuns &planner : experiment.planners)
                summaries.push_back(summarise(planner));
            // Databases from before the planners logged "propagations" (or of planners that do not) keep the
            // table they always had.
            const bool propagations =
                std::any_of(summaries.begin(), summaries.end(),
                            [](const Summary &s) { return std::isfinite(s.propagationsPerSecond); });
            md << "| Planner | NumSolns | FirstSolnIters | FirstSolnCost | FinalSolnIters | FinalSolnCost | "
                  "median time to first solution (s) | iterations/s |"
               << (propagations ? " propagation steps/s |" : "") << "\n";
            md << "|---|---:|---:|---:|---:|---:|---:|---:|" << (propagations ? "---:|" : "") << "\n";
            for (std::size_t p = 0; p < experiment.planners.size(); ++p)
            {
                const Summary &s = summaries[p];
                md << "| " << markdownText(experiment.planners[p].name) << " | " << s.solved << "/" << s.runs << " | "
                   << fixed(s.firstIterations, 0) << " | " << fixed(s.firstCost, 2) << " | "
                   << fixed(s.finalIterations, 0) << " | " << fixed(s.finalCost, 2) << " | "
                   << significant(s.medianFirstTime) << " | " << fixed(s.iterationsPerSecond, 0) << " |";
                if (propagations)
                    md << " " << fixed(s.propagationsPerSecond, 0) << " |";
                md << "\n";
            }
            md << "\nNumSolns: runs that ended with an exact solution, of all runs. FirstSolnIters, FirstSolnCost, "
                  "FinalSolnIters, FinalSolnCost: means over those runs (as in the DIRT paper); costs are solution "
                  "durations in s; \"first\" is the run's first exact solution, \"final\" the one it ended with "
                  "(FinalSolnIters: the iteration that found it). Median time to first solution: over all runs, a "
                  "run without a solution counting as never (∞ when fewer than half solved). Iterations/s: all "
                  "iterations over all run time.";
            if (propagations)
                md << " Propagation steps/s: all propagation steps integrated (the run property \""
                   << P::kPropagations.words() << "\") over all run time, as for iterations/s.";
            md << " RRT stops at its first solution, so its first and final solutions "
                  "are one; SST ranks solutions by a lower bound of the duration, so its final duration can exceed "
                  "its first. N/A: not reported by the planner.\n";
            md << "\nMedians over all runs (a run without a solution counts as ∞):\n\n";
            md << "| Planner | FirstSolnIters | FirstSolnCost | FinalSolnCost |\n|---|---:|---:|---:|\n";
            for (std::size_t p = 0; p < experiment.planners.size(); ++p)
                md << "| " << markdownText(experiment.planners[p].name) << " | "
                   << fixed(summaries[p].medianFirstIterations, 0) << " | " << fixed(summaries[p].medianFirstCost, 2)
                   << " | " << fixed(summaries[p].medianFinalCost, 2) << " |\n";
            md << costOverTimeTable(experiment);
            md << maneuverOutcomesTable(experiment);
            md << "\n" << describeExperiment(experiment) << "\n";
        }
        return md.str();
    }
}  // namespace ompl_dirt::report
