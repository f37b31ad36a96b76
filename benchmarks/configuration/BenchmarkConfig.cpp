#include "configuration/BenchmarkConfig.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/problem/VehicleFile.h"
#include "experiment/BenchmarkPlanners.h"
#include "ompl_dirt/session/PlanSession.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <system_error>
#include <vector>

namespace ompl_dirt::benchmark_tool
{
    namespace
    {
        namespace bm = benchmark;
        namespace fs = std::filesystem;
        using cli::UsageError;

        constexpr double kMaxCoordinate = 1e9;  // m: far beyond any world (kMaxWorldSide), still finite

        /// One entry of the file and where it is: every error about it names the file, the line and the key.
        class Entry
        {
        public:
            Entry(const IniFile &file, const IniEntry &entry) : file_(file), entry_(entry)
            {
            }

            const std::string &key() const
            {
                return entry_.key;
            }
            const std::string &value() const
            {
                return entry_.value;
            }
            std::string at() const
            {
                return file_.at(entry_.line);
            }

            [[noreturn]] void fail(const std::string &problem) const
            {
                throw UsageError(at() + ": " + entry_.key + ": " + problem);
            }

            /// parse(key), whose cli::UsageError "--<key>: ..." (the flag parsers' form) becomes fail("...").
            template <class Parse>
            auto parsed(Parse parse) const -> decltype(parse(std::string()))
            {
                try
                {
                    return parse(entry_.key);
                }
                catch (const UsageError &e)
                {
                    fail(cli::withoutFlag(e.what(), entry_.key));
                }
            }

            double number(double min, double max) const
            {
                return parsed([&](const std::string &key) { return cli::parseNumberInRange(key, value(), min, max); });
            }
            double positive(double max) const
            {
                return parsed([&](const std::string &key) { return cli::parsePositiveNumber(key, value(), max); });
            }
            unsigned long long integer(unsigned long long min, unsigned long long max) const
            {
                return parsed([&](const std::string &key) { return cli::parseInteger(key, value(), min, max); });
            }
            /// The value as a path: relative to the directory of the configuration file.
            std::string path() const
            {
                if (value().empty())
                    fail("empty path");
                const fs::path given(value());
                if (given.is_absolute())
                    return value();
                return (fs::path(file_.path).parent_path() / given).lexically_normal().string();
            }

        private:
            const IniFile &file_;
            const IniEntry &entry_;
        };

        /// The entries of one section, each key at most once.
        class KeySet
        {
        public:
            explicit KeySet(const IniFile &file) : file_(file)
            {
            }

            void add(const IniEntry &entry)
            {
                const auto [earlier, inserted] = lines_.emplace(entry.key, entry.line);
                if (!inserted)
                    Entry(file_, entry).fail("given twice (first at line " + std::to_string(earlier->second) + ")");
            }

            /// The line of `key`; nullopt when the section does not have it.
            std::optional<unsigned int> line(const std::string &key) const
            {
                const auto found = lines_.find(key);
                return found == lines_.end() ? std::nullopt : std::optional<unsigned int>(found->second);
            }

        private:
            const IniFile &file_;
            std::map<std::string, unsigned int> lines_;
        };

        [[noreturn]] void unknownKey(const Entry &entry, const std::string &section, const std::string &known)
        {
            entry.fail("unknown key in [" + section + "] (known: " + known + ")");
        }

        // ---- [problem] ---------------------------------------------------------------------------------------

        bm::ProblemSpec readProblem(const IniFile &file, const IniSection &section)
        {
            bm::ProblemSpec spec;
            KeySet keys(file);
            std::optional<unsigned int> worldLine;
            const std::map<std::string, std::optional<double> StartAndGoal::*> poses = {
                {"start.x", &StartAndGoal::startX}, {"start.y", &StartAndGoal::startY},
                {"start.theta", &StartAndGoal::startTheta}, {"goal.x", &StartAndGoal::goalX},
                {"goal.y", &StartAndGoal::goalY}, {"goal.theta", &StartAndGoal::goalTheta}};
            for (const IniEntry &raw : section.entries)
            {
                keys.add(raw);
                const Entry entry(file, raw);
                if (entry.key() == "name")
                {
                    if (entry.value().empty())
                        entry.fail("empty name");
                    spec.name = entry.value();
                    spec.nameOrigin = entry.at();
                }
                else if (entry.key() == "world")
                {
                    // A file next to the configuration file, else the text as the tools take --world: a file from
                    // the current directory or an embedded world's name.
                    const std::string path = entry.path();
                    std::error_code error;
                    spec.world = fs::exists(path, error) ? path : entry.value();
                    worldLine = raw.line;
                }
                else if (const auto pose = poses.find(entry.key()); pose != poses.end())
                    spec.poses.*(pose->second) = entry.number(-kMaxCoordinate, kMaxCoordinate);
                else if (entry.key() == "goal.radius")
                    spec.poses.goalRadius = entry.positive(kMaxCoordinate);
                else if (entry.key() == "goal.heading_tolerance")
                    spec.poses.goalHeadingTolerance = entry.number(1e-9, M_PI);
                else if (entry.key() == "unknown_is_free")
                    spec.maps.unknownIsFree = entry.integer(0, 1) == 1;
                else
                    unknownKey(entry, "problem", "name, world, start.x, start.y, start.theta, goal.x, goal.y, "
                                                 "goal.radius, goal.theta, goal.heading_tolerance, unknown_is_free");
            }
            if (!worldLine)
                throw UsageError(file.at(section.line) + ": [problem] without a world: add 'world = FILE_OR_NAME' "
                                 "(a world file or " + cli::join(defaultWorldNames()) + ")");
            spec.origin = file.at(*worldLine) + ": world";
            return spec;
        }

        // ---- [benchmark] -------------------------------------------------------------------------------------

        void readBenchmark(const IniFile &file, const std::vector<const IniSection *> &sections,
                           bm::BenchmarkOptions &o)
        {
            KeySet keys(file);
            std::optional<std::string> output;
            const std::string stem = fs::path(file.path).stem().string();
            // The vehicle file first, so that the section's integrator, min_steps and max_steps override it.
            for (const IniSection *section : sections)
                for (const IniEntry &raw : section->entries)
                    if (const Entry entry(file, raw); entry.key() == "vehicle")
                    {
                        try
                        {
                            o.problem = loadVehicleFile(entry.path(), o.problem);
                        }
                        catch (const VehicleFileError &e)
                        {
                            entry.fail(e.what());
                        }
                    }
            const std::vector<BenchmarkSetting> &settings = benchmarkSettings();
            for (const IniSection *section : sections)
                for (const IniEntry &raw : section->entries)
                {
                    keys.add(raw);
                    const Entry entry(file, raw);
                    const std::string &key = entry.key();
                    const auto setting = std::find_if(settings.begin(), settings.end(),
                                                      [&key](const BenchmarkSetting &s) { return key == s.key; });
                    if (key == "vehicle")
                        continue;  // read above
                    if (setting != settings.end())
                        entry.parsed([&](const std::string &name) { setting->set(o, name, entry.value()); });
                    else if (key == "output")
                    {
                        output = entry.path();
                        std::error_code error;
                        if (!fs::is_directory(*output, error))
                            entry.fail("no directory '" + *output + "' for the logs");
                    }
                    else if (key == "models")
                    {
                        o.models = learnedModels(entry.path());
                        o.modelsOrigin = entry.at() + ": models";
                    }
                    else
                    {
                        std::vector<std::string> known;
                        for (const BenchmarkSetting &s : settings)
                            known.push_back(s.key);
                        unknownKey(entry, "benchmark", cli::join(known) + ", output, vehicle, models");
                    }
                }
            if (const std::optional<unsigned int> timeBudget = keys.line("time_budget"))
                for (const BenchmarkSetting &setting : settings)
                    if (const std::optional<unsigned int> line = keys.line(setting.key);
                        line && setting.excludedByTimeBudget)
                        throw UsageError(file.at(std::max(*line, *timeBudget)) + ": " +
                                         timeBudgetConflict("time_budget", setting.key) + " (line " +
                                         std::to_string(std::min(*line, *timeBudget)) + ")");
            o.log = (output ? (fs::path(*output) / (stem + ".log")).string() : stem + ".log");
        }

        // ---- [planner] ---------------------------------------------------------------------------------------

        /// One "KIND.NAME = VALUE" line for `instance`: its sampler, configuration, name or a planner parameter.
        void readPlannerSetting(const Entry &entry, const std::string &name, bm::PlannerInstance &instance)
        {
            const bool dirt = instance.kind == "dirt";
            if (name == "name")
            {
                if (entry.value().empty())
                    entry.fail("empty name");
                instance.name = entry.value();
                instance.nameOrigin = entry.at();
            }
            else if (dirt && name == "maneuver_sampler")
            {
                const std::vector<std::string> samplers = cli::catalogSamplerNames();
                if (std::find(samplers.begin(), samplers.end(), entry.value()) == samplers.end())
                    entry.fail("unknown sampler '" + entry.value() + "' (expected one of: " + cli::join(samplers) +
                               ")");
                instance.sampler = entry.value();
            }
            else if (dirt && name == "configuration")
            {
                if (findDirtConfiguration(entry.value()) == nullptr)
                    entry.fail("unknown configuration '" + entry.value() + "' (expected one of: " +
                               cli::join(dirtConfigurationNames()) + ")");
                instance.configuration = entry.value();
            }
            else if (dirt && name == "max_iterations")
                entry.fail("DIRT's iteration budget is [benchmark] iterations, which the experiment records");
            else
            {
                instance.parameters.push_back({instance.kind, name, entry.value()});
                instance.parameterOrigins.push_back(entry.at());
            }
        }

        void readPlanners(const IniFile &file, const std::vector<const IniSection *> &sections,
                          bm::BenchmarkOptions &o)
        {
            const std::vector<std::string> kinds = plannerKindNames();
            std::vector<bm::PlannerInstance> instances;
            std::map<std::string, std::map<std::string, unsigned int>> settingLines;  // per instance: key -> line
            for (const IniSection *section : sections)
                for (const IniEntry &raw : section->entries)
                {
                    const Entry entry(file, raw);
                    if (std::find(kinds.begin(), kinds.end(), entry.key()) != kinds.end())
                    {
                        if (!entry.value().empty())
                            entry.fail("a planner line takes no value ('" + entry.key() + " ='); set its parameters "
                                       "as " + entry.key() + ".NAME = VALUE on the lines after it");
                        bm::PlannerInstance instance;
                        instance.kind = entry.key();
                        instance.origin = entry.at();
                        instances.push_back(instance);
                        continue;
                    }
                    const std::size_t dot = entry.key().find('.');
                    const std::string kind = entry.key().substr(0, dot);
                    if (dot == std::string::npos || std::find(kinds.begin(), kinds.end(), kind) == kinds.end())
                        entry.fail("unknown key in [planner] (expected a planner, " + cli::join(kinds) +
                                   ", or KIND.NAME = VALUE for a parameter of the planner above)");
                    const std::string name = entry.key().substr(dot + 1);
                    if (name.empty())
                        entry.fail("no parameter name after '" + kind + ".'");
                    // The latest planner of this kind, as OMPL.app's ompl_benchmark reads it.
                    const auto latest = std::find_if(instances.rbegin(), instances.rend(),
                                                     [&](const bm::PlannerInstance &p) { return p.kind == kind; });
                    if (latest == instances.rend())
                        entry.fail("comes before any '" + kind + " =' line: a parameter is for the planner above it");
                    const auto [earlier, inserted] = settingLines[latest->origin].emplace(name, raw.line);
                    if (!inserted)
                        entry.fail("given twice for the planner of " + latest->origin + " (first at line " +
                                   std::to_string(earlier->second) + ")");
                    readPlannerSetting(entry, name, *latest);
                }
            if (instances.empty())
                throw UsageError(file.path + ": [planner] names no planner: add a line per planner, e.g. 'dirt =' "
                                 "(planners: " + cli::join(kinds) + ")");
            // Names given with KIND.name: each once. Names made from the settings are checked when the planners
            // are built (checkBeforeRunning()), where the sampler's label is known.
            std::map<std::string, std::string> named;
            for (const bm::PlannerInstance &instance : instances)
                if (!instance.name.empty())
                {
                    const auto [earlier, inserted] = named.emplace(instance.name, instance.origin);
                    if (!inserted)
                        throw UsageError(instance.nameOrigin + ": " + instance.kind + ".name: the planner name " +
                                         instance.name + " is also that of the planner of " + earlier->second);
                }
            o.instances = instances;
            o.planners.clear();
            for (const bm::PlannerInstance &instance : instances)
                if (std::find(o.planners.begin(), o.planners.end(), instance.kind) == o.planners.end())
                    o.planners.push_back(instance.kind);
        }

        std::vector<const IniSection *> sectionsNamed(const IniFile &file, const std::string &name)
        {
            std::vector<const IniSection *> sections;
            for (const IniSection &section : file.sections)
                if (section.name == name)
                    sections.push_back(&section);
            return sections;
        }
    }  // namespace

    namespace
    {
        using Options = bm::BenchmarkOptions;

        /// Sets `field` to a number > 0 and <= `max`.
        template <class Field>
        std::function<void(Options &, const std::string &, const std::string &)> positive(Field Options::*field,
                                                                                          double max)
        {
            return [field, max](Options &o, const std::string &name, const std::string &value) {
                o.*field = cli::parsePositiveNumber(name, value, max);
            };
        }

        /// Sets `field` to an integer from `min` to `max`.
        template <class Field>
        std::function<void(Options &, const std::string &, const std::string &)>
        integer(Field Options::*field, unsigned long long min, unsigned long long max)
        {
            return [field, min, max](Options &o, const std::string &name, const std::string &value) {
                o.*field = static_cast<Field>(cli::parseInteger(name, value, min, max));
            };
        }
    }  // namespace

    const std::vector<BenchmarkSetting> &benchmarkSettings()
    {
        static const std::vector<BenchmarkSetting> settings = {
            {"max-time", "time_limit", positive(&Options::maxTime, 1e6)},
            {"mem-limit", "mem_limit", positive(&Options::memoryLimit, 1e12)},
            {"runs", "run_count", integer(&Options::runs, 1, bm::kMaxRuns)},
            {"iterations", "iterations", integer(&Options::iterations, 1, std::numeric_limits<unsigned int>::max()),
             true},
            {"seed", "seed", integer(&Options::seed, 1, bm::kMaxSeed)},
            // The command line sets these three with the problem flags, over a --vehicle file's values.
            {nullptr, "integrator",
             [](Options &o, const std::string &name, const std::string &value) {
                 o.problem.vehicle.integrator = cli::parseIntegrator(name, value);
             }},
            {"time-budget", "time_budget", positive(&Options::timeBudget, 1e6)},
            {"time-factor", "time_factor", positive(&Options::timeFactor, 1e6), true},
            {"budget", "budget", positive(&Options::budget, 1e6), true},
            {nullptr, "min_steps",
             [](Options &o, const std::string &name, const std::string &value) {
                 o.problem.minControlSteps = cli::parseControlSteps(name, value);
             }},
            {nullptr, "max_steps",
             [](Options &o, const std::string &name, const std::string &value) {
                 o.problem.maxControlSteps = cli::parseControlSteps(name, value);
             }},
            {"progress-interval", "progress_interval", positive(&Options::progressInterval, 10.0)},
        };
        return settings;
    }

    std::string timeBudgetConflict(const std::string &timeBudget, const std::string &other)
    {
        return timeBudget + " gives every planner the same wall time: it cannot be combined with " + other;
    }

    void applyBenchmarkConfig(const IniFile &file, bm::BenchmarkOptions &options)
    {
        for (const IniSection &section : file.sections)
            if (section.name != "problem" && section.name != "benchmark" && section.name != "planner")
                throw UsageError(file.at(section.line) + ": [" + section.name +
                                 "]: unknown section (expected [problem], [benchmark] or [planner])");
        const std::vector<const IniSection *> problems = sectionsNamed(file, "problem");
        if (problems.empty())
            throw UsageError(file.path + ": no [problem] section: add one with 'world = FILE_OR_NAME' per world to "
                             "benchmark");
        const std::vector<const IniSection *> planners = sectionsNamed(file, "planner");
        if (planners.empty())
            throw UsageError(file.path + ": no [planner] section: add one with a line per planner, e.g. 'dirt ='");

        options.problems.clear();
        std::map<std::string, std::string> names;  // an experiment name given twice would merge two worlds' runs
        for (const IniSection *section : problems)
        {
            options.problems.push_back(readProblem(file, *section));
            const bm::ProblemSpec &spec = options.problems.back();
            if (spec.name.empty())
                continue;
            const auto [earlier, inserted] = names.emplace(spec.name, spec.nameOrigin);
            if (!inserted)
                throw UsageError(spec.nameOrigin + ": name: the experiment name " + spec.name +
                                 " is also that of the [problem] of " + earlier->second);
        }
        readBenchmark(file, sectionsNamed(file, "benchmark"), options);
        readPlanners(file, planners, options);
        options.configurationFile = file.path;
        options.configurationText = file.text;
    }

    void readBenchmarkConfig(const std::string &path, bm::BenchmarkOptions &options)
    {
        applyBenchmarkConfig(readIniFile(path), options);
    }
}  // namespace ompl_dirt::benchmark_tool
