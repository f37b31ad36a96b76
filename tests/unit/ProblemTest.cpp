// Tests of TreadedVehicleProblem: the OMPL problem a world turns into (spaces, durations, start, goal disc,
// heuristic, objective), its option checking, and one short plan with OMPL's control RRT.

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    namespace
    {
        namespace ob = ompl::base;
        namespace oc = ompl::control;

        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        constexpr double kInf = std::numeric_limits<double>::infinity();

        /// OMPL logs every setup and solve at INFO level; keep the test output readable.
        class QuietOmpl : public testing::Environment
        {
        public:
            void SetUp() override
            {
                ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            }
        };
        const auto *const kQuiet = testing::AddGlobalTestEnvironment(new QuietOmpl);

        TreadedState stateOf(const ob::ScopedState<> &s)
        {
            return TreadedStateSpace::read(s.get());
        }
    }  // namespace

    // ---------------------------------------------------------------- what the problem is made of

    TEST(ProblemTest, DefaultsFollowTheSpec)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const oc::SpaceInformationPtr &si = problem.spaceInformation();
        EXPECT_DOUBLE_EQ(si->getPropagationStepSize(), 0.1);
        EXPECT_EQ(si->getMinControlDuration(), 1u);
        EXPECT_EQ(si->getMaxControlDuration(), 50u);

        // Controls: tread accelerations in [-0.2, 0.2]^2.
        const auto *controls = si->getControlSpace()->as<oc::RealVectorControlSpace>();
        ASSERT_EQ(controls->getDimension(), 2u);
        for (unsigned int i = 0; i < 2; ++i)
        {
            EXPECT_EQ(controls->getBounds().low[i], -0.2);
            EXPECT_EQ(controls->getBounds().high[i], 0.2);
        }

        // States: SE(2) in the world's bounds x tread speeds in [-0.7, 0.7]^2.
        const auto *space = si->getStateSpace()->as<ob::CompoundStateSpace>();
        ASSERT_EQ(space->getSubspaceCount(), 2u);
        const auto &pose = space->getSubspace(0)->as<ob::SE2StateSpace>()->getBounds();
        EXPECT_EQ(pose.low[0], -10.0);
        EXPECT_EQ(pose.low[1], -10.0);
        EXPECT_EQ(pose.high[0], 30.0);
        EXPECT_EQ(pose.high[1], 30.0);
        const auto &speeds = space->getSubspace(1)->as<ob::RealVectorStateSpace>()->getBounds();
        EXPECT_EQ(speeds.low[0], -0.7);
        EXPECT_EQ(speeds.high[1], 0.7);

        EXPECT_EQ(problem.options().propagationStep, 0.1);
        EXPECT_EQ(problem.world().name, "Greedy");
        EXPECT_EQ(&problem.validityChecker(), si->getStateValidityChecker().get());
        EXPECT_EQ(problem.goal().get(), problem.setup().getProblemDefinition()->getGoal().get());
    }

    TEST(ProblemTest, CustomDurationsAndStepAreApplied)
    {
        ProblemOptions options;
        options.propagationStep = 0.05;
        options.minControlSteps = 5;
        options.maxControlSteps = 20;
        TreadedVehicleProblem problem(defaultWorld("Explore"), options);
        EXPECT_DOUBLE_EQ(problem.spaceInformation()->getPropagationStepSize(), 0.05);
        EXPECT_EQ(problem.spaceInformation()->getMinControlDuration(), 5u);
        EXPECT_EQ(problem.spaceInformation()->getMaxControlDuration(), 20u);
    }

    TEST(ProblemTest, StartStateEqualsTheWorldStart)
    {
        for (const World &world : {defaultWorld("Greedy"), generateRandomWorld(3, 4)})
        {
            SCOPED_TRACE(world.name);
            TreadedVehicleProblem problem(world);
            const auto &pdef = problem.setup().getProblemDefinition();
            ASSERT_EQ(pdef->getStartStateCount(), 1u);
            const TreadedState start = TreadedStateSpace::read(pdef->getStartState(0));
            EXPECT_EQ(start.x, world.startX);
            EXPECT_EQ(start.y, world.startY);
            EXPECT_EQ(start.theta, world.startTheta);
            EXPECT_EQ(start.vLeft, world.startVLeft);
            EXPECT_EQ(start.vRight, world.startVRight);
            EXPECT_TRUE(problem.validityChecker().isValid(pdef->getStartState(0)));
            EXPECT_FALSE(problem.goal()->isSatisfied(pdef->getStartState(0)));
        }
    }

    TEST(ProblemTest, AcceptedWorldsHaveAValidStartState)
    {
        // A world the problem accepts must give planners a start they can use: a heading outside [-pi, pi) must be
        // wrapped, and start tread speeds beyond the vehicle's bound must be refused. Accepting the world and then
        // handing the planner an invalid start (OMPL: "invalid start state") is the bug this test looks for.
        const std::vector<std::pair<const char *, std::function<void(World &)>>> variants = {
            {"theta 3.5", [](World &w) { w.startTheta = 3.5; }},
            {"theta -4", [](World &w) { w.startTheta = -4.0; }},
            {"theta 2 pi + 0.1", [](World &w) { w.startTheta = 2 * M_PI + 0.1; }},
            {"v_left 0.9", [](World &w) { w.startVLeft = 0.9; }},
            {"v_right -1", [](World &w) { w.startVRight = -1.0; }},
        };
        for (const auto &[what, change] : variants)
        {
            SCOPED_TRACE(what);
            World world = defaultWorld("Greedy");
            change(world);
            try
            {
                TreadedVehicleProblem problem(world);
                const ob::State *start = problem.setup().getProblemDefinition()->getStartState(0);
                EXPECT_TRUE(problem.validityChecker().isValid(start))
                    << "the world was accepted but its start state is invalid";
            }
            catch (const ompl::Exception &)
            {
                // refusing the world is fine
            }
        }
    }

    // ---------------------------------------------------------------- goal, heuristic, metric

    TEST(ProblemTest, GoalDiscIsSatisfiedInsideOnlyWhateverTheHeadingAndSpeeds)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const auto &goal = *problem.goal();
        EXPECT_EQ(goal.centre().x, 20.0);
        EXPECT_EQ(goal.centre().y, 20.0);
        EXPECT_EQ(goal.radius(), 0.5);

        ob::ScopedState<> s(problem.spaceInformation()->getStateSpace());
        std::mt19937 rng(21);
        std::uniform_real_distribution<double> angle(-M_PI, M_PI), speed(-0.7, 0.7);
        for (int i = 0; i < 1000; ++i)
        {
            const double direction = angle(rng);
            for (const auto &[radius, inside] : std::vector<std::pair<double, bool>>{
                     {0.0, true}, {0.25, true}, {0.499, true}, {0.501, false}, {1.0, false}, {10.0, false}})
            {
                TreadedStateSpace::write({20 + radius * std::cos(direction), 20 + radius * std::sin(direction),
                                          angle(rng), speed(rng), speed(rng)},
                                         s.get());
                double distance = -1;
                EXPECT_EQ(goal.isSatisfied(s.get(), &distance), inside) << "radius " << radius;
                EXPECT_NEAR(distance, std::max(0.0, radius - 0.5), 1e-12);
            }
        }
        TreadedStateSpace::write({kNaN, 20, 0, 0, 0}, s.get());
        EXPECT_FALSE(goal.isSatisfied(s.get()));
    }

    TEST(ProblemTest, HeuristicIsDistanceToTheDiscOverTopSpeed)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const auto &si = problem.spaceInformation();
        const auto &objective = problem.setup().getProblemDefinition()->getOptimizationObjective();
        ASSERT_TRUE(objective);
        ASSERT_TRUE(objective->hasCostToGoHeuristic());
        const ob::Goal *goal = problem.goal().get();
        ob::ScopedState<> s(si->getStateSpace()), t(si->getStateSpace());

        std::mt19937 rng(22);
        std::uniform_real_distribution<double> pos(-10, 30), angle(-M_PI, M_PI), speed(-0.7, 0.7);
        for (int i = 0; i < 2000; ++i)
        {
            const TreadedState v{pos(rng), pos(rng), angle(rng), speed(rng), speed(rng)};
            TreadedStateSpace::write(v, s.get());
            const double expected = std::max(0.0, std::hypot(v.x - 20, v.y - 20) - 0.5) / 0.7;
            EXPECT_NEAR(problem.heuristic(s.get()), expected, 1e-12);
            EXPECT_NEAR(objective->costToGo(s.get(), goal).value(), expected, 1e-12);
        }
        // Zero inside the disc, whatever the heading.
        TreadedStateSpace::write({20.3, 19.8, 2.0, 0.5, -0.5}, s.get());
        EXPECT_EQ(problem.heuristic(s.get()), 0.0);
        EXPECT_EQ(objective->costToGo(s.get(), goal).value(), 0.0);
        // From Greedy's start: (sqrt(800) - 0.5) / 0.7 = 39.69 s, a lower bound on any plan.
        TreadedStateSpace::write({0, 0, 0, 0, 0}, s.get());
        EXPECT_NEAR(problem.heuristic(s.get()), (std::sqrt(800.0) - 0.5) / 0.7, 1e-12);

        // Costs are durations: no state cost, and the motion cost is the same planar lower bound.
        TreadedStateSpace::write({1, 2, 0, 0, 0}, s.get());
        TreadedStateSpace::write({4, 6, 1, 0.3, 0.3}, t.get());
        EXPECT_EQ(objective->stateCost(s.get()).value(), objective->identityCost().value());
        EXPECT_NEAR(objective->motionCost(s.get(), t.get()).value(), 5.0 / 0.7, 1e-12);
    }

    TEST(ProblemTest, PlanarDistanceIgnoresHeadingAndSpeeds)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        ob::ScopedState<> a(problem.spaceInformation()->getStateSpace()),
            b(problem.spaceInformation()->getStateSpace());
        TreadedStateSpace::write({1, 2, 0.5, 0.1, 0.2}, a.get());
        TreadedStateSpace::write({4, 6, -2.0, -0.7, 0.7}, b.get());
        EXPECT_DOUBLE_EQ(TreadedVehicleProblem::planarDistance(a.get(), b.get()), 5.0);
        EXPECT_DOUBLE_EQ(TreadedVehicleProblem::planarDistance(b.get(), a.get()), 5.0);
        EXPECT_EQ(TreadedVehicleProblem::planarDistance(a.get(), a.get()), 0.0);
        TreadedStateSpace::write({1, 2, 3.0, -0.5, 0.5}, b.get());
        EXPECT_EQ(TreadedVehicleProblem::planarDistance(a.get(), b.get()), 0.0);
    }

    TEST(ProblemTest, GoalSamplesLieInTheDiscAndInTheStateSpace)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const GoalDisc &goal = *problem.goal();
        EXPECT_TRUE(goal.canSample());
        EXPECT_GT(goal.maxSampleCount(), 0u);
        const auto &si = problem.spaceInformation();
        ob::ScopedState<> s(si->getStateSpace());
        double farthest = 0;
        for (int i = 0; i < 2000; ++i)
        {
            goal.sampleGoal(s.get());
            const TreadedState v = stateOf(s);
            EXPECT_TRUE(goal.isSatisfied(s.get()));
            EXPECT_TRUE(si->satisfiesBounds(s.get()));
            farthest = std::max(farthest, std::hypot(v.x - 20, v.y - 20));
        }
        EXPECT_GT(farthest, 0.4);  // samples fill the disc, not just its centre
    }

    // ---------------------------------------------------------------- refused configurations

    TEST(ProblemTest, InvalidOptionsThrow)
    {
        const std::vector<std::pair<const char *, std::function<void(ProblemOptions &)>>> cases = {
            {"minControlSteps 0", [](auto &o) { o.minControlSteps = 0; }},
            {"maxControlSteps < minControlSteps", [](auto &o) { o.minControlSteps = 10, o.maxControlSteps = 5; }},
            {"propagationStep 0", [](auto &o) { o.propagationStep = 0.0; }},
            {"propagationStep < 0", [](auto &o) { o.propagationStep = -0.1; }},
            {"propagationStep NaN", [](auto &o) { o.propagationStep = kNaN; }},
            {"propagationStep inf", [](auto &o) { o.propagationStep = kInf; }},
            {"gridResolution 0", [](auto &o) { o.validity.gridResolution = 0.0; }},
            {"gridResolution NaN", [](auto &o) { o.validity.gridResolution = kNaN; }},
            {"vehicle icrLeft 0", [](auto &o) { o.vehicle.icrLeft = 0.0; }},
            {"vehicle bodyWidth NaN", [](auto &o) { o.vehicle.bodyWidth = kNaN; }},
        };
        EXPECT_NO_THROW(ProblemOptions{}.validate());
        for (const auto &[what, breakIt] : cases)
        {
            ProblemOptions options;
            breakIt(options);
            EXPECT_THROW(options.validate(), ompl::Exception) << what;
            EXPECT_THROW(TreadedVehicleProblem(defaultWorld("Greedy"), options), ompl::Exception) << what;
        }
    }

    TEST(ProblemTest, WorldWithCollidingStartThrows)
    {
        World world = defaultWorld("Greedy");
        world.obstacles.push_back({{0.5, 0.0}, 0.5, 0.5, 0.0});
        try
        {
            TreadedVehicleProblem problem(world);
            FAIL() << "accepted a world whose start collides";
        }
        catch (const ompl::Exception &e)
        {
            EXPECT_NE(std::string(e.what()).find("collides"), std::string::npos) << e.what();
        }

        // The vehicle's own footprint is used: a start that only a longer body reaches.
        World near = defaultWorld("Greedy");
        near.obstacles.push_back({{1.2, 0.0}, 1.0, 1.0, 0.0});  // from x = 0.7
        EXPECT_NO_THROW(TreadedVehicleProblem{near});
        ProblemOptions longBody;
        longBody.vehicle.bodyLength = 2.0;
        EXPECT_THROW(TreadedVehicleProblem(near, longBody), ompl::Exception);

        World outside = defaultWorld("Greedy");
        outside.startX = 31;
        EXPECT_THROW(TreadedVehicleProblem{outside}, ompl::Exception);
    }

    // ---------------------------------------------------------------- a short plan

    TEST(ProblemTest, ControlRrtFindsAValidPathOnGreedy)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        oc::SimpleSetup &setup = problem.setup();
        auto planner = std::make_shared<oc::RRT>(problem.spaceInformation());
        planner->setGoalBias(0.05);
        setup.setPlanner(planner);
        setup.setup();

        // An iteration budget (RRT checks the condition once per iteration); the time limit is only a safety cap.
        unsigned long iterations = 0;
        const ob::PlannerTerminationCondition budget([&iterations] { return ++iterations > 200000; });
        const ob::PlannerStatus status =
            setup.solve(ob::plannerOrTerminationCondition(budget, ob::timedPlannerTerminationCondition(60.0)));
        RecordProperty("rrt_iterations", std::to_string(iterations));
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION) << "after " << iterations << " iterations";

        const oc::PathControl &path = setup.getSolutionPath();
        ASSERT_GE(path.getStateCount(), 2u);
        ASSERT_EQ(path.getControlCount(), path.getStateCount() - 1);
        EXPECT_TRUE(path.check());  // re-propagates every segment and checks every state

        const auto &si = problem.spaceInformation();
        const TreadedState first = TreadedStateSpace::read(path.getState(0));
        EXPECT_EQ(first.x, 0.0);
        EXPECT_EQ(first.y, 0.0);
        EXPECT_TRUE(problem.goal()->isSatisfied(path.getState(path.getStateCount() - 1)));

        // Re-propagate step by step: every intermediate state (every 0.1 s) is valid, not only the stored ones.
        ob::ScopedState<> s(si->getStateSpace());
        double duration = 0;
        for (std::size_t i = 0; i < path.getControlCount(); ++i)
        {
            const double steps = path.getControlDuration(i) / 0.1;
            EXPECT_NEAR(steps, std::round(steps), 1e-9);
            EXPECT_GE(std::lround(steps), 1);
            EXPECT_LE(std::lround(steps), 50);
            const double *u = path.getControl(i)->as<oc::RealVectorControlSpace::ControlType>()->values;
            EXPECT_LE(std::abs(u[0]), 0.2);
            EXPECT_LE(std::abs(u[1]), 0.2);
            si->copyState(s.get(), path.getState(i));
            for (long k = 0; k < std::lround(steps); ++k)
            {
                si->propagate(s.get(), path.getControl(i), 1, s.get());
                ASSERT_TRUE(si->isValid(s.get())) << "segment " << i << " step " << k;
            }
            EXPECT_LT(TreadedVehicleProblem::planarDistance(s.get(), path.getState(i + 1)), 1e-9);
            duration += path.getControlDuration(i);
        }
        // The heuristic is admissible: no plan is faster than it says.
        EXPECT_DOUBLE_EQ(path.length(), duration);
        EXPECT_GE(duration, problem.heuristic(path.getState(0)));
        RecordProperty("plan_duration_s", std::to_string(duration));
    }
}  // namespace ompl_dirt
