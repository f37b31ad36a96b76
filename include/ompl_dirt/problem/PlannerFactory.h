#pragma once

#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/planner/sst/DurationSST.h"
#include "ompl_dirt/problem/TreadedTimeBounds.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/CuratedManeuverSampler.h"
#include "ompl_dirt/samplers/LearnedManeuverSampler.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"

#include <memory>
#include <string>

namespace ompl_dirt
{
    struct LearnedModelCache;

    /// Trained networks for the learned samplers: given, or read from `directory` when a learned sampler of that
    /// architecture is first used. Any may be empty.
    struct LearnedModels
    {
        std::shared_ptr<const ManeuverNetworkModel> fc;
        std::shared_ptr<const ManeuverNetworkModel> conv;
        std::string directory;  ///< holds fc.model and conv.model; read only for a model not given
        std::shared_ptr<LearnedModelCache> cache;  ///< the models read from `directory`, shared by copies

        /// The models of `directory`, each read once, when first needed (a missing file throws ModelFileError then).
        static LearnedModels fromDirectory(const std::string &directory);

        /// The model of `architecture`: the one given, else the one of `directory` (read on the first call; thread-
        /// safe), else nullptr. Throws ModelFileError for a file that does not load.
        std::shared_ptr<const ManeuverNetworkModel> model(NetworkArchitecture architecture) const;
    };

    /// Where the shipped models are: $OMPL_DIRT_MODELS if set, else the source tree's models/ when it exists,
    /// else the installed share/ompl_dirt/models.
    std::string shippedModelDirectory();
    /// Loads `directory`/fc.model and `directory`/conv.model. Throws ModelFileError for a missing or bad file.
    LearnedModels loadLearnedModels(const std::string &directory = shippedModelDirectory());

    /// How DIRT is set up for a treaded-vehicle problem beyond its declared parameters.
    struct DirtProblemOptions
    {
        /// Speed (m/s) of the time heuristic: planar distance to the goal disc over this speed. 0 (default): the
        /// vehicle's top planar speed, the strongest admissible choice; a larger speed gives a weaker heuristic.
        double heuristicSpeed = 0.0;
        /// The bounds of the heuristic and of the informed set when heuristicSpeed is 0 (TreadedTimeBounds): by
        /// default the obstacle-aware distance and the acceleration limit; both off gives the paper's heuristic.
        TimeBoundOptions timeBounds;
    };

    /// The maneuver samplers of samplerCatalog() for a treaded-vehicle problem: the problem's time heuristic and
    /// (x, y) trajectories for the curated one, its world and `models` for the learned ones (loaded on first use).
    /// The problem must outlive the registry.
    ManeuverSamplerRegistry treadedSamplerRegistry(const TreadedVehicleProblem &problem,
                                                   const LearnedModels &models = {});

    /// Sets up `dirt` for a treaded-vehicle problem: the time bounds of `options` as heuristic and cost-to-come
    /// (TreadedTimeBounds; building the wavefront on the problem's first use), the planar (x, y) region metric, and
    /// treadedSamplerRegistry(problem, models) for the "maneuver_sampler" parameter. The problem must outlive the
    /// planner.
    /// Throws ompl::Exception for a heuristic speed below the vehicle's top speed (inadmissible).
    void configureDirt(DIRT &dirt, const TreadedVehicleProblem &problem, const LearnedModels &models = {},
                       const DirtProblemOptions &options = {});
    /// A new DIRT, configured by configureDirt().
    std::shared_ptr<DIRT> makeDirt(const TreadedVehicleProblem &problem, const LearnedModels &models = {},
                                   const DirtProblemOptions &options = {});

    /// Sets up a DurationSST for a treaded-vehicle problem: both radii on the planar (x, y) distance, as in the
    /// research implementation.
    void configureDurationSst(DurationSST &sst);

    /// The planar (x, y) position of a treaded-vehicle state.
    std::array<double, 2> treadedPosition(const ompl::base::State *state);

    /// The curated sampler for a treaded-vehicle problem: the problem's time heuristic, (x, y) trajectories.
    ManeuverSamplerAllocator curatedSamplerAllocator(const TreadedVehicleProblem &problem,
                                                     const CuratedSamplerOptions &options = {});

    /// A learned sampler for a treaded-vehicle problem: its world, the time heuristic at the top planar speed.
    ManeuverSamplerAllocator learnedSamplerAllocator(const TreadedVehicleProblem &problem,
                                                     std::shared_ptr<const ManeuverNetworkModel> model,
                                                     LearnedMode mode);
}  // namespace ompl_dirt
