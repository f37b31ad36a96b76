#include "experiment/BenchmarkLog.h"

#include "common/CommandLineSupport.h"
#include "experiment/Machine.h"
#include "ompl_dirt/util/Integers.h"

#include <ompl/util/Time.h>

#include <cctype>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>
#include <system_error>
#include <vector>

namespace ompl_dirt::benchmark
{
    namespace ot = ompl::tools;

    namespace
    {
        /// The log's lines in order, each failure naming the file and the line.
        class LogLines
        {
        public:
            explicit LogLines(const std::string &path) : path_(path), in_(path)
            {
                if (!in_) fail("cannot open the log");
            }

            [[noreturn]] void fail(const std::string &problem) const
            {
                throw BenchmarkLogError(path_ + ": line " + std::to_string(number_) + ": " + problem);
            }

            std::string next(const char *what)
            {
                std::string line;
                if (!std::getline(in_, line)) fail(std::string("the log ends where ") + what + " should be");
                ++number_;
                return line;
            }

            /// The text after `prefix` on the next line.
            std::string after(const std::string &prefix)
            {
                const std::string line = next(prefix.c_str());
                if (line.compare(0, prefix.size(), prefix) != 0)
                    fail("expected '" + prefix + "...', found '" + line + "'");
                return line.substr(prefix.size());
            }

            /// The number N of the next line "N<suffix>".
            unsigned long long count(const std::string &suffix)
            {
                const std::string line = next(suffix.c_str());
                const std::size_t digits = line.size() >= suffix.size() ? line.size() - suffix.size() : 0;
                const std::optional<unsigned long long> n =
                    parseWholeInteger<unsigned long long>(std::string_view(line).substr(0, digits));
                if (!n || line.substr(digits) != suffix)
                    fail("expected 'N" + suffix + "', found '" + line + "'");
                return *n;
            }

            /// The number of the next line "<number><suffix>", as the log's stream wrote it.
            double number(const std::string &suffix)
            {
                const std::string line = next(suffix.c_str());
                if (line.size() <= suffix.size() || line.compare(line.size() - suffix.size(), suffix.size(), suffix))
                    fail("expected '<number>" + suffix + "', found '" + line + "'");
                std::istringstream in(line.substr(0, line.size() - suffix.size()));
                double value = 0;
                if (!(in >> value) || !in.eof()) fail("expected '<number>" + suffix + "', found '" + line + "'");
                return value;
            }

            /// The text between a line "<<<|" and the next "|>>>".
            std::string block()
            {
                if (next("'<<<|'") != "<<<|") fail("expected '<<<|'");
                std::string text;
                for (;;)
                {
                    const std::string line = next("'|>>>'");
                    const std::string end = "|>>>";
                    if (line.size() >= end.size() && line.compare(line.size() - end.size(), end.size(), end) == 0)
                        return text + line.substr(0, line.size() - end.size());
                    text += line + "\n";
                }
            }

            /// "name = value" as name and value.
            std::pair<std::string, std::string> assignment()
            {
                const std::string line = next("a 'name = value' line");
                const std::size_t at = line.find(" = ");
                if (at == std::string::npos) fail("expected 'name = value', found '" + line + "'");
                return {line.substr(0, at), line.substr(at + 3)};
            }

        private:
            std::string path_;
            std::ifstream in_;
            unsigned long long number_ = 0;
        };

        /// `text` cut at every `separator`, the piece after the last one (empty in OMPL's lines) left out.
        std::vector<std::string> fields(const std::string &text, const std::string &separator)
        {
            std::vector<std::string> pieces;
            std::size_t start = 0;
            for (std::size_t at = text.find(separator); at != std::string::npos; at = text.find(separator, start))
            {
                pieces.push_back(text.substr(start, at - start));
                start = at + separator.size();
            }
            return pieces;
        }

        /// "Starting at" as time::as_string() writes it: local time "%F %T".
        ompl::time::point parseStartTime(LogLines &lines, const std::string &text)
        {
            std::tm tm{};
            std::istringstream in(text);
            in >> std::get_time(&tm, "%Y-%m-%d %H:%M:%S");
            if (in.fail()) lines.fail("expected a start time YYYY-MM-DD HH:MM:SS, found '" + text + "'");
            tm.tm_isdst = -1;
            return std::chrono::system_clock::from_time_t(std::mktime(&tm));
        }

        void readPlanner(LogLines &lines, ot::Benchmark::PlannerExperiment &planner)
        {
            planner.name = lines.next("a planner name");
            const unsigned long long common = lines.count(" common properties");
            for (unsigned long long k = 0; k < common; ++k) planner.common.insert(lines.assignment());
            std::vector<std::string> properties(lines.count(" properties for each run"));
            for (std::string &property : properties) property = lines.next("a run property name");
            const unsigned long long runs = lines.count(" runs");
            for (unsigned long long r = 0; r < runs; ++r)
            {
                const std::vector<std::string> values = fields(lines.next("a run"), "; ");
                if (values.size() != properties.size())
                    lines.fail("a run of " + std::to_string(values.size()) + " values, not " +
                               std::to_string(properties.size()));
                ot::Benchmark::RunProperties run;
                for (std::size_t k = 0; k < values.size(); ++k)
                    if (!values[k].empty())  // an empty field is a property this run does not have
                        run[properties[k]] = values[k];
                planner.runs.push_back(run);
            }

            std::string line = lines.next("'.' or the progress properties");
            if (line == ".") return;
            const std::string suffix = " progress properties for each run";
            if (line.size() <= suffix.size() || line.compare(line.size() - suffix.size(), suffix.size(), suffix))
                lines.fail("expected '.' or 'N" + suffix + "', found '" + line + "'");
            const std::optional<unsigned long long> names =
                parseWholeInteger<unsigned long long>(std::string_view(line).substr(0, line.size() - suffix.size()));
            if (!names || *names > 1000)
                lines.fail("expected 'N" + suffix + "', found '" + line + "'");
            planner.progressPropertyNames.resize(*names);
            for (std::string &name : planner.progressPropertyNames) name = lines.next("a progress property name");
            const unsigned long long progressRuns = lines.count(" runs");
            if (progressRuns != runs)
                lines.fail("progress of " + std::to_string(progressRuns) + " runs, not " + std::to_string(runs));
            for (unsigned long long r = 0; r < progressRuns; ++r)
            {
                ot::Benchmark::RunProgressData progress;
                for (const std::string &sample : fields(lines.next("a run's progress"), ";"))
                {
                    const std::vector<std::string> values = fields(sample, ",");
                    if (values.size() != planner.progressPropertyNames.size())
                        lines.fail("a progress sample of " + std::to_string(values.size()) + " values, not " +
                                   std::to_string(planner.progressPropertyNames.size()));
                    std::map<std::string, std::string> point;
                    for (std::size_t k = 0; k < values.size(); ++k) point[planner.progressPropertyNames[k]] = values[k];
                    progress.push_back(point);
                }
                planner.runsProgressData.push_back(progress);
            }
            if (lines.next("'.'") != ".") lines.fail("expected '.' after the planner's progress");
        }

        /// `log` with its first line "OMPL version <OMPL_VERSION>" naming the version of the OMPL macros when
        /// OMPL_VERSION is empty (Debian's): ompl_benchmark_statistics takes the line's last word as the version.
        std::string withOmplVersion(std::string log)
        {
            const std::string empty = "OMPL version \n";
            if (log.compare(0, empty.size(), empty) == 0)
                log.replace(0, empty.size(), "OMPL version " + omplVersion() + "\n");
            return log;
        }

        /// Holds an experiment for saveResultsToStream(), which writes the protected member exp_.
        class LogWriter : public ot::Benchmark
        {
        public:
            LogWriter(ompl::control::SimpleSetup &setup, const Experiment &experiment) : ot::Benchmark(setup)
            {
                exp_ = experiment;
            }
        };
    }  // namespace

    Experiment readBenchmarkLog(const std::string &path)
    {
        LogLines lines(path);
        Experiment experiment;
        lines.after("OMPL version");
        experiment.name = lines.after("Experiment ");
        const unsigned long long parameters = lines.count(" experiment properties");
        for (unsigned long long k = 0; k < parameters; ++k) experiment.parameters.insert(lines.assignment());
        experiment.host = lines.after("Running on ");
        experiment.startTime = parseStartTime(lines, lines.after("Starting at "));
        experiment.setupInfo = lines.block();
        experiment.cpuInfo = lines.block();
        experiment.seed = static_cast<std::uint_fast32_t>(lines.count(" is the random seed"));
        experiment.maxTime = lines.number(" seconds per run");
        experiment.maxMem = lines.number(" MB per run");
        experiment.runCount = static_cast<unsigned int>(lines.count(" runs per planner"));
        experiment.totalDuration = lines.number(" seconds spent to collect the data");
        if (lines.next("the enum types") != "1 enum type") lines.fail("expected '1 enum type'");
        lines.after("status|");
        experiment.planners.resize(lines.count(" planners"));
        for (ot::Benchmark::PlannerExperiment &planner : experiment.planners) readPlanner(lines, planner);
        return experiment;
    }

    void writeBenchmarkLog(const std::string &path, const Experiment &experiment, ompl::control::SimpleSetup &setup)
    {
        const LogWriter writer(setup, experiment);
        const std::string temporary = path + ".tmp";
        cli::writeOutputFile(temporary, "the log", [&writer](std::ostream &out) {
            std::ostringstream text;
            if (!writer.saveResultsToStream(text))
                return false;
            out << withOmplVersion(text.str());
            return static_cast<bool>(out);
        });
        std::error_code error;
        std::filesystem::rename(temporary, path, error);
        if (error)
            throw std::runtime_error("cannot rename the log '" + temporary + "' to '" + path + "': " + error.message());
    }
}  // namespace ompl_dirt::benchmark
