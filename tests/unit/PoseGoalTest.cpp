// Goals with a heading (World::goalTheta, GoalDisc), start and goal changes (withStartAndGoal) and trajectories
// sampled from a solution (io/Trajectory.h).

#include "ompl_dirt/io/Trajectory.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdint>
#include <memory>
#include <sstream>

using namespace ompl_dirt;
namespace ob = ompl::base;

namespace
{
    /// A state of `problem` at (x, y, theta), tread speeds 0.
    ob::ScopedState<> stateAt(const TreadedVehicleProblem &problem, double x, double y, double theta)
    {
        ob::ScopedState<> state(problem.spaceInformation()->getStateSpace());
        TreadedStateSpace::write({x, y, theta, 0.0, 0.0}, state.get());
        return state;
    }
}  // namespace

TEST(PoseGoalTest, AGoalHeadingIsCheckedSampledAndBoundsTheDistance)
{
    World world = defaultWorld("Greedy");
    world = withStartAndGoal(world, {{}, {}, {}, {}, {}, {}, M_PI / 2, 0.2}, "test");
    ASSERT_TRUE(world.goalTheta.has_value());
    TreadedVehicleProblem problem(world);
    const GoalDisc &goal = *problem.goal();
    EXPECT_TRUE(goal.isSatisfied(stateAt(problem, 20.0, 20.1, M_PI / 2 + 0.19).get()));
    EXPECT_FALSE(goal.isSatisfied(stateAt(problem, 20.0, 20.1, M_PI / 2 + 0.25).get()));
    EXPECT_FALSE(goal.isSatisfied(stateAt(problem, 21.0, 20.0, M_PI / 2).get()));
    // Across the wrap-around: -3/2 pi is pi/2.
    EXPECT_TRUE(goal.isSatisfied(stateAt(problem, 20.0, 20.0, -1.5 * M_PI).get()));
    // Inside the disc with a wrong heading the distance is the heading error beyond the tolerance, at the vehicle's
    // top speed over its top yaw rate: a lower bound of the time to turn, times the top speed.
    const TreadedVehicleParameters vehicle;
    const double metresPerRadian = maxPlanarSpeed(vehicle) / maxYawRate(vehicle);
    EXPECT_NEAR(goal.distanceGoal(stateAt(problem, 20.0, 20.0, M_PI / 2 + 1.2).get()), 1.0 * metresPerRadian, 1e-12);
    EXPECT_NEAR(goal.distanceGoal(stateAt(problem, 25.0, 20.0, M_PI / 2).get()), 4.5, 1e-12);
    for (int i = 0; i < 200; ++i)
    {
        ob::ScopedState<> sample(problem.spaceInformation()->getStateSpace());
        goal.sampleGoal(sample.get());
        EXPECT_TRUE(goal.isSatisfied(sample.get()));
    }
}

TEST(PoseGoalTest, StartAndGoalChangesAreValidatedAndGoalHeadingsRoundTripInWorldFiles)
{
    const World greedy = defaultWorld("Greedy");
    EXPECT_THROW(withStartAndGoal(greedy, {{}, {}, {}, 500.0, {}, {}, {}, {}}, "far"), WorldFileError);
    EXPECT_THROW(withStartAndGoal(greedy, {10.0, 10.0, {}, {}, {}, {}, {}, {}}, "in the box"), WorldFileError);
    EXPECT_THROW(withStartAndGoal(greedy, {{}, {}, {}, {}, {}, {}, {}, 0.3}, "no heading"), WorldFileError);
    EXPECT_THROW(withStartAndGoal(greedy, {{}, {}, {}, {}, {}, {}, 1.0, 4.0}, "tolerance > pi"), WorldFileError);
    const World moved = withStartAndGoal(greedy, {1.0, 2.0, 0.5, 15.0, 25.0, 1.0, -2.0, 0.4}, "moved");
    EXPECT_EQ(moved.startX, 1.0);
    EXPECT_EQ(moved.startTheta, 0.5);
    EXPECT_EQ(moved.goalCentre.y, 25.0);
    std::ostringstream file;
    writeWorld(file, moved);
    const World read = parseWorldText(file.str(), "moved.world");
    ASSERT_TRUE(read.goalTheta.has_value());
    EXPECT_EQ(*read.goalTheta, -2.0);
    EXPECT_EQ(read.goalHeadingTolerance, 0.4);
    EXPECT_THROW(parseWorldText("format ompl_dirt_world 1\nbounds 0 0 10 10\nstart 1 1 0\ngoal 5 5 1 nan\n", "w"),
                 WorldFileError);
    EXPECT_FALSE(parseWorldText("format ompl_dirt_world 1\nbounds 0 0 10 10\nstart 1 1 0\ngoal 5 5 1\n", "w")
                     .goalTheta.has_value());
}

namespace
{
    /// A problem on the embedded world `name` that DIRT has solved within `iterations`, OMPL seeded with `seed`.
    std::unique_ptr<TreadedVehicleProblem> solvedProblem(const std::string &name, std::uint32_t seed,
                                                         unsigned int iterations)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        reseedOmpl(seed);
        auto problem = std::make_unique<TreadedVehicleProblem>(defaultWorld(name));
        const auto dirt = makeDirt(*problem);
        dirt->setMaxIterations(iterations);
        problem->setup().setPlanner(dirt);
        EXPECT_TRUE(problem->setup().solve(60.0));
        return problem;
    }

    /// The trajectory as sampleTrajectory() first computed it: each sample propagated afresh from its segment's
    /// start, in whole steps and then the rest of a step.
    std::vector<TreadedState> samplesFromEachSegmentsStart(const ompl::control::PathControl &path, double period)
    {
        const auto *si = dynamic_cast<const ompl::control::SpaceInformation *>(path.getSpaceInformation().get());
        ompl::base::State *state = si->allocState();
        std::vector<TreadedState> samples;
        double segmentStart = 0.0;
        std::size_t next = 0;
        for (std::size_t k = 0; k < path.getControlCount(); ++k)
        {
            const double segmentEnd = segmentStart + path.getControlDuration(k);
            for (; next * period < segmentEnd - 1e-12; ++next)
            {
                const double offset = next * period - segmentStart, step = si->getPropagationStepSize();
                const auto steps = static_cast<int>(std::floor(offset / step + 1e-9));
                si->copyState(state, path.getState(k));
                if (steps > 0)
                    si->propagate(path.getState(k), path.getControl(k), steps, state);
                if (offset - steps * step > 1e-12)
                    si->getStatePropagator()->propagate(state, path.getControl(k), offset - steps * step, state);
                samples.push_back(TreadedStateSpace::read(state));
            }
            segmentStart = segmentEnd;
        }
        si->freeState(state);
        return samples;
    }
}  // namespace

TEST(PoseGoalTest, ATrajectorySampledIncrementallyEqualsOneSampledFromEachSegmentsStart)
{
    const auto problem = solvedProblem("Explore", 5, 20000);
    const ompl::control::PathControl &path = problem->setup().getSolutionPath();
    // Periods shorter and longer than a step (0.1 s), and one that is not a multiple of it.
    for (const double period : {0.03, 0.1, 0.25, 0.37, 2.0})
    {
        const std::vector<TrajectoryPoint> samples = sampleTrajectory(path, period);
        const std::vector<TreadedState> reference = samplesFromEachSegmentsStart(path, period);
        ASSERT_EQ(samples.size(), reference.size() + 1) << period;  // and the path's last state
        for (std::size_t i = 0; i < reference.size(); ++i)
        {
            const TreadedState &a = samples[i].state, &b = reference[i];
            ASSERT_TRUE(a.x == b.x && a.y == b.y && a.theta == b.theta && a.vLeft == b.vLeft && a.vRight == b.vRight)
                << "period " << period << ", sample " << i;
        }
    }
}

TEST(PoseGoalTest, ATrajectoryIsThePathPropagatedEveryPeriod)
{
    const auto problem = solvedProblem("Greedy", 3, 5000);
    const ompl::control::PathControl &path = problem->setup().getSolutionPath();
    const std::vector<TrajectoryPoint> samples = sampleTrajectory(path, 0.25);
    ASSERT_GE(samples.size(), 3u);
    for (std::size_t i = 0; i + 1 < samples.size(); ++i)
        EXPECT_NEAR(samples[i].time, 0.25 * static_cast<double>(i), 1e-12);
    EXPECT_NEAR(samples.back().time, path.length(), 1e-12);
    const TreadedState end = TreadedStateSpace::read(path.getState(path.getStateCount() - 1));
    EXPECT_EQ(samples.back().state.x, end.x);
    EXPECT_EQ(samples.front().state.x, 0.0);
    // Consecutive samples are no further apart than the top speed allows.
    for (std::size_t i = 0; i + 1 < samples.size(); ++i)
        EXPECT_LE(std::hypot(samples[i + 1].state.x - samples[i].state.x, samples[i + 1].state.y - samples[i].state.y),
                  0.7 * 0.25 + 1e-9);
    std::ostringstream csv, yaml;
    writeTrajectoryCsv(samples, csv);
    writeTrajectoryYaml(samples, yaml);
    EXPECT_EQ(csv.str().rfind("time,x,y,theta,v_left,v_right\n", 0), 0u);
    EXPECT_NE(yaml.str().find("frame_id: map"), std::string::npos);
    EXPECT_THROW(sampleTrajectory(path, 0.0), std::invalid_argument);
    EXPECT_THROW(sampleTrajectory(path, 1e-12), std::invalid_argument);
}
