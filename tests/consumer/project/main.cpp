#include <ompl_dirt/problem/TreadedVehicleProblem.h>

#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <iostream>

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Greedy"));
    problem.setup().setPlanner(std::make_shared<ompl::control::RRT>(problem.spaceInformation()));
    problem.setup().setup();
    // Only linking and running the installed package matters here; the plan is a smoke check.
    const auto status = problem.setup().solve(1.0);
    std::cout << "consumer: " << status.asString() << std::endl;
    return problem.spaceInformation()->getPropagationStepSize() == 0.1 ? 0 : 1;
}
