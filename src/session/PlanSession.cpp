#include "ompl_dirt/session/PlanSession.h"

#include "JoinedNames.h"

#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/session/PlanError.h"
#include "ompl_dirt/session/PlannerTable.h"

#include <ompl/base/PlannerTerminationCondition.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <filesystem>
#include <limits>
#include <memory>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        bool equalsIgnoringCase(const std::string &a, const std::string &b)
        {
            return a.size() == b.size() &&
                   std::equal(a.begin(), a.end(), b.begin(),
                              [](unsigned char x, unsigned char y) { return std::tolower(x) == std::tolower(y); });
        }

    }  // namespace

    const char *statusName(ob::PlannerStatus::StatusType status)
    {
        switch (status)
        {
            case ob::PlannerStatus::INVALID_START:
                return "INVALID_START";
            case ob::PlannerStatus::INVALID_GOAL:
                return "INVALID_GOAL";
            case ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE:
                return "UNRECOGNIZED_GOAL_TYPE";
            case ob::PlannerStatus::TIMEOUT:
                return "TIMEOUT";
            case ob::PlannerStatus::APPROXIMATE_SOLUTION:
                return "APPROXIMATE_SOLUTION";
            case ob::PlannerStatus::EXACT_SOLUTION:
                return "EXACT_SOLUTION";
            case ob::PlannerStatus::CRASH:
                return "CRASH";
            case ob::PlannerStatus::ABORT:
                return "ABORT";
            default:
                return "UNKNOWN";
        }
    }

    namespace
    {
        /// True once request.progress returns false; calls it every request.progressInterval s.
        ob::PlannerTerminationCondition progressCondition(TreadedVehicleProblem &problem, const PlanRequest &request)
        {
            using Clock = std::chrono::steady_clock;
            const Clock::time_point start = Clock::now();
            auto next = std::make_shared<Clock::time_point>(start);
            const ob::ProblemDefinitionPtr pdef = problem.setup().getProblemDefinition();
            const auto interval = std::chrono::duration_cast<Clock::duration>(
                std::chrono::duration<double>(std::max(request.progressInterval, 1e-3)));
            return ob::PlannerTerminationCondition([progress = request.progress, start, next, pdef, interval] {
                const Clock::time_point now = Clock::now();
                if (now < *next)
                    return false;
                *next = now + interval;
                const double best = pdef->hasExactSolution() ? pdef->getSolutionPath()->length()
                                                             : std::numeric_limits<double>::infinity();
                return !progress(std::chrono::duration<double>(now - start).count(), best);
            });
        }
    }  // namespace

    World loadWorldByPathOrName(const std::string &spec, const Footprint &footprint, const OccupancyMapOptions &maps)
    {
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(spec, error);
        if (std::filesystem::exists(status))
        {
            if (std::filesystem::is_directory(status))
                throw PlanError("world", "'" + spec + "' is a directory, not a world file");
            return loadWorld(spec, footprint, maps);
        }
        for (const std::string &name : defaultWorldNames())
            if (equalsIgnoringCase(name, spec))
                return defaultWorld(name);
        throw PlanError("world", "no world file '" + spec + "' (nor an embedded world of that name: " +
                                     joinedNames(defaultWorldNames()) + ")");
    }

    LearnedModels learnedModels(const std::string &directory)
    {
        return LearnedModels::fromDirectory(directory.empty() ? shippedModelDirectory() : directory);
    }

    void requireCatalogSampler(const std::string &name)
    {
        for (const SamplerDescription &sampler : samplerCatalog())
            if (sampler.name == name)
                return;
        throw PlanError("sampler", "unknown sampler '" + name + "' (expected one of: " + samplerCatalogNames() + ")");
    }

    ManeuverSamplerAllocator samplerAllocator(const ManeuverSamplerRegistry &registry, const std::string &name)
    {
        try
        {
            return registry.allocator(name);
        }
        catch (const ModelFileError &e)
        {
            throw PlanError("models", e.what());
        }
    }

    void selectSampler(DIRT &dirt, const std::string &name)
    {
        samplerAllocator(dirt.maneuverSamplerRegistry(), name);  // made once, here, for its errors
        dirt.setManeuverSamplerName(name);
    }

    PlanResult runPlan(const PlanRequest &request)
    {
        const Footprint footprint{request.problem.vehicle.bodyLength, request.problem.vehicle.bodyWidth};
        return runPlan(loadWorldByPathOrName(request.world, footprint, request.maps), request);
    }

    PlanResult runPlan(World world, const PlanRequest &request)
    {
        PlanResult run;
        const Footprint footprint{request.problem.vehicle.bodyLength, request.problem.vehicle.bodyWidth};
        const std::string source = world.name + " with the requested start and goal";
        run.world = request.poses.any() ? withStartAndGoal(std::move(world), request.poses, source, footprint)
                                        : std::move(world);
        run.problem = std::make_unique<TreadedVehicleProblem>(run.world, request.problem);
        TreadedVehicleProblem &problem = *run.problem;
        const LearnedModels models = learnedModels(request.models);
        const PlannerKind &kind = plannerKind(request.planner);
        run.planner = kind.make(problem, models, *findDirtConfiguration("default"));
        // Before the planner is renamed, so that errors name it plainly ("DIRT"), and before its setup.
        run.parameters =
            applyPlannerParameters(*run.planner, request.planner, request.parameters, reservedParameters());
        auto *dirt = dynamic_cast<DIRT *>(run.planner.get());
        // DIRT's own budget too (the same iterations alone, where the condition below counts them), so that with
        // several threads it is the budget of all its trees together.
        if (dirt != nullptr && request.iterations)
            dirt->setMaxIterations(static_cast<unsigned int>(
                std::min<unsigned long long>(*request.iterations, std::numeric_limits<unsigned int>::max())));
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
                throw PlanError("sampler", request.planner + " samples plain controls; use dirt or rrt");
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

        ob::PlannerTerminationCondition budget = request.iterations
                                                     ? iterationTerminationCondition(*request.iterations)
                                                     : ob::timedPlannerTerminationCondition(request.seconds);
        if (request.progress)
            budget = ob::plannerOrTerminationCondition(budget, progressCondition(problem, request));
        run.status = setup.solve(budget);
        run.tree = std::make_unique<oc::PlannerData>(problem.spaceInformation());
        setup.getPlannerData(*run.tree);
        run.path = setup.haveSolutionPath() ? &setup.getSolutionPath() : nullptr;
        run.pathValid = run.path != nullptr && run.path->check();
        return run;
    }
}  // namespace ompl_dirt
