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
        /// The collision screen, off by default. When on, each network maneuver is rolled out step by step with the
        /// problem's state propagator for its whole duration, until its position leaves the window of o_local; one
        /// that puts a point of the body (`screenFootprint`, sampled on a grid at most a cell apart, corners
        /// included) into an occupied cell of o_local, or reaches a state that is not finite, is replaced by a
        /// uniform random maneuver before the planner sees it. The replaced ones count as random members
        /// (informedMembers()). Body points outside the window are not checked. The members that pass are rolled out
        /// to their end (beyond the window without checks) and handed to the planner with their states
        /// (Maneuver::rollout), which it then does not propagate again.
        bool collisionScreen = false;
        /// The body the screen checks (the treaded vehicle's: 0.9 m x 0.6 m about its centre).
        Footprint screenFootprint;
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
        ~LearnedManeuverSampler() override;

        /// The network's members of the last set that passed the collision screen, which come first in it
        /// (Exploit mode: at most u^0; without the screen every network member).
        std::size_t informedMembers(std::size_t count) const override
        {
            return std::min(count, lastInformed_);
        }
        /// "FC-Exploit", "FC-All", "Conv-Exploit" or "Conv-All", with "-Screened" when the screen is on.
        std::string name() const override;

        /// Network maneuvers the collision screen replaced, over all sets so far.
        unsigned long long screenedOut() const
        {
            return screenedOut_;
        }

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
        /// Whether `maneuver` from `state` (read as `start`) puts a body point into an occupied cell of the last
        /// o_local while its position is in the window, or reaches a state that is not finite. Writes the states of
        /// its roll-out into `states` (maneuver.steps of them), all of them when it returns false.
        bool hitsOccupiedCell(const ompl::base::State *state, const TreadedState &start, const Maneuver &maneuver,
                              ompl::base::State *const *states);
        /// The row (of `forward`) or column (of `left`) of an offset from the window's centre, unbounded.
        double cellCoordinate(double offset) const;
        /// The occupied flag of the o_local cell at (`forward`, `left`) from the window's centre; false outside.
        bool occupiedAt(double forward, double left) const;
        /// nearOccupied_ of the last o_local: a cell is set when an occupied cell lies within bodyReach_ cells of it
        /// along both axes (a square max filter), so that no body point of a position in a clear cell can be in an
        /// occupied one and the screen skips its body points there.
        void markNearOccupied();

        LearnedMode mode_;
        std::shared_ptr<const LocalMapExtractor> maps_;
        ManeuverNetwork network_;
        bool screen_;
        std::vector<Point2> bodyPoints_;  ///< the screen's points of the body, in its frame (x forward, y left)
        int bodyReach_ = 0;               ///< cells a body point can be from its position's cell, along an axis
        std::vector<unsigned char> nearOccupied_, rowFiltered_;  ///< N*N each (markNearOccupied())
        std::vector<float> features_, occupancy_, heuristic_, predicted_;
        std::unique_ptr<RolloutBuffers> rollouts_;  ///< the screen's roll-outs: one per network member, max steps each
        std::size_t lastInformed_ = 0;
        unsigned long long screenedOut_ = 0;
    };

    /// Throws ompl::Exception (one line, naming the mismatch) unless `model` fits the space information: the
    /// same step range, propagation step and acceleration scale, kStateFeatureCount state features, and the
    /// map parameters of options.requiredMaps if set.
    void checkLearnedModel(const ompl::control::SpaceInformation &si, const ManeuverNetworkModel &model,
                           const LearnedSamplerOptions &options = {});

    /// "FC-Exploit", "Conv-All", ... ("FC-All-Screened" with the collision screen): the sampler's name() and its
    /// label in planner names.
    std::string learnedSamplerLabel(NetworkArchitecture architecture, LearnedMode mode, bool screened = false);

    /// An allocator for DIRT: `model` and one LocalMapExtractor of `world` with the time heuristic at `topSpeed`,
    /// made here (so no planner pays for rasterising the world inside solve()), are shared by every sampler it
    /// makes. Checks the model against `si` at once (checkLearnedModel). `world` need not outlive the allocator.
    ManeuverSamplerAllocator learnedSamplerAllocator(const ompl::control::SpaceInformation &si, const World &world,
                                                     double topSpeed, std::shared_ptr<const ManeuverNetworkModel> model,
                                                     LearnedMode mode, const LearnedSamplerOptions &options = {});
}  // namespace ompl_dirt
