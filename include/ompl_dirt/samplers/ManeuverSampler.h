#pragma once

#include "ompl_dirt/control/Heuristic.h"
#include "ompl_dirt/control/Propagation.h"

#include <ompl/base/State.h>
#include <ompl/control/Control.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/DirectedControlSampler.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// A maneuver slot: a control (storage owned by the caller) held for `steps` propagation steps, and the
    /// sampler's roll-out of it when the sampler propagated it.
    struct Maneuver
    {
        ompl::control::Control *control = nullptr;
        unsigned int steps = 0;
        /// Handed roll-out: `steps` states, rollout[k] the state after k + 1 propagation steps of `control` from the
        /// set's state, exactly those SpaceInformation::propagate computes (the space information's propagator and
        /// step size, one step at a time); nullptr when the sampler did not propagate the whole maneuver. Owned by
        /// the sampler and valid until its next sampleManeuverSet() or sampleTo(). Not checked for validity: the
        /// planner checks the states itself, as it would check its own.
        const ompl::base::State *const *rollout = nullptr;
    };

    /// Roll-outs a sampler hands out: `count` sequences of up to `steps` states each, allocated at construction and
    /// only written on the hot path. Not copyable or movable (the states belong to `si`'s space).
    class RolloutBuffers
    {
    public:
        RolloutBuffers(const ompl::base::SpaceInformation *si, std::size_t count, unsigned int steps);
        ~RolloutBuffers();
        RolloutBuffers(const RolloutBuffers &) = delete;
        RolloutBuffers &operator=(const RolloutBuffers &) = delete;

        /// Sequence i (< count()): `steps` states.
        ompl::base::State *const *states(std::size_t i) const
        {
            return states_.data() + i * steps_;
        }
        std::size_t count() const
        {
            return steps_ == 0 ? 0 : states_.size() / steps_;
        }

    private:
        const ompl::base::SpaceInformation *si_;
        unsigned int steps_;
        std::vector<ompl::base::State *> states_;
    };

    /// @anchor ManeuverSampler
    /// The maneuver-sampler family: it proposes the informed maneuver set that DIRT propagates first from a
    /// node (sampleManeuverSet) and the uniform random maneuvers that follow once the set is used up
    /// (sampleRandom). As an OMPL DirectedControlSampler it also serves RRT, EST and PDST through
    /// SpaceInformation::setDirectedControlSamplerAllocator.
    ///
    /// Thread-safety: one sampler per planner (it keeps an RNG and work buffers).
    class ManeuverSampler : public ompl::control::DirectedControlSampler
    {
    public:
        explicit ManeuverSampler(const ompl::control::SpaceInformation *si);
        ~ManeuverSampler() override;

        /// Writes up to maneuvers.size() maneuvers for `state` into the given slots (their controls are
        /// preallocated by the caller) and returns how many it wrote. Fewer than asked is allowed (e.g. few
        /// collision-free candidates); 0 means none, always the answer for a state with a non-finite component or
        /// outside the state space's bounds. Steps lie in the space information's duration range. A member the
        /// implementation propagated step by step from `state` for its whole duration carries those states
        /// (Maneuver::rollout) when handsRollouts(); every other slot's rollout is nullptr.
        std::size_t sampleManeuverSet(const ompl::base::State *state, std::vector<Maneuver> &maneuvers);

        /// One maneuver with the control uniform in the control bounds and the duration uniform in steps (no
        /// roll-out).
        void sampleRandom(Maneuver &maneuver);

        /// Whether sampleManeuverSet() passes on the roll-outs its implementation made (default true). false: every
        /// rollout is nullptr, so the planner propagates each maneuver itself; the sets are the same either way
        /// (the reference the handed states are tested against).
        void setHandsRollouts(bool hands)
        {
            handsRollouts_ = hands;
        }
        bool handsRollouts() const
        {
            return handsRollouts_;
        }

        /// True if sampleManeuverSet() returns informed maneuvers (statistics tell them from random ones).
        virtual bool informed() const = 0;

        /// How many of the first `count` members of the last set are informed; the rest are uniform random.
        /// Default: all of them if informed(), none otherwise.
        virtual std::size_t informedMembers(std::size_t count) const
        {
            return informed() ? count : 0;
        }

        /// A short name for logs and planner names ("Random", "Curated", ...).
        virtual std::string name() const = 0;

        /// DirectedControlSampler: a maneuver from `source` towards `dest`; `dest` is overwritten with the
        /// state reached, and the number of valid steps is returned (0, with `dest` = `source`, when either state
        /// has a non-finite component or lies outside the bounds). The default takes the best of the
        /// informed set by distance to `dest`.
        unsigned int sampleTo(ompl::control::Control *control, const ompl::base::State *source,
                              ompl::base::State *dest) override;
        unsigned int sampleTo(ompl::control::Control *control, const ompl::control::Control *previous,
                              const ompl::base::State *source, ompl::base::State *dest) override;

        /// Seeds this sampler's RNG (for tests and reproducible runs).
        void setLocalSeed(std::uint_fast32_t seed)
        {
            rng_.setLocalSeed(seed);
        }

    protected:
        /// A control uniform in the bounds. For real-vector control spaces it draws from this sampler's own RNG
        /// (so setLocalSeed() fixes every draw); otherwise it uses the space's control sampler.
        void sampleControl(ompl::control::Control *control);

        /// Implementations fill the slots; `maneuvers` is non-empty and every rollout in it nullptr. An
        /// implementation sets a slot's rollout only to states it propagated from `state` with the control and step
        /// count it returns in that slot, one propagation step at a time.
        virtual std::size_t doSampleManeuverSet(const ompl::base::State *state, std::vector<Maneuver> &maneuvers) = 0;

        /// Steers towards `dest`; the default samples the informed set and keeps the maneuver whose end state
        /// is closest to `dest`. Returns the number of valid steps and writes the end state into `dest`.
        virtual unsigned int doSampleTo(ompl::control::Control *control, const ompl::base::State *source,
                                        ompl::base::State *dest);

        const ompl::control::SpaceInformation *siC_;
        ompl::control::ControlSamplerPtr controlSampler_;
        ompl::RNG rng_;
        std::vector<double> controlLow_, controlHigh_;  ///< bounds of a real-vector control space, else empty

    private:
        /// Every real of `state` finite and the state within the space's bounds.
        bool usable(const ompl::base::State *state) const;

        bool handsRollouts_ = true;
        std::vector<ompl::control::Control *> sampleToControls_;
        std::vector<Maneuver> sampleToSlots_;
        ompl::base::State *sampleToState_ = nullptr;
        ompl::base::State *sampleToScratch_ = nullptr;
    };

    using ManeuverSamplerPtr = std::shared_ptr<ManeuverSampler>;
    using ManeuverSamplerAllocator = std::function<ManeuverSamplerPtr(const ompl::control::SpaceInformation *)>;

    /// "DIRT - Random": the set is `setSize` uniform random maneuvers (DIRT asks for blossom_number).
    class RandomManeuverSampler : public ManeuverSampler
    {
    public:
        /// name(), and the label of this sampler in planner names.
        static constexpr const char *kName = "Random";

        explicit RandomManeuverSampler(const ompl::control::SpaceInformation *si);

        bool informed() const override
        {
            return false;
        }
        std::string name() const override
        {
            return kName;
        }

    protected:
        std::size_t doSampleManeuverSet(const ompl::base::State *state, std::vector<Maneuver> &maneuvers) override;
    };
}  // namespace ompl_dirt
