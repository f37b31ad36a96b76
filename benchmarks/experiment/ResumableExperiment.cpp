#include "experiment/ResumableExperiment.h"

#include "common/CommandLineSupport.h"

#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl/util/Time.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <filesystem>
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
            header.setupInfo = info.str() + plan.setupNotes;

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

        /// The first difference between two property maps, "'<name>' is <a>, this command's <b>", or "", leaving
        /// out the names in `ignored`.
        std::string propertyDifference(const std::map<std::string, std::string> &found,
                                       const std::map<std::string, std::string> &expected,
                                       const std::vector<std::string> &ignored = {})
        {
            std::map<std::string, std::string> names = found;
            names.insert(expected.begin(), expected.end());
            for (const auto &name : names)
            {
                if (std::find(ignored.begin(), ignored.end(), name.first) != ignored.end())
                    continue;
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
                                         const std::vector<ot::Benchmark::PlannerExperiment> &planners,
                                         const std::vector<std::string> &closingProperties)
        {
            if (found.name != expected.name) return "experiment " + found.name + ", this command's " + expected.name;
            if (found.runCount != expected.runCount)
                return std::to_string(found.runCount) + " runs per planner, this command's " +
                       std::to_string(expected.runCount);
            if (formatNumber(found.maxTime) != formatNumber(expected.maxTime))
                return formatNumber(found.maxTime) + " s per run, this command's " + formatNumber(expected.maxTime);
            if (const std::string difference =
                    propertyDifference(found.parameters, expected.parameters, closingProperties);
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
                                 const std::vector<ot::Benchmark::PlannerExperiment> &planners,
                                 const std::vector<std::string> &closingProperties)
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
            const std::string difference = experimentDifference(found, expected, planners, closingProperties);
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

        /// Runs the missing runs of planner `i` of `set` as one Benchmark (which starts `lscpu` once, not once a
        /// run), adding each finished run to `record` and calling `save` after it: from the pre-run event of the
        /// next run, when OMPL has stored the run's progress too, and at the end. False when `interrupted` ended it;
        /// a run it cut short is not added. OMPL catches what an event throws, so a failure of `save` stops the
        /// remaining runs at once and is thrown here.
        bool runPlanner(TreadedVehicleProblem &problem, const PlannerSet &set, std::size_t i,
                        const ExperimentPlan &plan, RunRecorder &recorder, const std::function<bool()> &interrupted,
                        ot::Benchmark::PlannerExperiment &record, const std::function<void()> &save,
                        const RunFinished &finished)
        {
            const auto first = static_cast<unsigned int>(record.runs.size());
            if (first >= plan.request.runCount) return true;
            if (interrupted()) return false;
            ot::Benchmark benchmark(problem.setup(), plan.name);
            benchmark.addPlanner(set.planners[i]);
            std::exception_ptr failure;
            std::size_t taken = 0;
            const auto takeFinishedRuns = [&]
            {
                const Experiment &data = benchmark.getRecordedExperimentData();
                if (failure || interrupted() || data.planners.empty() || taken == data.planners.front().runs.size())
                    return;
                const ot::Benchmark::PlannerExperiment &ran = data.planners.front();
                try
                {
                    const std::size_t before = taken;
                    for (; taken < ran.runs.size(); ++taken)
                    {
                        record.runs.push_back(ran.runs[taken]);
                        if (taken < ran.runsProgressData.size())
                            record.runsProgressData.push_back(ran.runsProgressData[taken]);
                    }
                    save();
                    if (finished)
                        for (std::size_t k = before; k < taken; ++k)
                            finished(set.names[i], plan.firstRun + first + static_cast<unsigned int>(k),
                                     ran.runs[k]);
                }
                catch (...)
                {
                    failure = std::current_exception();
                }
            };
            // The planner polls this run's state only while it runs here, whatever way this function is left.
            struct StopRequest
            {
                BudgetedPlanner *counter;
                ~StopRequest()
                {
                    if (counter != nullptr) counter->stopWhen({});
                }
            } const stopRequest{dynamic_cast<BudgetedPlanner *>(set.planners[i].get())};
            if (stopRequest.counter != nullptr)
                stopRequest.counter->stopWhen([&] { return failure != nullptr || interrupted(); });
            recorder.attach(benchmark, plan.firstRun + first, set.stopsAtFirstSolution, takeFinishedRuns);
            ot::Benchmark::Request request = plan.request;
            request.runCount = plan.request.runCount - first;
            benchmark.benchmark(request);
            takeFinishedRuns();
            if (failure) std::rethrow_exception(failure);
            if (interrupted()) return false;
            if (record.runs.size() != plan.request.runCount)
                throw std::runtime_error("the Benchmark recorded no result for run " +
                                         std::to_string(plan.firstRun + record.runs.size()) + " of " + set.names[i]);
            return true;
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
                data_ = readResumable(path, data_, planners_, plan_.closingProperties);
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

    ExperimentOutcome ResumableExperiment::run(RunRecorder &recorder, const std::function<bool()> &stop,
                                               const RunFinished &finished)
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

        const double durationBefore = outcome.data.totalDuration;
        const auto started = std::chrono::steady_clock::now();
        const auto interrupted = [&stop] { return stop && stop(); };
        const auto savePartialLog = [&]
        {
            outcome.data.totalDuration =
                durationBefore + std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            writeBenchmarkLog(partial, outcome.data, problem_.setup());
        };
        for (std::size_t i = 0; i < set_.planners.size(); ++i)
        {
            if (outcome.data.planners.size() == i) outcome.data.planners.push_back(planners_[i]);
            ot::Benchmark::PlannerExperiment &record = outcome.data.planners[i];
            if (!runPlanner(problem_, set_, i, plan_, recorder, interrupted, record, savePartialLog, finished))
            {
                outcome.interrupted = true;
                outcome.interruptedPlanner = set_.names[i];
                outcome.interruptedRun = plan_.firstRun + static_cast<unsigned int>(record.runs.size());
                return outcome;
            }
        }
        if (plan_.close)
            plan_.close(outcome.data);
        writeBenchmarkLog(plan_.log, outcome.data, problem_.setup());
        fs::remove(partial, error);
        return outcome;
    }
}  // namespace ompl_dirt::benchmark
