#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    void TreadedVehicleParameters::validate() const
    {
        auto require = [](bool ok, const char *what) {
            if (!ok)
                throw ompl::Exception("TreadedVehicleParameters", what);
        };
        require(std::isfinite(icrLeft) && icrLeft > 0.0, "icrLeft (y_l) must be finite and > 0");
        require(std::isfinite(icrRight) && icrRight < 0.0, "icrRight (y_r) must be finite and < 0");
        require(std::isfinite(icrLongitudinal), "icrLongitudinal (x_v) must be finite");
        require(std::isfinite(maxTreadSpeed) && maxTreadSpeed > 0.0, "maxTreadSpeed must be finite and > 0");
        require(std::isfinite(maxTreadAcceleration) && maxTreadAcceleration > 0.0,
                "maxTreadAcceleration must be finite and > 0");
        require(std::isfinite(bodyLength) && bodyLength > 0.0, "bodyLength must be finite and > 0");
        require(std::isfinite(bodyWidth) && bodyWidth > 0.0, "bodyWidth must be finite and > 0");
        require(std::isfinite(integrationStep) && integrationStep >= 0.0, "integrationStep must be finite and >= 0");
    }

    TreadedStateSpace::TreadedStateSpace(const ob::RealVectorBounds &positionBounds, double maxTreadSpeed)
    {
        setName("TreadedVehicle" + getName());
        auto se2 = std::make_shared<ob::SE2StateSpace>();
        se2->setBounds(positionBounds);
        auto speeds = std::make_shared<ob::RealVectorStateSpace>(2);
        speeds->setBounds(-maxTreadSpeed, maxTreadSpeed);
        addSubspace(se2, 1.0);
        addSubspace(speeds, 0.0);
        lock();
    }

    TreadedState TreadedStateSpace::read(const ob::State *state)
    {
        const auto *compound = state->as<ob::CompoundState>();
        const auto *pose = compound->as<ob::SE2StateSpace::StateType>(0);
        const auto *speeds = compound->as<ob::RealVectorStateSpace::StateType>(1);
        return {pose->getX(), pose->getY(), pose->getYaw(), speeds->values[0], speeds->values[1]};
    }

    void TreadedStateSpace::write(const TreadedState &values, ob::State *state)
    {
        auto *compound = state->as<ob::CompoundState>();
        auto *pose = compound->as<ob::SE2StateSpace::StateType>(0);
        auto *speeds = compound->as<ob::RealVectorStateSpace::StateType>(1);
        pose->setXY(values.x, values.y);
        pose->setYaw(values.theta);
        speeds->values[0] = values.vLeft;
        speeds->values[1] = values.vRight;
    }

    TreadedControlSpace::TreadedControlSpace(const ob::StateSpacePtr &stateSpace, double maxTreadAcceleration)
      : oc::RealVectorControlSpace(stateSpace, 2)
    {
        setName("TreadedAcceleration" + getName());
        ob::RealVectorBounds bounds(2);
        bounds.setLow(-maxTreadAcceleration);
        bounds.setHigh(maxTreadAcceleration);
        setBounds(bounds);
    }

    BodyVelocity bodyVelocity(const TreadedVehicleParameters &params, double vLeft, double vRight)
    {
        const double track = params.icrLeft - params.icrRight;
        const double omega = (vRight - vLeft) / track;
        const double forward = (vRight * params.icrLeft - vLeft * params.icrRight) / track;
        return {forward, -omega * params.icrLongitudinal, omega};
    }

    double maxYawRate(const TreadedVehicleParameters &params)
    {
        return std::abs(bodyVelocity(params, -params.maxTreadSpeed, params.maxTreadSpeed).yawRate);
    }

    double maxPlanarSpeed(const TreadedVehicleParameters &params)
    {
        // Planar speed is the norm of a linear map of (v_l, v_r), so its maximum over the square of tread speeds
        // is at a corner. With x_v = 0 it is exactly the top tread speed (forward speed is a convex combination
        // of v_l and v_r because y_l > 0 > y_r); returned as such to avoid a rounding difference.
        if (params.icrLongitudinal == 0.0)
            return params.maxTreadSpeed;
        double best = 0.0;
        for (const double vl : {-params.maxTreadSpeed, params.maxTreadSpeed})
            for (const double vr : {-params.maxTreadSpeed, params.maxTreadSpeed})
            {
                const BodyVelocity v = bodyVelocity(params, vl, vr);
                best = std::max(best, std::hypot(v.forward, v.lateral));
            }
        return best;
    }

    namespace
    {
        struct PoseRate
        {
            double dx, dy, dtheta;
        };

        /// A heading given by its cosine and sine.
        struct Heading
        {
            double c, s;
        };

        /// The heading rotated by a small angle delta. For |delta| <= 0.5 the Taylor series of degree 13/14
        /// is exact to double rounding (remainder < 0.5^15/15! < 3e-17), and costs far less than sin and cos.
        Heading rotated(const Heading &h, double delta)
        {
            double sd, cd;
            if (std::abs(delta) <= 0.5)
            {
                const double d2 = delta * delta;
                sd = delta * (1 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 +
                         d2 * (-1.0 / 39916800 + d2 * (1.0 / 6227020800.0)))))));
                cd = 1 + d2 * (-0.5 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 +
                         d2 * (-1.0 / 3628800 + d2 * (1.0 / 479001600.0 + d2 * (-1.0 / 87178291200.0)))))));
            }
            else
            {
                sd = std::sin(delta);
                cd = std::cos(delta);
            }
            return {h.c * cd - h.s * sd, h.s * cd + h.c * sd};
        }

        /// bodyVelocity() with the division by the track done once per step (divisions dominate otherwise).
        PoseRate poseRate(const TreadedVehicleParameters &params, double inverseTrack, const Heading &heading,
                          double vLeft, double vRight)
        {
            const double omega = (vRight - vLeft) * inverseTrack;
            const double forward = (vRight * params.icrLeft - vLeft * params.icrRight) * inverseTrack;
            const double lateral = -omega * params.icrLongitudinal;
            return {forward * heading.c - lateral * heading.s, forward * heading.s + lateral * heading.c, omega};
        }

        double wrapAngle(double angle)
        {
            if (angle >= -M_PI && angle < M_PI)
                return angle;
            const double wrapped = std::remainder(angle, 2.0 * M_PI);  // in [-pi, pi]
            return wrapped >= M_PI ? wrapped - 2.0 * M_PI : wrapped;
        }
    }  // namespace

    namespace
    {
        /// Time in (0, h) at which a tread speed v + a t reaches the saturation bound, or h if it does not.
        double saturationTime(double v, double a, double vmax, double h)
        {
            const double end = v + a * h;
            if (end <= vmax && end >= -vmax)
                return h;  // the common case, without a division
            if (a > 0 && v < vmax)
                return std::min(h, (vmax - v) / a);
            if (a < 0 && v > -vmax)
                return std::min(h, (-vmax - v) / a);
            return h;
        }

        /// One integrator step of length h over which the tread speeds are affine (no saturation inside).
        void smoothStep(const TreadedVehicleParameters &params, TreadedState &s, double aLeft, double aRight, double h)
        {
            const double inverseTrack = 1.0 / (params.icrLeft - params.icrRight);
            const double vmax = params.maxTreadSpeed;
            // Speeds are exact: clamping only removes rounding beyond the bound.
            const auto speedsAt = [&](double tau, double &vl, double &vr) {
                vl = std::clamp(s.vLeft + aLeft * tau, -vmax, vmax);
                vr = std::clamp(s.vRight + aRight * tau, -vmax, vmax);
            };
            double vl0, vr0;
            speedsAt(0.0, vl0, vr0);
            const Heading heading{std::cos(s.theta), std::sin(s.theta)};
            const PoseRate k1 = poseRate(params, inverseTrack, heading, vl0, vr0);
            if (params.integrator == Integrator::Euler)
            {
                s.x += h * k1.dx;
                s.y += h * k1.dy;
                s.theta += h * k1.dtheta;
            }
            else
            {
                double vlm, vrm, vl1, vr1;
                speedsAt(0.5 * h, vlm, vrm);
                speedsAt(h, vl1, vr1);
                // The stage headings differ from theta by small angles: rotate instead of three more sin/cos.
                const PoseRate k2 = poseRate(params, inverseTrack, rotated(heading, 0.5 * h * k1.dtheta), vlm, vrm);
                const PoseRate k3 = poseRate(params, inverseTrack, rotated(heading, 0.5 * h * k2.dtheta), vlm, vrm);
                const PoseRate k4 = poseRate(params, inverseTrack, rotated(heading, h * k3.dtheta), vl1, vr1);
                s.x += h / 6.0 * (k1.dx + 2.0 * k2.dx + 2.0 * k3.dx + k4.dx);
                s.y += h / 6.0 * (k1.dy + 2.0 * k2.dy + 2.0 * k3.dy + k4.dy);
                s.theta += h / 6.0 * (k1.dtheta + 2.0 * k2.dtheta + 2.0 * k3.dtheta + k4.dtheta);
            }
            speedsAt(h, s.vLeft, s.vRight);
        }
    }  // namespace

    TreadedState integrateTreaded(const TreadedVehicleParameters &params, const TreadedState &start, double aLeft,
                                  double aRight, double duration, double integrationStep)
    {
        const double stepCount = integrationStep > 0.0 ? std::round(duration / integrationStep) : 1.0;
        const bool integrable = std::isfinite(start.x) && std::isfinite(start.y) && std::isfinite(start.theta) &&
                                std::isfinite(start.vLeft) && std::isfinite(start.vRight) && std::isfinite(aLeft) &&
                                std::isfinite(aRight) && std::isfinite(duration) && duration >= 0.0 &&
                                stepCount <= kMaxIntegrationSteps;
        if (!integrable)
        {
            const double nan = std::numeric_limits<double>::quiet_NaN();
            return {nan, nan, nan, nan, nan};
        }
        const int steps = std::max(1, static_cast<int>(stepCount));
        const double h = duration / steps;
        const double vmax = params.maxTreadSpeed;
        TreadedState s = start;
        for (int i = 0; i < steps; ++i)
        {
            if (params.integrator == Integrator::Euler)
            {
                smoothStep(params, s, aLeft, aRight, h);
                continue;
            }
            // A tread that saturates inside the step puts a kink in the speed; RK4 is only accurate on smooth
            // pieces, so the step is split at the saturation instants (at most two extra pieces, rarely any).
            const double tl = saturationTime(s.vLeft, aLeft, vmax, h), tr = saturationTime(s.vRight, aRight, vmax, h);
            const double first = std::min(tl, tr), second = std::max(tl, tr);
            double done = 0.0;
            for (const double until : {first, second, h})
            {
                const double piece = until - done;
                if (piece <= 1e-12 * h)
                    continue;
                const double al = std::abs(s.vLeft) >= vmax && aLeft * s.vLeft > 0 ? 0.0 : aLeft;
                const double ar = std::abs(s.vRight) >= vmax && aRight * s.vRight > 0 ? 0.0 : aRight;
                smoothStep(params, s, al, ar, piece);
                done = until;
            }
        }
        s.theta = wrapAngle(s.theta);
        return s;
    }

    TreadedVehiclePropagator::TreadedVehiclePropagator(const oc::SpaceInformationPtr &si,
                                                       const TreadedVehicleParameters &params)
      : oc::StatePropagator(si), params_(params)
    {
        params_.validate();
    }

    void TreadedVehiclePropagator::propagate(const ob::State *state, const oc::Control *control, double duration,
                                             ob::State *result) const
    {
        const double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
        const TreadedState next =
            integrateTreaded(params_, TreadedStateSpace::read(state), u[0], u[1], duration, params_.integrationStep);
        TreadedStateSpace::write(next, result);
    }
}  // namespace ompl_dirt
