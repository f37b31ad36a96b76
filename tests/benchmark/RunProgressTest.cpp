// The line per finished run of ompl_dirt_benchmark (RunProgress.h): what it says of the run, the count, and the ETA
// that the last run leaves out.

#include "experiment/RunProgress.h"
#include "experiment/ExperimentProperties.h"

#include <ompl/base/PlannerStatus.h>

#include <gtest/gtest.h>

#include <sstream>
#include <string>

namespace
{
    namespace bm = ompl_dirt::benchmark;
    namespace P = ompl_dirt::properties;

    ompl::tools::Benchmark::RunProperties run(int status, const std::string &time, const std::string &cost)
    {
        ompl::tools::Benchmark::RunProperties properties;
        properties["status ENUM"] = std::to_string(status);
        properties[P::kTime.logName()] = time;
        properties[P::kSolutionDuration.logName()] = cost;
        return properties;
    }
}  // namespace

TEST(RunProgressTest, OneLinePerRunWithStatusTimeCostAndEta)
{
    std::ostringstream out;
    bm::RunProgress progress(out, 4);
    progress.resumed(1);
    progress.finished("Greedy", "DIRT-Random", 1, run(ompl::base::PlannerStatus::EXACT_SOLUTION, "0.18345", "46.31"));
    progress.finished("Greedy", "RRT", 0, run(ompl::base::PlannerStatus::APPROXIMATE_SOLUTION, "0.2", "inf"));
    progress.finished("Greedy", "SST", 0, {});
    std::istringstream lines(out.str());
    std::string first, second, third, none;
    std::getline(lines, first);
    std::getline(lines, second);
    std::getline(lines, third);
    EXPECT_FALSE(std::getline(lines, none));
    EXPECT_EQ(first.substr(0, first.find("; ETA ")),
              "[2/4] Greedy DIRT-Random run 1: Exact solution, 0.183 s, cost 46.3 s");
    EXPECT_NE(first.find("; ETA "), std::string::npos);
    EXPECT_EQ(second.substr(0, second.find("; ETA ")),
              "[3/4] Greedy RRT run 0: Approximate solution, 0.2 s, cost none");
    EXPECT_EQ(third, "[4/4] Greedy SST run 0: no status, ?, cost none");  // the last run: no ETA
}

TEST(RunProgressTest, ReadableDurations)
{
    EXPECT_EQ(bm::readableDuration(0.4), "0 s");
    EXPECT_EQ(bm::readableDuration(59.4), "59 s");
    EXPECT_EQ(bm::readableDuration(130), "2 min 10 s");
    EXPECT_EQ(bm::readableDuration(3 * 3600 + 5 * 60 + 10), "3 h 05 min");
    EXPECT_EQ(bm::readableDuration(-1), "unknown");
    EXPECT_EQ(bm::readableDuration(1.0 / 0.0), "unknown");
}
