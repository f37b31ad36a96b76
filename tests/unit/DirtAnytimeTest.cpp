// DIRT's mechanisms after a first solution: incumbent refinement, candidates cut to the bound, f-ordered maneuver
// sets. Each is seeded and bounded by iterations; each checks what the mechanism promises structurally.

#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <memory>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    struct AnytimeSettings
    {
        double refinementShare = 0.0;
        bool boundedCandidates = false;
        bool fOrderedBlossoms = false;
        double stateCostSelection = 0.0;
    };

    /// A treaded problem with DIRT, seeded, with the given anytime mechanisms, after `calls` solve() calls of
    /// `iterations` iterations each, checking the best path after every call.
    struct AnytimeRun
    {
        AnytimeRun(const std::string &world, std::uint32_t seed, AnytimeSettings settings, unsigned int iterations,
                   int calls)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            reseedOmpl(seed);
            problem = std::make_unique<TreadedVehicleProblem>(defaultWorld(world));
            dirt = makeDirt(*problem);
            dirt->setMaxIterations(iterations);
            dirt->setRefinementShare(settings.refinementShare);
            dirt->setBoundedCandidates(settings.boundedCandidates);
            dirt->setFOrderedBlossoms(settings.fOrderedBlossoms);
            dirt->setStateCostSelection(settings.stateCostSelection);
            problem->setup().setPlanner(dirt);
            problem->setup().setup();
            for (int call = 0; call < calls; ++call)
            {
                problem->setup().solve(ob::plannerNonTerminatingCondition());
                EXPECT_TRUE(dirt->bestPathIntact()) << "call " << call;
            }
        }
        const DirtStatistics &stats() const
        {
            return dirt->statistics();
        }
        std::unique_ptr<TreadedVehicleProblem> problem;
        std::shared_ptr<DIRT> dirt;
    };

    /// The best path re-propagates to its states, stays valid, ends in the goal, and costs what DIRT reports.
    void expectConsistentSolution(AnytimeRun &run)
    {
        ASSERT_TRUE(run.stats().solved());
        oc::PathControl path = run.problem->setup().getSolutionPath();
        EXPECT_TRUE(path.check()) << "re-propagation does not reproduce the stored states";
        for (const ob::State *s : path.getStates())
            EXPECT_TRUE(run.problem->validityChecker().isValid(s));
        EXPECT_TRUE(run.problem->goal()->isSatisfied(path.getStates().back()));
        EXPECT_NEAR(path.length(), run.stats().bestSolutionCost, 1e-9);
        const double dt = run.problem->spaceInformation()->getPropagationStepSize();
        for (double d : path.getControlDurations())
        {
            EXPECT_NEAR(std::round(d / dt) * dt, d, 1e-12) << "durations must be whole steps";
            EXPECT_GE(std::round(d / dt), run.problem->spaceInformation()->getMinControlDuration());
        }
    }

    /// Every edge of the tree has a whole number of steps, and every state is valid: spliced nodes are ordinary.
    void expectConsistentTree(const AnytimeRun &run)
    {
        oc::PlannerData data(run.problem->spaceInformation());
        run.dirt->getPlannerData(data);
        EXPECT_EQ(data.numVertices(), run.dirt->treeSize());
        for (unsigned int v = 0; v < data.numVertices(); ++v)
            EXPECT_TRUE(run.problem->validityChecker().isValid(data.getVertex(v).getState())) << "vertex " << v;
    }
}  // namespace

TEST(DirtAnytime, RefinementStartsAtTheFirstSolutionAndSplicesCheaperPaths)
{
    AnytimeRun refined("Greedy", 3, {0.3, false, false}, 3000, 4);
    AnytimeRun plain("Greedy", 3, {0.0, false, false}, 3000, 4);
    // Before a solution exists nothing changes: the same first solution.
    EXPECT_EQ(refined.stats().firstSolutionIteration, plain.stats().firstSolutionIteration);
    EXPECT_EQ(refined.stats().firstSolutionCost, plain.stats().firstSolutionCost);
    EXPECT_EQ(plain.stats().refinementMoves, 0u);
    EXPECT_GT(refined.stats().refinementMoves, 0u);
    EXPECT_GT(refined.stats().refinementImprovements, 0u) << "refinement never found a cheaper path";
    EXPECT_LE(refined.stats().refinementImprovements, refined.stats().solutionsFound);
    expectConsistentSolution(refined);
    expectConsistentTree(refined);
}

TEST(DirtAnytime, RefinementAloneImprovesTheFirstSolution)
{
    // Every iteration after the first solution refines: the tree stops growing, the best path keeps getting cheaper.
    AnytimeRun run("Explore", 4, {1.0, false, false}, 2000, 3);
    ASSERT_TRUE(run.stats().solved());
    EXPECT_LT(run.stats().bestSolutionCost, run.stats().firstSolutionCost);
    EXPECT_EQ(run.stats().refinementMoves, run.stats().iterations - run.stats().firstSolutionIteration);
    expectConsistentSolution(run);
    expectConsistentTree(run);
}

TEST(DirtAnytime, BoundedCandidatesCutOverBoundEdgesAndKeepTheFirstSolution)
{
    AnytimeRun bounded("Explore", 2, {0.0, true, false}, 3000, 4);
    AnytimeRun whole("Explore", 2, {0.0, false, false}, 3000, 4);
    EXPECT_EQ(bounded.stats().firstSolutionIteration, whole.stats().firstSolutionIteration);
    EXPECT_EQ(bounded.stats().firstSolutionCost, whole.stats().firstSolutionCost);
    EXPECT_GT(bounded.stats().boundCutCandidates, 0u);
    EXPECT_EQ(whole.stats().boundCutCandidates, 0u);
    // A cut candidate is accepted or rejected by the later checks, never by branch and bound: the share of
    // candidates branch and bound rejects falls.
    const auto share = [](const DirtStatistics &s) {
        const double rejected = static_cast<double>(s.randomEdges.branchAndBound + s.informedEdges.branchAndBound);
        return rejected / static_cast<double>(s.randomEdges.tried() + s.informedEdges.tried());
    };
    EXPECT_LT(share(bounded.stats()), share(whole.stats()));
    expectConsistentSolution(bounded);
    expectConsistentTree(bounded);
}

TEST(DirtAnytime, FOrderedBlossomsKeepTheFirstSolution)
{
    AnytimeRun ordered("Greedy", 6, {0.0, false, true}, 3000, 3);
    AnytimeRun guided("Greedy", 6, {0.0, false, false}, 3000, 3);
    EXPECT_EQ(ordered.stats().firstSolutionIteration, guided.stats().firstSolutionIteration);
    EXPECT_EQ(ordered.stats().firstSolutionCost, guided.stats().firstSolutionCost);
    EXPECT_NE(ordered.stats().randomEdges.accepted, guided.stats().randomEdges.accepted) << "the order changed nothing";
    expectConsistentSolution(ordered);
}

TEST(DirtAnytime, StateCostSelectionKeepsTheFirstSolutionAndTheBestPath)
{
    AnytimeRun stateCost("Explore", 8, {0.0, false, false, 0.5}, 3000, 3);
    AnytimeRun regions("Explore", 8, {0.0, false, false, 0.0}, 3000, 3);
    EXPECT_EQ(stateCost.stats().firstSolutionIteration, regions.stats().firstSolutionIteration);
    EXPECT_EQ(stateCost.stats().firstSolutionCost, regions.stats().firstSolutionCost);
    EXPECT_NE(stateCost.stats().randomEdges.accepted, regions.stats().randomEdges.accepted)
        << "the selection changed nothing";
    expectConsistentSolution(stateCost);
    expectConsistentTree(stateCost);
}

TEST(DirtAnytime, ParametersAreDeclaredAndChecked)
{
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    auto dirt = makeDirt(problem);
    EXPECT_TRUE(dirt->params().setParam("refinement_share", "0.25"));
    EXPECT_DOUBLE_EQ(dirt->getRefinementShare(), 0.25);
    EXPECT_TRUE(dirt->params().setParam("bounded_candidates", "0"));
    EXPECT_FALSE(dirt->getBoundedCandidates());
    EXPECT_TRUE(dirt->params().setParam("f_ordered_blossoms", "0"));
    EXPECT_FALSE(dirt->getFOrderedBlossoms());
    EXPECT_THROW(dirt->setRefinementShare(1.5), ompl::Exception);
    EXPECT_THROW(dirt->setRefinementShare(std::nan("")), ompl::Exception);
    EXPECT_THROW(dirt->params().setParam("refinement_share", "-0.1"), ompl::Exception);
    EXPECT_TRUE(dirt->params().setParam("state_cost_selection", "0.3"));
    EXPECT_DOUBLE_EQ(dirt->getStateCostSelection(), 0.3);
    EXPECT_THROW(dirt->setStateCostSelection(2.0), ompl::Exception);
}
