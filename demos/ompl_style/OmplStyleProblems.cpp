#include "OmplStyleProblems.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/ODESolver.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "ompl_dirt/problem/Seeding.h"

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::ompl_style
{
    namespace
    {
        /// An axis-aligned box obstacle in the plane.
        struct Box
        {
            double xMin, yMin, xMax, yMax;
            bool contains(double x, double y) const
            {
                return x >= xMin && x <= xMax && y >= yMin && y <= yMax;
            }
        };

        const double *controlValues(const oc::Control *control)
        {
            return control->as<oc::RealVectorControlSpace::ControlType>()->values;
        }

        std::shared_ptr<oc::RealVectorControlSpace> controlSpace(const ob::StateSpacePtr &space,
                                                                 const std::vector<double> &low,
                                                                 const std::vector<double> &high)
        {
            auto cspace = std::make_shared<oc::RealVectorControlSpace>(space, static_cast<unsigned int>(low.size()));
            ob::RealVectorBounds bounds(static_cast<unsigned int>(low.size()));
            bounds.low = low;
            bounds.high = high;
            cspace->setBounds(bounds);
            return cspace;
        }

        ob::RealVectorBounds squareBounds(unsigned int dimension, double low, double high)
        {
            ob::RealVectorBounds bounds(dimension);
            bounds.setLow(low);
            bounds.setHigh(high);
            return bounds;
        }

        void setSe2Start(oc::SimpleSetup &ss, double x, double y, double yaw)
        {
            ob::ScopedState<ob::SE2StateSpace> start(ss.getStateSpace());
            start->setXY(x, y);
            start->setYaw(yaw);
            ss.setStartState(start);
        }

        /// A disc of positions in the plane, any heading: distanceGoal is the distance to the disc's centre, the
        /// threshold its radius. Works on SE(2) states and on compound states whose first component is SE(2).
        class PositionDiscGoal : public ob::GoalRegion
        {
        public:
            PositionDiscGoal(const ob::SpaceInformationPtr &si, double x, double y, double radius)
                : ob::GoalRegion(si), x_(x), y_(y)
            {
                setThreshold(radius);
            }
            double distanceGoal(const ob::State *st) const override
            {
                const auto *se2 = st->as<ob::SE2StateSpace::StateType>();
                return std::hypot(se2->getX() - x_, se2->getY() - y_);
            }

        private:
            double x_, y_;
        };

        /// (x, y) of a compound state whose first component is SE(2), for KPIECE1's grid.
        class PlanarProjection : public ob::ProjectionEvaluator
        {
        public:
            explicit PlanarProjection(const ob::StateSpace *space) : ob::ProjectionEvaluator(space) {}
            unsigned int getDimension() const override
            {
                return 2;
            }
            void defaultCellSizes() override
            {
                cellSizes_ = {0.5, 0.5};
            }
            void project(const ob::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
            {
                const auto *se2 = state->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
                projection(0) = se2->getX();
                projection(1) = se2->getY();
            }
        };
    }  // namespace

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
                if (!raw->satisfiesBounds(state)) return false;
                for (const Box &b : boxes)
                    if (b.contains(se2->getX(), se2->getY())) return false;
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
}  // namespace ompl_dirt::ompl_style
