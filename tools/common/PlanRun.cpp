#include "common/PlanRun.h"

#include "common/CommandLineSupport.h"
#include "common/ProblemArguments.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedPlanners.h"

#include <ompl/base/PlannerTerminationCondition.h>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::cli
{
    PlanRun runPlan(const PlanRequest &request)
    {
        const Footprint footprint{request.problem.vehicle.bodyLength, request.problem.vehicle.bodyWidth};
        return runPlan(loadWorldByPathOrName(request.world, footprint), request);
    }

    PlanRun runPlan(World world, const PlanRequest &request)
    {
        PlanRun run;
        run.world = std::move(world);
        run.problem = std::make_unique<TreadedVehicleProblem>(run.world, request.problem);
        TreadedVehicleProblem &problem = *run.problem;
        const LearnedModels models = modelsFlag(request.models);
        const TreadedPlannerKind *kind = findTreadedPlannerKind(request.planner);
        if (kind == nullptr)
        {
            std::string names;
            for (const TreadedPlannerKind &known : treadedPlannerKinds())
                names += (names.empty() ? "" : ", ") + known.name;
            throw UsageError("unknown planner '" + request.planner + "' (expected one of: " + names + ")");
        }
        run.planner = kind->make(problem, models);
        // Before the planner is renamed, so that errors name it plainly ("DIRT"), and before its setup.
        run.parameters = applyPlannerParameters(*run.planner, request.planner, request.parameters, request.reserved);
        auto *dirt = dynamic_cast<DIRT *>(run.planner.get());
        if (dirt != nullptr && request.customSampler)
        {
            dirt->setManeuverSamplerAllocator(request.customSampler);
            dirt->setName("DIRT-" + request.customSamplerLabel);
        }
        else if (dirt != nullptr)
        {
            selectSampler(*dirt, request.sampler);
            dirt->setName("DIRT-" + dirt->maneuverSamplerRegistry().label(request.sampler));
        }
        else if (request.customSampler || request.sampler != ManeuverSamplerRegistry::randomSamplerName())
        {
            if (request.planner != "rrt")
                throw UsageError("sampler: " + request.planner + " samples plain controls; use dirt or rrt");
            // RRT's directed control sampler.
            const ManeuverSamplerAllocator sampler =
                request.customSampler ? request.customSampler
                                      : samplerAllocator(treadedSamplerRegistry(problem, models), request.sampler);
            problem.spaceInformation()->setDirectedControlSamplerAllocator(
                [sampler](const oc::SpaceInformation *si) -> oc::DirectedControlSamplerPtr { return sampler(si); });
        }
        oc::SimpleSetup &setup = problem.setup();
        setup.setPlanner(run.planner);
        setup.setup();

        run.status = request.iterations ? setup.solve(iterationTerminationCondition(*request.iterations))
                                        : setup.solve(ob::timedPlannerTerminationCondition(request.seconds));
        run.tree = std::make_unique<oc::PlannerData>(problem.spaceInformation());
        setup.getPlannerData(*run.tree);
        run.path = setup.haveSolutionPath() ? &setup.getSolutionPath() : nullptr;
        run.pathValid = run.path != nullptr && run.path->check();
        return run;
    }
}  // namespace ompl_dirt::cli
