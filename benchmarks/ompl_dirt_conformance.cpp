// ompl_dirt_conformance: DIRT, added with nothing but ss.setPlanner(make_shared<DIRT>(si)), against OMPL's control
// RRT and KPIECE1 on the control problems of demos/ompl_style, written like OMPL's demos. Each planner gets the
// same iteration budget per run and stops at its first exact solution; the table gives how many runs found one, and
// the median iterations and planning time to it. A second table gives DIRT against OMPL's SST, both optimising each
// problem's path-length objective for the same wall time. Run with --help for the flags.

#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <iostream>
#include <thread>

#include "ConformanceCommandLine.h"
#include "OmplStyleProblems.h"
#include "common/CommandLineSupport.h"
#include "ompl_dirt/planner/dirt/DIRT.h"

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace cli = ompl_dirt::cli;
namespace conformance_tool = ompl_dirt::conformance_tool;
using namespace ompl_dirt::ompl_style;

namespace
{
    constexpr const char *kProgram = "ompl_dirt_conformance";

    struct PlannerEntry
    {
        std::string name;
        PlannerAllocator make;
    };

    const std::vector<PlannerEntry> &planners()
    {
        static const std::vector<PlannerEntry> entries = {
            {"DIRT", [](const oc::SpaceInformationPtr &si) { return std::make_shared<ompl_dirt::DIRT>(si); }},
            {"RRT", [](const oc::SpaceInformationPtr &si) { return std::make_shared<oc::RRT>(si); }},
            {"KPIECE1", [](const oc::SpaceInformationPtr &si) { return std::make_shared<oc::KPIECE1>(si); }},
        };
        return entries;
    }

    /// DIRT (which optimises the problem's objective by default) against OMPL's SST, both with their defaults, on
    /// each problem with a path-length objective, for the same wall time per run.
    void printPathLengthTable(const conformance_tool::CommandLine &line)
    {
        const std::vector<PlannerEntry> optimising = {
            {"DIRT", [](const oc::SpaceInformationPtr &si) { return std::make_shared<ompl_dirt::DIRT>(si); }},
            {"SST", [](const oc::SpaceInformationPtr &si) { return std::make_shared<oc::SST>(si); }},
        };
        std::cout << "\nwith each problem's path-length objective: " << cli::formatFixed(line.objectiveSeconds, 2)
                  << " s per run, " << line.runs << " runs per planner (path length re-propagated at every step)\n\n"
                  << "| problem | planner | exact | mean path length | min | max |\n|---|---|---:|---:|---:|---:|\n";
        for (const auto &make : conformanceProblems())
            for (const PlannerEntry &planner : optimising)
            {
                std::vector<double> lengths;
                unsigned int invalid = 0;
                for (std::uint32_t k = 0; k < line.runs; ++k)
                {
                    const RunOutcome outcome = runWithPathLength(make, planner.make, line.objectiveSeconds, k + 1);
                    if (!outcome.exact)
                        continue;
                    invalid += !outcome.pathValid;
                    lengths.push_back(outcome.cost);
                }
                double mean = 0.0;
                for (double l : lengths)
                    mean += l / static_cast<double>(lengths.size());
                const auto text = [&lengths](double v) {
                    return lengths.empty() ? std::string("-") : cli::formatFixed(v, 3);
                };
                std::cout << "| " << make().name << " | " << planner.name << " | " << lengths.size() << "/" << line.runs
                          << (invalid > 0 ? " (" + std::to_string(invalid) + " FAILED check)" : "") << " | "
                          << text(mean) << " | " << text(lengths.empty() ? 0 : *std::min_element(lengths.begin(), lengths.end()))
                          << " | " << text(lengths.empty() ? 0 : *std::max_element(lengths.begin(), lengths.end()))
                          << " |\n";
            }
    }

    int run(int argc, char **argv)
    {
        const conformance_tool::CommandLine line = conformance_tool::parseCommandLine(argc, argv);
        if (line.help)
        {
            cli::printUsage(std::cout, kProgram, {"[options]"},
                            "Runs DIRT (defaults only), OMPL's RRT and KPIECE1 on the OMPL-style control problems to\n"
                            "their first exact solution within an iteration budget, then DIRT and OMPL's SST for the\n"
                            "same wall time with each problem's path-length objective; run k is seeded with k + 1.\n",
                            conformance_tool::optionsDescription());
            return cli::kExitOk;
        }
        const std::uint32_t runs = line.runs;
        const unsigned long long iterations = line.iterations;

        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        std::cout << "machine: " << std::thread::hardware_concurrency() << " hardware threads; one planning thread\n"
                  << "budget: " << iterations << " iterations per run, " << runs << " runs per planner\n\n"
                  << "| problem | planner | exact | median iterations | median time (ms) | median duration (s) |\n"
                  << "|---|---|---:|---:|---:|---:|\n";
        for (const auto &make : conformanceProblems())
        {
            const std::string problem = make().name;
            for (const PlannerEntry &planner : planners())
            {
                std::vector<double> iterationsToSolution, seconds, durations;
                unsigned int invalid = 0;
                for (std::uint32_t k = 0; k < runs; ++k)
                {
                    const RunOutcome outcome = runToFirstSolution(make, planner.make, iterations, k + 1);
                    if (!outcome.exact) continue;
                    invalid += !outcome.pathValid;
                    iterationsToSolution.push_back(static_cast<double>(outcome.iterations));
                    seconds.push_back(outcome.seconds * 1e3);
                    durations.push_back(outcome.cost);
                }
                const auto medianText = [](const std::vector<double> &v, int decimals)
                { return v.empty() ? std::string("-") : cli::formatFixed(cli::median(v), decimals); };
                std::cout << "| " << problem << " | " << planner.name << " | " << iterationsToSolution.size() << "/"
                          << runs << (invalid > 0 ? " (" + std::to_string(invalid) + " FAILED check)" : "") << " | "
                          << medianText(iterationsToSolution, 0) << " | " << medianText(seconds, 2) << " | "
                          << medianText(durations, 2) << " |\n";
            }
        }
        printPathLengthTable(line);
        return cli::kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runReportingErrors(kProgram, cli::kExitFailure, [&] { return run(argc, argv); });
}
