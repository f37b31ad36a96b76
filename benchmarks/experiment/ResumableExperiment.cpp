#include "experiment/ResumableExperiment.h"

#include "common/CommandLineSupport.h"

#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>
#include <sstream>
#include <system_error>
#include <utility>
#include <vector>

namespace ompl_dirt::benchmark
{
    namespace ot = ompl::tools;
    namespace fs = std::filesystem;
    using cli::formatNumber;

    namespace
    {
        /// An experiment before its first run, as ompl::tools::Benchmark::benchmark() begins one: the header, and
        /// for each planner its name, parameters and progress property names, without runs.
        struct ExperimentStart
        {
            Experiment header;
            std::vector<ot::Benchmark::PlannerExperiment> planners;
        };

        ExperimentStart startExperiment(TreadedVehicleProblem &problem, const PlannerSet &set,
                                        const ExperimentPlan &plan)
        {
            ompl::control::SimpleSetup &setup = problem.setup();
            ExperimentStart start;
            Experiment &header = start.header;
            header.name = plan.name;
            header.parameters = plan.properties;
            header.maxTime = plan.request.maxTime;
            header.maxMem = plan.request.maxMem;
            header.runCount = plan.request.runCount;
            header.host = ompl::machine::getHostname();
            header.cpuInfo = ompl::machine::getCPUInfo();
            header.seed = ompl::RNG::getSeed();
            header.startTime = ompl::time::now();
            header.totalDuration = 0.0;

            if (!setup.getSpaceInformation()->isSetup()) setup.getSpaceInformation()->setup();
            setup.getProblemDefinition()->clearSolutionPaths();
            for (const ob::PlannerPtr &planner : set.planners)
            {
                planner->setProblemDefinition(setup.getProblemDefinition());
                if (!planner->isSetup()) planner->setup();
            }
            std::ostringstream info;
            setup.print(info);
            info << std::endl << "Properties of benchmarked planners:" << std::endl;
            for (const ob::PlannerPtr &planner : set.planners) planner->printProperties(info);
            header.setupInfo = info.str();

            for (const ob::PlannerPtr &planner : set.planners)
            {
                ot::Benchmark::PlannerExperiment entry;
                entry.name = "control_" + planner->getName();
                planner->params().getParams(entry.common);
                planner->getSpaceInformation()->params().getParams(entry.common);
                entry.progressPropertyNames.push_back("time REAL");
                for (const auto &property : planner->getPlannerProgressProperties())
                    entry.progressPropertyNames.push_back(property.first);
                std::sort(entry.progressPropertyNames.begin(), entry.progressPropertyNames.end());
                start.planners.push_back(entry);
            }
            return start;
        }

        /// The first difference between two property maps, "'<name>' is <a>, this command's <b>", or "".
        std::string propertyDifference(const std::map<std::string, std::string> &found,
                                       const std::map<std::string, std::string> &expected)
        {
            std::map<std::string, std::string> names = found;
            names.insert(expected.begin(), expected.end());
            for (const auto &name : names)
            {
                const auto a = found.find(name.first), b = expected.find(name.first);
                const std::string foundValue = a == found.end() ? "(none)" : a->second;
                const std::string expectedValue = b == expected.end() ? "(none)" : b->second;
                if (foundValue != expectedValue)
                    return "'" + name.first + "' is " + foundValue + ", this command's " + expectedValue;
            }
            return "";
        }

        /// How the experiment of a log differs from the one `start` begins, or "" when the log can be continued.
        std::string experimentDifference(const Experiment &found, const Experiment &expected,
                                         const std::vector<ot::Benchmark::PlannerExperiment> &planners)
        {
            if (found.name != expected.name) return "experiment " + found.name + ", this command's " + expected.name;
            if (found.runCount != expected.runCount)
                return std::to_string(found.runCount) + " runs per planner, this command's " +
                       std::to_string(expected.runCount);
            if (formatNumber(found.maxTime) != formatNumber(expected.maxTime))
                return formatNumber(found.maxTime) + " s per run, this command's " + formatNumber(expected.maxTime);
            if (const std::string difference = propertyDifference(found.parameters, expected.parameters);
                !difference.empty())
                return difference;
            for (std::size_t i = 0; i < found.planners.size(); ++i)
            {
                if (i >= planners.size() || found.planners[i].name != planners[i].name)
                    return "planner " + std::to_string(i + 1) + " is " + found.planners[i].name + ", this command's " +
                           (i < planners.size() ? planners[i].name : "(none)");
                if (const std::string difference = propertyDifference(found.planners[i].common, planners[i].common);
                    !difference.empty())
                    return found.planners[i].name + ": " + difference;
                if (found.planners[i].runs.size() > found.runCount)
                    return found.planners[i].name + " has " + std::to_string(found.planners[i].runs.size()) + " runs";
            }
            return "";
        }

        unsigned long long runsIn(const Experiment &experiment)
        {
            unsigned long long runs = 0;
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.planners) runs += planner.runs.size();
            return runs;
        }

        /// The log at `path`, checked to be one this command can continue.
        Experiment readResumable(const std::string &path, const Experiment &expected,
                                 const std::vector<ot::Benchmark::PlannerExperiment> &planners)
        {
            Experiment found;
            try
            {
                found = readBenchmarkLog(path);
            }
            catch (const BenchmarkLogError &e)
            {
                throw cli::UsageError(std::string("--resume: ") + e.what() + " (remove it, or run without --resume)");
            }
            const std::string difference = experimentDifference(found, expected, planners);
            if (!difference.empty())
                throw cli::UsageError("--resume: " + path + " is of another command (" + difference +
                                      "): resume with the flags that wrote it, or run without --resume");
            return found;
        }

        bool isComplete(const Experiment &experiment, std::size_t planners)
        {
            if (experiment.planners.size() != planners) return false;
            for (const ot::Benchmark::PlannerExperiment &planner : experiment.planners)
                if (planner.runs.size() != experiment.runCount) return false;
            return true;
        }

        /// One run of one planner, as a Benchmark of its own.
        ot::Benchmark::PlannerExperiment runOnce(TreadedVehicleProblem &problem, const PlannerSet &set,
                                                 std::size_t planner, unsigned int run, const ExperimentPlan &plan,
                                                 RunRecorder &recorder)
        {
            ot::Benchmark benchmark(problem.setup(), plan.name);
            benchmark.addPlanner(set.planners[planner]);
            recorder.attach(benchmark, run, set.stopsAtFirstSolution);
            ot::Benchmark::Request request = plan.request;
            request.runCount = 1;
            benchmark.benchmark(request);
            const Experiment &data = benchmark.getRecordedExperimentData();
            if (data.planners.empty() || data.planners.front().runs.size() != 1)
                throw std::runtime_error("the Benchmark recorded no result for run " + std::to_string(run) + " of " +
                                         set.names[planner]);
            return data.planners.front();
        }
    }  // namespace

    std::string partialLogPath(const std::string &log)
    {
        return log + ".partial";
    }

    ResumableExperiment::ResumableExperiment(TreadedVehicleProblem &problem, const PlannerSet &set, ExperimentPlan plan)
        : problem_(problem), set_(set), plan_(std::move(plan))
    {
        ExperimentStart start = startExperiment(problem_, set_, plan_);
        planners_ = std::move(start.planners);
        data_ = std::move(start.header);
        if (!plan_.resume) return;
        std::error_code error;
        for (const std::string &path : {plan_.log, partialLogPath(plan_.log)})
            if (fs::exists(path, error))
            {
                data_ = readResumable(path, data_, planners_);
                resumedFrom_ = path;
                break;
            }
        if (resumedFrom_ == plan_.log && !isComplete(data_, planners_.size()))
            throw cli::UsageError("--resume: " + plan_.log + " lacks runs (remove it, or run without --resume)");
    }

    unsigned long long ResumableExperiment::resumedRuns() const
    {
        return resumedFrom_.empty() ? 0 : runsIn(data_);
    }

    ExperimentOutcome ResumableExperiment::run(RunRecorder &recorder, const std::function<bool()> &stop)
    {
        const std::string partial = partialLogPath(plan_.log);
        std::error_code error;
        ExperimentOutcome outcome;
        outcome.data = data_;
        if (resumedFrom_ == plan_.log)
        {
            fs::remove(partial, error);  // left when a process was killed between writing the log and this
            return outcome;
        }

        for (const ob::PlannerPtr &planner : set_.planners)
            if (auto *counter = dynamic_cast<LoopCounter *>(planner.get())) counter->stopWhen(stop);
        const double durationBefore = outcome.data.totalDuration;
        const auto started = std::chrono::steady_clock::now();
        const auto interrupted = [&stop] { return stop && stop(); };
        for (std::size_t i = 0; i < set_.planners.size(); ++i)
        {
            if (outcome.data.planners.size() == i) outcome.data.planners.push_back(planners_[i]);
            ot::Benchmark::PlannerExperiment &record = outcome.data.planners[i];
            for (auto run = static_cast<unsigned int>(record.runs.size()); run < plan_.request.runCount; ++run)
            {
                std::optional<ot::Benchmark::PlannerExperiment> one;
                if (!interrupted()) one = runOnce(problem_, set_, i, run, plan_, recorder);
                if (!one || interrupted())  // not begun, or cut short: the partial log holds the finished runs
                {
                    outcome.interrupted = true;
                    outcome.interruptedPlanner = set_.names[i];
                    outcome.interruptedRun = run;
                    return outcome;
                }
                record.runs.push_back(one->runs.front());
                if (!one->runsProgressData.empty()) record.runsProgressData.push_back(one->runsProgressData.front());
                outcome.data.totalDuration =
                    durationBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
                writeBenchmarkLog(partial, outcome.data, problem_.setup());
            }
        }
        writeBenchmarkLog(plan_.log, outcome.data, problem_.setup());
        fs::remove(partial, error);
        return outcome;
    }
}  // namespace ompl_dirt::benchmark
