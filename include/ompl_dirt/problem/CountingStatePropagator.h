#pragma once

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <memory>

namespace ompl_dirt
{
    /**
       A StatePropagator that forwards to another and counts the calls of propagate(): with OMPL's
       SpaceInformation::propagate (one call per step) and this project's planners and samplers, the number of
       propagation steps integrated, whichever planner asks for them. A benchmark installs it to compare planners
       by work done, not only by iterations, whose cost differs from planner to planner.

       Each thread counts in a slot of its own (a cache line each, so that threads propagating at once, as DIRT's
       trees with threads > 1 do, never contend for one), with a relaxed load and store: exact as long as no two
       threads that propagate at the same time have the same slot (the threads a process has made, modulo
       kSlots); never a data race. Owns a shared pointer to the wrapped propagator.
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
            std::atomic<unsigned long long> &count = slots_[threadSlot()].count;
            count.store(count.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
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
            unsigned long long total = 0;
            for (const Slot &slot : slots_)
                total += slot.count.load(std::memory_order_relaxed);
            return total;
        }
        void reset()
        {
            for (Slot &slot : slots_)
                slot.count.store(0, std::memory_order_relaxed);
        }
        /// Slots of counts, one per thread (modulo).
        static constexpr std::size_t kSlots = 64;
        const ompl::control::StatePropagatorPtr &wrapped() const
        {
            return propagator_;
        }

    private:
        ompl::control::StatePropagatorPtr propagator_;
        struct alignas(64) Slot
        {
            std::atomic<unsigned long long> count{0};
        };
        /// This thread's slot: threads are numbered in the order they first propagate through any counter.
        static std::size_t threadSlot()
        {
            static std::atomic<std::size_t> threads{0};
            thread_local const std::size_t slot = threads.fetch_add(1, std::memory_order_relaxed) % kSlots;
            return slot;
        }

        mutable std::array<Slot, kSlots> slots_;
    };
}  // namespace ompl_dirt
