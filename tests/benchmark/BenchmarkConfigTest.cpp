// ompl_dirt_benchmark --config: OMPL.app-style configuration files read into BenchmarkOptions (BenchmarkConfig.h),
// the flags over them (BenchmarkCommandLine.h), and the planners and experiment names they make
// (BenchmarkRunner.h). Malformed files must fail with one line naming the file, the line and the key.

#include "BenchmarkCommandLine.h"
#include "common/CommandLineSupport.h"
#include "configuration/BenchmarkConfig.h"
#include "configuration/IniFile.h"
#include "experiment/BenchmarkPlanners.h"
#include "experiment/BenchmarkRunner.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace
{
    namespace fs = std::filesystem;
    namespace bm = ompl_dirt::benchmark;
    using ompl_dirt::benchmark_tool::applyBenchmarkConfig;
    using ompl_dirt::benchmark_tool::parseIni;
    using ompl_dirt::cli::UsageError;

    const std::string kPaperLike = "# a comment\n"
                                   "[problem]\n"
                                   "name = Greedy\n"
                                   "world = Greedy\n"
                                   "\n"
                                   "[problem]\n"
                                   "world = Explore   # trailing comment\n"
                                   "start.x = 1.5\n"
                                   "\n"
                                   "[benchmark]\n"
                                   "run_count = 7\n"
                                   "iterations = 1234\n"
                                   "seed = 3\n"
                                   "integrator = euler\n"
                                   "time_limit = 12\n"
                                   "mem_limit = 500\n"
                                   "\n"
                                   "[planner]\n"
                                   "dirt =\n"
                                   "dirt.maneuver_sampler = curated\n"
                                   "sst =\n"
                                   "dirt =\n"
                                   "dirt.blossom_number = 10\n"
                                   "sst.selection_radius = 0.5\n"
                                   "rrt =\n"
                                   "rrt.name = MyRRT\n";

    bm::BenchmarkOptions read(const std::string &text, const std::string &path = "dir/test.cfg")
    {
        bm::BenchmarkOptions options;
        applyBenchmarkConfig(parseIni(text, path), options);
        return options;
    }

    /// The message of the UsageError that `work` throws; "" when it throws none.
    template <class Work>
    std::string usageErrorOf(Work work)
    {
        try
        {
            work();
        }
        catch (const UsageError &e)
        {
            return e.what();
        }
        return "";
    }

    /// The message of the UsageError that reading `text` throws; "" when it reads.
    std::string errorOf(const std::string &text)
    {
        return usageErrorOf([&] { read(text); });
    }

    /// The message of the UsageError that building the planners of `text` throws, on its first world.
    std::string checkErrorOf(const std::string &text)
    {
        const bm::BenchmarkOptions options = read(text);
        return usageErrorOf([&] { bm::checkBeforeRunning(options, bm::loadWorlds(options).front()); });
    }

    /// The message of the UsageError that loading the worlds of the configuration file `path` throws.
    std::string loadErrorOf(const fs::path &path)
    {
        bm::BenchmarkOptions options;
        ompl_dirt::benchmark_tool::readBenchmarkConfig(path.string(), options);
        return usageErrorOf([&] { bm::loadWorlds(options); });
    }

    std::string withPlanners(const std::string &benchmarkAndPlanners)
    {
        return "[problem]\nworld = Greedy\n" + benchmarkAndPlanners;
    }

    /// A scratch directory of this test, emptied first.
    fs::path scratch(const std::string &name)
    {
        const fs::path directory = fs::path(testing::TempDir()) / ("ompl_dirt_config_" + name);
        fs::remove_all(directory);
        fs::create_directories(directory);
        return directory;
    }

    void writeFile(const fs::path &path, const std::string &text)
    {
        std::ofstream(path) << text;
    }

    /// parseCommandLine() of `arguments` (without the program name).
    ompl_dirt::benchmark_tool::CommandLine parse(std::vector<std::string> arguments)
    {
        arguments.insert(arguments.begin(), "ompl_dirt_benchmark");
        std::vector<char *> argv;
        for (std::string &argument : arguments)
            argv.push_back(argument.data());
        return ompl_dirt::benchmark_tool::parseCommandLine(static_cast<int>(argv.size()), argv.data());
    }
}  // namespace

TEST(IniFileTest, KeepsSectionsEntriesAndLines)
{
    const auto file = parseIni("; note\n[a]\r\nx = 1 \n  y=two words # comment\n[ b ]\nz =\n", "f.cfg");
    ASSERT_EQ(file.sections.size(), 2u);
    EXPECT_EQ(file.sections[0].name, "a");
    EXPECT_EQ(file.sections[0].line, 2u);
    ASSERT_EQ(file.sections[0].entries.size(), 2u);
    EXPECT_EQ(file.sections[0].entries[0].key, "x");
    EXPECT_EQ(file.sections[0].entries[0].value, "1");
    EXPECT_EQ(file.sections[0].entries[1].value, "two words");
    EXPECT_EQ(file.sections[0].entries[1].line, 4u);
    EXPECT_EQ(file.sections[1].name, "b");
    EXPECT_EQ(file.sections[1].entries[0].value, "");
    EXPECT_EQ(file.at(6), "f.cfg:6");
}

TEST(IniFileTest, RejectsWhatIsNotIni)
{
    const auto message = [](const std::string &text) { return usageErrorOf([&] { parseIni(text, "f.cfg"); }); };
    EXPECT_EQ(message("x = 1\n"), "f.cfg:1: x: a key before the first section; put it under [problem], [benchmark] "
                                  "or [planner]");
    EXPECT_EQ(message("[a]\njust words\n"), "f.cfg:2: expected 'key = value' or '[section]', found 'just words'");
    EXPECT_EQ(message("[a\n"), "f.cfg:1: expected '[section]', found '[a'");
    EXPECT_EQ(message("[ ]\n"), "f.cfg:1: a section without a name, '[ ]'");
    EXPECT_EQ(message("[a]\n= 3\n"), "f.cfg:2: a value without a key, '= 3'");
    EXPECT_EQ(message(std::string("[a]\nx = 1\0\n", 11)), "f.cfg:2: a NUL byte: not a text file");
}

TEST(BenchmarkConfigTest, ReadsProblemsBenchmarkAndPlanners)
{
    const bm::BenchmarkOptions o = read(kPaperLike);
    ASSERT_EQ(o.problems.size(), 2u);
    EXPECT_EQ(o.problems[0].name, "Greedy");
    EXPECT_EQ(o.problems[0].world, "Greedy");
    EXPECT_EQ(o.problems[0].origin, "dir/test.cfg:4: world");
    EXPECT_EQ(o.problems[1].name, "");
    EXPECT_EQ(o.problems[1].world, "Explore");  // no file dir/Explore: the embedded world
    EXPECT_EQ(o.problems[1].poses.startX, 1.5);
    EXPECT_FALSE(o.problems[1].poses.startY.has_value());

    EXPECT_EQ(o.runs, 7u);
    EXPECT_EQ(o.iterations, 1234u);
    EXPECT_EQ(o.seed, 3u);
    EXPECT_EQ(o.problem.vehicle.integrator, ompl_dirt::Integrator::Euler);
    EXPECT_EQ(o.maxTime, 12.0);
    EXPECT_EQ(o.memoryLimit, 500.0);
    EXPECT_EQ(o.log, "test.log");  // no output: the current directory, named after the file
    EXPECT_EQ(o.configurationFile, "dir/test.cfg");
    EXPECT_EQ(o.configurationText, kPaperLike);

    ASSERT_EQ(o.instances.size(), 4u);
    EXPECT_EQ(o.planners, (std::vector<std::string>{"dirt", "sst", "rrt"}));
    EXPECT_EQ(o.instances[0].kind, "dirt");
    EXPECT_EQ(o.instances[0].sampler, "curated");
    EXPECT_TRUE(o.instances[0].parameters.empty());
    EXPECT_EQ(o.instances[0].origin, "dir/test.cfg:19");
    // A parameter belongs to the latest planner of its kind: the SST declared before the second DIRT.
    EXPECT_EQ(o.instances[1].kind, "sst");
    ASSERT_EQ(o.instances[1].parameters.size(), 1u);
    EXPECT_EQ(o.instances[1].parameters[0].text(), "sst.selection_radius=0.5");
    EXPECT_EQ(o.instances[1].parameterOrigins[0], "dir/test.cfg:24");
    EXPECT_EQ(o.instances[2].sampler, "random");
    EXPECT_EQ(o.instances[2].parameters[0].text(), "dirt.blossom_number=10");
    EXPECT_EQ(o.instances[3].name, "MyRRT");
}

TEST(BenchmarkConfigTest, BuildsNamedPlannersInFileOrder)
{
    const bm::BenchmarkOptions o = read(kPaperLike);
    const std::vector<bm::WorldEntry> worlds = bm::loadWorlds(o);
    ASSERT_EQ(worlds.size(), 2u);
    ompl_dirt::TreadedVehicleProblem problem(worlds[0].world, o.problem);
    bm::PlannerSet set;
    bm::addDirtPlanners(o, problem, ompl_dirt::treadedSamplerRegistry(problem, o.models), 1.0, set);
    bm::addTimedPlanners(o, problem, 1.0, set);
    EXPECT_EQ(set.names, (std::vector<std::string>{"DIRT-Curated", "DIRT-Random[blossom_number=10]",
                                                   "SST[selection_radius=0.5]", "MyRRT"}));
    EXPECT_EQ(ompl_dirt::describePlannerParameters(set.parameters),
              "dirt.blossom_number=10, sst.selection_radius=0.5");
    EXPECT_NO_THROW(bm::checkBeforeRunning(o, worlds[0]));
}

TEST(BenchmarkConfigTest, UnknownSectionsAndKeysNameFileLineAndKey)
{
    EXPECT_EQ(errorOf("[problem]\nworld = Greedy\n[planner]\ndirt =\n[plot]\nx = 1\n"),
              "dir/test.cfg:5: [plot]: unknown section (expected [problem], [benchmark] or [planner])");
    EXPECT_EQ(errorOf("[problem]\nworld = Greedy\nrobot = car.dae\n[planner]\ndirt =\n"),
              "dir/test.cfg:3: robot: unknown key in [problem] (known: name, world, start.x, start.y, start.theta, "
              "goal.x, goal.y, goal.radius, goal.theta, goal.heading_tolerance, unknown_is_free)");
    EXPECT_NE(errorOf(withPlanners("[benchmark]\nsave_paths = all\n[planner]\ndirt =\n"))
                  .find("dir/test.cfg:4: save_paths: unknown key in [benchmark] (known: time_limit,"),
              std::string::npos);
    EXPECT_NE(errorOf(withPlanners("[planner]\nprm =\n"))
                  .find("dir/test.cfg:4: prm: unknown key in [planner] (expected a planner, dirt, sst, sst-ompl, rrt"),
              std::string::npos);
    EXPECT_EQ(errorOf(withPlanners("[planner]\ndirt =\nproblem.sampler = uniform\n")).substr(0, 39),
              "dir/test.cfg:5: problem.sampler: unknow");
}

TEST(BenchmarkConfigTest, BadValuesNameFileLineAndKey)
{
    EXPECT_EQ(errorOf(withPlanners("[benchmark]\nrun_count = 0\n[planner]\ndirt =\n")),
              "dir/test.cfg:4: run_count: '0' is not an integer from 1 to 1000");
    EXPECT_EQ(errorOf(withPlanners("[benchmark]\ntime_limit = fast\n[planner]\ndirt =\n")),
              "dir/test.cfg:4: time_limit: 'fast' is not a number > 0 and <= 1e+06");
    EXPECT_EQ(errorOf(withPlanners("[benchmark]\nintegrator = midpoint\n[planner]\ndirt =\n")),
              "dir/test.cfg:4: integrator: unknown integrator 'midpoint' (expected rk4 or euler)");
    EXPECT_EQ(errorOf(withPlanners("[benchmark]\noutput = no_such_dir\n[planner]\ndirt =\n")),
              "dir/test.cfg:4: output: no directory 'dir/no_such_dir' for the logs");
    EXPECT_EQ(errorOf("[problem]\nworld = Greedy\ngoal.x = nan\n[planner]\ndirt =\n"),
              "dir/test.cfg:3: goal.x: 'nan' is not a number from -1e+09 to 1e+09");
    EXPECT_EQ(errorOf(withPlanners("[planner]\ndirt =\ndirt.maneuver_sampler = clever\n")).substr(0, 61),
              "dir/test.cfg:5: dirt.maneuver_sampler: unknown sampler 'cleve");
    EXPECT_EQ(errorOf(withPlanners("[planner]\ndirt =\ndirt.configuration = fast\n")),
              "dir/test.cfg:5: dirt.configuration: unknown configuration 'fast' (expected one of: default, classic, "
              "parity)");
    EXPECT_EQ(errorOf(withPlanners("[planner]\ndirt = yes\n")).substr(0, 55),
              "dir/test.cfg:4: dirt: a planner line takes no value ('d");
    EXPECT_EQ(errorOf(withPlanners("[planner]\ndirt =\ndirt.max_iterations = 5\n")),
              "dir/test.cfg:5: dirt.max_iterations: DIRT's iteration budget is [benchmark] iterations, which the "
              "experiment records");
    EXPECT_EQ(errorOf(withPlanners("[benchmark]\niterations = 100\ntime_budget = 1\n[planner]\ndirt =\n")),
              "dir/test.cfg:5: time_budget gives every planner the same wall time: it cannot be combined with "
              "iterations (line 4)");
}

TEST(BenchmarkConfigTest, MissingSectionsAndWorlds)
{
    EXPECT_EQ(errorOf("[benchmark]\nrun_count = 2\n[planner]\ndirt =\n"),
              "dir/test.cfg: no [problem] section: add one with 'world = FILE_OR_NAME' per world to benchmark");
    EXPECT_EQ(errorOf("[problem]\nworld = Greedy\n"),
              "dir/test.cfg: no [planner] section: add one with a line per planner, e.g. 'dirt ='");
    EXPECT_EQ(errorOf("[problem]\nworld = Greedy\n[planner]\n"),
              "dir/test.cfg: [planner] names no planner: add a line per planner, e.g. 'dirt =' (planners: dirt, "
              "sst, sst-ompl, rrt)");
    EXPECT_EQ(errorOf("[problem]\nname = g\n[planner]\ndirt =\n"),
              "dir/test.cfg:1: [problem] without a world: add 'world = FILE_OR_NAME' (a world file or Greedy, "
              "Explore)");
}

TEST(BenchmarkConfigTest, RepeatedKeysAndParametersBeforeTheirPlanner)
{
    EXPECT_EQ(errorOf(withPlanners("[benchmark]\nseed = 1\nseed = 2\n[planner]\ndirt =\n")),
              "dir/test.cfg:5: seed: given twice (first at line 4)");
    EXPECT_EQ(errorOf("[problem]\nworld = Greedy\nworld = Explore\n[planner]\ndirt =\n"),
              "dir/test.cfg:3: world: given twice (first at line 2)");
    EXPECT_EQ(errorOf(withPlanners("[planner]\nsst.selection_radius = 0.5\nsst =\n")),
              "dir/test.cfg:4: sst.selection_radius: comes before any 'sst =' line: a parameter is for the planner "
              "above it");
    EXPECT_EQ(errorOf(withPlanners("[planner]\nsst =\nsst.goal_bias = 0.1\nsst.goal_bias = 0.2\n")),
              "dir/test.cfg:6: sst.goal_bias: given twice for the planner of dir/test.cfg:4 (first at line 5)");
}

TEST(BenchmarkConfigTest, DuplicatePlannerNamesAreRefused)
{
    // Given names: found while reading.
    EXPECT_EQ(errorOf(withPlanners("[planner]\ndirt =\ndirt.name = A\nsst =\nsst.name = A\n")),
              "dir/test.cfg:7: sst.name: the planner name A is also that of the planner of dir/test.cfg:4");
    EXPECT_EQ(checkErrorOf(withPlanners("[planner]\nsst =\nrrt =\nrrt.name = SST\n")),
              "dir/test.cfg:6: rrt.name: the planner name SST is taken by an earlier planner");
    EXPECT_EQ(errorOf("[problem]\nname = a\nworld = Greedy\n[problem]\nworld = Explore\nname = a\n[planner]\ndirt =\n"),
              "dir/test.cfg:6: name: the experiment name a is also that of the [problem] of dir/test.cfg:2");
    // Names made of the settings: found when the planners are built, before anything runs.
    EXPECT_EQ(checkErrorOf(withPlanners("[planner]\ndirt =\ndirt =\n")),
              "dir/test.cfg:5: dirt: the planner name DIRT-Random is taken by an earlier planner; give this one "
              "another with dirt.name=NAME or other parameters");
}

TEST(BenchmarkConfigTest, ParametersThePlannerRefusesNameTheirLine)
{
    const std::string pruning = checkErrorOf(withPlanners("[planner]\ndirt =\ndirt.pruning = maybe\n"));
    EXPECT_EQ(pruning.substr(0, 44), "dir/test.cfg:5: dirt.pruning: DIRT's pruning");
    EXPECT_NE(pruning.find("'maybe' is not 0, 1, true or false"), std::string::npos) << pruning;
    EXPECT_EQ(checkErrorOf(withPlanners("[planner]\nrrt =\nrrt.range = 3\n")).substr(0, 55),
              "dir/test.cfg:5: rrt.range: unknown parameter 'range' fo");
}

TEST(BenchmarkConfigTest, WorldsAreFilesNextToTheConfigurationOrEmbeddedOnes)
{
    const fs::path directory = scratch("worlds");
    // Two world files without a name line: two experiments named after the files, not two "unnamed" that merge.
    const std::string world = "format ompl_dirt_world 1\nbounds -10 -10 30 30\nstart 0 0 0 0 0\ngoal 20 20 0.5\n";
    fs::create_directories(directory / "a");
    writeFile(directory / "a" / "open.world", world);
    writeFile(directory / "open.world", world);
    writeFile(directory / "c.cfg", "[problem]\nworld = a/open.world\n[problem]\nworld = open.world\n"
                                   "[problem]\nworld = open.world\ngoal.x = 15\n[problem]\nname = my world\n"
                                   "world = Greedy\n[planner]\ndirt =\n");
    bm::BenchmarkOptions o;
    ompl_dirt::benchmark_tool::readBenchmarkConfig((directory / "c.cfg").string(), o);
    EXPECT_EQ(o.problems[0].world, (directory / "a" / "open.world").string());
    const std::vector<bm::WorldEntry> worlds = bm::loadWorlds(o);
    ASSERT_EQ(worlds.size(), 4u);
    EXPECT_EQ(worlds[0].world.name, "open");
    EXPECT_EQ(worlds[1].world.name, "open-2");
    EXPECT_EQ(worlds[2].world.name, "open-3");
    EXPECT_EQ(worlds[2].world.goalCentre.x, 15.0);
    EXPECT_EQ(worlds[3].world.name, "my_world");  // ompl_benchmark_statistics keeps an experiment name's last word
    EXPECT_EQ(worlds[1].slug, "open-2");
    EXPECT_NE(worlds[0].slug, worlds[1].slug);

    writeFile(directory / "bad.cfg", "[problem]\nworld = open.world\ngoal.x = 500\n[planner]\ndirt =\n");
    const std::string outside = loadErrorOf(directory / "bad.cfg");
    EXPECT_EQ(outside.rfind((directory / "bad.cfg").string() + ":2: world: ", 0), 0u) << outside;
    writeFile(directory / "missing.cfg", "[problem]\nworld = nowhere.world\n[planner]\ndirt =\n");
    EXPECT_EQ(loadErrorOf(directory / "missing.cfg"),
              (directory / "missing.cfg").string() +
                  ":2: world: no world file 'nowhere.world' (nor an embedded world of that name: Greedy, Explore)");
}

TEST(BenchmarkConfigTest, FlagsOverrideTheFile)
{
    const fs::path directory = scratch("flags");
    const fs::path config = directory / "p.cfg";
    writeFile(config, kPaperLike);
    const bm::BenchmarkOptions file = parse({"--config", config.string()}).options;
    EXPECT_EQ(file.runs, 7u);
    EXPECT_EQ(file.instances.size(), 4u);
    EXPECT_EQ(file.log, "p.log");
    EXPECT_EQ(file.commandLine, "--config " + config.string());

    const bm::BenchmarkOptions o = parse({"--config", config.string(), "--runs", "2", "--world", "Explore", "--seed",
                                          "9", "--log", (directory / "x.log").string(), "--param",
                                          "dirt.blossom_number=3", "--mem-limit", "64", "--quiet"})
                                       .options;
    EXPECT_EQ(o.runs, 2u);
    EXPECT_EQ(o.seed, 9u);
    EXPECT_EQ(o.iterations, 1234u);  // kept from the file
    ASSERT_EQ(o.problems.size(), 1u);
    EXPECT_EQ(o.problems[0].world, "Explore");
    EXPECT_EQ(o.log, (directory / "x.log").string());
    // --param goes over every DIRT of the file, after the file's own parameters.
    ompl_dirt::TreadedVehicleProblem problem(bm::loadWorlds(o).front().world, o.problem);
    bm::PlannerSet set;
    bm::addDirtPlanners(o, problem, ompl_dirt::treadedSamplerRegistry(problem, o.models), 1.0, set);
    EXPECT_EQ(set.names, (std::vector<std::string>{"DIRT-Curated[blossom_number=3]",
                                                   "DIRT-Random[blossom_number=3]"}));
    EXPECT_EQ(ompl_dirt::describePlannerParameters(set.parameters), "dirt.blossom_number=3");
    EXPECT_EQ(o.memoryLimit, 64.0);
    EXPECT_TRUE(o.quiet);

    // --planners, --sampler and --dirt-config replace the file's planners.
    const bm::BenchmarkOptions flags = parse({"--config", config.string(), "--sampler", "random"}).options;
    EXPECT_TRUE(flags.instances.empty());
    EXPECT_EQ(flags.planners, (std::vector<std::string>{"dirt", "sst", "rrt"}));
    EXPECT_EQ(bm::plannerInstances(flags).size(), 3u);

    // --iterations over the file's time_budget.
    writeFile(directory / "t.cfg", "[problem]\nworld = Greedy\n[benchmark]\ntime_budget = 2\n[planner]\ndirt =\n");
    EXPECT_TRUE(parse({"--config", (directory / "t.cfg").string()}).options.timeBudget.has_value());
    EXPECT_FALSE(parse({"--config", (directory / "t.cfg").string(), "--iterations", "10"}).options.timeBudget);

    // --time-factor over the file's fixed budget; the flags' maneuver lengths over the file's.
    writeFile(directory / "b.cfg", "[problem]\nworld = Greedy\n[benchmark]\nbudget = 5\nmin_steps = 60\n"
                                   "[planner]\ndirt =\nsst =\n");
    const std::string b = (directory / "b.cfg").string();
    const bm::BenchmarkOptions factor = parse({"--config", b, "--time-factor", "2", "--max-steps", "100"}).options;
    EXPECT_FALSE(factor.budget.has_value());
    EXPECT_EQ(factor.timeFactor, 2.0);
    EXPECT_EQ(factor.problem.minControlSteps, 60u);
    EXPECT_EQ(factor.problem.maxControlSteps, 100u);
    EXPECT_EQ(usageErrorOf([&] { parse({"--config", b}); }), b + ": [benchmark] min_steps (60) exceeds max_steps (50)");

    // --param for a planner the file does not run.
    const std::string t = (directory / "t.cfg").string();
    EXPECT_EQ(usageErrorOf([&] { parse({"--config", t, "--param", "sst.goal_bias=0.1"}); }),
              "--param: 'sst.goal_bias=0.1' is for sst, but the [planner] section of " + t + " runs dirt");
}

TEST(BenchmarkConfigTest, ConfigFlagErrors)
{
    const auto message = [](const std::vector<std::string> &arguments) {
        return usageErrorOf([&] { parse(arguments); });
    };
    EXPECT_EQ(message({"--config", "no_such.cfg"}), "--config: no configuration file 'no_such.cfg'");
    EXPECT_EQ(message({"--config", "parity"}),
              "--config: no configuration file 'parity'; DIRT's configurations are --dirt-config parity");
    EXPECT_EQ(message({"--config", testing::TempDir()}),
              "--config: no configuration file '" + testing::TempDir() + "'");
}
