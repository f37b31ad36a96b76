// DIRT with the shipped learned models (models/fc.model, models/conv.model).
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "PlanningTestSupport.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
using namespace ompl_dirt;

namespace
{
    using test::shippedModels;

    struct LearnedRun
    {
        LearnedRun(const std::string &world, const std::string &sampler, std::uint32_t seed, unsigned int iterations)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            reseedOmpl(seed);
            problem = std::make_unique<TreadedVehicleProblem>(defaultWorld(world));
            dirt = makeDirt(*problem, shippedModels());
            EXPECT_TRUE(dirt->params().setParam("maneuver_sampler", sampler));
            dirt->setMaxIterations(iterations);
            problem->setup().setPlanner(dirt);
        }
        std::unique_ptr<TreadedVehicleProblem> problem;
        std::shared_ptr<DIRT> dirt;
    };

    double collisionFraction(const EdgeOutcomes &e)
    {
        return static_cast<double>(e.collision) / static_cast<double>(e.tried());
    }
}  // namespace

TEST(LearnedPlanningTest, ShippedModelsLoadAndRegisterFourSamplers)
{
    ASSERT_TRUE(shippedModels().fc);
    ASSERT_TRUE(shippedModels().conv);
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    auto dirt = makeDirt(problem, shippedModels());
    for (const char *name : {"random", "curated", "fc-exploit", "fc-all", "conv-exploit", "conv-all"})
        EXPECT_NO_THROW(dirt->setManeuverSamplerName(name)) << name;
    EXPECT_THROW(dirt->setManeuverSamplerName("fc-some"), ompl::Exception);
    auto withoutModels = makeDirt(problem);
    EXPECT_THROW(withoutModels->setManeuverSamplerName("fc-all"), ompl::Exception);
}

TEST(LearnedPlanningTest, EveryLearnedSamplerSolvesGreedyAndExplore)
{
    for (const std::string world : {"Greedy", "Explore"})
        for (const std::string sampler : {"fc-exploit", "fc-all", "conv-exploit", "conv-all"})
            for (std::uint32_t seed = 1; seed <= 5; ++seed)
            {
                LearnedRun run(world, sampler, seed, 50000);
                const auto status = run.problem->setup().solve(
                    ob::exactSolnPlannerTerminationCondition(run.problem->setup().getProblemDefinition()));
                EXPECT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << world << " " << sampler << " seed " << seed;
                EXPECT_TRUE(run.problem->setup().getSolutionPath().check());
            }
}

TEST(LearnedPlanningTest, ExploitModeCountsOnlyTheNetworksMemberAsInformed)
{
    LearnedRun run("Explore", "fc-exploit", 3, 3000);
    run.problem->setup().solve(ob::plannerNonTerminatingCondition());
    const DirtStatistics &s = run.dirt->statistics();
    EXPECT_GT(s.maneuverSets, 0u);
    EXPECT_LE(s.informedEdges.tried(), s.maneuverSets) << "one informed member per set";
    EXPECT_GT(s.randomEdges.tried(), s.informedEdges.tried());
}

TEST(LearnedPlanningTest, LearnedManeuversCollideLessOftenThanRandomOnes)
{
    for (const std::string sampler : {"fc-all", "conv-all"})
    {
        LearnedRun run("Explore", sampler, 4, 20000);
        run.problem->setup().solve(ob::plannerNonTerminatingCondition());
        const DirtStatistics &s = run.dirt->statistics();
        ASSERT_GT(s.informedEdges.tried(), 100u);
        EXPECT_LT(collisionFraction(s.informedEdges), collisionFraction(s.randomEdges)) << sampler;
    }
}
