#include "PlanCommandLine.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/session/PlanSession.h"
#include "ompl_dirt/session/PlannerTable.h"

#include <filesystem>
#include <limits>

namespace po = boost::program_options;

namespace ompl_dirt::plan_tool
{
    namespace
    {
        using cli::UsageError;

        constexpr double kMaxSeconds = 1e7;  // beyond this, seconds-to-chrono conversions overflow soon

        std::string plannerSummaries()
        {
            std::string text;
            for (const PlannerKind &kind : plannerKinds())
                text += "; " + kind.name + ": " + kind.summary;
            return text;
        }
    }  // namespace

    po::options_description optionsDescription()
    {
        po::options_description options("Options", 110, 60);
        // Values are taken as text and parsed here, so every bad value gets a message naming its flag
        // (program_options would accept "-5" for an unsigned, wrapping it around).
        options.add_options()
            ("world", po::value<std::string>()->value_name("FILE"),
             "world file (format: docs/world-format.md). When no file FILE exists, FILE may name an embedded "
             "world instead: Greedy or Explore (case-insensitive). Default: Greedy.")
            ("unknown-free", po::bool_switch(),
             "a map's unknown cells (between its thresholds) are free; by default they are obstacles")
            ("planner", po::value<std::string>()->value_name("NAME"),
             ("control planner, one of " + cli::join(plannerKindNames()) + " (default " + kDefaultPlanner + ")" +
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
            ("trajectory", po::value<std::string>()->value_name("OUT.csv|OUT.yaml"),
             "write the solution as a robot follows it: timestamped poses with tread speeds every --period s, "
             "propagated from the path's controls; .csv: time,x,y,theta,v_left,v_right; .yaml: a nav_msgs/Path "
             "(frame map) (docs/outputs.md)")
            ("period", po::value<std::string>()->value_name("S"),
             "sample period of --trajectory in seconds (default 0.1)")
            ("tree", po::value<std::string>()->value_name("OUT.graphml"),
             "write the planner data (search tree) as GraphML (PlannerData::printGraphML(), docs/outputs.md)")
            ("param", po::value<std::vector<std::string>>()->value_name("NAME=VALUE"),
             "set a parameter the planner declares (ompl::base::ParamSet) before its setup; repeatable. NAME may be "
             "qualified with the planner: blossom_number=10 or dirt.blossom_number=10. E.g. dirt: blossom_number, "
             "pruning, goal_bias (its maneuver_sampler is --sampler's); sst: selection_radius, pruning_radius; "
             "rrt: intermediate_states; an unknown NAME's error lists them all. Bools are 0, 1, true or false")
            ("quiet", po::bool_switch(), "show only OMPL warnings and errors (OMPL log level warn)")
            ("sampler", po::value<std::string>()->value_name("NAME"),
             ("maneuver sampler, one of " + samplerCatalogNames() +
              " (default random; the learned ones use --models); for dirt its maneuver sets, for rrt its directed "
              "control sampler").c_str())
            ("models", po::value<std::string>()->value_name("DIR"),
             "directory with fc.model and conv.model (default: the shipped models, $OMPL_DIRT_MODELS if set)");
        cli::addPoseFlags(options);
        cli::addProblemFlags(options);
        options.add_options()("help", "print this help and exit");
        return options;
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        if (argc <= 1)
        {
            line.svg = kNoArgumentSvg;
            return line;
        }

        const po::variables_map vm = cli::parseFlags(argc, argv, optionsDescription(), line.help);
        if (line.help)
            return line;
        const auto text = [&vm](const char *flag) { return cli::flagText(vm, flag); };

        if (const auto world = text("world"))
            line.world = cli::requireNonEmpty("world", *world, "file name");
        if (const auto planner = text("planner"))
            line.planner = cli::flagChecked([&] { return plannerKind(*planner).name; });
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
            cli::flagChecked([&] { requireCatalogSampler(*sampler); });
            if (line.planner != "dirt" && line.planner != "rrt")
                throw UsageError("--sampler: " + line.planner + " samples plain controls; use dirt or rrt");
            line.sampler = *sampler;
        }
        if (const auto models = text("models"))
            line.models = *models;
        line.problem = cli::readProblemFlags(vm);
        line.poses = cli::readPoseFlags(vm);
        line.maps.unknownIsFree = vm["unknown-free"].as<bool>();
        if (vm.count("param"))
        {
            cli::flagChecked([&] {
                line.parameters =
                    parsePlannerParameters(vm["param"].as<std::vector<std::string>>(), plannerKindNames(), false);
                requireRunningKinds(line.parameters, {line.planner}, "--planner");
            });
        }
        if (const auto path = text("path"))
            line.path = cli::requireNonEmpty("path", *path, "file name");
        if (const auto trajectory = text("trajectory"))
        {
            line.trajectory = cli::requireNonEmpty("trajectory", *trajectory, "file name");
            const std::string extension = std::filesystem::path(line.trajectory).extension().string();
            if (extension != ".csv" && extension != ".yaml" && extension != ".yml")
                throw UsageError("--trajectory: '" + line.trajectory + "' is neither .csv nor .yaml");
        }
        if (const auto period = text("period"))
        {
            if (line.trajectory.empty())
                throw UsageError("--period: without --trajectory there is nothing to sample");
            line.period = cli::parsePositiveNumber("period", *period, 3600.0, "a number of seconds");
        }
        if (const auto tree = text("tree"))
            line.tree = cli::requireNonEmpty("tree", *tree, "file name");

        // Before planning, not after a minute of it.
        cli::requireOutputFiles(
            {{"svg", line.svg}, {"path", line.path}, {"trajectory", line.trajectory}, {"tree", line.tree}});
        return line;
    }

}  // namespace ompl_dirt::plan_tool
