#pragma once

#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/learning/ManeuverNetwork.h"
#include "ompl_dirt/samplers/ManeuverSampler.h"
#include "ompl_dirt/world/World.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// How much of the maneuver set the network provides (the paper's two uses).
    enum class LearnedMode
    {
        Exploit,  ///< u^0 from the network, the other members uniform random
        All       ///< every member the network has a head for from the network
    };

    /// "Exploit" or "All".
    std::string learnedModeName(LearnedMode mode);

    /// Options of the learned sampler beyond the model and the mode.
    struct LearnedSamplerOptions
    {
        /// If set, the model's map parameters must equal these (e.g. those of the data a tool works with).
        std::optional<LocalMapParameters> requiredMaps;
        /// Cell size (m) of the world raster the local maps are read from.
        double rasterResolution = 0.05;
    };

    /// @anchor LearnedManeuverSampler
    /// @par Short description
    /// Maneuver sets predicted by a network trained to imitate the curated sampler (docs/learning.md): from a
    /// state it extracts the state features and the local maps o_local, h_local, runs the Eigen forward pass
    /// and turns each predicted (a_l / a_max, a_r / a_max, duration fraction) into a control and
    /// min_steps + round(fraction x (max_steps - min_steps)) steps. Buffers are allocated at construction; a set
    /// costs one map extraction and one forward pass and allocates nothing. Slots beyond the network's set size
    /// (and, in Exploit mode, all slots but the first) get uniform random maneuvers.
    /// @par External documentation
    /// A. Sivaramakrishnan, Z. Littlefield, K. E. Bekris, Towards Learning Efficient Maneuver Sets for
    /// Kinodynamic Motion Planning, 2019.
    /// Not copyable (ManeuverSampler); one per planner.
    class LearnedManeuverSampler : public ManeuverSampler
    {
    public:
        /// @param si        a treaded-vehicle space (2 controls in [-a_max, a_max]); must outlive the sampler
        /// @param world     the world the local maps are rasterised from (copied)
        /// @param model     a loaded model (loadModelFile); shared, never modified
        /// @param topSpeed  v_max (m/s) of the time heuristic behind h_local and the state features: the planner's,
        ///                  maxPlanarSpeed(vehicle) (learnedSamplerAllocator() passes it)
        /// Throws ompl::Exception if the model does not fit the problem: its step range, propagation step or
        /// acceleration scale differ from the space information's, its state features are not
        /// kStateFeatureCount, or its map parameters differ from options.requiredMaps.
        LearnedManeuverSampler(const ompl::control::SpaceInformation *si, const World &world,
                               std::shared_ptr<const ManeuverNetworkModel> model, LearnedMode mode, double topSpeed,
                               const LearnedSamplerOptions &options = {});
        /// The same with an extractor made beforehand and shared (rasterising a world takes milliseconds; the
        /// extractor is immutable, so samplers of several planners and threads can share it). Its map parameters
        /// must be the model's. options.rasterResolution is unused.
        LearnedManeuverSampler(const ompl::control::SpaceInformation *si, std::shared_ptr<const LocalMapExtractor> maps,
                               std::shared_ptr<const ManeuverNetworkModel> model, LearnedMode mode,
                               const LearnedSamplerOptions &options = {});

        bool informed() const override
        {
            return true;
        }
        /// Exploit mode: only u^0 comes from the network.
        std::size_t informedMembers(std::size_t count) const override
        {
            return mode_ == LearnedMode::Exploit ? std::min<std::size_t>(count, 1) : count;
        }
        /// "FC-Exploit", "FC-All", "Conv-Exploit" or "Conv-All".
        std::string name() const override;

        LearnedMode mode() const
        {
            return mode_;
        }
        const ManeuverNetworkModel &model() const
        {
            return network_.model();
        }
        const LocalMapExtractor &localMaps() const
        {
            return *maps_;
        }

    protected:
        std::size_t doSampleManeuverSet(const ompl::base::State *state, std::vector<Maneuver> &maneuvers) override;

    private:
        LearnedMode mode_;
        std::shared_ptr<const LocalMapExtractor> maps_;
        ManeuverNetwork network_;
        std::vector<float> features_, occupancy_, heuristic_, predicted_;
    };

    /// Throws ompl::Exception (one line, naming the mismatch) unless `model` fits the space information: the
    /// same step range, propagation step and acceleration scale, kStateFeatureCount state features, and the
    /// map parameters of options.requiredMaps if set.
    void checkLearnedModel(const ompl::control::SpaceInformation &si, const ManeuverNetworkModel &model,
                           const LearnedSamplerOptions &options = {});

    /// "FC-Exploit", "Conv-All", ...: the sampler's name() and its label in planner names.
    std::string learnedSamplerLabel(NetworkArchitecture architecture, LearnedMode mode);

    /// An allocator for DIRT: `model` and one LocalMapExtractor of `world` with the time heuristic at `topSpeed`,
    /// made here (so no planner pays for rasterising the world inside solve()), are shared by every sampler it
    /// makes. Checks the model against `si` at once (checkLearnedModel). `world` need not outlive the allocator.
    ManeuverSamplerAllocator learnedSamplerAllocator(const ompl::control::SpaceInformation &si, const World &world,
                                                     double topSpeed, std::shared_ptr<const ManeuverNetworkModel> model,
                                                     LearnedMode mode);
}  // namespace ompl_dirt
