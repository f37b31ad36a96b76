#pragma once

#include "ompl_dirt/control/StateChecks.h"

#include <ompl/base/spaces/RealVectorBounds.h>
#include <ompl/base/StateSpace.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <memory>

namespace ompl_dirt
{
    /// How the pose is integrated over one propagation step. Tread speeds are always exact.
    enum class Integrator
    {
        RungeKutta4,  ///< classic RK4 on the pose, with the exact (saturated) tread speeds at each stage
        Euler         ///< explicit Euler, for parity with other implementations
    };

    /// Parameters of the skid-steer vehicle (ICR model, Pentzer et al. 2014). Units: m, s, rad.
    struct TreadedVehicleParameters
    {
        double icrLeft = 0.3;           ///< y_l: lateral offset of the left tread ICR (m), > 0
        double icrRight = -0.3;         ///< y_r: lateral offset of the right tread ICR (m), < 0
        double icrLongitudinal = 0.0;   ///< x_v: longitudinal offset of the body ICR (m), side slip
        double maxTreadSpeed = 0.7;     ///< |v_l|, |v_r| bound (m/s); speeds saturate at it
        double maxTreadAcceleration = 0.2;  ///< |a_l|, |a_r| bound (m/s^2): the control bounds
        double bodyLength = 0.9;        ///< footprint along the heading (m)
        double bodyWidth = 0.6;         ///< footprint across the heading (m)
        Integrator integrator = Integrator::RungeKutta4;
        /// Integration sub-step (s); 0 means one step per propagate() call, i.e. the propagation step.
        double integrationStep = 0.0;

        /// Throws ompl::Exception naming the first inconsistent field.
        void validate() const;
    };

    /// Pose and tread speeds as plain numbers: (x, y, theta, v_l, v_r).
    struct TreadedState
    {
        double x = 0, y = 0, theta = 0, vLeft = 0, vRight = 0;
    };

    /// State space SE(2) x [-v_max, v_max]^2 with typed accessors.
    /// Subspace 0 is SE(2) (position bounds from the world), subspace 1 holds (v_l, v_r). Its bounds are its
    /// components' (ComponentwiseBoundsSpace), so planners check its states directly.
    class TreadedStateSpace : public ompl::base::CompoundStateSpace, public ComponentwiseBoundsSpace
    {
    public:
        TreadedStateSpace(const ompl::base::RealVectorBounds &positionBounds, double maxTreadSpeed);

        static TreadedState read(const ompl::base::State *state);

        const std::type_info &markedType() const override
        {
            return typeid(TreadedStateSpace);
        }
        static void write(const TreadedState &values, ompl::base::State *state);
    };

    /// Control space (a_l, a_r) in [-a_max, a_max]^2.
    class TreadedControlSpace : public ompl::control::RealVectorControlSpace
    {
    public:
        TreadedControlSpace(const ompl::base::StateSpacePtr &stateSpace, double maxTreadAcceleration);
    };

    /// Body-frame velocities of the ICR model for given tread speeds.
    struct BodyVelocity
    {
        double forward;  ///< v_x (m/s)
        double lateral;  ///< v_y (m/s)
        double yawRate;  ///< omega (rad/s), counter-clockwise positive
    };

    /// The kinematic map of the ICR model; also the inverse map, for tests and tools.
    BodyVelocity bodyVelocity(const TreadedVehicleParameters &params, double vLeft, double vRight);

    /// The largest planar speed (m/s) the vehicle can reach: the top tread speed when x_v = 0, more with side
    /// slip (the lateral velocity -omega x_v adds to the forward one). The time heuristic divides by it.
    double maxPlanarSpeed(const TreadedVehicleParameters &params);
    /// The largest yaw rate (rad/s) the vehicle can reach: at opposite top tread speeds.
    double maxYawRate(const TreadedVehicleParameters &params);

    /// The most integration steps one integrateTreaded() call takes: 10^4 s at the default 0.01 s step, far beyond
    /// any maneuver, and short of a call that would seem to hang.
    constexpr double kMaxIntegrationSteps = 1e6;

    /// Advances a state by `duration` seconds under constant tread accelerations (a_l, a_r).
    /// Pure function of its inputs; allocates nothing. theta of the result is wrapped to [-pi, pi).
    /// Inputs it cannot integrate give a state whose five components are all NaN, which no bounds and no validity
    /// checker accept: a non-finite component of `start`, a non-finite acceleration, a duration that is not finite
    /// and >= 0 (the vehicle does not propagate backward), or more than kMaxIntegrationSteps steps.
    TreadedState integrateTreaded(const TreadedVehicleParameters &params, const TreadedState &start, double aLeft,
                                  double aRight, double duration, double integrationStep);

    /// OMPL state propagator for the treaded vehicle. propagate() does not allocate.
    class TreadedVehiclePropagator : public ompl::control::StatePropagator
    {
    public:
        TreadedVehiclePropagator(const ompl::control::SpaceInformationPtr &si, const TreadedVehicleParameters &params);

        /// integrateTreaded() from `state` under `control` (a_l, a_r): what it cannot integrate gives a NaN state.
        void propagate(const ompl::base::State *state, const ompl::control::Control *control, double duration,
                       ompl::base::State *result) const override;

        /// Negative durations are not integrated (they give a NaN state).
        bool canPropagateBackward() const override
        {
            return false;
        }

        const TreadedVehicleParameters &parameters() const
        {
            return params_;
        }

    private:
        TreadedVehicleParameters params_;
    };
}  // namespace ompl_dirt
