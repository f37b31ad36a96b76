#include "BenchmarkDatabase.h"

#include "SqliteDatabase.h"
#include "common/CommandLineSupport.h"

#include <algorithm>
#include <filesystem>
#include <initializer_list>
#include <iterator>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace ompl_dirt::report
{
    namespace
    {
        using cli::UsageError;
        namespace P = properties;

        /// A number of a Run, the run property it is read from, and its value when the run has none.
        struct NumberColumn
        {
            double Run::*field;
            const RunProperty *property;
            double none;
        };
        const NumberColumn kRunNumbers[] = {{&Run::time, &P::kTime, kNaN},
                                            {&Run::duration, &P::kSolutionDuration, kInfinity},
                                            {&Run::iterations, &P::kIterations, kNaN},
                                            {&Run::firstIterations, &P::kFirstSolutionIterations, kNaN},
                                            {&Run::firstTime, &P::kFirstSolutionTime, kNaN},
                                            {&Run::firstCost, &P::kFirstSolutionCost, kNaN},
                                            {&Run::bestIterations, &P::kBestSolutionIterations, kNaN},
                                            {&Run::bestTime, &P::kBestSolutionTime, kNaN},
                                            {&Run::bestCost, &P::kBestSolutionCost, kNaN},
                                            {&Run::propagations, &P::kPropagations, kNaN}};

        /// The four run properties of one edge kind, in the order edgeOutcomes() reads them.
        std::vector<const RunProperty *> outcomeProperties(const EdgeKind &kind)
        {
            const EdgeOutcomeProperties &p = *kind.properties;
            return {&p.accepted, &p.collision, &p.pruned, &p.branchAndBound};
        }

        /// The outcomes of one edge kind in the current row; none when the run lacks one (not a DIRT run).
        std::optional<EdgeOutcomes> edgeOutcomes(const SqliteDatabase::Statement &s, const EdgeKind &kind)
        {
            std::vector<unsigned long long> counts;
            for (const RunProperty *property : outcomeProperties(kind))
            {
                const std::optional<double> value = s.number(s.column(property->column()));
                if (!value)
                    return std::nullopt;
                counts.push_back(static_cast<unsigned long long>(*value));
            }
            EdgeOutcomes outcomes;
            outcomes.accepted = counts[0];
            outcomes.collision = counts[1];
            outcomes.pruned = counts[2];
            outcomes.branchAndBound = counts[3];
            return outcomes;
        }

        /// Throws the UsageError of a database without the table or column OMPL always writes.
        [[noreturn]] void notABenchmarkDatabase(const std::string &path, const std::string &what)
        {
            throw UsageError("'" + path + "' is not an ompl_benchmark_statistics database (no " + what + ")");
        }

        void requireColumns(const SqliteDatabase &db, const std::string &table,
                            std::initializer_list<std::string> columns)
        {
            const std::set<std::string> present = db.columns(table);
            for (const std::string &column : columns)
                if (present.count(column) == 0)
                    notABenchmarkDatabase(db.path(), "column " + table + "." + column);
        }

        /// The experiments table's rows (all columns but the long "setup"), grouped by name; `experimentOfId`
        /// maps each row's id to its group.
        std::vector<Experiment> readExperiments(const SqliteDatabase &db,
                                                std::map<long long, std::size_t> &experimentOfId)
        {
            std::vector<Experiment> experiments;
            SqliteDatabase::Statement s = db.query("SELECT * FROM experiments ORDER BY id");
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
            return experiments;
        }

        /// One row of the runs table.
        struct RunRow
        {
            long long id;
            std::size_t experiment;
            std::string planner;
            Run run;
        };

        std::vector<RunRow> readRuns(const SqliteDatabase &db, const std::map<long long, std::size_t> &experimentOfId)
        {
            // Run properties a benchmark log may lack (other tools' logs) are left out of the query and read as NULL.
            const std::set<std::string> runColumns = db.columns("runs");
            std::vector<std::string> wanted = {P::kSolved.column()};
            for (const NumberColumn &number : kRunNumbers)
                wanted.push_back(number.property->column());
            for (const EdgeKind &kind : kEdgeKinds)
                for (const RunProperty *property : outcomeProperties(kind))
                    wanted.push_back(property->column());
            std::string select =
                "SELECT runs.id AS id, runs.experimentid AS experimentid, plannerConfigs.name AS planner";
            for (const std::string &column : wanted)
                if (runColumns.count(column) != 0)
                    select += ", runs." + column + " AS " + column;
            select += " FROM runs JOIN plannerConfigs ON runs.plannerid = plannerConfigs.id ORDER BY runs.id";

            std::vector<RunRow> rows;
            SqliteDatabase::Statement s = db.query(select);
            const std::optional<int> idColumn = s.column("id"), experimentColumn = s.column("experimentid"),
                                     solvedColumn = s.column(P::kSolved.column());
            const int plannerColumn = *s.column("planner");
            std::vector<std::optional<int>> numberColumns;
            for (const NumberColumn &number : kRunNumbers)
                numberColumns.push_back(s.column(number.property->column()));
            while (s.step())
            {
                const auto runId = s.number(idColumn), experimentId = s.number(experimentColumn);
                if (!runId || !experimentId)
                    continue;
                const auto experiment = experimentOfId.find(static_cast<long long>(*experimentId));
                if (experiment == experimentOfId.end())
                    continue;
                Run run;
                run.solved = s.number(solvedColumn).value_or(0) == 1.0;
                for (std::size_t k = 0; k < std::size(kRunNumbers); ++k)
                    run.*kRunNumbers[k].field = s.number(numberColumns[k]).value_or(kRunNumbers[k].none);
                for (const EdgeKind &kind : kEdgeKinds)
                    run.*kind.outcomes = edgeOutcomes(s, kind);
                rows.push_back({static_cast<long long>(*runId), experiment->second,
                                cli::plannerLabel(s.text(plannerColumn)), run});
            }
            return rows;
        }

        /// The progress samples (time, best cost) of the runs in `rows`, when the database has them.
        void readProgress(const SqliteDatabase &db, std::vector<RunRow> &rows)
        {
            if (db.tables().count("progress") == 0 || db.columns("progress").count(P::kBestCost.column()) == 0)
                return;
            // OMPL's Benchmark samples the time (s, P::kTime) with every progress property.
            const std::string time = P::kTime.column(), bestCost = P::kBestCost.column();
            requireColumns(db, "progress", {"runid", time});
            std::map<long long, std::size_t> rowOfId;
            for (std::size_t i = 0; i < rows.size(); ++i)
                rowOfId[rows[i].id] = i;
            SqliteDatabase::Statement p =
                db.query("SELECT runid, " + time + ", " + bestCost + " FROM progress ORDER BY runid, " + time);
            const std::optional<int> runColumn = p.column("runid"), timeColumn = p.column(time),
                                     costColumn = p.column(bestCost);
            while (p.step())
            {
                const auto runId = p.number(runColumn), sampleTime = p.number(timeColumn);
                if (!runId || !sampleTime)
                    continue;
                const auto it = rowOfId.find(static_cast<long long>(*runId));
                if (it != rowOfId.end())
                    rows[it->second].run.progress.emplace_back(*sampleTime, p.number(costColumn).value_or(kInfinity));
            }
        }
    }  // namespace

    std::vector<Experiment> readBenchmarkDatabase(const std::string &path)
    {
        std::error_code error;
        if (!fs::exists(path, error))
            throw UsageError("no database '" + path + "'");
        if (fs::is_directory(path, error))
            throw UsageError("'" + path + "' is a directory, not a database");
        const SqliteDatabase db(path);
        const std::set<std::string> tables = db.tables();
        for (const char *table : {"experiments", "plannerConfigs", "runs"})
            if (tables.count(table) == 0)
                notABenchmarkDatabase(path, "table '" + std::string(table) + "'");
        requireColumns(db, "runs", {P::kSolved.column(), P::kTime.column(), "id", "experimentid", "plannerid"});
        requireColumns(db, "experiments", {"id", "name"});
        requireColumns(db, "plannerConfigs", {"id", "name"});

        std::map<long long, std::size_t> experimentOfId;
        std::vector<Experiment> experiments = readExperiments(db, experimentOfId);
        std::vector<RunRow> rows = readRuns(db, experimentOfId);
        if (rows.empty())
            throw UsageError("'" + path + "' holds no benchmark runs");
        readProgress(db, rows);
        for (RunRow &row : rows)
            experiments[row.experiment].planner(row.planner).runs.push_back(std::move(row.run));
        // Experiments without runs (e.g. an empty log) are left out.
        experiments.erase(std::remove_if(experiments.begin(), experiments.end(),
                                         [](const Experiment &e) { return e.planners.empty(); }),
                          experiments.end());
        return experiments;
    }
}  // namespace ompl_dirt::report
