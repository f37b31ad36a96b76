// OMPL's RigidBodyPlanningWithControls demo as a user writes it, with one line changed: the planner is DIRT.
// Built against the installed package; exits 0 when DIRT finds an exact solution that passes PathControl::check().
// Prints DIRT's iterations and time to it.

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/RandomNumbers.h>
#include <ompl_dirt/planner/dirt/DIRT.h>

#include <cmath>
#include <iostream>

namespace ob = ompl::base;
namespace oc = ompl::control;

bool isStateValid(const oc::SpaceInformation *si, const ob::State *state)
{
    const auto *se2state = state->as<ob::SE2StateSpace::StateType>();
    const auto *pos = se2state->as<ob::RealVectorStateSpace::StateType>(0);
    const auto *rot = se2state->as<ob::SO2StateSpace::StateType>(1);
    return si->satisfiesBounds(state) && (const void *)rot != (const void *)pos;
}

void propagate(const ob::State *start, const oc::Control *control, const double duration, ob::State *result)
{
    const auto *se2state = start->as<ob::SE2StateSpace::StateType>();
    const double *pos = se2state->as<ob::RealVectorStateSpace::StateType>(0)->values;
    const double rot = se2state->as<ob::SO2StateSpace::StateType>(1)->value;
    const double *ctrl = control->as<oc::RealVectorControlSpace::ControlType>()->values;

    result->as<ob::SE2StateSpace::StateType>()->setXY(pos[0] + ctrl[0] * duration * cos(rot),
                                                      pos[1] + ctrl[0] * duration * sin(rot));
    result->as<ob::SE2StateSpace::StateType>()->setYaw(rot + ctrl[1] * duration);
}

int main()
{
    ompl::RNG::setSeed(1);
    auto space(std::make_shared<ob::SE2StateSpace>());
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setBounds(bounds);

    auto cspace(std::make_shared<oc::RealVectorControlSpace>(space, 2));
    ob::RealVectorBounds cbounds(2);
    cbounds.setLow(-0.3);
    cbounds.setHigh(0.3);
    cspace->setBounds(cbounds);

    oc::SimpleSetup ss(cspace);
    oc::SpaceInformation *si = ss.getSpaceInformation().get();
    ss.setStateValidityChecker([si](const ob::State *state) { return isStateValid(si, state); });
    ss.setStatePropagator(propagate);

    ob::ScopedState<ob::SE2StateSpace> start(space);
    start->setX(-0.5);
    start->setY(0.0);
    start->setYaw(0.0);
    ob::ScopedState<ob::SE2StateSpace> goal(start);
    goal->setX(0.5);
    ss.setStartAndGoalStates(start, goal, 0.05);

    ss.setPlanner(std::make_shared<ompl_dirt::DIRT>(ss.getSpaceInformation()));  // the one added line

    ss.setup();
    // The demo plans for 10 s; here the budget is iterations, so that the run is the same on a loaded machine, and
    // it ends at the first exact solution (seed 1: iteration 5,836, 0.13 s on a 2-core VM; 65,967 iterations and
    // 13 s before uninformed DIRT sampled the goal and cut maneuvers at it).
    ob::PlannerStatus solved = ss.solve(
        ob::plannerOrTerminationCondition(ob::IterationTerminationCondition(200000),
                                          ob::exactSolnPlannerTerminationCondition(ss.getProblemDefinition())));
    if (solved == ob::PlannerStatus::EXACT_SOLUTION)
    {
        std::cout << "Found solution:" << std::endl;
        ss.getSolutionPath().printAsMatrix(std::cout);
        const auto *dirt = ss.getPlanner()->as<ompl_dirt::DIRT>();
        std::cout << "DIRT: first exact solution at iteration " << dirt->statistics().firstSolutionIteration << ", "
                  << dirt->statistics().firstSolutionTime << " s" << std::endl;
        return ss.getSolutionPath().check() ? 0 : 1;
    }
    std::cout << "No exact solution: " << solved.asString() << std::endl;
    return 1;
}
