#pragma once

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include <atomic>
#include <memory>

namespace ompl_dirt
{
    /**
       A StatePropagator that forwards to another and counts the calls of propagate(): with OMPL's
       SpaceInformation::propagate (one call per step) and this project's planners and samplers, the number of
       propagation steps integrated, whichever planner asks for them. A benchmark installs it to compare planners
       by work done, not only by iterations, whose cost differs from planner to planner.

       The count is exact with one planning thread. Several threads propagating at once may lose counts (a
       relaxed load and store, no read-modify-write, so counting never slows or serialises propagation), but
       never race undefinedly. Owns a shared pointer to the wrapped propagator.
    */
    class CountingStatePropagator : public ompl::control::StatePropagator
    {
    public:
        CountingStatePropagator(const ompl::control::SpaceInformationPtr &si,
                                ompl::control::StatePropagatorPtr propagator)
            : ompl::control::StatePropagator(si), propagator_(std::move(propagator))
        {
        }

        /// Wraps the propagator `si` has now and installs the counter in its place; returns it.
        static std::shared_ptr<CountingStatePropagator> install(const ompl::control::SpaceInformationPtr &si)
        {
            auto counting = std::make_shared<CountingStatePropagator>(si, si->getStatePropagator());
            si->setStatePropagator(counting);
            return counting;
        }

        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override
        {
            count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
            propagator_->propagate(state, control, duration, result);
        }
        bool canPropagateBackward() const override
        {
            return propagator_->canPropagateBackward();
        }
        bool steer(const ompl::base::State *from, const ompl::base::State *to, ompl::control::Control *result,
                   double &duration) const override
        {
            return propagator_->steer(from, to, result, duration);
        }
        bool canSteer() const override
        {
            return propagator_->canSteer();
        }

        /// Calls of propagate() since construction or the last reset().
        unsigned long long count() const
        {
            return count_.load(std::memory_order_relaxed);
        }
        void reset()
        {
            count_.store(0, std::memory_order_relaxed);
        }
        const ompl::control::StatePropagatorPtr &wrapped() const
        {
            return propagator_;
        }

    private:
        ompl::control::StatePropagatorPtr propagator_;
        mutable std::atomic<unsigned long long> count_{0};
    };
}  // namespace ompl_dirt
