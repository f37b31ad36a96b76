// The OMPL-style problems beyond the plane (a double integrator, a rigid body in SE(3)), the conformance list and
// the seeded run to a first solution (see OmplStyleProblems.h); the planar problems are in PlanarProblems.cpp.
#include "OmplStyleProblems.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "OmplStyleSupport.h"
#include "ompl_dirt/problem/Seeding.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::ompl_style
{
    OmplStyleProblem doubleIntegrator2D()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(4);
        ob::RealVectorBounds bounds(4);
        bounds.setLow(0, 0.0);
        bounds.setHigh(0, 10.0);
        bounds.setLow(1, 0.0);
        bounds.setHigh(1, 10.0);
        bounds.setLow(2, -1.0);
        bounds.setHigh(2, 1.0);
        bounds.setLow(3, -1.0);
        bounds.setHigh(3, 1.0);
        space->setBounds(bounds);
        auto cspace = controlSpace(space, {-0.5, -0.5}, {0.5, 0.5});
        auto ss = std::make_shared<oc::SimpleSetup>(cspace);
        const oc::SpaceInformation *si = ss->getSpaceInformation().get();
        const Box wall{4.5, 0.0, 5.5, 6.0};
        ss->setStateValidityChecker(
            [si, wall](const ob::State *state)
            {
                const double *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
                return si->satisfiesBounds(state) && !wall.contains(q[0], q[1]);
            });
        ss->setStatePropagator(
            [](const ob::State *start, const oc::Control *control, const double duration, ob::State *result)
            {
                const double *q = start->as<ob::RealVectorStateSpace::StateType>()->values;
                const double *u = controlValues(control);
                double *out = result->as<ob::RealVectorStateSpace::StateType>()->values;
                out[0] = q[0] + q[2] * duration + 0.5 * u[0] * duration * duration;
                out[1] = q[1] + q[3] * duration + 0.5 * u[1] * duration * duration;
                out[2] = q[2] + u[0] * duration;
                out[3] = q[3] + u[1] * duration;
            });
        ss->getSpaceInformation()->setPropagationStepSize(0.2);
        ss->getSpaceInformation()->setMinMaxControlDuration(1, 10);
        ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
        start[0] = 1.0;
        start[1] = 1.0;
        start[2] = start[3] = 0.0;
        goal[0] = 9.0;
        goal[1] = 1.0;
        goal[2] = goal[3] = 0.0;
        ss->setStartAndGoalStates(start, goal, 0.8);
        return {"double_integrator_2d", "2-D double integrator through the gap of a wall", ss};
    }

    OmplStyleProblem rigidBody3D()
    {
        auto space = std::make_shared<ob::SE3StateSpace>();
        space->setBounds(squareBounds(3, -5.0, 5.0));
        // forward speed, roll, pitch and yaw rates in the body frame
        auto cspace = controlSpace(space, {0.0, -1.0, -1.0, -1.0}, {1.0, 1.0, 1.0, 1.0});
        auto ss = std::make_shared<oc::SimpleSetup>(cspace);
        const oc::SpaceInformation *si = ss->getSpaceInformation().get();
        ss->setStateValidityChecker(
            [si](const ob::State *state)
            {
                const auto *se3 = state->as<ob::SE3StateSpace::StateType>();
                const bool inBox =
                    std::abs(se3->getX()) < 1.5 && std::abs(se3->getY()) < 1.5 && std::abs(se3->getZ()) < 1.5;
                return si->satisfiesBounds(state) && !inBox;
            });
        ss->setStatePropagator(
            [](const ob::State *start, const oc::Control *control, const double duration, ob::State *result)
            {
                const auto *in = start->as<ob::SE3StateSpace::StateType>();
                const auto &r = in->rotation();
                const double *u = controlValues(control);
                // body x axis of the quaternion (w, x, y, z)
                const double fx = 1.0 - 2.0 * (r.y * r.y + r.z * r.z);
                const double fy = 2.0 * (r.x * r.y + r.w * r.z);
                const double fz = 2.0 * (r.x * r.z - r.w * r.y);
                auto *out = result->as<ob::SE3StateSpace::StateType>();
                out->setXYZ(in->getX() + u[0] * duration * fx, in->getY() + u[0] * duration * fy,
                            in->getZ() + u[0] * duration * fz);
                // q <- q * exp(omega dt / 2), then normalised
                const double wx = u[1] * duration, wy = u[2] * duration, wz = u[3] * duration;
                const double angle = std::sqrt(wx * wx + wy * wy + wz * wz);
                double dw = 1.0, dx = 0.0, dy = 0.0, dz = 0.0;
                if (angle > 1e-12)
                {
                    const double s = std::sin(0.5 * angle) / angle;
                    dw = std::cos(0.5 * angle);
                    dx = wx * s;
                    dy = wy * s;
                    dz = wz * s;
                }
                const double qw = r.w * dw - r.x * dx - r.y * dy - r.z * dz;
                const double qx = r.w * dx + r.x * dw + r.y * dz - r.z * dy;
                const double qy = r.w * dy - r.x * dz + r.y * dw + r.z * dx;
                const double qz = r.w * dz + r.x * dy - r.y * dx + r.z * dw;
                const double norm = std::sqrt(qw * qw + qx * qx + qy * qy + qz * qz);
                auto &q = out->rotation();
                q.w = qw / norm;
                q.x = qx / norm;
                q.y = qy / norm;
                q.z = qz / norm;
            });
        ss->getSpaceInformation()->setPropagationStepSize(0.1);
        ss->getSpaceInformation()->setMinMaxControlDuration(1, 20);
        ob::ScopedState<ob::SE3StateSpace> start(space), goal(space);
        start->setXYZ(-3.0, -3.0, -3.0);
        start->rotation().setIdentity();
        goal->setXYZ(3.0, 3.0, 3.0);
        goal->rotation().setIdentity();
        ss->setStartAndGoalStates(start, goal, 2.0);
        return {"rigid_body_3d", "SE(3) body, forward speed and body rates, GoalState with a threshold", ss};
    }

    std::vector<std::function<OmplStyleProblem()>> conformanceProblems()
    {
        return {se2VelocityBody, odeKinematicCar, dynamicCar, doubleIntegrator2D, rigidBody3D, unicycleGoalRegion};
    }
}  // namespace ompl_dirt::ompl_style

namespace ompl_dirt::ompl_style
{
    RunOutcome runToFirstSolution(const std::function<OmplStyleProblem()> &makeProblem, const PlannerAllocator &planner,
                                  unsigned long long iterationBudget, std::uint32_t seed)
    {
        ompl_dirt::reseedOmpl(seed);
        const OmplStyleProblem problem = makeProblem();
        oc::SimpleSetup &ss = *problem.setup;
        ss.setPlanner(planner(ss.getSpaceInformation()));
        ss.setup();
        auto evaluations = std::make_shared<unsigned long long>(0);
        const ob::PlannerTerminationCondition budget([evaluations, iterationBudget]
                                                     { return ++*evaluations > iterationBudget; });
        const ob::PlannerTerminationCondition ptc = ob::plannerOrTerminationCondition(
            budget, ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition()));
        RunOutcome outcome;
        outcome.status = ss.solve(ptc);
        outcome.exact = outcome.status == ob::PlannerStatus::EXACT_SOLUTION;
        // The condition was evaluated once per iteration and once more when it ended the loop.
        outcome.iterations = std::min(*evaluations > 0 ? *evaluations - 1 : 0, iterationBudget);
        outcome.seconds = ss.getLastPlanComputationTime();
        if (outcome.exact)
        {
            outcome.pathValid = ss.getSolutionPath().check();
            outcome.cost = ss.getSolutionPath().length();
        }
        return outcome;
    }

    RunOutcome runWithPathLength(const std::function<OmplStyleProblem()> &makeProblem, const PlannerAllocator &planner,
                                 double seconds, std::uint32_t seed)
    {
        ompl_dirt::reseedOmpl(seed);
        const OmplStyleProblem problem = makeProblem();
        oc::SimpleSetup &ss = *problem.setup;
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation());
        ss.setOptimizationObjective(objective);
        ss.setPlanner(planner(ss.getSpaceInformation()));
        ss.setup();
        RunOutcome outcome;
        outcome.status = ss.solve(seconds);
        outcome.exact = outcome.status == ob::PlannerStatus::EXACT_SOLUTION;
        if (outcome.exact)
        {
            oc::PathControl path = ss.getSolutionPath();
            outcome.pathValid = path.check();
            path.interpolate();
            outcome.cost = path.asGeometric().cost(objective).value();
        }
        return outcome;
    }
}  // namespace ompl_dirt::ompl_style
