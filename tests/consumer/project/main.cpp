// The README's library example, built against the installed package.
#include <ompl_dirt/problem/PlannerFactory.h>
#include <ompl_dirt/problem/Seeding.h>

#include <ompl/util/Console.h>

#include <iostream>

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    ompl_dirt::reseedOmpl(1);
    ompl_dirt::TreadedVehicleProblem problem(ompl_dirt::defaultWorld("Explore"));
    auto dirt = ompl_dirt::makeDirt(problem);
    dirt->setMaxIterations(50000);
    problem.setup().setPlanner(dirt);
    const bool solved = problem.setup().solve(60.0) == ompl::base::PlannerStatus::EXACT_SOLUTION;
    std::cout << dirt->statistics().summary();
    return solved && problem.setup().getSolutionPath().check() ? 0 : 1;
}
