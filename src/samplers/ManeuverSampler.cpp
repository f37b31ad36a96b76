#include "ompl_dirt/samplers/ManeuverSampler.h"

#include "ompl_dirt/control/StateChecks.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <limits>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    ManeuverSampler::ManeuverSampler(const oc::SpaceInformation *si)
      : oc::DirectedControlSampler(si), siC_(si), controlSampler_(si->allocControlSampler())
    {
        if (const auto *space = dynamic_cast<const oc::RealVectorControlSpace *>(si->getControlSpace().get()))
        {
            controlLow_ = space->getBounds().low;
            controlHigh_ = space->getBounds().high;
        }
    }

    void ManeuverSampler::sampleControl(oc::Control *control)
    {
        if (controlLow_.empty())
        {
            controlSampler_->sample(control);
            return;
        }
        double *values = control->as<oc::RealVectorControlSpace::ControlType>()->values;
        for (std::size_t i = 0; i < controlLow_.size(); ++i)
            values[i] = rng_.uniformReal(controlLow_[i], controlHigh_[i]);
    }

    ManeuverSampler::~ManeuverSampler()
    {
        for (oc::Control *c : sampleToControls_)
            siC_->freeControl(c);
        if (sampleToState_ != nullptr)
            siC_->freeState(sampleToState_);
        if (sampleToScratch_ != nullptr)
            siC_->freeState(sampleToScratch_);
    }

    RolloutBuffers::RolloutBuffers(const ob::SpaceInformation *si, std::size_t count, unsigned int steps)
      : si_(si), steps_(steps), states_(count * steps, nullptr)
    {
        for (ob::State *&state : states_)
            state = si_->allocState();
    }

    RolloutBuffers::~RolloutBuffers()
    {
        for (ob::State *state : states_)
            si_->freeState(state);
    }

    std::size_t ManeuverSampler::sampleManeuverSet(const ob::State *state, std::vector<Maneuver> &maneuvers)
    {
        for (Maneuver &m : maneuvers)
            m.rollout = nullptr;
        // A state with a non-finite or out-of-bounds component has no maneuvers: the implementations would turn
        // it into a local map index or a network input.
        if (maneuvers.empty() || !usable(state))
            return 0;
        const std::size_t count = doSampleManeuverSet(state, maneuvers);
        if (count > maneuvers.size())
            throw ompl::Exception(name() + " maneuver sampler", "returned more maneuvers than slots");
        for (std::size_t i = 0; i < count; ++i)
            if (maneuvers[i].steps < siC_->getMinControlDuration() || maneuvers[i].steps > siC_->getMaxControlDuration())
                throw ompl::Exception(name() + " maneuver sampler", "returned a duration outside the step range");
        // Only the members returned carry a roll-out, and none when handing is off.
        for (std::size_t i = handsRollouts_ ? count : 0; i < maneuvers.size(); ++i)
            maneuvers[i].rollout = nullptr;
        return count;
    }

    void ManeuverSampler::sampleRandom(Maneuver &maneuver)
    {
        maneuver.rollout = nullptr;
        sampleControl(maneuver.control);
        maneuver.steps = static_cast<unsigned int>(
            rng_.uniformInt(static_cast<int>(siC_->getMinControlDuration()), static_cast<int>(siC_->getMaxControlDuration())));
    }

    unsigned int ManeuverSampler::sampleTo(oc::Control *control, const ob::State *source, ob::State *dest)
    {
        // Neither state reaches an implementation unless the space's distance can measure it (OMPL's SO(2)
        // asserts on an angle out of bounds).
        if (!usable(source) || !usable(dest))
        {
            siC_->copyState(dest, source);
            return 0;
        }
        return doSampleTo(control, source, dest);
    }

    unsigned int ManeuverSampler::sampleTo(oc::Control *control, const oc::Control * /*previous*/,
                                           const ob::State *source, ob::State *dest)
    {
        return sampleTo(control, source, dest);
    }

    bool ManeuverSampler::usable(const ob::State *state) const
    {
        // The locations are read here, not kept: the space computes them in its setup(), which may come later.
        return finiteAndInBounds(*siC_, siC_->getStateSpace()->getValueLocations(), state);
    }

    unsigned int ManeuverSampler::doSampleTo(oc::Control *control, const ob::State *source, ob::State *dest)
    {
        constexpr std::size_t kSetSize = 5;
        if (sampleToControls_.empty())
        {
            for (std::size_t i = 0; i < kSetSize; ++i)
            {
                sampleToControls_.push_back(siC_->allocControl());
                sampleToSlots_.push_back({sampleToControls_.back(), 0});
            }
            sampleToState_ = siC_->allocState();
            sampleToScratch_ = siC_->allocState();
        }
        for (std::size_t i = 0; i < kSetSize; ++i)
            sampleToSlots_[i].control = sampleToControls_[i];
        const std::size_t count = sampleManeuverSet(source, sampleToSlots_);
        double best = std::numeric_limits<double>::infinity();
        unsigned int bestSteps = 0;
        for (std::size_t i = 0; i < count; ++i)
        {
            const unsigned int steps = propagateWhileValid(*siC_, source, sampleToSlots_[i].control,
                                                           sampleToSlots_[i].steps, sampleToState_, sampleToScratch_);
            const double d = siC_->distance(sampleToState_, dest);
            if (steps > 0 && d < best)
            {
                best = d;
                bestSteps = steps;
                siC_->copyControl(control, sampleToSlots_[i].control);
            }
        }
        if (bestSteps == 0)
        {
            // Nothing valid: report zero steps, as OMPL's SimpleDirectedControlSampler does.
            siC_->copyState(dest, source);
            return 0;
        }
        siC_->propagate(source, control, static_cast<int>(bestSteps), dest);
        return bestSteps;
    }

    RandomManeuverSampler::RandomManeuverSampler(const oc::SpaceInformation *si) : ManeuverSampler(si)
    {
    }

    std::size_t RandomManeuverSampler::doSampleManeuverSet(const ob::State * /*state*/, std::vector<Maneuver> &maneuvers)
    {
        for (Maneuver &m : maneuvers)
            sampleRandom(m);
        return maneuvers.size();
    }
}  // namespace ompl_dirt
