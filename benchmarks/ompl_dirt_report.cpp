// ompl_dirt_report: the DIRT paper's comparison table, as Markdown, and SVG plots, from the SQLite database that
// `ompl_benchmark_statistics -d DB LOG...` makes of ompl_dirt_benchmark's logs. Run with --help for the usage.
//
// The path of one report through this file: main() -> parseCommandLine() -> readDatabase() (experiments, runs,
// progress; grouped by experiment name, i.e. world, then planner) -> summarise() and totalEdgeOutcomes() per planner
// -> markdownFor() (with costOverTimeTable() and maneuverOutcomesTable()) -> plotBestCost() and plotSuccess() with
// SvgLinePlot. costOverTime() is the one reading of a run's best cost at time t, for the table and the plots alike.

#include "common/CommandLineSupport.h"

#include "ompl_dirt/io/SvgWriter.h"

#include <sqlite3.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
namespace cli = ompl_dirt::cli;

namespace
{
    using cli::kExitFailure, cli::kExitOk, cli::UsageError;

    constexpr const char *kProgram = "ompl_dirt_report";
    constexpr double kInfinity = std::numeric_limits<double>::infinity();
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    constexpr int kGridPoints = 200;  // time grid of the plots

    // ---- SQLite ---------------------------------------------------------------------------------------------

    /// A read-only connection. Owns the handle; movable, not copyable.
    class Database
    {
    public:
        explicit Database(const std::string &path) : path_(path)
        {
            sqlite3 *handle = nullptr;
            const int rc = sqlite3_open_v2(path.c_str(), &handle, SQLITE_OPEN_READONLY, nullptr);
            db_.reset(handle);
            if (rc != SQLITE_OK)
                throw UsageError("cannot open '" + path + "': " + (handle ? sqlite3_errmsg(handle) : "out of memory"));
        }

        /// One row per result; every value as an optional double or text.
        class Statement
        {
        public:
            Statement(sqlite3 *db, const std::string &sql, const std::string &path)
            {
                sqlite3_stmt *statement = nullptr;
                if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK)
                {
                    const std::string message = sqlite3_errmsg(db);
                    sqlite3_finalize(statement);
                    throw UsageError("'" + path + "' is not an ompl_benchmark_statistics database (" + message + ")");
                }
                statement_.reset(statement);
            }
            bool step()
            {
                const int rc = sqlite3_step(statement_.get());
                if (rc == SQLITE_ROW)
                    return true;
                if (rc == SQLITE_DONE)
                    return false;
                throw UsageError(std::string("reading the database failed: ") +
                                 sqlite3_errmsg(sqlite3_db_handle(statement_.get())));
            }
            int columns() const
            {
                return sqlite3_column_count(statement_.get());
            }
            std::string name(int i) const
            {
                const char *n = sqlite3_column_name(statement_.get(), i);
                return n ? n : "";
            }
            /// NULL (OMPL's "inf" and missing values) as nullopt.
            std::optional<double> number(int i) const
            {
                if (sqlite3_column_type(statement_.get(), i) == SQLITE_NULL)
                    return std::nullopt;
                return sqlite3_column_double(statement_.get(), i);
            }
            std::string text(int i) const
            {
                const unsigned char *t = sqlite3_column_text(statement_.get(), i);
                return t ? reinterpret_cast<const char *>(t) : "";
            }

        private:
            struct Finalize
            {
                void operator()(sqlite3_stmt *s) const
                {
                    sqlite3_finalize(s);
                }
            };
            std::unique_ptr<sqlite3_stmt, Finalize> statement_;
        };

        Statement query(const std::string &sql) const
        {
            return Statement(db_.get(), sql, path_);
        }

        std::set<std::string> tables() const
        {
            std::set<std::string> names;
            Statement s = query("SELECT name FROM sqlite_master WHERE type = 'table'");
            while (s.step())
                names.insert(s.text(0));
            return names;
        }

        std::set<std::string> columns(const std::string &table) const
        {
            std::set<std::string> names;
            Statement s = query("PRAGMA table_info(" + table + ")");
            while (s.step())
                names.insert(s.text(1));
            return names;
        }

    private:
        struct Close
        {
            void operator()(sqlite3 *db) const
            {
                sqlite3_close(db);
            }
        };
        std::string path_;
        std::unique_ptr<sqlite3, Close> db_;
    };

    // ---- The data ----------------------------------------------------------------------------------------------

    /// What became of DIRT's candidate edges of one kind (DirtStatistics::EdgeOutcomes, logged as the run columns
    /// "<kind>_edges_accepted" etc.).
    struct EdgeOutcomes
    {
        unsigned long long accepted = 0, collision = 0, pruned = 0, branchAndBound = 0;

        unsigned long long tried() const
        {
            return accepted + collision + pruned + branchAndBound;
        }
        EdgeOutcomes &operator+=(const EdgeOutcomes &other)
        {
            accepted += other.accepted;
            collision += other.collision;
            pruned += other.pruned;
            branchAndBound += other.branchAndBound;
            return *this;
        }
    };

    /// One benchmark run. Missing values are NaN, "no solution" is +inf.
    struct Run
    {
        bool solved = false;   ///< exact solution at the end of the run
        double time = kNaN;    ///< wall time of the run (s)
        double duration = kInfinity;  ///< solution duration (s)
        double iterations = kNaN;
        double propagations = kNaN;  ///< propagation steps integrated; NaN when the planner does not log them
        double firstIterations = kNaN, firstTime = kNaN, firstCost = kNaN;
        double bestIterations = kNaN, bestCost = kNaN, bestTime = kNaN;
        std::vector<std::pair<double, double>> progress;  ///< (time, best cost or inf), by time
        std::optional<EdgeOutcomes> informedEdges, randomEdges;  ///< none for planners other than DIRT
    };

    /// A kind of DIRT's candidate edges: the prefix of its run columns and where a Run keeps it.
    struct EdgeKind
    {
        const char *name;
        std::optional<EdgeOutcomes> Run::*outcomes;
    };
    const EdgeKind kEdgeKinds[] = {{"informed", &Run::informedEdges}, {"random", &Run::randomEdges}};

    struct PlannerRuns
    {
        std::string name;  ///< without OMPL's "control_" prefix
        std::vector<Run> runs;
    };

    /// All runs of one experiment name (one world; ompl_dirt_benchmark logs DIRT's and the wall-time-budgeted
    /// planners' runs as two experiments of the same name).
    struct Experiment
    {
        std::string name;
        std::vector<PlannerRuns> planners;
        std::vector<std::map<std::string, std::string>> rows;  ///< the experiments table's rows of this name

        PlannerRuns &planner(const std::string &plannerName)
        {
            for (PlannerRuns &p : planners)
                if (p.name == plannerName)
                    return p;
            planners.push_back({plannerName, {}});
            return planners.back();
        }
        /// A column of the experiment rows: the first non-empty value.
        std::string value(const std::string &column) const
        {
            for (const auto &row : rows)
            {
                const auto it = row.find(column);
                if (it != row.end() && !it->second.empty())
                    return it->second;
            }
            return "";
        }
    };

    /// The columns accepted, collision, pruned, branch_and_bound of one edge kind, from `first` on; none when the
    /// run lacks one (not a DIRT run).
    std::optional<EdgeOutcomes> edgeOutcomesAt(const Database::Statement &s, int first)
    {
        const std::optional<double> accepted = s.number(first), collision = s.number(first + 1),
                                    pruned = s.number(first + 2), branchAndBound = s.number(first + 3);
        if (!accepted || !collision || !pruned || !branchAndBound)
            return std::nullopt;
        const auto count = [](double value) { return static_cast<unsigned long long>(value); };
        return EdgeOutcomes{count(*accepted), count(*collision), count(*pruned), count(*branchAndBound)};
    }

    std::vector<Experiment> readDatabase(const std::string &path)
    {
        std::error_code error;
        if (!fs::exists(path, error))
            throw UsageError("no database '" + path + "'");
        if (fs::is_directory(path, error))
            throw UsageError("'" + path + "' is a directory, not a database");
        const Database db(path);
        const std::set<std::string> tables = db.tables();
        for (const char *table : {"experiments", "plannerConfigs", "runs"})
            if (tables.count(table) == 0)
                throw UsageError("'" + path + "' is not an ompl_benchmark_statistics database (no table '" + table +
                                 "')");
        const std::set<std::string> runColumns = db.columns("runs");
        for (const char *column : {"solved", "time"})
            if (runColumns.count(column) == 0)
                throw UsageError("'" + path + "' is not an ompl_benchmark_statistics database (no column runs." +
                                 column + ")");

        std::vector<Experiment> experiments;
        std::map<long long, std::size_t> experimentOfId;
        {
            Database::Statement s = db.query("SELECT * FROM experiments ORDER BY id");
            while (s.step())
            {
                std::map<std::string, std::string> row;
                for (int i = 0; i < s.columns(); ++i)
                    if (s.name(i) != "setup")
                        row[s.name(i)] = s.text(i);
                const std::string name = row["name"];
                auto it = std::find_if(experiments.begin(), experiments.end(),
                                       [&name](const Experiment &e) { return e.name == name; });
                if (it == experiments.end())
                {
                    experiments.push_back({name, {}, {}});
                    it = experiments.end() - 1;
                }
                it->rows.push_back(row);
                experimentOfId[std::stoll(row["id"])] = static_cast<std::size_t>(it - experiments.begin());
            }
        }

        // Columns a benchmark log may lack (other tools' logs) are read as NULL.
        std::vector<std::string> wanted = {"solved",
                                           "time",
                                           "solution_duration",
                                           "iterations",
                                           "first_solution_iterations",
                                           "first_solution_time",
                                           "first_solution_cost",
                                           "best_solution_iterations",
                                           "best_solution_time",
                                           "best_solution_cost",
                                           "propagations"};
        const int firstEdgeColumn = 3 + static_cast<int>(wanted.size());
        for (const EdgeKind &kind : kEdgeKinds)
            for (const char *outcome : {"accepted", "collision", "pruned", "branch_and_bound"})  // as edgeOutcomesAt()
                wanted.push_back(std::string(kind.name) + "_edges_" + outcome);
        std::string select = "SELECT runs.id, runs.experimentid, plannerConfigs.name";
        for (const std::string &column : wanted)
            select += runColumns.count(column) ? ", runs." + column : ", NULL";
        select += " FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ORDER BY runs.id";

        struct Row
        {
            long long id;
            std::size_t experiment;
            std::string planner;
            Run run;
        };
        std::vector<Row> rows;
        std::map<long long, std::size_t> rowOfId;
        Database::Statement s = db.query(select);
        while (s.step())
        {
            const auto runId = s.number(0), experimentId = s.number(1);
            if (!runId || !experimentId || experimentOfId.count(static_cast<long long>(*experimentId)) == 0)
                continue;
            const auto value = [&s](int column, double none) { return s.number(column).value_or(none); };
            Run run;
            run.solved = value(3, 0) == 1.0;
            run.time = value(4, kNaN);
            run.duration = value(5, kInfinity);
            run.iterations = value(6, kNaN);
            run.firstIterations = value(7, kNaN);
            run.firstTime = value(8, kNaN);
            run.firstCost = value(9, kNaN);
            run.bestIterations = value(10, kNaN);
            run.bestTime = value(11, kNaN);
            run.bestCost = value(12, kNaN);
            run.propagations = value(13, kNaN);
            for (std::size_t k = 0; k < std::size(kEdgeKinds); ++k)
                run.*kEdgeKinds[k].outcomes = edgeOutcomesAt(s, firstEdgeColumn + 4 * static_cast<int>(k));
            rowOfId[static_cast<long long>(*runId)] = rows.size();
            rows.push_back({static_cast<long long>(*runId), experimentOfId[static_cast<long long>(*experimentId)],
                            cli::plannerLabel(s.text(2)), run});
        }
        if (rows.empty())
            throw UsageError("'" + path + "' holds no benchmark runs");

        if (tables.count("progress") != 0 && db.columns("progress").count("best_cost") != 0)
        {
            Database::Statement p = db.query("SELECT runid, time, best_cost FROM progress ORDER BY runid, time");
            while (p.step())
            {
                const auto runId = p.number(0), time = p.number(1);
                if (!runId || !time)
                    continue;
                const auto it = rowOfId.find(static_cast<long long>(*runId));
                if (it != rowOfId.end())
                    rows[it->second].run.progress.emplace_back(*time, p.number(2).value_or(kInfinity));
            }
        }
        for (Row &row : rows)
            experiments[row.experiment].planner(row.planner).runs.push_back(std::move(row.run));
        // Experiments without runs (e.g. an empty log) are left out.
        experiments.erase(std::remove_if(experiments.begin(), experiments.end(),
                                         [](const Experiment &e) { return e.planners.empty(); }),
                          experiments.end());
        return experiments;
    }

    // ---- Statistics ---------------------------------------------------------------------------------------------

    /// The time of the first exact solution of a run: the planner's own record (DIRT, SST, RRT as logged by
    /// ompl_dirt_benchmark), else the first finite "best cost" progress sample; +inf when the run did not solve,
    /// NaN when a solved run says nothing about it.
    double firstSolutionTime(const Run &run)
    {
        if (!run.solved)
            return kInfinity;
        if (std::isfinite(run.firstTime))
            return run.firstTime;
        for (const auto &[t, cost] : run.progress)
            if (std::isfinite(cost))
                return t;
        return kNaN;
    }

    double firstSolutionCost(const Run &run)
    {
        if (!run.solved)
            return kInfinity;
        if (std::isfinite(run.firstCost))
            return run.firstCost;
        for (const auto &[t, cost] : run.progress)
            if (std::isfinite(cost))
                return cost;
        return kNaN;
    }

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

    struct Summary
    {
        std::size_t runs = 0, solved = 0;
        double firstIterations, firstCost, finalIterations, finalCost;  ///< means over solved runs
        double medianFirstTime, medianFirstIterations, medianFirstCost, medianFinalCost;  ///< over all runs
        double iterationsPerSecond, propagationsPerSecond;
    };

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

    /// The outcomes of one edge kind summed over the runs that report them; none when no run does.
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

    /// The duration of the solution a run holds at each of the (ascending) times (+inf before its first): its
    /// progress samples and its exactly timed first and final solutions, the last one at or before t. From the
    /// end of the run on it is the solution the run ended with (solution_duration, what FinalSolnCost averages),
    /// so that a planner without progress samples still has its final cost, and every view of a finished run
    /// agrees with the main table.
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
        std::stable_sort(events.begin(), events.end(),
                         [](const auto &a, const auto &b) { return a.first < b.first; });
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

    /// The q-quantile, interpolated between neighbouring order statistics as cli::median() is (q = 0.5 is the
    /// median); +inf sorts above every number, so a quantile that falls among unsolved runs is +inf. NaN when
    /// `values` is empty or holds a NaN.
    double quantile(std::vector<double> values, double q)
    {
        if (values.empty() || std::any_of(values.begin(), values.end(), [](double v) { return std::isnan(v); }))
            return kNaN;
        std::sort(values.begin(), values.end());
        const double position = q * static_cast<double>(values.size() - 1);
        const std::size_t below = static_cast<std::size_t>(std::floor(position));
        const double fraction = position - static_cast<double>(below);
        if (below + 1 >= values.size() || fraction == 0)
            return values[below];
        // Interpolating towards +inf would give inf (or NaN from inf - inf); either way the quantile is unsolved.
        if (std::isinf(values[below + 1]))
            return values[below + 1];
        return values[below] + fraction * (values[below + 1] - values[below]);
    }

    // ---- Markdown -----------------------------------------------------------------------------------------------

    std::string fixed(double value, int decimals)
    {
        if (std::isnan(value))
            return "N/A";
        if (std::isinf(value))
            return "∞";
        return cli::formatFixed(value, decimals);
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

    std::string cpuModel(const std::string &cpuinfo)
    {
        std::istringstream in(cpuinfo);
        std::string line;
        while (std::getline(in, line))
            if (line.rfind("Model name:", 0) == 0)
            {
                std::string model = line.substr(line.find(':') + 1);
                model.erase(0, model.find_first_not_of(" \t"));
                return model;
            }
        return "";
    }

    std::string describeExperiment(const Experiment &experiment)
    {
        std::ostringstream out;
        const std::string iterations = experiment.value("iterationbudget");
        const std::string budget = experiment.value("walltimebudget");
        const std::string factor = experiment.value("timefactor");
        std::vector<std::string> dirt, timed;
        for (const PlannerRuns &p : experiment.planners)
            (p.name.rfind("DIRT", 0) == 0 ? dirt : timed).push_back(p.name);
        out << "Runs per planner: " << experiment.value("runcount") << ".";
        if (!dirt.empty() && !iterations.empty())
            out << " " << cli::join(dirt) << ": " << iterations << " iterations per run.";
        if (!timed.empty() && !budget.empty())
        {
            out << " " << cli::join(timed) << ": " << significant(std::stod(budget)) << " s of wall time per run";
            if (!factor.empty() && !experiment.value("meandirttime").empty() &&
                std::isfinite(std::stod(experiment.value("meandirttime"))))
                out << " (" << factor << " × the mean DIRT planning time)";
            out << ".";
        }
        if (!experiment.value("baseseed").empty())
            out << " Seeds " << experiment.value("baseseed") << "×1000+k for run k.";
        if (!experiment.value("integrator").empty())
            out << " Integrator " << experiment.value("integrator") << ", maneuvers of " << experiment.value("minsteps")
                << "–" << experiment.value("maxsteps") << " steps of " << experiment.value("propagationstep")
                << " s.";
        const std::string cpu = cpuModel(experiment.value("cpuinfo"));
        const std::string ompl = experiment.value("omplversion");
        out << " Host " << experiment.value("hostname") << (cpu.empty() ? "" : " (" + cpu + ")") << ", "
            << (ompl.empty() ? experiment.value("version") : "OMPL " + ompl);
        if (!experiment.value("buildtype").empty())
            out << ", " << experiment.value("buildtype") << " build";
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
                const double collisionFraction =
                    total->tried() == 0 ? kNaN
                                        : static_cast<double>(total->collision) / static_cast<double>(total->tried());
                rows << "| " << markdownText(planner.name) << " | " << kind.name << " | " << total->accepted << " | "
                     << total->collision << " | " << total->pruned << " | " << total->branchAndBound << " | "
                     << fixed(collisionFraction, 3) << " |\n";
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
               "invalid or the end state left the state space's bounds; pruned: a dominating region swallowed the new "
               "one; branch and bound: it could not beat the "
               "best solution any more. Collision fraction: the fraction of the tried edges (all four) that "
               "collided; N/A when none was tried.\n";
    }

    /// The longest wall time of the experiment's runs (s); 0 when no run has one.
    double longestRunTime(const Experiment &experiment)
    {
        double longest = 0;
        for (const PlannerRuns &planner : experiment.planners)
            for (const Run &run : planner.runs)
                if (std::isfinite(run.time))
                    longest = std::max(longest, run.time);
        return longest;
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
        md << "\nMean: over the runs with an exact solution by t. Median: over all runs, a run without one counting as "
              "∞ (— unless more than half have one). Solved: the runs with a solution by t, of all runs. A run's "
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

    struct PlotFiles
    {
        std::string bestCost, success;  ///< as linked from the Markdown
    };

    std::string markdownFor(const std::vector<Experiment> &experiments, const std::vector<PlotFiles> &plots)
    {
        std::ostringstream md;
        md << "# DIRT benchmark report\n";
        for (std::size_t e = 0; e < experiments.size(); ++e)
        {
            const Experiment &experiment = experiments[e];
            md << "\n## " << markdownText(experiment.name) << "\n\n";
            std::vector<Summary> summaries;
            for (const PlannerRuns &planner : experiment.planners)
                summaries.push_back(summarise(planner));
            // Databases from before the planners logged "propagations" (or of planners that do not) keep the
            // table they always had.
            const bool propagations = std::any_of(summaries.begin(), summaries.end(), [](const Summary &s) {
                return std::isfinite(s.propagationsPerSecond);
            });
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
                md << " Propagation steps/s: all propagation steps integrated (the run property \"propagations\") "
                      "over all run time, as for iterations/s.";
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
            if (e < plots.size())
                md << "\n![" << markdownText(experiment.name) << ": best cost over time](" << plots[e].bestCost
                   << ")\n![" << markdownText(experiment.name) << ": success over time](" << plots[e].success << ")\n";
        }
        return md.str();
    }

    // ---- SVG line plots -----------------------------------------------------------------------------------------

    /// A minimal self-contained SVG line plot: axes with ticks, optional log-scale x, one polyline per series
    /// (broken where a value is not finite) over an optional shaded band, a legend and caption lines under it.
    /// Copies its data.
    class SvgLinePlot
    {
    public:
        struct Series
        {
            std::string name;
            std::vector<std::pair<double, double>> points;  ///< (x, y); a non-finite y breaks the line
            /// Empty, or (low, high) at each point's x: a band in the series' colour, broken where low is not
            /// finite; a high of +inf runs off the top of the plot.
            std::vector<std::pair<double, double>> band;
        };

        SvgLinePlot(std::string title, std::string xLabel, std::string yLabel, bool logX)
          : title_(std::move(title)), xLabel_(std::move(xLabel)), yLabel_(std::move(yLabel)), logX_(logX)
        {
        }
        void add(Series series)
        {
            series_.push_back(std::move(series));
        }
        /// Fixes the y range (e.g. [0, 1] for rates); else it fits the data.
        void setYRange(double low, double high)
        {
            yRange_ = {low, high};
        }
        /// Lines of text under the legend, e.g. what the lines and bands are.
        void setCaption(std::vector<std::string> lines)
        {
            caption_ = std::move(lines);
        }

        void save(const std::string &path) const
        {
            std::ofstream out(path);
            out << render();
            if (!(out << std::flush))
                throw std::runtime_error("cannot write '" + path + "'");
        }

        std::string render() const
        {
            double xMin = kInfinity, xMax = -kInfinity, yMin = kInfinity, yMax = -kInfinity;
            const auto fitY = [&](double y) {
                if (std::isfinite(y))
                {
                    yMin = std::min(yMin, y);
                    yMax = std::max(yMax, y);
                }
            };
            for (const Series &s : series_)
                for (std::size_t k = 0; k < s.points.size(); ++k)
                {
                    const auto [x, y] = s.points[k];
                    if (!std::isfinite(x) || (logX_ && x <= 0))
                        continue;
                    xMin = std::min(xMin, x);
                    xMax = std::max(xMax, x);
                    fitY(y);
                    if (k < s.band.size())
                    {
                        fitY(s.band[k].first);
                        fitY(s.band[k].second);
                    }
                }
            if (!(xMin < xMax))
            {
                xMin = logX_ ? 1e-3 : 0;
                xMax = 1;
            }
            if (yRange_)
                std::tie(yMin, yMax) = *yRange_;
            else if (!(yMin <= yMax))
            {
                yMin = 0;
                yMax = 1;
            }
            const std::vector<double> yTicks = niceTicks(yMin, yMax);
            if (!yRange_)
            {
                yMin = std::min(yMin, yTicks.front());
                yMax = std::max(yMax, yTicks.back());
                if (yMin == yMax)
                    yMax = yMin + 1;
            }
            const double lx0 = logX_ ? std::log10(xMin) : xMin, lx1 = logX_ ? std::log10(xMax) : xMax;
            const auto px = [&](double x) {
                const double v = logX_ ? std::log10(x) : x;
                return kLeft + (v - lx0) / (lx1 - lx0) * kPlotWidth;
            };
            const auto py = [&](double y) { return kTop + (yMax - y) / (yMax - yMin) * kPlotHeight; };

            std::ostringstream svg;
            svg << std::fixed << std::setprecision(2);
            svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
                << "\" viewBox=\"0 0 " << kWidth << " " << kHeight
                << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
                << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
                << "<text x=\"" << kLeft + kPlotWidth / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"15\">"
                << xml(title_) << "</text>\n";
            // grid and ticks
            for (double y : yTicks)
            {
                if (y < yMin - 1e-12 || y > yMax + 1e-12)
                    continue;
                svg << "<line x1=\"" << kLeft << "\" y1=\"" << py(y) << "\" x2=\"" << kLeft + kPlotWidth << "\" y2=\""
                    << py(y) << "\" stroke=\"#e0e0e0\"/>\n"
                    << "<text x=\"" << kLeft - 6 << "\" y=\"" << py(y) + 4 << "\" text-anchor=\"end\">"
                    << tickLabel(y) << "</text>\n";
            }
            // On a log axis of many decades only the powers of ten are labelled, so that labels do not collide.
            const bool labelAll = !logX_ || std::log10(xMax / xMin) <= 3;
            for (double x : xTicks(xMin, xMax))
            {
                svg << "<line x1=\"" << px(x) << "\" y1=\"" << kTop << "\" x2=\"" << px(x) << "\" y2=\""
                    << kTop + kPlotHeight << "\" stroke=\"#e0e0e0\"/>\n";
                const double mantissa = logX_ ? x / std::pow(10.0, std::floor(std::log10(x) + 1e-9)) : 1;
                if (labelAll || std::fabs(mantissa - 1) < 1e-6)
                    svg << "<text x=\"" << px(x) << "\" y=\"" << kTop + kPlotHeight + 16
                        << "\" text-anchor=\"middle\">" << tickLabel(x) << "</text>\n";
            }
            svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kPlotWidth << "\" height=\""
                << kPlotHeight << "\" fill=\"none\" stroke=\"black\"/>\n"
                << "<text x=\"" << kLeft + kPlotWidth / 2 << "\" y=\"" << kHeight - 12 << "\" text-anchor=\"middle\">"
                << xml(xLabel_) << (logX_ ? " (log scale)" : "") << "</text>\n"
                << "<text transform=\"translate(18," << kTop + kPlotHeight / 2
                << ") rotate(-90)\" text-anchor=\"middle\">" << xml(yLabel_) << "</text>\n";
            const auto colourOf = [](std::size_t i) { return kColours[i % (sizeof(kColours) / sizeof(kColours[0]))]; };
            const auto inX = [&](double x) { return std::isfinite(x) && !(logX_ && x <= 0) && x >= xMin && x <= xMax; };
            // The bands first, so that no band hides another series' line.
            for (std::size_t i = 0; i < series_.size(); ++i)
            {
                const Series &s = series_[i];
                std::vector<std::pair<double, std::pair<double, double>>> stretch;  // (x, (low, high)) on screen
                const auto flush = [&] {
                    if (stretch.size() >= 2)
                    {
                        svg << "<polygon fill=\"" << colourOf(i)
                            << "\" fill-opacity=\"0.15\" stroke=\"none\" points=\"";
                        for (const auto &[x, range] : stretch)
                            svg << x << "," << range.second << " ";
                        for (auto it = stretch.rbegin(); it != stretch.rend(); ++it)
                            svg << it->first << "," << it->second.first << " ";
                        svg << "\"/>\n";
                    }
                    stretch.clear();
                };
                for (std::size_t k = 0; k < s.points.size() && k < s.band.size(); ++k)
                {
                    const double x = s.points[k].first;
                    const auto [low, high] = s.band[k];
                    if (!inX(x) || !std::isfinite(low) || std::isnan(high))
                    {
                        flush();
                        continue;
                    }
                    stretch.push_back({px(x), {py(std::clamp(low, yMin, yMax)), py(std::clamp(high, yMin, yMax))}});
                }
                flush();
            }
            for (std::size_t i = 0; i < series_.size(); ++i)
            {
                const char *colour = colourOf(i);
                std::string points;
                const auto flush = [&] {
                    if (!points.empty())
                        svg << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\""
                            << points << "\"/>\n";
                    points.clear();
                };
                for (const auto &[x, y] : series_[i].points)
                {
                    if (!inX(x) || !std::isfinite(y))
                    {
                        flush();
                        continue;
                    }
                    std::ostringstream p;
                    p << std::fixed << std::setprecision(2) << px(x) << "," << py(std::clamp(y, yMin, yMax)) << " ";
                    points += p.str();
                }
                flush();
                const double ly = kTop + 10 + 20.0 * static_cast<double>(i);
                if (!series_[i].band.empty())
                    svg << "<rect x=\"" << kLeft + kPlotWidth + 15 << "\" y=\"" << ly - 6 << "\" width=\"25\" "
                        << "height=\"12\" fill=\"" << colour << "\" fill-opacity=\"0.15\"/>\n";
                svg << "<line x1=\"" << kLeft + kPlotWidth + 15 << "\" y1=\"" << ly << "\" x2=\""
                    << kLeft + kPlotWidth + 40 << "\" y2=\"" << ly << "\" stroke=\"" << colour
                    << "\" stroke-width=\"2\"/>\n"
                    << "<text x=\"" << kLeft + kPlotWidth + 46 << "\" y=\"" << ly + 4 << "\">" << xml(series_[i].name)
                    << "</text>\n";
            }
            for (std::size_t k = 0; k < caption_.size(); ++k)
                svg << "<text x=\"" << kLeft + kPlotWidth + 15 << "\" y=\""
                    << kTop + 34 + 20.0 * static_cast<double>(series_.size()) + 15.0 * static_cast<double>(k)
                    << "\" font-size=\"11\" fill=\"#555555\">" << xml(caption_[k]) << "</text>\n";
            svg << "</svg>\n";
            return svg.str();
        }

    private:
        static constexpr double kWidth = 800, kHeight = 460, kLeft = 70, kTop = 40, kPlotWidth = 560,
                                kPlotHeight = 360;
        static constexpr const char *kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                   "#9467bd", "#8c564b", "#e377c2", "#7f7f7f"};

        static std::string xml(const std::string &text)
        {
            return ompl_dirt::escapeXml(text);
        }

        static std::string tickLabel(double v)
        {
            std::ostringstream text;
            text << std::setprecision(4) << v;
            return text.str();
        }

        /// 1, 2 or 5 times a power of ten, about six ticks over [low, high].
        static std::vector<double> niceTicks(double low, double high)
        {
            if (!std::isfinite(low) || !std::isfinite(high))
                return {};
            // A range below the numbers' own resolution (two costs a rounding error apart) is treated as a point:
            // a step that small would not advance t below.
            if (!(high - low > 1e-9 * std::max({1.0, std::fabs(low), std::fabs(high)})))
            {
                const double pad = std::max(1.0, std::fabs(low) * 0.1);
                low -= pad;
                high += pad;
            }
            const double rough = (high - low) / 6;
            const double power = std::pow(10.0, std::floor(std::log10(rough)));
            double step = power;
            for (double m : {1.0, 2.0, 5.0, 10.0})
                if (m * power >= rough)
                {
                    step = m * power;
                    break;
                }
            std::vector<double> ticks;
            const double first = std::floor(low / step) * step, last = std::ceil(high / step) * step;
            for (int k = 0; k <= 20 && first + k * step <= last + step * 1e-9; ++k)
            {
                const double t = first + k * step;
                ticks.push_back(std::fabs(t) < step * 1e-9 ? 0.0 : t);
            }
            return ticks;
        }

        std::vector<double> xTicks(double low, double high) const
        {
            if (!logX_)
            {
                std::vector<double> ticks;
                for (double t : niceTicks(low, high))
                    if (t >= low && t <= high)
                        ticks.push_back(t);
                return ticks;
            }
            std::vector<double> ticks;
            const int first = static_cast<int>(std::floor(std::log10(low)));
            const int last = static_cast<int>(std::ceil(std::log10(high)));
            for (int e = first; e <= last; ++e)
                for (double m : {1.0, 2.0, 5.0})
                {
                    const double t = m * std::pow(10.0, e);
                    if (t >= low * (1 - 1e-9) && t <= high * (1 + 1e-9))
                        ticks.push_back(t);
                }
            return ticks;
        }

        std::string title_, xLabel_, yLabel_;
        bool logX_;
        std::optional<std::pair<double, double>> yRange_;
        std::vector<std::string> caption_;
        std::vector<Series> series_;
    };

    // ---- Plots of one experiment ------------------------------------------------------------------------------

    /// Log-spaced times from a little before the earliest first solution to the longest run.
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
                series.points.emplace_back(t, planner.runs.empty() ? kNaN
                                                                   : static_cast<double>(solved) /
                                                                         static_cast<double>(planner.runs.size()));
            }
            plot.add(series);
        }
        plot.save(path);
    }

    // ---- Command line ---------------------------------------------------------------------------------------------

    struct CommandLine
    {
        bool help = false;
        std::string database;
        std::string markdown;  ///< also write the Markdown here
        std::string plots;     ///< directory for the SVG plots; none when empty
    };

    void printHelp(std::ostream &out)
    {
        out << "Usage: " << kProgram << " DB [--markdown OUT.md] [--plots DIR]\n"
            << "\n"
            << "Reads DB, made by `ompl_benchmark_statistics -d DB LOG...` from ompl_dirt_benchmark's logs, and\n"
            << "prints per experiment (world) the DIRT paper's table as Markdown: NumSolns, FirstSolnIters,\n"
            << "FirstSolnCost, FinalSolnIters, FinalSolnCost, the median time to a first solution and the\n"
            << "iterations per second of each planner (and propagation steps per second, when the runs log\n"
            << "\"propagations\"); the best cost over time: per planner and time t of 0.01, 0.03, 0.1, ... s up to\n"
            << "the longest run, the mean / median (solved/runs) of the solution durations the runs hold at t; and\n"
            << "for DIRT the maneuver outcomes: how many of its informed and random candidate edges were accepted,\n"
            << "collided, were pruned or cut by branch and bound, summed over the runs (a note under each table says\n"
            << "which statistic each is).\n"
            << "\n"
            << "  --markdown OUT.md  also write the Markdown to OUT.md\n"
            << "  --plots DIR        write two SVG plots per experiment into DIR (created if missing):\n"
            << "                     <world>_best_cost.svg, the median over runs of the best solution's duration\n"
            << "                     over time, with a band from the runs' 25 % to 75 % quantile (a run without a\n"
            << "                     solution counting as infinite), and <world>_success.svg, the fraction of\n"
            << "                     runs with a solution by time t; the Markdown links them\n"
            << "  --help             print this help and exit\n"
            << "\n"
            << "Exit status: 0 report written; 1 an output file could not be written;\n"
            << "             2 bad command line, or DB missing or not such a database (one line on stderr).\n";
    }

    CommandLine parseCommandLine(int argc, char **argv)
    {
        CommandLine line;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const auto valueOf = [&](const std::string &flag) {
                if (i + 1 >= argc)
                    throw UsageError(flag + " needs a value (see --help)");
                const std::string value = argv[++i];
                if (value.empty())
                    throw UsageError(flag + ": empty path");
                return value;
            };
            if (arg == "--help" || arg == "-h")
                line.help = true;
            else if (arg == "--markdown")
                line.markdown = valueOf(arg);
            else if (arg == "--plots")
                line.plots = valueOf(arg);
            else if (arg.rfind("-", 0) == 0)
                throw UsageError("unknown option '" + arg + "' (see --help)");
            else if (line.database.empty())
                line.database = arg;
            else
                throw UsageError("more than one database: '" + line.database + "' and '" + arg + "'");
        }
        if (!line.help && line.database.empty())
            throw UsageError("no database given (usage: " + std::string(kProgram) +
                             " DB [--markdown OUT.md] [--plots DIR])");
        if (!line.markdown.empty())
            cli::requireParentDirectory("markdown", line.markdown);
        return line;
    }

    /// `target` as the Markdown file at `markdown` should link it.
    std::string linkFrom(const std::string &markdown, const fs::path &target)
    {
        if (markdown.empty())
            return target.generic_string();
        const fs::path from = fs::absolute(fs::path(markdown)).parent_path();
        const fs::path relative = fs::absolute(target).lexically_normal().lexically_relative(from.lexically_normal());
        return relative.empty() ? target.generic_string() : relative.generic_string();
    }

    int report(const CommandLine &line)
    {
        const std::vector<Experiment> experiments = readDatabase(line.database);
        std::vector<PlotFiles> plots;
        if (!line.plots.empty())
        {
            std::error_code error;
            fs::create_directories(line.plots, error);
            if (!fs::is_directory(line.plots))
                throw std::runtime_error("cannot create the plot directory '" + line.plots + "'");
            std::set<std::string> used;
            for (const Experiment &experiment : experiments)
            {
                const std::string base = cli::slugOf(experiment.name, "experiment");
                std::string slug = base;
                for (int i = 2; used.count(slug) != 0; ++i)
                    slug = base + "-" + std::to_string(i);
                used.insert(slug);
                const fs::path bestCost = fs::path(line.plots) / (slug + "_best_cost.svg");
                const fs::path success = fs::path(line.plots) / (slug + "_success.svg");
                const std::vector<double> grid = timeGrid(experiment);
                plotBestCost(experiment, grid, bestCost.string());
                plotSuccess(experiment, grid, success.string());
                plots.push_back({linkFrom(line.markdown, bestCost), linkFrom(line.markdown, success)});
            }
        }
        const std::string markdown = markdownFor(experiments, plots);
        std::cout << markdown;
        std::cout.flush();
        if (!line.markdown.empty())
        {
            std::ofstream out(line.markdown);
            out << markdown;
            if (!(out << std::flush))
                throw std::runtime_error("cannot write '" + line.markdown + "'");
        }
        return kExitOk;
    }
}  // namespace

int main(int argc, char **argv)
{
    return cli::runReportingErrors(kProgram, kExitFailure, [&] {
        const CommandLine line = parseCommandLine(argc, argv);
        if (line.help)
        {
            printHelp(std::cout);
            return kExitOk;
        }
        return report(line);
    });
}
