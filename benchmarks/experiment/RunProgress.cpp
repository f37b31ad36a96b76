#include "experiment/RunProgress.h"

#include "common/CommandLineSupport.h"
#include "experiment/ExperimentProperties.h"
#include "ompl_dirt/util/Integers.h"

#include <ompl/base/PlannerStatus.h>

#include <cmath>
#include <cstdio>

namespace ompl_dirt::benchmark
{
    namespace
    {
        namespace P = properties;

        /// The value of `property` in `properties`, or nullptr.
        const std::string *valueOf(const ompl::tools::Benchmark::RunProperties &properties,
                                   const RunProperty &property)
        {
            const auto found = properties.find(property.logName());
            return found == properties.end() ? nullptr : &found->second;
        }

        /// "Exact solution", as OMPL names the run's status ("status ENUM", the index of its StatusType).
        std::string statusText(const ompl::tools::Benchmark::RunProperties &properties)
        {
            const auto found = properties.find("status ENUM");
            if (found == properties.end())
                return "no status";
            const std::optional<int> index = parseWholeInteger<int>(found->second);
            if (index && *index >= 0 && *index < ompl::base::PlannerStatus::TYPE_COUNT)
                return ompl::base::PlannerStatus(static_cast<ompl::base::PlannerStatus::StatusType>(*index))
                    .asString();
            return "status " + found->second;
        }

        std::string secondsText(const std::string *value)
        {
            if (value == nullptr)
                return "?";
            try
            {
                return cli::formatNumber(std::stod(*value), 3) + " s";
            }
            catch (const std::exception &)
            {
                return *value;
            }
        }
    }  // namespace

    RunProgress::RunProgress(std::ostream &out, unsigned long long totalRuns) : out_(out), total_(totalRuns)
    {
    }

    void RunProgress::resumed(unsigned long long runs)
    {
        done_ += runs;
    }

    void RunProgress::finished(const std::string &world, const std::string &planner, unsigned int run,
                               const ompl::tools::Benchmark::RunProperties &properties)
    {
        ++done_;
        ++ran_;
        const std::string *cost = valueOf(properties, P::kSolutionDuration);
        out_ << "[" << done_ << "/" << total_ << "] " << world << " " << planner << " run " << run << ": "
             << statusText(properties) << ", " << secondsText(valueOf(properties, P::kTime)) << ", cost "
             << (cost == nullptr || *cost == "inf" ? std::string("none") : secondsText(cost));
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double perRun = elapsed / static_cast<double>(ran_);
        if (done_ < total_)
            out_ << "; ETA " << readableDuration(perRun * static_cast<double>(total_ - done_));
        out_ << std::endl;
    }

    std::string readableDuration(double seconds)
    {
        if (!std::isfinite(seconds) || seconds < 0)
            return "unknown";
        const auto whole = static_cast<unsigned long long>(std::llround(seconds));
        char text[64];
        if (whole < 60)
            std::snprintf(text, sizeof text, "%llu s", whole);
        else if (whole < 3600)
            std::snprintf(text, sizeof text, "%llu min %02llu s", whole / 60, whole % 60);
        else
            std::snprintf(text, sizeof text, "%llu h %02llu min", whole / 3600, (whole / 60) % 60);
        return text;
    }
}  // namespace ompl_dirt::benchmark
