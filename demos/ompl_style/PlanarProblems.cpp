// The planar OMPL-style problems: SE(2) bodies and cars (see OmplStyleProblems.h).
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/ODESolver.h>

#include <cmath>
#include <memory>

#include "OmplStyleProblems.h"
#include "OmplStyleSupport.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::ompl_style
{
    OmplStyleProblem se2VelocityBody()
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        space->setBounds(squareBounds(2, -1.0, 1.0));
        auto cspace = controlSpace(space, {-0.3, -0.3}, {0.3, 0.3});
        auto ss = std::make_shared<oc::SimpleSetup>(cspace);
        const oc::SpaceInformation *si = ss->getSpaceInformation().get();
        ss->setStateValidityChecker([si](const ob::State *state) { return si->satisfiesBounds(state); });
        ss->setStatePropagator(
            [](const ob::State *start, const oc::Control *control, const double duration, ob::State *result)
            {
                const auto *se2 = start->as<ob::SE2StateSpace::StateType>();
                const double *u = controlValues(control);
                auto *out = result->as<ob::SE2StateSpace::StateType>();
                out->setXY(se2->getX() + u[0] * duration * std::cos(se2->getYaw()),
                           se2->getY() + u[0] * duration * std::sin(se2->getYaw()));
                out->setYaw(se2->getYaw() + u[1] * duration);  // not wrapped, as in OMPL's demo
            });
        ob::ScopedState<ob::SE2StateSpace> start(space), goal(space);
        start->setXY(-0.5, 0.0);
        start->setYaw(0.0);
        goal->setXY(0.0, 0.5);
        goal->setYaw(0.0);
        ss->setStartAndGoalStates(start, goal, 0.1);
        return {"se2_velocity_body", "SE(2) body, velocity controls, unwrapped heading, default step", ss};
    }

    namespace
    {
        constexpr double kCarLength = 0.2;

        void kinematicCarOde(const oc::ODESolver::StateType &q, const oc::Control *control,
                             oc::ODESolver::StateType &qdot)
        {
            const double *u = controlValues(control);
            qdot.resize(q.size(), 0.0);
            qdot[0] = u[0] * std::cos(q[2]);
            qdot[1] = u[0] * std::sin(q[2]);
            qdot[2] = u[0] * std::tan(u[1]) / kCarLength;
        }

        void wrapHeading(const ob::State * /*start*/, const oc::Control * /*control*/, const double /*duration*/,
                         ob::State *result)
        {
            ob::SO2StateSpace so2;  // as OMPL's demo writes it: a space made on every call, which allocates
            so2.enforceBounds(result->as<ob::SE2StateSpace::StateType>()->as<ob::SO2StateSpace::StateType>(1));
        }
    }  // namespace

    OmplStyleProblem odeKinematicCar()
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        space->setBounds(squareBounds(2, -1.0, 1.0));
        auto cspace = controlSpace(space, {-0.3, -0.5}, {0.3, 0.5});
        auto ss = std::make_shared<oc::SimpleSetup>(cspace);
        const oc::SpaceInformationPtr &si = ss->getSpaceInformation();
        const Box obstacle{-0.2, -0.6, 0.2, 0.3};
        const oc::SpaceInformation *raw = si.get();
        ss->setStateValidityChecker(
            [raw, obstacle](const ob::State *state)
            {
                const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
                return raw->satisfiesBounds(state) && !obstacle.contains(se2->getX(), se2->getY());
            });
        // ODESolver keeps the SpaceInformation it serves, which keeps the propagator that keeps the solver: a
        // shared_ptr cycle that never frees the problem. The SpaceInformation owns the solver, so a non-owning
        // pointer to it is safe and breaks the cycle.
        const oc::SpaceInformationPtr unowned(si.get(), [](oc::SpaceInformation *) {});
        auto solver = std::make_shared<oc::ODEBasicSolver<>>(unowned, &kinematicCarOde);
        ss->setStatePropagator(oc::ODESolver::getStatePropagator(solver, &wrapHeading));
        si->setPropagationStepSize(0.1);
        si->setMinMaxControlDuration(1, 20);
        setSe2Start(*ss, -0.6, -0.5, 0.0);
        ob::ScopedState<ob::SE2StateSpace> goal(space);
        goal->setXY(0.6, -0.5);
        goal->setYaw(0.0);
        ss->setGoalState(goal, 0.15);
        return {"ode_kinematic_car", "kinematic car through ODESolver, heading wrapped by a post-propagation event",
                ss};
    }

    OmplStyleProblem dynamicCar()
    {
        auto pose = std::make_shared<ob::SE2StateSpace>();
        pose->setBounds(squareBounds(2, 0.0, 10.0));
        auto speedSteer = std::make_shared<ob::RealVectorStateSpace>(2);
        ob::RealVectorBounds vb(2);
        vb.setLow(0, -0.5);
        vb.setHigh(0, 2.0);
        vb.setLow(1, -0.6);
        vb.setHigh(1, 0.6);
        speedSteer->setBounds(vb);
        auto space = std::make_shared<ob::CompoundStateSpace>();
        space->addSubspace(pose, 1.0);
        space->addSubspace(speedSteer, 0.0);  // reaching the pose is what counts; speed and steering weigh nothing
        space->lock();
        space->registerDefaultProjection(std::make_shared<PlanarProjection>(space.get()));
        auto cspace = controlSpace(space, {-1.0, -1.0}, {1.0, 1.0});
        auto ss = std::make_shared<oc::SimpleSetup>(cspace);
        const oc::SpaceInformation *si = ss->getSpaceInformation().get();
        const Box obstacle{4.0, 0.0, 6.0, 6.5};
        ss->setStateValidityChecker(
            [si, obstacle](const ob::State *state)
            {
                const auto *se2 = state->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
                return si->satisfiesBounds(state) && !obstacle.contains(se2->getX(), se2->getY());
            });
        ss->setStatePropagator(
            [](const ob::State *start, const oc::Control *control, const double duration, ob::State *result)
            {
                // Euler substeps of x' = v cos(theta), y' = v sin(theta), theta' = v tan(phi) / L, v' = a, phi' = w.
                const auto *in = start->as<ob::CompoundState>();
                const auto *inPose = in->as<ob::SE2StateSpace::StateType>(0);
                const double *inVs = in->as<ob::RealVectorStateSpace::StateType>(1)->values;
                double x = inPose->getX(), y = inPose->getY(), theta = inPose->getYaw(), v = inVs[0], phi = inVs[1];
                const double *u = controlValues(control);
                constexpr int kSubsteps = 4;
                const double h = duration / kSubsteps;
                for (int i = 0; i < kSubsteps; ++i)
                {
                    x += h * v * std::cos(theta);
                    y += h * v * std::sin(theta);
                    theta += h * v * std::tan(phi) / 0.5;
                    v += h * u[0];
                    phi += h * u[1];
                }
                auto *out = result->as<ob::CompoundState>();
                auto *outPose = out->as<ob::SE2StateSpace::StateType>(0);
                outPose->setXY(x, y);
                outPose->setYaw(std::remainder(theta, 2.0 * M_PI));
                double *outVs = out->as<ob::RealVectorStateSpace::StateType>(1)->values;
                outVs[0] = v;
                outVs[1] = phi;
            });
        ss->getSpaceInformation()->setPropagationStepSize(0.1);
        ss->getSpaceInformation()->setMinMaxControlDuration(1, 20);
        ob::ScopedState<ob::CompoundStateSpace> start(space), goal(space);
        start[0] = 1.0;  // x
        start[1] = 1.0;  // y
        start[2] = 0.0;  // yaw
        start[3] = 0.0;  // speed
        start[4] = 0.0;  // steering
        goal = start;
        goal[0] = 9.0;
        goal[2] = 0.0;
        ss->setStartAndGoalStates(start, goal, 1.0);
        return {"dynamic_car", "second-order car, compound space with a weight-0 component", ss};
    }

    OmplStyleProblem unicycleGoalRegion()
    {
        auto space = std::make_shared<ob::SE2StateSpace>();
        space->setBounds(squareBounds(2, 0.0, 10.0));
        auto cspace = controlSpace(space, {0.0, -1.0}, {1.0, 1.0});
        auto ss = std::make_shared<oc::SimpleSetup>(cspace);
        const oc::SpaceInformationPtr &si = ss->getSpaceInformation();
        const std::vector<Box> boxes = {{2.0, 0.0, 3.0, 7.0}, {6.0, 3.0, 7.0, 10.0}};
        const oc::SpaceInformation *raw = si.get();
        ss->setStateValidityChecker(
            [raw, boxes](const ob::State *state)
            {
                const auto *se2 = state->as<ob::SE2StateSpace::StateType>();
                if (!raw->satisfiesBounds(state))
                    return false;
                for (const Box &b : boxes)
                    if (b.contains(se2->getX(), se2->getY()))
                        return false;
                return true;
            });
        ss->setStatePropagator(
            [](const ob::State *start, const oc::Control *control, const double duration, ob::State *result)
            {
                const auto *in = start->as<ob::SE2StateSpace::StateType>();
                const double *u = controlValues(control);
                auto *out = result->as<ob::SE2StateSpace::StateType>();
                const double yaw = in->getYaw() + 0.5 * u[1] * duration;  // midpoint heading
                out->setXY(in->getX() + u[0] * duration * std::cos(yaw), in->getY() + u[0] * duration * std::sin(yaw));
                out->setYaw(std::remainder(in->getYaw() + u[1] * duration, 2.0 * M_PI));
            });
        si->setPropagationStepSize(0.1);
        si->setMinMaxControlDuration(1, 30);
        setSe2Start(*ss, 1.0, 1.0, M_PI / 2);
        ss->setGoal(std::make_shared<PositionDiscGoal>(si, 9.0, 1.0, 0.5));
        return {"unicycle_goal_region", "unicycle among boxes, GoalRegion disc of positions, any heading", ss};
    }
}  // namespace ompl_dirt::ompl_style
