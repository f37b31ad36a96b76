#pragma once

#include "ompl_dirt/world/WavefrontDistance.h"

#include <ompl/base/State.h>
#include <ompl/base/StateSampler.h>
#include <ompl/util/RandomNumbers.h>

#include <memory>

namespace ompl_dirt
{
    class TreadedVehicleProblem;

    /// Which admissible bounds of the remaining and elapsed duration DIRT plans with on a treaded-vehicle problem.
    struct TimeBoundOptions
    {
        /// The distance to the goal around the obstacles (WavefrontDistance) instead of the straight-line one.
        bool wavefront = true;
        /// The least time to cover the distance from the state's forward speed under the tread acceleration limit
        /// (timeToCover), instead of the distance over the top speed. Applies when the vehicle has no side slip
        /// (x_v = 0), where the forward speed is the planar speed; ignored otherwise.
        bool acceleration = true;
        /// The wavefront of the paths that keep the body's clearance (TreadedVehicleProblem::wavefrontClearance()):
        /// cells nearer than that to an obstacle are blocked, so the wavefront goes around gaps narrower than the
        /// body instead of through them. Applies with `wavefront`.
        bool wavefrontClearance = true;
    };

    /**
       Admissible lower bounds of the duration of the treaded vehicle's motions, for DIRT's heuristic (cost-to-go)
       and its informed set (cost-to-come). With both options off they equal the time heuristic of the paper (planar
       distance over the top speed). With the acceleration option, the distance is first lowered by half a propagation
       step at the top speed, a margin for the integrator's pose error within a step. Immutable; safe to share between threads; the problem must
       outlive it.
    */
    class TreadedTimeBounds
    {
    public:
        TreadedTimeBounds(const TreadedVehicleProblem &problem, const TimeBoundOptions &options);

        /// Lower bound (s) of the time from `state` to the goal disc.
        double costToGo(const ompl::base::State *state) const;
        /// Lower bound (s) of the time from `start` to `state`.
        double costToCome(const ompl::base::State *state, const ompl::base::State *start) const;
        /**
           Direct informed sampling (DIRT::setInformedSampler) for one start: draws `state` uniformly from the states
           whose position p satisfies |p - s| + |p - c| <= v (cost bound) + 2 e + r, where s is the start's
           position, c and r are the goal disc's centre and radius, v the top planar speed and e the distance margin
           (0 without the acceleration option). Both bounds are at least (straight-line distance - e) / v, so every
           state with costToCome() + costToGo() <= `costBound` is among them. The position is drawn in that ellipse
           and within the world's bounds, the rest of the state by `uniform`. False when the ellipse is empty or
           covers more area than the world (sampling the world is then as good).
        */
        bool sampleInformed(ompl::base::State *state, const ompl::base::State *start, double costBound,
                            ompl::base::StateSampler &uniform, ompl::RNG &rng) const;
        /// The wavefront in use; nullptr without the wavefront option.
        const std::shared_ptr<const WavefrontDistance> &wavefront() const
        {
            return wavefront_;
        }

    private:
        double timeFor(double distance, double speed) const;
        double goalDistance(const ompl::base::State *state) const;
        double forwardSpeed(const ompl::base::State *state) const;

        const TreadedVehicleProblem &problem_;
        std::shared_ptr<const WavefrontDistance> wavefront_;
        bool acceleration_;
        double topSpeed_, maxAcceleration_, margin_;
    };
}  // namespace ompl_dirt
