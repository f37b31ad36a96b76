// Roll-outs handed from the samplers to DIRT (Maneuver::rollout): the handed states are those DIRT propagates, DIRT
// grows the same tree from them as when it propagates every maneuver itself, with fewer propagations, and OMPL's
// planners still plan with the samplers that hand them.
#include "ompl_dirt/problem/CountingStatePropagator.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/samplers/CuratedManeuverSampler.h"
#include "ompl_dirt/samplers/LearnedManeuverSampler.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "PlanningTestSupport.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    using test::shippedModels;

    std::array<double, 5> reals(const ob::State *state)
    {
        const TreadedState s = TreadedStateSpace::read(state);
        return {s.x, s.y, s.theta, s.vLeft, s.vRight};
    }

    /// The samplers that hand roll-outs, for `problem`: screened FC-All and Conv-All, and the curator.
    std::vector<ManeuverSamplerPtr> handingSamplers(const TreadedVehicleProblem &problem)
    {
        LearnedSamplerOptions screened;
        screened.collisionScreen = true;
        const double speed = maxPlanarSpeed(problem.options().vehicle);
        const oc::SpaceInformation *si = problem.spaceInformation().get();
        std::vector<ManeuverSamplerPtr> samplers;
        samplers.push_back(std::make_shared<LearnedManeuverSampler>(si, problem.world(), shippedModels().fc,
                                                                    LearnedMode::All, speed, screened));
        samplers.push_back(std::make_shared<LearnedManeuverSampler>(si, problem.world(), shippedModels().conv,
                                                                    LearnedMode::All, speed, screened));
        CuratedSamplerOptions curated;
        curated.candidates = 100;
        samplers.push_back(curatedSamplerAllocator(problem, curated)(si));
        return samplers;
    }

    /// What a seeded DIRT run leaves: its statistics, every node's state, the propagations it made.
    struct Grown
    {
        DirtStatistics stats;
        std::vector<std::array<double, 5>> states;
        unsigned long long propagations = 0;
    };

    struct RunSettings
    {
        std::string world = "Greedy";
        std::string sampler;
        bool handing = true;
        unsigned int threads = 1;
        bool boundedCandidates = false;
        unsigned int iterations = 1500;
    };

    Grown grow(const RunSettings &run)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        reseedOmpl(5);
        TreadedVehicleProblem problem(defaultWorld(run.world));
        const auto counter = CountingStatePropagator::install(problem.spaceInformation());
        auto dirt = makeDirt(problem, shippedModels());
        dirt->setManeuverSamplerName(run.sampler);
        const ManeuverSamplerAllocator allocator = dirt->maneuverSamplerAllocator();
        const bool handing = run.handing;
        dirt->setManeuverSamplerAllocator([allocator, handing](const oc::SpaceInformation *si) {
            ManeuverSamplerPtr sampler = allocator(si);
            sampler->setHandsRollouts(handing);
            return sampler;
        });
        dirt->setThreads(run.threads);
        dirt->setBoundedCandidates(run.boundedCandidates);
        dirt->setMaxIterations(run.iterations);
        problem.setup().setPlanner(dirt);
        problem.setup().solve(ob::plannerNonTerminatingCondition());
        Grown grown;
        grown.stats = dirt->statistics();
        grown.propagations = counter->count();
        ob::PlannerData data(problem.spaceInformation());
        dirt->getPlannerData(data);
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            grown.states.push_back(reals(data.getVertex(i).getState()));
        return grown;
    }

    void expectSameEdges(const EdgeOutcomes &a, const EdgeOutcomes &b, const char *kind)
    {
        EXPECT_EQ(a.accepted, b.accepted) << kind;
        EXPECT_EQ(a.collision, b.collision) << kind;
        EXPECT_EQ(a.pruned, b.pruned) << kind;
        EXPECT_EQ(a.branchAndBound, b.branchAndBound) << kind;
    }
}  // namespace

TEST(HandedRolloutTest, HandedStatesAreThePropagatedOnes)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    TreadedVehicleProblem problem(defaultWorld("Explore"));
    const auto &si = problem.spaceInformation();
    ob::State *state = si->allocState(), *propagated = si->allocState();
    std::vector<oc::Control *> controls(5);
    for (auto &c : controls) c = si->allocControl();
    std::vector<Maneuver> slots(5);
    ompl::RNG rng(11);
    for (const ManeuverSamplerPtr &sampler : handingSamplers(problem))
    {
        sampler->setLocalSeed(2);
        std::size_t handed = 0, members = 0;
        for (int trial = 0; trial < 40; ++trial)
        {
            TreadedStateSpace::write({rng.uniformReal(1, 19), rng.uniformReal(1, 19), rng.uniformReal(-3, 3),
                                      rng.uniformReal(0, 0.5), rng.uniformReal(0, 0.5)},
                                     state);
            for (std::size_t k = 0; k < slots.size(); ++k) slots[k] = {controls[k], 0};
            const std::size_t count = sampler->sampleManeuverSet(state, slots);
            members += count;
            for (std::size_t k = 0; k < slots.size(); ++k)
            {
                if (slots[k].rollout == nullptr) continue;
                ASSERT_LT(k, count) << sampler->name() << ": a slot not returned carries a roll-out";
                ++handed;
                for (unsigned int step = 1; step <= slots[k].steps; ++step)
                {
                    si->propagate(state, slots[k].control, static_cast<int>(step), propagated);
                    ASSERT_EQ(reals(slots[k].rollout[step - 1]), reals(propagated))
                        << sampler->name() << ", member " << k << ", step " << step;
                }
            }
        }
        EXPECT_GT(handed, members / 2) << sampler->name();
    }
    for (auto *c : controls) si->freeControl(c);
    si->freeState(state);
    si->freeState(propagated);
}

TEST(HandedRolloutTest, ScreenedMembersCarryRollOutsRandomOnesDoNotAndHandingOffGivesTheSameSets)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    TreadedVehicleProblem problem(defaultWorld("Explore"));
    const auto &si = problem.spaceInformation();
    ob::State *state = si->allocState();
    std::vector<oc::Control *> controls(10);
    for (auto &c : controls) c = si->allocControl();
    std::vector<Maneuver> handing(5), silent(5);
    const auto samplers = handingSamplers(problem), twins = handingSamplers(problem);
    for (std::size_t s = 0; s < samplers.size(); ++s)
    {
        samplers[s]->setLocalSeed(4);
        twins[s]->setLocalSeed(4);
        twins[s]->setHandsRollouts(false);
        ompl::RNG rng(9);
        for (int trial = 0; trial < 30; ++trial)
        {
            TreadedStateSpace::write({rng.uniformReal(1, 19), rng.uniformReal(1, 19), rng.uniformReal(-3, 3), 0.3,
                                      0.4},
                                     state);
            for (std::size_t k = 0; k < 5; ++k)
            {
                handing[k] = {controls[k], 0};
                silent[k] = {controls[5 + k], 0};
            }
            const std::size_t count = samplers[s]->sampleManeuverSet(state, handing);
            ASSERT_EQ(twins[s]->sampleManeuverSet(state, silent), count);
            const std::size_t informed = samplers[s]->informedMembers(count);
            for (std::size_t k = 0; k < count; ++k)
            {
                EXPECT_EQ(handing[k].steps, silent[k].steps);
                const double *a = handing[k].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                const double *b = silent[k].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                EXPECT_EQ(a[0], b[0]);
                EXPECT_EQ(a[1], b[1]);
                EXPECT_EQ(silent[k].rollout, nullptr);
                // The screen's informed members and every curated member were rolled out; random ones were not.
                EXPECT_EQ(handing[k].rollout != nullptr, k < informed) << samplers[s]->name() << ", member " << k;
            }
        }
    }
    for (auto *c : controls) si->freeControl(c);
    si->freeState(state);
}

TEST(HandedRolloutTest, DirtGrowsTheSameTreeFromHandedStatesWithFewerPropagations)
{
    for (const std::string world : {"Greedy", "Explore"})
        for (const std::string sampler : {"fc-all-screened", "conv-all-screened", "curated", "fc-all", "random"})
        {
            SCOPED_TRACE(world + ", " + sampler);
            RunSettings run;
            run.world = world;
            run.sampler = sampler;
            run.iterations = sampler == "curated" ? 300 : 1500;
            const Grown handed = grow(run);
            run.handing = false;
            const Grown propagated = grow(run);
            EXPECT_EQ(handed.stats.iterations, propagated.stats.iterations);
            EXPECT_EQ(handed.stats.maneuverSets, propagated.stats.maneuverSets);
            EXPECT_EQ(handed.stats.firstSolutionIteration, propagated.stats.firstSolutionIteration);
            EXPECT_EQ(handed.stats.bestSolutionCost, propagated.stats.bestSolutionCost);
            expectSameEdges(handed.stats.informedEdges, propagated.stats.informedEdges, "informed");
            expectSameEdges(handed.stats.randomEdges, propagated.stats.randomEdges, "random");
            EXPECT_EQ(handed.states, propagated.states) << "the trees' states differ";
            const bool hands = sampler != "fc-all" && sampler != "random";
            if (hands)
            {
                EXPECT_LT(handed.propagations, propagated.propagations);
            }
            else
            {
                EXPECT_EQ(handed.propagations, propagated.propagations);
            }
        }
}

TEST(HandedRolloutTest, SameTreeWithBoundedCandidatesAndWithTwoThreads)
{
    for (unsigned int threads : {1u, 2u})
    {
        SCOPED_TRACE(std::to_string(threads) + " thread(s)");
        RunSettings run;
        run.sampler = "fc-all-screened";
        run.threads = threads;
        run.boundedCandidates = true;
        run.iterations = 4000;
        const Grown handed = grow(run);
        run.handing = false;
        const Grown propagated = grow(run);
        ASSERT_TRUE(handed.stats.solved()) << "the bound must come into play";
        EXPECT_EQ(handed.stats.bestSolutionCost, propagated.stats.bestSolutionCost);
        EXPECT_EQ(handed.stats.boundCutCandidates, propagated.stats.boundCutCandidates);
        expectSameEdges(handed.stats.informedEdges, propagated.stats.informedEdges, "informed");
        expectSameEdges(handed.stats.randomEdges, propagated.stats.randomEdges, "random");
        EXPECT_EQ(handed.states, propagated.states) << "the trees' states differ";
        EXPECT_LT(handed.propagations, propagated.propagations);
    }
}

TEST(HandedRolloutTest, OmplRrtPlansWithTheScreenedSampler)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    LearnedSamplerOptions options;
    options.collisionScreen = true;
    test::expectRrtPlansWith(problem, learnedSamplerAllocator(*problem.spaceInformation(), problem.world(),
                                                              maxPlanarSpeed(problem.options().vehicle),
                                                              shippedModels().fc, LearnedMode::All, options));
}
