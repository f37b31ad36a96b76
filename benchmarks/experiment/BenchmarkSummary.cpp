#include "experiment/BenchmarkSummary.h"

#include "common/CommandLineSupport.h"
#include "experiment/ExperimentProperties.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <string>
#include <vector>

namespace ompl_dirt::benchmark
{
    namespace ot = ompl::tools;

    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        double numberOf(const ot::Benchmark::RunProperties &run, const std::string &key)
        {
            const auto it = run.find(key);
            if (it == run.end() || it->second.empty())
                return std::numeric_limits<double>::quiet_NaN();
            try
            {
                return std::stod(it->second);
            }
            catch (const std::exception &)
            {
                return std::numeric_limits<double>::quiet_NaN();
            }
        }

        std::string cell(double value, int decimals)
        {
            return cli::formatCell(value, decimals, "n/a", "none");
        }
    }  // namespace

    void printSummary(const WorldResult &result, std::ostream &out)
    {
        const WorldEntry &entry = *result.entry;
        out << "\n" << entry.world.name << " (" << entry.source << ")";
        if (std::isfinite(result.meanDirtTime))
            out << ": mean DIRT planning time " << cell(result.meanDirtTime, 4) << " s per run";
        if (std::isfinite(result.budget))
            out << ", SST/RRT budget " << cell(result.budget, 4) << " s per run";
        out << "\n";
        // The planner column fits the longest name, e.g. DIRT-Random[cheapest_selection=0,informed_sampling=0].
        std::size_t width = 20;
        for (const ExperimentResult &experiment : result.experiments)
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.data.planners)
                width = std::max(width, cli::plannerLabel(planner.name).size() + 2);
        const auto nameWidth = static_cast<int>(width);
        out << std::left << std::setw(nameWidth) << "planner" << std::setw(10) << "solved" << std::setw(30)
            << "median first solution (s)"
            << "mean final cost (s)\n";
        for (const ExperimentResult &experiment : result.experiments)
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.data.planners)
            {
                std::size_t solved = 0;
                double costSum = 0;
                std::vector<double> firstTimes;
                for (const ot::Benchmark::RunProperties &run : planner.runs)
                {
                    const bool exact = numberOf(run, properties::kSolved.logName()) == 1.0;
                    const double first = numberOf(run, properties::kFirstSolutionTime.logName());
                    // Unsolved as +inf: the median is finite only when at least half of the runs solved.
                    firstTimes.push_back(exact && std::isfinite(first) ? first : kInfinity);
                    if (exact)
                    {
                        ++solved;
                        costSum += numberOf(run, properties::kSolutionDuration.logName());
                    }
                }
                const std::string solvedText = std::to_string(solved) + "/" + std::to_string(planner.runs.size());
                out << std::left << std::setw(nameWidth) << cli::plannerLabel(planner.name) << std::setw(10)
                    << solvedText
                    << std::setw(30) << cell(cli::median(firstTimes), 4)
                    << cell(solved > 0 ? costSum / static_cast<double>(solved) : kInfinity, 2) << "\n";
            }
        out << std::right;
    }

    void printInterruption(const Interruption &interruption, const std::string &program, std::ostream &out)
    {
        out << program << ": interrupted in run " << interruption.run << " of " << interruption.planner << " on "
            << interruption.world << "; "
            << (interruption.partialLog.empty() ? "no run of that experiment had finished"
                                                : "its finished runs are in " + interruption.partialLog)
            << (interruption.resumable ? ". Run the same command with --resume to finish the benchmark."
                                       : ". Nothing is left to resume: run the same command again to start over.")
            << std::endl;
    }

    std::string secondsCell(double seconds)
    {
        return cell(seconds, 1);
    }
}  // namespace ompl_dirt::benchmark
