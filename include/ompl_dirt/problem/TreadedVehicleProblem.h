#pragma once

#include "ompl_dirt/collision/WorldValidityChecker.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "ompl_dirt/world/WavefrontDistance.h"
#include "ompl_dirt/world/World.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/StateSampler.h>
#include <ompl/control/SimpleSetup.h>

#include <cmath>
#include <memory>
#include <mutex>
#include <optional>

namespace ompl_dirt
{
    /// Options of a treaded-vehicle planning problem. Defaults follow docs/treaded-vehicle.md.
    struct ProblemOptions
    {
        double propagationStep = 0.1;      ///< control/collision resolution dt (s)
        unsigned int minControlSteps = 1;  ///< shortest maneuver, in steps of dt
        unsigned int maxControlSteps = 50; ///< longest maneuver, in steps of dt
        TreadedVehicleParameters vehicle;  ///< dynamics, footprint and integrator
        ValidityCheckOptions validity;     ///< collision checking

        /// Throws ompl::Exception naming the first inconsistent field.
        void validate() const;
    };

    /// The goal: a disc on (x, y), and, when it has a heading, a heading within a tolerance; tread speeds are free.
    /// Sampleable, so goal-biased planners can use it. distanceGoal() is the planar distance to the disc (0 inside),
    /// or, when larger, the heading error beyond the tolerance times `metresPerRadian`: with metresPerRadian = the
    /// top planar speed over the top yaw rate, distanceGoal() over the top speed stays a lower bound of the time to
    /// the goal, so the objective's cost-to-go stays admissible.
    class GoalDisc : public ompl::base::GoalSampleableRegion
    {
    public:
        GoalDisc(const ompl::base::SpaceInformationPtr &si, Point2 centre, double radius,
                 std::optional<double> heading = std::nullopt, double headingTolerance = M_PI,
                 double metresPerRadian = 0.0);

        double distanceGoal(const ompl::base::State *state) const override;
        /// Inside or on the disc (GoalRegion's own test is strict, which a clamped distance never passes).
        bool isSatisfied(const ompl::base::State *state) const override;
        bool isSatisfied(const ompl::base::State *state, double *distance) const override;
        void sampleGoal(ompl::base::State *state) const override;
        unsigned int maxSampleCount() const override;

        Point2 centre() const
        {
            return centre_;
        }
        double radius() const
        {
            return radius_;
        }
        const std::optional<double> &heading() const
        {
            return heading_;
        }
        double headingTolerance() const
        {
            return headingTolerance_;
        }
        /// How far (rad) the state's heading is beyond the tolerance around the goal heading; 0 without a heading.
        double headingExcess(const ompl::base::State *state) const;

    private:
        Point2 centre_;
        double radius_;
        std::optional<double> heading_;
        double headingTolerance_;
        double metresPerRadian_;
        mutable std::mutex samplingMutex_;  ///< planners in several threads may sample one goal
        mutable ompl::RNG rng_;
        mutable ompl::base::StateSamplerPtr stateSampler_;  ///< made at the first goal sample, then reused
    };

    /// Cost is time (s). costToGo is the admissible time heuristic: planar distance to the goal disc over
    /// the top forward speed. motionCost between two states is the same lower bound (OMPL 1.5 cannot pass the
    /// control to an objective), so planners that use it (SST) optimise a lower bound of the duration.
    class MinimumDurationObjective : public ompl::base::OptimizationObjective
    {
    public:
        MinimumDurationObjective(const ompl::base::SpaceInformationPtr &si, double topSpeed);

        ompl::base::Cost stateCost(const ompl::base::State *state) const override;
        ompl::base::Cost motionCost(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        /// The admissible time-to-go, installed as the objective's cost-to-go heuristic.
        ompl::base::Cost timeToGo(const ompl::base::State *state, const ompl::base::Goal *goal) const;

    private:
        double topSpeed_;
    };

    /// A world turned into a ready OMPL control problem (state and control spaces, propagator, validity
    /// checker, start, goal disc, objective) plus the problem-specific pieces an informed planner wants.
    /// Owns its SimpleSetup; not copyable.
    class TreadedVehicleProblem
    {
    public:
        /// Throws WorldFileError "<world>: the world has no start pose; give one" (or "no goal") for a world without
        /// them (one read from a map), and ompl::Exception for a world validateWorld() refuses.
        TreadedVehicleProblem(const World &world, const ProblemOptions &options = {});
        TreadedVehicleProblem(const TreadedVehicleProblem &) = delete;
        TreadedVehicleProblem &operator=(const TreadedVehicleProblem &) = delete;

        ompl::control::SimpleSetup &setup()
        {
            return *setup_;
        }
        const ompl::control::SimpleSetupPtr &setupPtr() const
        {
            return setup_;
        }
        const ompl::control::SpaceInformationPtr &spaceInformation() const
        {
            return setup_->getSpaceInformation();
        }
        const World &world() const
        {
            return world_;
        }
        const ProblemOptions &options() const
        {
            return options_;
        }
        const WorldValidityChecker &validityChecker() const
        {
            return *validity_;
        }
        const std::shared_ptr<GoalDisc> &goal() const
        {
            return goal_;
        }

        /// Admissible time-to-goal (s): max(0, |(x, y) - goal centre| - goal radius) / maxPlanarSpeed(vehicle).
        double heuristic(const ompl::base::State *state) const;
        /// The same at another speed (m/s): a larger one gives a weaker admissible heuristic.
        double heuristic(const ompl::base::State *state, double speed) const;
        /// The obstacle-aware distance to the goal disc (WavefrontDistance over the world), built on the first call
        /// (thread-safe) and kept. With `clearance`, the wavefront of the paths whose every point keeps the body's
        /// clearance (WavefrontDistance's clearance: wavefrontClearance()), which closes gaps narrower than the body.
        std::shared_ptr<const WavefrontDistance> goalWavefront(bool clearance = false) const;
        /// The distance (m) every point of a path of valid states keeps from the obstacles, as the straight chords
        /// between its propagation steps: half the body's width (the disc the body holds) less half the longest
        /// chord of a step, less 1 mm for rounding; 0 when that is not positive.
        double wavefrontClearance() const;
        /// Planar Euclidean distance between the two states' (x, y) (m): DIRT's region metric here.
        static double planarDistance(const ompl::base::State *a, const ompl::base::State *b);

    private:
        World world_;
        ProblemOptions options_;
        double topSpeed_;  ///< maxPlanarSpeed(options_.vehicle), m/s
        ompl::control::SimpleSetupPtr setup_;
        std::shared_ptr<WorldValidityChecker> validity_;
        std::shared_ptr<GoalDisc> goal_;
        mutable std::mutex wavefrontMutex_;
        mutable std::shared_ptr<const WavefrontDistance> wavefront_, clearedWavefront_;
    };
}  // namespace ompl_dirt
