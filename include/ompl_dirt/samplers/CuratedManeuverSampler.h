#pragma once

#include "ompl_dirt/samplers/ManeuverSampler.h"

#include <array>
#include <functional>
#include <vector>

namespace ompl_dirt
{
    /// Workspace position of a state, for the trajectory distance.
    using WorkspaceProjectionFn = std::function<std::array<double, 2>(const ompl::base::State *)>;

    /// Options of the curated sampler (docs/maneuvers.md). Defaults follow the paper.
    struct CuratedSamplerOptions
    {
        unsigned int candidates = 1000;      ///< M: random maneuvers propagated per set
        unsigned int exploratory = 4;        ///< N: dispersion picks after the exploit maneuver (set size N + 1)
        unsigned int trajectoryPoints = 10;  ///< n: samples per trajectory for the distance (>= 2)
        unsigned int minSteps = 0;           ///< shortest candidate, in propagation steps; 0 = the problem's
        unsigned int maxSteps = 0;           ///< longest candidate; 0 = the problem's
        bool lazyValidity = true;            ///< check validity only of candidates about to be chosen
        /// Candidates are ranked on a rollout of n - 1 propagator calls of duration/(n - 1) each, which gives
        /// the n trajectory samples and the end state directly; validity is always checked step by step
        /// (propagateWhileValid), exactly as the planner will. true = rank on the step-by-step rollout.
        bool exactRollouts = false;

        /// Throws ompl::Exception naming the first inconsistent field.
        void validate() const;
    };

    /// Time spent in each phase of the last sets, for benchmarks (seconds, cumulative since reset).
    struct CurationTimings
    {
        double sampling = 0, propagation = 0, validity = 0, dispersion = 0;
        unsigned long long sets = 0, validityChecks = 0;
    };

    /// Approximate area between two workspace trajectories given by n samples each at the same fractions of
    /// their durations: the trapezoidal sum over the n - 1 intervals of (mean gap) x (mean step length).
    /// Symmetric, zero for identical samples, length x gap for parallel straight trajectories.
    /// `a` and `b` hold n (x, y) pairs, interleaved: x0 y0 x1 y1 ...
    double trajectoryDistance(const double *a, const double *b, unsigned int n);

    /// @anchor CuratedManeuverSampler
    /// The online curator: from a state it propagates M random maneuvers, takes the valid one whose end state
    /// has the smallest heuristic (exploit), then N more by greedy max-min dispersion under
    /// trajectoryDistance(). Work buffers are allocated once; the set is built without allocation.
    /// With lazy validity, every member of a set was rolled out step by step for its validity check: those states
    /// are handed to the planner with it (Maneuver::rollout).
    /// As a DirectedControlSampler, sampleTo() returns the valid candidate whose end is closest to the target.
    class CuratedManeuverSampler : public ManeuverSampler
    {
    public:
        /// name(), and the label of this sampler in planner names.
        static constexpr const char *kName = "Curated";

        CuratedManeuverSampler(const ompl::control::SpaceInformation *si, HeuristicFn heuristic,
                               WorkspaceProjectionFn projection, const CuratedSamplerOptions &options = {});
        ~CuratedManeuverSampler() override;

        bool informed() const override
        {
            return true;
        }
        std::string name() const override
        {
            return kName;
        }
        const CuratedSamplerOptions &options() const
        {
            return options_;
        }
        const CurationTimings &timings() const
        {
            return timings_;
        }
        void resetTimings()
        {
            timings_ = CurationTimings();
        }
        /// Collect per-phase timings (costs a few clock reads per set). Off by default.
        void setTimingEnabled(bool enabled)
        {
            timing_ = enabled;
        }

        /// Inspection of the last set's candidates, for tests and tools: their scores (end-state heuristic, or
        /// distance to the sampleTo() target), their validity from `state` (checked on demand, memoised), and
        /// the indices chosen, exploit first.
        std::size_t candidateCount() const
        {
            return controls_.size();
        }
        double candidateScore(std::size_t i) const
        {
            return score_.at(i);
        }
        bool candidateValid(const ompl::base::State *state, std::size_t i);
        const std::vector<std::size_t> &chosenCandidates() const
        {
            return chosen_;
        }

    protected:
        std::size_t doSampleManeuverSet(const ompl::base::State *state, std::vector<Maneuver> &maneuvers) override;
        unsigned int doSampleTo(ompl::control::Control *control, const ompl::base::State *source,
                                ompl::base::State *dest) override;

    private:
        /// Samples and propagates the M candidates from `state`; fills the per-candidate buffers.
        void rollOutCandidates(const ompl::base::State *state, const ompl::base::State *target);
        /// The valid candidate with the lowest score (M when none is valid).
        std::size_t bestScoringValid(const ompl::base::State *state);
        /// Gives the chosen members their roll-outs, where their validity checks kept them.
        void handRollouts(std::vector<Maneuver> &maneuvers) const;

        HeuristicFn heuristic_;
        WorkspaceProjectionFn projection_;
        CuratedSamplerOptions options_;
        unsigned int minSteps_, maxSteps_;

        std::vector<ompl::control::Control *> controls_;  ///< M
        std::vector<unsigned int> steps_;                 ///< M
        std::vector<double> score_;                       ///< M: end heuristic (or distance to target)
        std::vector<double> samples_;                     ///< M x n x 2
        std::vector<double> pieces_;                      ///< M x (n - 1): lengths between samples
        std::vector<signed char> validity_;               ///< M: -1 unknown, 0 invalid, 1 valid
        std::vector<double> minDistance_;                 ///< M: to the chosen set
        std::vector<std::size_t> chosen_;
        /// The roll-outs of the valid candidates checked while a set is built (lazy validity: each is chosen right
        /// after its check): exploratory + 1 of them, and the candidate each belongs to (M: none).
        RolloutBuffers rollouts_;
        std::vector<std::size_t> rolloutOwner_;
        std::size_t nextRollout_ = 0;
        bool keepRollouts_ = false;  ///< inside doSampleManeuverSet() with lazy validity
        ompl::base::State *work_ = nullptr, *next_ = nullptr, *scratch_ = nullptr;
        CurationTimings timings_;
        bool timing_ = false;
    };

    /// An allocator for DIRT or OMPL (setDirectedControlSamplerAllocator needs a SpaceInformation*; this one
    /// binds the heuristic and projection).
    ManeuverSamplerAllocator curatedSamplerAllocator(HeuristicFn heuristic, WorkspaceProjectionFn projection,
                                                     const CuratedSamplerOptions &options = {});
}  // namespace ompl_dirt
