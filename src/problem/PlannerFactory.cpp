#include "ompl_dirt/problem/PlannerFactory.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <string>
#include <filesystem>
#include <mutex>

namespace ompl_dirt
{
    std::string shippedModelDirectory()
    {
        if (const char *fromEnvironment = std::getenv("OMPL_DIRT_MODELS"))
            return fromEnvironment;
        std::error_code error;
        if (std::filesystem::is_directory(OMPL_DIRT_SOURCE_MODEL_DIR, error))
            return OMPL_DIRT_SOURCE_MODEL_DIR;
        return OMPL_DIRT_INSTALLED_MODEL_DIR;
    }

    namespace
    {
        std::shared_ptr<const ManeuverNetworkModel> loadModel(const std::string &directory,
                                                              NetworkArchitecture architecture)
        {
            const char *file = architecture == NetworkArchitecture::FC ? "fc.model" : "conv.model";
            return std::make_shared<const ManeuverNetworkModel>(
                loadModelFile((std::filesystem::path(directory) / file).string()));
        }
    }  // namespace

    struct LearnedModelCache
    {
        std::mutex mutex;
        std::shared_ptr<const ManeuverNetworkModel> fc, conv;
    };

    LearnedModels LearnedModels::fromDirectory(const std::string &directory)
    {
        return {nullptr, nullptr, directory, std::make_shared<LearnedModelCache>()};
    }

    std::shared_ptr<const ManeuverNetworkModel> LearnedModels::model(NetworkArchitecture architecture) const
    {
        const bool isFc = architecture == NetworkArchitecture::FC;
        if (const auto &given = isFc ? fc : conv)
            return given;
        if (directory.empty())
            return nullptr;
        if (!cache)
            return loadModel(directory, architecture);
        const std::lock_guard<std::mutex> lock(cache->mutex);
        std::shared_ptr<const ManeuverNetworkModel> &loaded = isFc ? cache->fc : cache->conv;
        if (!loaded)
            loaded = loadModel(directory, architecture);
        return loaded;
    }

    LearnedModels loadLearnedModels(const std::string &directory)
    {
        return {loadModel(directory, NetworkArchitecture::FC), loadModel(directory, NetworkArchitecture::Conv), {},
                nullptr};
    }

    ManeuverSamplerRegistry treadedSamplerRegistry(const TreadedVehicleProblem &problem, const LearnedModels &models)
    {
        SamplerContext context;
        context.si = problem.spaceInformation().get();
        context.heuristic = [&problem](const ompl::base::State *s) { return problem.heuristic(s); };
        context.projection = treadedPosition;
        context.world = &problem.world();
        // The planner's heuristic speed: h_local is the local shape of the heuristic DIRT plans with.
        context.topSpeed = maxPlanarSpeed(problem.options().vehicle);
        context.model = [models](NetworkArchitecture architecture) { return models.model(architecture); };
        return makeSamplerRegistry(context);
    }

    void configureDirt(DIRT &dirt, const TreadedVehicleProblem &problem, const LearnedModels &models,
                       const DirtProblemOptions &options)
    {
        const double topSpeed = maxPlanarSpeed(problem.options().vehicle);
        if (options.heuristicSpeed == 0.0)
            dirt.setHeuristic([&problem](const ompl::base::State *s) { return problem.heuristic(s); });
        else
        {
            if (!(options.heuristicSpeed >= topSpeed && std::isfinite(options.heuristicSpeed)))
                throw ompl::Exception("heuristic speed " + std::to_string(options.heuristicSpeed) +
                                      " m/s is below the vehicle's top planar speed " + std::to_string(topSpeed) +
                                      " m/s: the heuristic would not be admissible");
            dirt.setHeuristic([&problem, speed = options.heuristicSpeed](const ompl::base::State *s) {
                return problem.heuristic(s, speed);
            });
        }
        dirt.setPlanarRegionMetric(treadedPosition);
        // Admissible cost-to-come for informed sampling: no path covers the planar distance from the nearest start
        // state faster than at the top planar speed.
        dirt.setCostToComeHeuristic([&problem, topSpeed](const ompl::base::State *s) {
            const ompl::base::ProblemDefinitionPtr &pdef = problem.setupPtr()->getProblemDefinition();
            const auto p = treadedPosition(s);
            double closest = std::numeric_limits<double>::infinity();
            for (unsigned int i = 0; i < pdef->getStartStateCount(); ++i)
            {
                const auto q = treadedPosition(pdef->getStartState(i));
                closest = std::min(closest, std::hypot(p[0] - q[0], p[1] - q[1]));
            }
            return std::isfinite(closest) ? closest / topSpeed : 0.0;
        });
        dirt.setManeuverSamplerRegistry(treadedSamplerRegistry(problem, models));
    }

    std::shared_ptr<DIRT> makeDirt(const TreadedVehicleProblem &problem, const LearnedModels &models,
                                   const DirtProblemOptions &options)
    {
        auto dirt = std::make_shared<DIRT>(problem.spaceInformation());
        configureDirt(*dirt, problem, models, options);
        return dirt;
    }

    void configureDurationSst(DurationSST &sst)
    {
        sst.setPlanarProjection(treadedPosition);
    }

    std::array<double, 2> treadedPosition(const ompl::base::State *state)
    {
        const TreadedState t = TreadedStateSpace::read(state);
        return {t.x, t.y};
    }

    ManeuverSamplerAllocator curatedSamplerAllocator(const TreadedVehicleProblem &problem,
                                                     const CuratedSamplerOptions &options)
    {
        return curatedSamplerAllocator([&problem](const ompl::base::State *s) { return problem.heuristic(s); },
                                       treadedPosition, options);
    }

    ManeuverSamplerAllocator learnedSamplerAllocator(const TreadedVehicleProblem &problem,
                                                     std::shared_ptr<const ManeuverNetworkModel> model,
                                                     LearnedMode mode)
    {
        return learnedSamplerAllocator(*problem.spaceInformation(), problem.world(),
                                       maxPlanarSpeed(problem.options().vehicle), std::move(model), mode);
    }
}  // namespace ompl_dirt
