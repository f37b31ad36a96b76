#pragma once

// Control problems written the way OMPL's own demos and users write them, independently of the treaded vehicle:
// plain propagator functions, validity checkers that reject out-of-bounds states, OMPL's goal classes. The
// conformance tests run DIRT and OMPL's control planners on them, and ompl_dirt_conformance measures both.
// None of them knows about DIRT: a planner is added with ss->setPlanner(...).

#include <ompl/control/SimpleSetup.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace ompl_dirt::ompl_style
{
    /// One problem: a ready SimpleSetup (spaces, propagator, validity checker, start, goal) and a line about it.
    struct OmplStyleProblem
    {
        std::string name;
        std::string description;
        ompl::control::SimpleSetupPtr setup;
    };

    /// An SE(2) body with velocity controls (forward speed, turn rate) whose propagator does not wrap the heading,
    /// and a validity checker that rejects out-of-bounds states (OMPL's RigidBodyPlanningWithControls demo), with
    /// the SpaceInformation's default propagation step and durations. GoalState with a threshold.
    OmplStyleProblem se2VelocityBody();

    /// A kinematic car integrated by ompl::control::ODESolver (ODEBasicSolver) whose post-propagation event wraps
    /// the heading (OMPL's RigidBodyPlanningWithODESolverAndControls demo), around a box obstacle.
    OmplStyleProblem odeKinematicCar();

    /// A second-order car, state SE(2) x (speed, steering angle) in a compound space whose second component has
    /// distance weight 0, controls (acceleration, steering rate), integrated inside its propagator.
    OmplStyleProblem dynamicCar();

    /// A 2-D double integrator (position, velocity in one RealVectorStateSpace) through the gap of a wall.
    OmplStyleProblem doubleIntegrator2D();

    /// A 3-D rigid body, SE(3) with forward speed and three body rates as controls (quaternion integrated in the
    /// propagator), to a GoalState with a threshold, around a box.
    OmplStyleProblem rigidBody3D();

    /// A unicycle among boxes with a GoalRegion subclass: a disc of positions, any heading (threshold = radius).
    OmplStyleProblem unicycleGoalRegion();

    /// All six, in the order above.
    std::vector<std::function<OmplStyleProblem()>> conformanceProblems();
}  // namespace ompl_dirt::ompl_style

namespace ompl_dirt::ompl_style
{
    /// One planner run on a fresh copy of a problem.
    struct RunOutcome
    {
        ompl::base::PlannerStatus status;
        bool exact = false;                 ///< an exact solution was found
        bool pathValid = false;             ///< the solution passes PathControl::check()
        unsigned long long iterations = 0;  ///< loop iterations to the first exact solution (all, without one)
        double seconds = 0;                 ///< planning time to the first exact solution (all, without one)
        double cost = 0;                    ///< the solution's control duration (s); 0 without one
    };

    using PlannerAllocator = std::function<ompl::base::PlannerPtr(const ompl::control::SpaceInformationPtr &)>;

    /// Seeds OMPL with `seed`, builds `makeProblem()`, adds the planner and solves until the first exact
    /// solution or `iterationBudget` loop iterations. The budget counts evaluations of the termination condition,
    /// which DIRT, RRT and KPIECE1 make once per loop iteration. For an optimising planner, the run stops at its
    /// first exact solution (exactSolnPlannerTerminationCondition).
    RunOutcome runToFirstSolution(const std::function<OmplStyleProblem()> &makeProblem, const PlannerAllocator &planner,
                                  unsigned long long iterationBudget, std::uint32_t seed);

    /// Seeds OMPL with `seed`, builds `makeProblem()` with a PathLengthOptimizationObjective, adds the planner and
    /// solves for `seconds` of wall time. `cost` is the path length of the solution re-propagated at every
    /// propagation step (PathControl::interpolate, then the objective's cost of the geometric path): one measure
    /// for every planner, whatever the planner itself sums. `seconds` in the outcome is the planning time to the
    /// first exact solution as the planner reports it, 0 when it does not.
    RunOutcome runWithPathLength(const std::function<OmplStyleProblem()> &makeProblem, const PlannerAllocator &planner,
                                 double seconds, std::uint32_t seed);
}  // namespace ompl_dirt::ompl_style
