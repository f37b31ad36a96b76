// ompl_dirt_plan: plans one treaded-vehicle problem with an OMPL control planner, prints the outcome and
// optionally draws it as SVG. Run with --help for the flags.
//
// The path of one plan through this file: main() -> parseCommandLine() -> loadWorldByPathOrName() (in
// tools/common/ProblemArguments.cpp) -> TreadedVehicleProblem (state/control spaces, propagator, validity checker,
// goal) -> TreadedPlannerKind::make() (ompl_dirt/problem/TreadedPlanners.h) -> applyPlannerParameters() (--param,
// tools/common/PlannerParameters.cpp) ->
// SimpleSetup::solve(terminationCondition()) -> the report -> SvgWriter, writePathMatrix() (--path,
// tools/common/PlanOutputs.cpp) and PlannerData::printGraphML() (--tree).

#include "common/CommandLineSupport.h"
#include "common/PlanOutputs.h"
#include "common/PlanRun.h"
#include "common/PlannerParameters.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/io/SvgWriter.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedPlanners.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <cstdint>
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
    using cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_plan";
    constexpr int kExitExact = 0, kExitNoExactSolution = 1;
    constexpr double kDefaultSeconds = 10.0;
    constexpr double kMaxSeconds = 1e7;  // beyond this, seconds-to-chrono conversions overflow soon
    constexpr const char *kDefaultWorld = "Greedy";
    constexpr const char *kDefaultPlanner = "dirt";
    constexpr const char *kNoArgumentSvg = "greedy_plan.svg";

    /// DIRT's maneuver sampler is --sampler's: the planner's name and the models to load follow from it.
    const std::vector<cli::ReservedParameter> kReservedParameters = {{"dirt", "maneuver_sampler", "--sampler"}};

    std::string plannerSummaries()
    {
        std::string text;
        for (const ompl_dirt::TreadedPlannerKind &kind : ompl_dirt::treadedPlannerKinds())
            text += "; " + kind.name + ": " + kind.summary;
        return text;
    }

    std::vector<std::string> plannerKinds()
    {
        std::vector<std::string> kinds;
        for (const ompl_dirt::TreadedPlannerKind &kind : ompl_dirt::treadedPlannerKinds())
            kinds.push_back(kind.name);
        return kinds;
    }

    // ---- Command line --------------------------------------------------------------------------------------

    struct CommandLine
    {
        bool help = false;
        std::string world = kDefaultWorld;             ///< a world file, or the name of an embedded world
        std::string planner = kDefaultPlanner;         ///< a treadedPlannerKinds() name
        std::string sampler = ompl_dirt::ManeuverSamplerRegistry::randomSamplerName();  ///< DIRT's or RRT's
        std::string models;                            ///< model directory; empty: the shipped models
        std::optional<std::uint32_t> seed;             ///< unseeded when empty
        std::optional<double> seconds;                 ///< planning time budget (s); kDefaultSeconds when empty
        std::optional<unsigned long long> iterations;  ///< planner loop iteration budget; excludes seconds
        std::string svg;                               ///< output picture; none when empty
        std::string path;                              ///< output solution path table; none when empty
        std::string tree;                              ///< output planner data GraphML; none when empty
        std::vector<cli::PlannerParameter> parameters; ///< --param, bare or qualified with --planner's kind
        bool quiet = false;                            ///< OMPL log level warn
        ompl_dirt::ProblemOptions problem;             ///< integrator and maneuver step range
    };

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag
        // (program_options would accept "-5" for an unsigned, wrapping it around).
        options.add_options()
            ("world", po::value<std::string>()->value_name("FILE"),
             "world file (format: docs/world-format.md). When no file FILE exists, FILE may name an embedded "
             "world instead: Greedy or Explore (case-insensitive). Default: Greedy.")
            ("planner", po::value<std::string>()->value_name("NAME"),
             ("control planner, one of " + cli::join(plannerKinds()) + " (default " + kDefaultPlanner + ")" +
              plannerSummaries())
                 .c_str())
            ("seed", po::value<std::string>()->value_name("N"),
             "seed OMPL's random number generators (1 to 4294967295) before anything is built; with "
             "--iterations the run is then reproducible. Default: unseeded.")
            ("time", po::value<std::string>()->value_name("S"),
             "planning time budget in seconds (default 10)")
            ("iterations", po::value<std::string>()->value_name("N"),
             "planning budget in planner loop iterations instead of time: counts the evaluations of the "
             "termination condition, which RRT and SST make once per loop iteration. Excludes --time.")
            ("svg", po::value<std::string>()->value_name("OUT.svg"),
             "draw the world, the search tree and the solution into OUT.svg")
            ("path", po::value<std::string>()->value_name("OUT.txt"),
             "write the solution path as a table: a header line '# x y theta v_left v_right a_left a_right "
             "duration', then a line per state in PathControl::printAsMatrix() layout (docs/outputs.md). An "
             "approximate solution is written too (exit status 1 tells); without any solution nothing is written")
            ("tree", po::value<std::string>()->value_name("OUT.graphml"),
             "write the planner data (search tree) as GraphML (PlannerData::printGraphML(), docs/outputs.md)")
            ("param", po::value<std::vector<std::string>>()->value_name("NAME=VALUE"),
             "set a parameter the planner declares (ompl::base::ParamSet) before its setup; repeatable. NAME may be "
             "qualified with the planner: blossom_number=10 or dirt.blossom_number=10. E.g. dirt: blossom_number, "
             "pruning, goal_bias (its maneuver_sampler is --sampler's); sst: selection_radius, pruning_radius; "
             "rrt: intermediate_states; an unknown NAME's error lists them all. Bools are 0, 1, true or false")
            ("quiet", po::bool_switch(), "show only OMPL warnings and errors (OMPL log level warn)")
            ("sampler", po::value<std::string>()->value_name("NAME"),
             ("maneuver sampler, one of " + ompl_dirt::samplerCatalogNames() +
              " (default random; the learned ones use --models); for dirt its maneuver sets, for rrt its directed "
              "control sampler").c_str())
            ("models", po::value<std::string>()->value_name("DIR"),
             "directory with fc.model and conv.model (default: the shipped models, $OMPL_DIRT_MODELS if set)");
        cli::addProblemFlags(options);
        options.add_options()("help", "print this help and exit");
        return options;
    }

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " [options]\n"
            << "\n"
            << "Plans a treaded-vehicle problem with an OMPL control planner and prints the status\n"
            << "(EXACT_SOLUTION, APPROXIMATE_SOLUTION, TIMEOUT, ...), the solution's duration, the planning time,\n"
            << "the tree size and whether the solution passes PathControl::check().\n"
            << "\n"
            << "Without any argument it plans the embedded Greedy world with DIRT for 10 s and writes\n"
            << kNoArgumentSvg << " in the current directory. With arguments, an SVG is written only with --svg.\n"
            << "\n"
            << optionsDescription() << "\n"
            << "Exit status: 0 exact solution found; 1 no exact solution (approximate or none);\n"
            << "             2 bad command line or unusable world file (one line on stderr).\n";
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        if (argc <= 1)
        {
            line.svg = kNoArgumentSvg;
            return line;
        }

        const po::variables_map vm = cli::parseFlags(argc, argv, optionsDescription());
        if (vm.count("help"))
        {
            line.help = true;
            return line;
        }
        const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };

        if (const auto world = text("world"))
            line.world = cli::requireNonEmpty("world", *world, "file name");
        if (const auto planner = text("planner"))
        {
            if (ompl_dirt::findTreadedPlannerKind(*planner) == nullptr)
                throw UsageError("--planner: unknown planner '" + *planner + "' (expected one of: " +
                                 cli::join(plannerKinds()) + ")");
            line.planner = *planner;
        }
        if (const auto seed = text("seed"))
            line.seed = static_cast<std::uint32_t>(cli::parseInteger("seed", *seed, 1, 4294967295ULL));
        if (vm.count("time") && vm.count("iterations"))
            throw UsageError("--time and --iterations exclude each other: give one budget");
        if (const auto seconds = text("time"))
            line.seconds = cli::parsePositiveNumber("time", *seconds, kMaxSeconds, "a number of seconds");
        if (const auto iterations = text("iterations"))
            line.iterations = cli::parseInteger("iterations", *iterations, 1, std::numeric_limits<long long>::max());
        if (const auto svg = text("svg"))
            line.svg = cli::requireNonEmpty("svg", *svg, "file name");
        line.quiet = vm["quiet"].as<bool>();
        if (const auto sampler = text("sampler"))
        {
            cli::requireCatalogSampler(*sampler);
            if (line.planner != "dirt" && line.planner != "rrt")
                throw UsageError("--sampler: " + line.planner + " samples plain controls; use dirt or rrt");
            line.sampler = *sampler;
        }
        if (const auto models = text("models"))
            line.models = *models;
        cli::readProblemFlags(vm, line.problem);
        if (vm.count("param"))
        {
            line.parameters =
                cli::parsePlannerParameters(vm["param"].as<std::vector<std::string>>(), plannerKinds(), false);
            cli::requireRunningKinds(line.parameters, {line.planner}, "--planner");
        }
        if (const auto path = text("path"))
            line.path = cli::requireNonEmpty("path", *path, "file name");
        if (const auto tree = text("tree"))
            line.tree = cli::requireNonEmpty("tree", *tree, "file name");

        // Before planning, not after a minute of it.
        cli::requireOutputFiles({{"svg", line.svg}, {"path", line.path}, {"tree", line.tree}});
        return line;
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

        const cli::PlanRun run = cli::runPlan({line.world, line.problem, line.planner, line.sampler, line.models,
                                               line.iterations, line.seconds.value_or(kDefaultSeconds),
                                               line.parameters, kReservedParameters});
        const ompl_dirt::World &world = run.world;
        oc::SimpleSetup &setup = run.problem->setup();
        const oc::PlannerData &tree = *run.tree;
        const oc::PathControl *path = run.path;
        const bool pathValid = run.pathValid;
        const std::vector<cli::PlannerParameter> &parameters = run.parameters;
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
            for (const cli::PlannerParameter &parameter : parameters)
                assignments.push_back(parameter.name + "=" + parameter.value);
            std::cout << "parameters:     " << cli::join(assignments) << "\n";
        }
        std::cout << "seed:           " << (line.seed ? std::to_string(*line.seed) : std::string("none")) << "\n"
                  << "budget:         " << budgetText(line) << "\n"
                  << "status:         " << cli::statusName(statusType) << "\n"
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
                  << budgetText(line) << " -> " << cli::statusName(statusType) << ", duration " << duration.str()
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
