// DIRT's statistics under one name each (dirtStatisticsSchema()): what DIRT publishes as planner data is the schema,
// and what it prints (DirtStatistics::summary()) uses the same words. The Python side (stats keys = database columns)
// is tests/python/test_module.py's test_stats_are_the_benchmark_database_columns.

#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/planner/dirt/DirtStatistics.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>

#include <set>
#include <sstream>
#include <string>

using namespace ompl_dirt;

TEST(DirtStatisticsSchemaTest, PlannerDataAndSummaryCarryTheSchemaNames)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    reseedOmpl(5);
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    const auto dirt = makeDirt(problem);
    dirt->setMaxIterations(3000);
    problem.setup().setPlanner(dirt);
    problem.setup().solve(10.0);
    ompl::control::PlannerData data(problem.spaceInformation());
    dirt->getPlannerData(data);

    std::set<std::string> schemaNames, columns;
    for (const DirtStatisticsField &field : dirtStatisticsSchema())
    {
        schemaNames.insert(field.property.logName());
        columns.insert(field.property.column());
    }
    EXPECT_EQ(columns.size(), dirtStatisticsSchema().size()) << "two fields share a column";
    // Besides the progress properties that OMPL's Planner adds ("best cost"; "iterations" is both).
    std::set<std::string> published;
    for (const auto &[name, value] : data.properties)
        if (schemaNames.count(name) != 0 || dirt->getPlannerProgressProperties().count(name) == 0)
            published.insert(name);
    EXPECT_EQ(published, schemaNames);
    EXPECT_EQ(data.properties.at(properties::kIterations.logName()), "3000");
    EXPECT_EQ(data.properties.at(properties::kActiveNodes.logName()),
              std::to_string(dirt->statistics().activeNodes));

    std::istringstream summary(dirt->statistics().summary());
    std::string line;
    for (const DirtStatisticsField &field : dirtStatisticsSchema())
    {
        ASSERT_TRUE(std::getline(summary, line));
        const std::string published = data.properties.at(field.property.logName());
        std::ostringstream value;  // reals with the stream's 6 significant digits
        if (field.property.type() == PropertyType::Real)
            value << std::stod(published);
        else
            value << published;
        EXPECT_EQ(line, std::string(field.property.words()) + ": " + value.str());
    }
    EXPECT_FALSE(std::getline(summary, line)) << "summary() prints more than the schema: " << line;
}
