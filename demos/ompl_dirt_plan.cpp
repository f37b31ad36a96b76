// ompl_dirt_plan: plans one treaded-vehicle problem with an OMPL control planner, prints the outcome and
// optionally draws it as SVG. Run with --help for the flags.
//
// The path of one plan through this file: main() -> parseCommandLine() -> runPlan() (the library's plan session,
// ompl_dirt/session/PlanSession.h: loadWorldByPathOrName(), TreadedVehicleProblem, PlannerKind::make() of the planner
// table, applyPlannerParameters() for --param, SimpleSetup::solve()) -> the report -> SvgWriter, writePathMatrix()
// (--path, tools/common/PlanOutputs.cpp) and PlannerData::printGraphML() (--tree).

#include "PlanCommandLine.h"
#include "common/CommandLineSupport.h"
#include "common/PlanOutputs.h"
#include "ompl_dirt/io/SvgWriter.h"
#include "ompl_dirt/io/Trajectory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/session/PlanSession.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace po = boost::program_options;
namespace cli = ompl_dirt::cli;

namespace
{
    constexpr const char *kProgram = "ompl_dirt_plan";
    constexpr int kExitExact = 0, kExitNoExactSolution = 1;
    using ompl_dirt::PlannerParameter, ompl_dirt::PlanRequest, ompl_dirt::PlanResult, ompl_dirt::runPlan,
        ompl_dirt::statusName;
    using ompl_dirt::plan_tool::CommandLine, ompl_dirt::plan_tool::optionsDescription,
        ompl_dirt::plan_tool::parseCommandLine;
    using ompl_dirt::plan_tool::kDefaultPlanner, ompl_dirt::plan_tool::kDefaultSeconds,
        ompl_dirt::plan_tool::kDefaultWorld, ompl_dirt::plan_tool::kNoArgumentSvg;

    void printHelp(std::ostream &out)
    {
        cli::printUsage(
            out, kProgram, {"[options]"},
            "Plans a treaded-vehicle problem with an OMPL control planner and prints the status\n"
            "(EXACT_SOLUTION, APPROXIMATE_SOLUTION, TIMEOUT, ...), the solution's duration, the planning time,\n"
            "the tree size and whether the solution passes PathControl::check().\n"
            "\n"
            "Without any argument it plans the embedded Greedy world with DIRT for 10 s and writes\n" +
                std::string(kNoArgumentSvg) +
                " in the current directory. With arguments, an SVG is written only with --svg.\n",
            optionsDescription(),
            "Exit status: 0 exact solution found; 1 no exact solution (approximate or none);\n"
            "             2 bad command line or unusable world file (one line on stderr).\n");
    }

    // ---- Planning and report -------------------------------------------------------------------------------

    std::string budgetText(const CommandLine &line)
    {
        std::ostringstream text;
        if (line.iterations)
            text << *line.iterations << " iterations";
        else
            text << line.seconds.value_or(kDefaultSeconds) << " s";
        return text.str();
    }

    int plan(const CommandLine &line)
    {
        ompl::msg::setLogLevel(line.quiet ? ompl::msg::LOG_WARN : ompl::msg::LOG_INFO);
        // Before anything that owns an RNG (goal region, planner, samplers) is built.
        if (line.seed)
            ompl_dirt::reseedOmpl(*line.seed);

        PlanRequest request;
        request.world = line.world;
        request.problem = line.problem.resolve();
        request.planner = line.planner;
        request.sampler = line.sampler;
        request.models = line.models;
        request.iterations = line.iterations;
        request.seconds = line.seconds.value_or(kDefaultSeconds);
        request.parameters = line.parameters;
        request.poses = line.poses;
        request.maps = line.maps;
        const PlanResult run = runPlan(request);
        const ompl_dirt::World &world = run.world;
        oc::SimpleSetup &setup = run.problem->setup();
        const oc::PlannerData &tree = *run.tree;
        const oc::PathControl *path = run.path;
        const bool pathValid = run.pathValid;
        const std::vector<PlannerParameter> &parameters = run.parameters;
        const ob::PlannerStatus::StatusType statusType = run.status;

        std::ostringstream duration;
        duration << std::fixed << std::setprecision(2);
        if (path != nullptr)
            duration << path->length() << " s";
        else
            duration << "none";

        std::cout << std::fixed << std::setprecision(2);
        std::cout << "world:          " << world.name << " (" << line.world << ")\n"
                  << "planner:        " << setup.getPlanner()->getName() << "\n";
        if (!parameters.empty())
        {
            std::vector<std::string> assignments;
            for (const PlannerParameter &parameter : parameters)
                assignments.push_back(parameter.name + "=" + parameter.value);
            std::cout << "parameters:     " << cli::join(assignments) << "\n";
        }
        std::cout << "seed:           " << (line.seed ? std::to_string(*line.seed) : std::string("none")) << "\n"
                  << "budget:         " << budgetText(line) << "\n"
                  << "status:         " << statusName(statusType) << "\n"
                  << "duration:       " << duration.str() << "\n";
        if (statusType == ob::PlannerStatus::APPROXIMATE_SOLUTION)
            std::cout << "goal distance:  " << std::setprecision(3)
                      << setup.getProblemDefinition()->getSolutionDifference() << std::setprecision(2) << " m\n";
        std::cout << "planning time:  " << setup.getLastPlanComputationTime() << " s\n"
                  << "tree size:      " << tree.numVertices() << " vertices\n"
                  << "path check:     " << (path == nullptr ? "n/a" : pathValid ? "passed" : "FAILED") << "\n";
        if (const auto *dirt = dynamic_cast<const ompl_dirt::DIRT *>(setup.getPlanner().get()))
            std::cout << dirt->statistics().summary();

        if (!line.svg.empty())
        {
            ompl_dirt::SvgWriter svg(*run.problem);
            std::ostringstream title;
            title << std::fixed << std::setprecision(1) << world.name << ": " << setup.getPlanner()->getName()
                  << ", seed " << (line.seed ? std::to_string(*line.seed) : std::string("none")) << ", "
                  << budgetText(line) << " -> " << statusName(statusType) << ", duration " << duration.str()
                  << ", tree " << tree.numVertices() << " vertices";
            svg.setTitle(title.str());
            svg.addTree(tree);
            if (path != nullptr)
                svg.addPath(*path);
            svg.save(line.svg);
            std::cout << "svg:            " << line.svg << "\n";
        }
        if (!line.path.empty() && path != nullptr)
        {
            cli::writeOutputFile(line.path, "the path", [path](std::ostream &out) {
                cli::writePathMatrix(*path, out);
                return true;
            });
            std::cout << "path:           " << line.path << " (" << path->getStateCount() << " states"
                      << (statusType == ob::PlannerStatus::EXACT_SOLUTION ? "" : ", approximate") << ")\n";
        }
        else if (!line.path.empty())
            std::cout << "path:           none, " << line.path << " not written\n";
        if (!line.trajectory.empty() && path != nullptr)
        {
            const std::vector<ompl_dirt::TrajectoryPoint> samples = ompl_dirt::sampleTrajectory(*path, line.period);
            const bool csv = std::filesystem::path(line.trajectory).extension() == ".csv";
            cli::writeOutputFile(line.trajectory, "the trajectory", [&](std::ostream &out) {
                if (csv)
                    ompl_dirt::writeTrajectoryCsv(samples, out);
                else
                    ompl_dirt::writeTrajectoryYaml(samples, out);
                return true;
            });
            std::cout << "trajectory:     " << line.trajectory << " (" << samples.size() << " poses every "
                      << line.period << " s)\n";
        }
        else if (!line.trajectory.empty())
            std::cout << "trajectory:     none, " << line.trajectory << " not written\n";
        if (!line.tree.empty())
        {
            cli::writeOutputFile(line.tree, "the tree", [&tree](std::ostream &out) {
                tree.printGraphML(out);
                return true;
            });
            std::cout << "tree:           " << line.tree << " (" << tree.numVertices() << " vertices, "
                      << tree.numEdges() << " edges)\n";
        }
        std::cout.flush();
        return statusType == ob::PlannerStatus::EXACT_SOLUTION ? kExitExact : kExitNoExactSolution;
    }
}  // namespace

int main(int argc, char **argv)
{
    // Exit code 1 means "no exact solution", so every error, a bad world file included, exits with 2.
    return cli::runReportingErrors(kProgram, cli::kExitUsage, [&] {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return kExitExact;
        }
        if (argc <= 1)
            std::cout << "No arguments: planning the embedded " << kDefaultWorld << " world with " << kDefaultPlanner
                      << " for " << kDefaultSeconds << " s; the picture goes to " << kNoArgumentSvg << "\n";
        return plan(line);
    });
}
