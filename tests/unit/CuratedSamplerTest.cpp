#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/samplers/CuratedManeuverSampler.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "PlanningTestSupport.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <random>
#include <set>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    std::vector<double> straightLine(double x0, double y0, double dx, double dy, unsigned int n)
    {
        std::vector<double> out;
        for (unsigned int j = 0; j < n; ++j)
        {
            out.push_back(x0 + dx * j / (n - 1));
            out.push_back(y0 + dy * j / (n - 1));
        }
        return out;
    }

    /// A sampler, slots for its sets and a supply of random valid states of one world.
    struct CuratorFixture
    {
        explicit CuratorFixture(const World &world, CuratedSamplerOptions options = {}, std::uint32_t seed = 1)
          : problem(world)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            const auto &si = problem.spaceInformation();
            sampler = std::make_unique<CuratedManeuverSampler>(
                si.get(), [this](const ob::State *s) { return problem.heuristic(s); }, treadedPosition, options);
            sampler->setLocalSeed(seed);
            for (auto &c : controls)
                c = si->allocControl();
            for (std::size_t k = 0; k < slots.size(); ++k)
                slots[k] = {controls[k], 0};
            state = si->allocState();
        }
        ~CuratorFixture()
        {
            for (auto *c : controls)
                problem.spaceInformation()->freeControl(c);
            problem.spaceInformation()->freeState(state);
        }
        /// A random valid state (x, y, heading, speeds) from `rng`.
        void randomValidState(std::mt19937 &rng)
        {
            const World &w = problem.world();
            std::uniform_real_distribution<double> ux(w.xMin, w.xMax), uy(w.yMin, w.yMax), ut(-M_PI, M_PI),
                uv(-0.7, 0.7);
            do
                TreadedStateSpace::write({ux(rng), uy(rng), ut(rng), uv(rng), uv(rng)}, state);
            while (!problem.spaceInformation()->isValid(state));
        }
        /// The set as (a_l, a_r, steps) triples.
        std::vector<std::array<double, 3>> set(std::size_t count) const
        {
            std::vector<std::array<double, 3>> out;
            for (std::size_t k = 0; k < count; ++k)
            {
                const double *u = slots[k].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                out.push_back({u[0], u[1], static_cast<double>(slots[k].steps)});
            }
            return out;
        }
        TreadedVehicleProblem problem;
        std::unique_ptr<CuratedManeuverSampler> sampler;
        std::array<oc::Control *, 5> controls{};
        std::vector<Maneuver> slots{5};
        ob::State *state = nullptr;
    };
}  // namespace

TEST(TrajectoryDistanceTest, SymmetricZeroForIdenticalAndLengthTimesGapForParallelLines)
{
    const unsigned int n = 12;
    const auto a = straightLine(0, 0, 3, 0, n), b = straightLine(0, 0.5, 3, 0, n), c = straightLine(0, 2, 3, 0, n);
    EXPECT_DOUBLE_EQ(trajectoryDistance(a.data(), a.data(), n), 0.0);
    EXPECT_DOUBLE_EQ(trajectoryDistance(a.data(), b.data(), n), trajectoryDistance(b.data(), a.data(), n));
    EXPECT_NEAR(trajectoryDistance(a.data(), b.data(), n), 3.0 * 0.5, 1e-12);
    EXPECT_NEAR(trajectoryDistance(a.data(), c.data(), n), 3.0 * 2.0, 1e-12);
    // Tilted parallel lines: still length x gap.
    const double len = 2.0, gap = 0.7, ux = std::cos(0.6), uy = std::sin(0.6);
    const auto d = straightLine(1, 1, len * ux, len * uy, n);
    const auto e = straightLine(1 - gap * uy, 1 + gap * ux, len * ux, len * uy, n);
    EXPECT_NEAR(trajectoryDistance(d.data(), e.data(), n), len * gap, 1e-12);
}

TEST(TrajectoryDistanceTest, GrowsWithSeparation)
{
    // A curved trajectory and copies of it moved ever further away.
    const unsigned int n = 15;
    std::vector<double> arc;
    for (unsigned int j = 0; j < n; ++j)
    {
        const double t = 1.5 * j / (n - 1);
        arc.push_back(2 * std::sin(t));
        arc.push_back(2 * (1 - std::cos(t)));
    }
    double previous = 0;
    for (double offset : {0.05, 0.2, 0.5, 1.0, 3.0})
    {
        std::vector<double> moved = arc;
        for (unsigned int j = 0; j < n; ++j)
        {
            moved[2 * j] += 0.6 * offset;
            moved[2 * j + 1] -= 0.8 * offset;
        }
        const double d = trajectoryDistance(arc.data(), moved.data(), n);
        EXPECT_GT(d, previous) << "offset " << offset;
        previous = d;
    }
}

TEST(CuratedSamplerTest, LazyAndEagerValidityGiveTheSameSets)
{
    std::vector<World> worlds = {defaultWorld("Greedy"), defaultWorld("Explore"), generateRandomWorld(3, 0),
                                 generateRandomWorld(3, 1)};
    const std::size_t statesPerWorld = 250;  // 1,000 states in all
    CuratedSamplerOptions lazyOptions;
    lazyOptions.candidates = 250;  // keeps the eager reference affordable; the selection logic is the same
    CuratedSamplerOptions eagerOptions = lazyOptions;
    eagerOptions.lazyValidity = false;
    for (const World &world : worlds)
    {
        CuratorFixture lazy(world, lazyOptions, 42), eager(world, eagerOptions, 42);
        std::mt19937 rng(7);
        for (std::size_t i = 0; i < statesPerWorld; ++i)
        {
            lazy.randomValidState(rng);
            lazy.problem.spaceInformation()->copyState(eager.state, lazy.state);
            const std::size_t a = lazy.sampler->sampleManeuverSet(lazy.state, lazy.slots);
            const std::size_t b = eager.sampler->sampleManeuverSet(eager.state, eager.slots);
            ASSERT_EQ(a, b) << world.name << " state " << i;
            ASSERT_EQ(lazy.set(a), eager.set(b)) << world.name << " state " << i;
        }
        EXPECT_LT(lazy.sampler->timings().validityChecks, eager.sampler->timings().validityChecks / 3)
            << "lazy validity checks far fewer candidates";
    }
}

TEST(CuratedSamplerTest, ExploitIsTheArgminOverValidCandidatesAndSetsAreDistinct)
{
    for (bool exact : {false, true})
    {
        CuratedSamplerOptions options;
        options.candidates = 300;
        options.exactRollouts = exact;
        CuratorFixture f(defaultWorld("Explore"), options, 9);
        const auto &si = f.problem.spaceInformation();
        ob::State *end = si->allocState();
        std::mt19937 rng(3);
        for (int trial = 0; trial < 60; ++trial)
        {
            f.randomValidState(rng);
            const std::size_t count = f.sampler->sampleManeuverSet(f.state, f.slots);
            std::size_t valid = 0;
            double best = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < f.sampler->candidateCount(); ++i)
                if (f.sampler->candidateValid(f.state, i))
                {
                    ++valid;
                    best = std::min(best, f.sampler->candidateScore(i));
                }
            ASSERT_EQ(count, std::min<std::size_t>(valid, 5)) << "N + 1 members unless fewer are valid";
            if (count == 0)
                continue;
            const auto &chosen = f.sampler->chosenCandidates();
            ASSERT_EQ(chosen.size(), count);
            EXPECT_EQ(f.sampler->candidateScore(chosen[0]), best) << "exploit = argmin over valid candidates";
            EXPECT_EQ(std::set<std::size_t>(chosen.begin(), chosen.end()).size(), count) << "distinct members";
            const auto members = f.set(count);
            EXPECT_EQ((std::set<std::array<double, 3>>(members.begin(), members.end()).size()), count);
            for (std::size_t k = 0; k < count; ++k)
            {
                const auto steps = f.slots[k].steps;
                EXPECT_EQ(si->propagateWhileValid(f.state, f.slots[k].control, static_cast<int>(steps), end), steps)
                    << "every member is valid";
            }
            if (exact)
            {
                si->propagate(f.state, f.slots[0].control, static_cast<int>(f.slots[0].steps), end);
                EXPECT_DOUBLE_EQ(f.problem.heuristic(end), best) << "exact rollouts score the true end state";
            }
        }
        si->freeState(end);
    }
}

TEST(CuratedSamplerTest, FewerValidCandidatesGiveASmallerSetAndNoneAnEmptyOne)
{
    // Open space, three candidates: at most three members.
    CuratedSamplerOptions three;
    three.candidates = 3;
    CuratorFixture few(defaultWorld("Greedy"), three, 2);
    TreadedStateSpace::write({0, 0, 0, 0, 0}, few.state);
    EXPECT_EQ(few.sampler->sampleManeuverSet(few.state, few.slots), 3u);

    // Full speed 5 cm in front of Greedy's box: every maneuver hits it within its first step.
    CuratorFixture none(defaultWorld("Greedy"));
    TreadedStateSpace::write({8.5 - 0.45 - 0.05, 10, 0, 0.7, 0.7}, none.state);
    ASSERT_TRUE(none.problem.spaceInformation()->isValid(none.state));
    EXPECT_EQ(none.sampler->sampleManeuverSet(none.state, none.slots), 0u);
    ob::State *dest = none.problem.spaceInformation()->allocState();
    EXPECT_EQ(none.sampler->sampleTo(none.controls[0], none.state, dest), 0u) << "sampleTo: nothing valid";
    none.problem.spaceInformation()->freeState(dest);
}

TEST(CuratedSamplerTest, SameSeedGivesTheSameSet)
{
    CuratorFixture a(defaultWorld("Explore"), {}, 77), b(defaultWorld("Explore"), {}, 77), c(defaultWorld("Explore"), {}, 78);
    for (CuratorFixture *f : {&a, &b, &c})
        TreadedStateSpace::write({-2, 1, 0.4, 0.3, 0.5}, f->state);
    const std::size_t na = a.sampler->sampleManeuverSet(a.state, a.slots);
    const std::size_t nb = b.sampler->sampleManeuverSet(b.state, b.slots);
    const std::size_t nc = c.sampler->sampleManeuverSet(c.state, c.slots);
    ASSERT_EQ(na, 5u);
    EXPECT_EQ(a.set(na), b.set(nb));
    EXPECT_NE(a.set(na), c.set(nc));
}

TEST(CuratedSamplerTest, BadOptionsAreRejected)
{
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    auto h = [&problem](const ob::State *s) { return problem.heuristic(s); };
    for (auto change : std::vector<std::function<void(CuratedSamplerOptions &)>>{
             [](auto &o) { o.candidates = 0; }, [](auto &o) { o.trajectoryPoints = 1; },
             [](auto &o) { o.minSteps = 10, o.maxSteps = 5; }})
    {
        CuratedSamplerOptions o;
        change(o);
        EXPECT_THROW(CuratedManeuverSampler(problem.spaceInformation().get(), h, treadedPosition, o), ompl::Exception);
    }
    EXPECT_THROW(CuratedManeuverSampler(problem.spaceInformation().get(), nullptr, treadedPosition), ompl::Exception);
}

TEST(CuratedSamplerTest, OmplControlRrtPlansWithItAsDirectedControlSampler)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    TreadedVehicleProblem problem(defaultWorld("Greedy"));
    CuratedSamplerOptions options;
    options.candidates = 50;
    test::expectRrtPlansWith(problem, curatedSamplerAllocator(problem, options));
}

TEST(CuratedSamplerTest, DirtWithTheCuratorReportsInformedEdgesAndObservesEverySet)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    reseedOmpl(6);
    TreadedVehicleProblem problem(defaultWorld("Explore"));
    auto dirt = makeDirt(problem);
    dirt->setManeuverSamplerAllocator(curatedSamplerAllocator(problem));
    std::size_t observed = 0, members = 0;
    dirt->setManeuverSetObserver([&](const ob::State *s, const std::vector<Maneuver> &set) {
        ASSERT_NE(s, nullptr);
        ++observed;
        members += set.size();
        EXPECT_LE(set.size(), 5u);
    });
    dirt->setMaxIterations(300);
    problem.setup().setPlanner(dirt);
    problem.setup().solve(ob::plannerNonTerminatingCondition());
    const DirtStatistics &s = dirt->statistics();
    EXPECT_EQ(dirt->maneuverSampler()->name(), "Curated");
    EXPECT_EQ(observed, s.maneuverSets);
    EXPECT_GT(s.informedEdges.accepted, 0u);
    EXPECT_LE(s.informedEdges.tried(), members) << "each informed maneuver is tried at most once";
    EXPECT_GT(s.informedEdges.tried(), members / 2);
}
