#include "ompl_dirt/problem/PlannerFactory.h"

#include "ompl_dirt/problem/TreadedTimeBounds.h"
#include "ompl_dirt/world/TimeHeuristic.h"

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
        if (*OMPL_DIRT_SOURCE_MODEL_DIR != '\0' && std::filesystem::is_directory(OMPL_DIRT_SOURCE_MODEL_DIR, error))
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

    namespace
    {
        /// DIRT's heuristic and cost-to-come from the treaded vehicle's time bounds.
        void installTimeBounds(DIRT &dirt, const TreadedVehicleProblem &problem, const TimeBoundOptions &options)
        {
            auto bounds = std::make_shared<const TreadedTimeBounds>(problem, options);
            dirt.setHeuristic([bounds](const ompl::base::State *s) { return bounds->costToGo(s); });
            // Admissible cost-to-come for informed sampling; DIRT takes the least over its start states.
            dirt.setCostToComeHeuristic([bounds](const ompl::base::State *s, const ompl::base::State *start) {
                return bounds->costToCome(s, start);
            });
            // The informed set of one start is inside an ellipse around the start and the goal (DIRT samples the
            // whole space and rejects when its problem has several starts).
            dirt.setInformedSampler([bounds](ompl::base::State *state, const ompl::base::State *start,
                                             double costBound, ompl::base::StateSampler &uniform, ompl::RNG &rng) {
                return bounds->sampleInformed(state, start, costBound, uniform, rng);
            });
        }

        /// Dominance within sectors of the direction the vehicle moves in (its heading, turned by pi when the forward
        /// speed is negative); 0 sectors: one class.
        void installMotionSectors(DIRT &dirt, const TreadedVehicleProblem &problem, unsigned int sectors)
        {
            if (sectors == 0)
            {
                dirt.setDominanceClass(nullptr);
                return;
            }
            const TreadedVehicleParameters vehicle = problem.options().vehicle;
            dirt.setDominanceClass([vehicle, sectors](const ompl::base::State *s) {
                const TreadedState t = TreadedStateSpace::read(s);
                const double forward = bodyVelocity(vehicle, t.vLeft, t.vRight).forward;
                const double twoPi = 2.0 * M_PI;
                double direction = std::fmod(t.theta + (forward < 0.0 ? M_PI : 0.0), twoPi);
                if (direction < 0.0)
                    direction += twoPi;
                if (!std::isfinite(direction))
                    return 0;
                return static_cast<int>(std::min<double>(sectors - 1, std::floor(direction / (twoPi / sectors))));
            });
        }

        /// The time bounds of `timeBounds` as DIRT's heuristic, and the parameters of the treaded vehicle's DIRT that
        /// switch them and the motion sectors (so that --param and configuration files reach them).
        void installTreadedParameters(DIRT &dirt, const TreadedVehicleProblem &problem,
                                      const TimeBoundOptions &timeBounds)
        {
            auto chosen = std::make_shared<TimeBoundOptions>(timeBounds);
            installTimeBounds(dirt, problem, *chosen);
            const auto declareSwitch = [&dirt, &problem, chosen](const char *name, bool TimeBoundOptions::*field) {
                dirt.params().declareParam<bool>(
                    name,
                    [&dirt, &problem, chosen, field](bool on) {
                        (*chosen).*field = on;
                        installTimeBounds(dirt, problem, *chosen);
                    },
                    [chosen, field] { return (*chosen).*field; });
                dirt.params()[name].setRangeSuggestion("0,1");
            };
            declareSwitch("wavefront_heuristic", &TimeBoundOptions::wavefront);
            declareSwitch("acceleration_heuristic", &TimeBoundOptions::acceleration);
            declareSwitch("wavefront_clearance", &TimeBoundOptions::wavefrontClearance);
            auto sectors = std::make_shared<unsigned int>(0);
            dirt.params().declareParam<unsigned int>(
                "motion_sectors",
                [&dirt, &problem, sectors](unsigned int n) {
                    if (n > 64)
                        throw ompl::Exception("motion_sectors must be at most 64");
                    *sectors = n;
                    installMotionSectors(dirt, problem, n);
                },
                [sectors] { return *sectors; });
            dirt.params()["motion_sectors"].setRangeSuggestion("0:1:16");
        }
    }  // namespace

    void configureDirt(DIRT &dirt, const TreadedVehicleProblem &problem, const LearnedModels &models,
                       const DirtProblemOptions &options)
    {
        const double topSpeed = maxPlanarSpeed(problem.options().vehicle);
        dirt.setPlanarRegionMetric(treadedPosition);
        // No propagation step moves the body faster than the top planar speed (RK4 and Euler average speeds at
        // most that), so a goal disc further than that allows is out of reach, whatever the controls.
        dirt.setGoalReachTime([topSpeed](const ompl::base::Goal &goal, const ompl::base::State *s) {
            const auto *disc = dynamic_cast<const GoalDisc *>(&goal);
            if (disc == nullptr)
                return 0.0;
            const std::array<double, 2> p = treadedPosition(s);
            return timeToGoalDisc({p[0], p[1]}, disc->centre(), disc->radius(), topSpeed);
        });
        // The problem's objective (MinimumDurationObjective) is only a lower bound of the duration it reports.
        dirt.setOptimizeObjective(false);
        if (options.heuristicSpeed != 0.0)
        {
            // The research implementation's weaker heuristic: the planar distance to the goal at a chosen speed.
            if (!(options.heuristicSpeed >= topSpeed && std::isfinite(options.heuristicSpeed)))
                throw ompl::Exception("heuristic speed " + std::to_string(options.heuristicSpeed) +
                                      " m/s is below the vehicle's top planar speed " + std::to_string(topSpeed) +
                                      " m/s: the heuristic would not be admissible");
            installTimeBounds(dirt, problem, TimeBoundOptions{false, false});
            dirt.setHeuristic([&problem, speed = options.heuristicSpeed](const ompl::base::State *s) {
                return problem.heuristic(s, speed);
            });
        }
        else
            installTreadedParameters(dirt, problem, options.timeBounds);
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
