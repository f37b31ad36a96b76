#pragma once

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/samplers/ManeuverSampler.h"

#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/util/Console.h>

#include <cstdint>
#include <memory>
#include <string>

namespace ompl_dirt::test
{
    /// The shipped models of the source tree (models/fc.model, models/conv.model), loaded once.
    inline const LearnedModels &shippedModels()
    {
        static const LearnedModels models = loadLearnedModels(std::string(OMPL_DIRT_SOURCE_DIR) + "/models");
        return models;
    }

    /// OMPL's control RRT (goal bias 0.05, OMPL seed `seed`) with the samplers of `allocator` as its directed control
    /// sampler solves `problem` exactly, with a valid path.
    inline void expectRrtPlansWith(TreadedVehicleProblem &problem, const ManeuverSamplerAllocator &allocator,
                                   std::uint32_t seed = 4)
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        reseedOmpl(seed);
        problem.spaceInformation()->setDirectedControlSamplerAllocator(
            [allocator](const ompl::control::SpaceInformation *si) -> ompl::control::DirectedControlSamplerPtr {
                return allocator(si);
            });
        auto rrt = std::make_shared<ompl::control::RRT>(problem.spaceInformation());
        rrt->setGoalBias(0.05);
        problem.setup().setPlanner(rrt);
        // RRT counts no iterations; the exact-solution condition ends it, 120 s is only a safety cap.
        const auto status = problem.setup().solve(ompl::base::plannerOrTerminationCondition(
            ompl::base::exactSolnPlannerTerminationCondition(problem.setup().getProblemDefinition()),
            ompl::base::timedPlannerTerminationCondition(120.0)));
        ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(problem.setup().getSolutionPath().check());
    }
}  // namespace ompl_dirt::test
