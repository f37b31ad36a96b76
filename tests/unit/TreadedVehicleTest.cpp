// Tests of the skid-steer vehicle model (docs: shared/spec/treaded-vehicle.md): the ICR kinematics
// against closed forms, saturation of the tread speeds, angle wrapping, and the integrators against
// a 1000x finer reference.

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "ompl_dirt/world/World.h"

namespace ompl_dirt
{
    namespace
    {
        constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
        constexpr double kInf = std::numeric_limits<double>::infinity();

        /// Signed smallest difference of two angles, in [-pi, pi].
        double angleDifference(double a, double b)
        {
            return std::remainder(a - b, 2.0 * M_PI);
        }

        double positionError(const TreadedState &a, const TreadedState &b)
        {
            return std::hypot(a.x - b.x, a.y - b.y);
        }

        /// Closed form of the pose after `t` seconds at constant tread speeds (no acceleration):
        /// the body velocity (v_x, v_y, omega) is constant, so the path is a circle (or a line).
        TreadedState constantSpeedClosedForm(const TreadedVehicleParameters &p, const TreadedState &s, double t)
        {
            const BodyVelocity b = bodyVelocity(p, s.vLeft, s.vRight);
            TreadedState out = s;
            if (b.yawRate == 0.0)
            {
                out.x += t * (b.forward * std::cos(s.theta) - b.lateral * std::sin(s.theta));
                out.y += t * (b.forward * std::sin(s.theta) + b.lateral * std::cos(s.theta));
                return out;
            }
            const double t0 = s.theta, t1 = s.theta + b.yawRate * t;
            out.x +=
                (b.forward * (std::sin(t1) - std::sin(t0)) + b.lateral * (std::cos(t1) - std::cos(t0))) / b.yawRate;
            out.y +=
                (-b.forward * (std::cos(t1) - std::cos(t0)) + b.lateral * (std::sin(t1) - std::sin(t0))) / b.yawRate;
            out.theta = t1;
            return out;
        }

        /// Tread speed after t seconds at constant acceleration a, saturated at +-vmax (exact).
        double exactSpeed(double v0, double a, double t, double vmax = 0.7)
        {
            return std::clamp(v0 + a * t, -vmax, vmax);
        }

        struct Maneuver
        {
            TreadedState start;
            double aLeft, aRight;
        };

        /// Random start states (anywhere, any heading, any admissible speed) and random admissible controls.
        std::vector<Maneuver> randomManeuvers(unsigned int seed, int count)
        {
            std::mt19937 rng(seed);
            std::uniform_real_distribution<double> pos(-10.0, 30.0), angle(-M_PI, M_PI), speed(-0.7, 0.7),
                accel(-0.2, 0.2);
            std::vector<Maneuver> out;
            for (int i = 0; i < count; ++i)
            {
                const TreadedState s{pos(rng), pos(rng), angle(rng), speed(rng), speed(rng)};
                const double aLeft = accel(rng);
                out.push_back({s, aLeft, accel(rng)});
            }
            return out;
        }

        std::string describe(const Maneuver &m)
        {
            std::ostringstream out;
            out.precision(17);
            out << "start (" << m.start.x << ", " << m.start.y << ", " << m.start.theta << ", " << m.start.vLeft << ", "
                << m.start.vRight << "), u (" << m.aLeft << ", " << m.aRight << ")";
            return out.str();
        }

        /// The largest pose errors over many maneuvers, and the maneuvers they came from.
        struct WorstError
        {
            double position = 0, heading = 0;
            std::string positionCase, headingCase;
            int over = 0;  // maneuvers whose position error exceeds the tolerance

            void add(const TreadedState &got, const TreadedState &reference, const Maneuver &m, double tolerance)
            {
                const double p = positionError(got, reference);
                const double h = std::abs(angleDifference(got.theta, reference.theta));
                over += p >= tolerance;
                if (p > position)
                {
                    position = p;
                    positionCase = describe(m);
                }
                if (h > heading)
                {
                    heading = h;
                    headingCase = describe(m);
                }
            }
        };

        constexpr double kStep = 0.1;            // the propagation step (s)
        constexpr double kReferenceStep = 1e-4;  // 1000x finer
        constexpr double kManeuver = 5.0;        // the longest maneuver (s)
    }                                            // namespace

    // ---------------------------------------------------------------- kinematics (closed forms)

    TEST(TreadedVehicleTest, EqualTreadSpeedsDriveStraightAtThatSpeed)
    {
        const TreadedVehicleParameters params;
        for (const double v : {0.7, 0.35, -0.5, 0.0})
            for (const double theta : {0.0, 0.3, -2.0, 3.0})
            {
                const BodyVelocity body = bodyVelocity(params, v, v);
                EXPECT_EQ(body.yawRate, 0.0);
                EXPECT_NEAR(body.forward, v, 1e-15);
                EXPECT_EQ(body.lateral, 0.0);

                const TreadedState start{1.0, -2.0, theta, v, v};
                const double t = 3.0;
                for (const double step : {0.0, 0.1})  // one RK4 step and 30 RK4 steps
                {
                    const TreadedState end = integrateTreaded(params, start, 0.0, 0.0, t, step);
                    EXPECT_NEAR(end.x, 1.0 + v * t * std::cos(theta), 1e-12) << "v=" << v << " theta=" << theta;
                    EXPECT_NEAR(end.y, -2.0 + v * t * std::sin(theta), 1e-12) << "v=" << v << " theta=" << theta;
                    EXPECT_NEAR(angleDifference(end.theta, theta), 0.0, 1e-15);
                    EXPECT_EQ(end.vLeft, v);
                    EXPECT_EQ(end.vRight, v);
                }
            }
    }

    TEST(TreadedVehicleTest, EqualAccelerationsDriveStraightWithExactQuadraticDistance)
    {
        // Both treads at the same speed and acceleration: a straight line, s(t) = v0 t + a t^2 / 2,
        // which RK4 integrates exactly (the integrand is linear in time).
        const TreadedVehicleParameters params;
        const double theta = 0.8, v0 = 0.1, a = 0.15, t = 4.0;  // v(4) = 0.7: reaches the bound exactly
        const TreadedState start{2.0, 3.0, theta, v0, v0};
        const TreadedState end = integrateTreaded(params, start, a, a, t, kStep);
        const double s = v0 * t + 0.5 * a * t * t;
        EXPECT_NEAR(end.x, 2.0 + s * std::cos(theta), 1e-12);
        EXPECT_NEAR(end.y, 3.0 + s * std::sin(theta), 1e-12);
        EXPECT_NEAR(end.theta, theta, 1e-15);
        EXPECT_NEAR(end.vLeft, 0.7, 1e-12);
        EXPECT_NEAR(end.vRight, 0.7, 1e-12);
    }

    TEST(TreadedVehicleTest, FasterRightTreadTurnsLeft)
    {
        const TreadedVehicleParameters params;
        const BodyVelocity body = bodyVelocity(params, 0.2, 0.5);
        EXPECT_GT(body.yawRate, 0.0);
        EXPECT_NEAR(body.yawRate, (0.5 - 0.2) / 0.6, 1e-15);
        EXPECT_NEAR(body.forward, 0.35, 1e-15);
        EXPECT_LT(bodyVelocity(params, 0.5, 0.2).yawRate, 0.0);  // and the mirror turns right

        // Facing +x and turning left, the vehicle ends up at y > 0 with theta > 0, on the circle of radius v_x/omega.
        const TreadedState start{0.0, 0.0, 0.0, 0.2, 0.5};
        const TreadedState end = integrateTreaded(params, start, 0.0, 0.0, 2.0, 1e-3);
        EXPECT_GT(end.theta, 0.0);
        EXPECT_GT(end.y, 0.0);
        const TreadedState exact = constantSpeedClosedForm(params, start, 2.0);
        EXPECT_NEAR(end.x, exact.x, 1e-10);
        EXPECT_NEAR(end.y, exact.y, 1e-10);
        EXPECT_NEAR(end.theta, exact.theta, 1e-12);
        const double radius = body.forward / body.yawRate;
        EXPECT_NEAR(std::hypot(end.x, end.y - radius), radius, 1e-10);
    }

    TEST(TreadedVehicleTest, OppositeTreadSpeedsSpinInPlace)
    {
        const TreadedVehicleParameters params;  // x_v = 0
        const BodyVelocity body = bodyVelocity(params, -0.5, 0.5);
        EXPECT_EQ(body.forward, 0.0);
        EXPECT_EQ(body.lateral, 0.0);
        EXPECT_NEAR(body.yawRate, 1.0 / 0.6, 1e-15);

        const TreadedState start{4.0, -1.5, 0.25, -0.5, 0.5};
        const TreadedState end = integrateTreaded(params, start, 0.0, 0.0, 3.0, kStep);
        EXPECT_EQ(end.x, 4.0);
        EXPECT_EQ(end.y, -1.5);
        EXPECT_NEAR(angleDifference(end.theta, 0.25 + 3.0 / 0.6), 0.0, 1e-12);
        EXPECT_GE(end.theta, -M_PI);
        EXPECT_LT(end.theta, M_PI);

        // With a longitudinal ICR offset the body side-slips while spinning: it no longer stays in place.
        TreadedVehicleParameters slipping;
        slipping.icrLongitudinal = 0.2;
        const TreadedState slipped = integrateTreaded(slipping, start, 0.0, 0.0, 1.0, 1e-3);
        EXPECT_GT(positionError(slipped, start), 0.05);
        const TreadedState exact = constantSpeedClosedForm(slipping, start, 1.0);
        EXPECT_NEAR(slipped.x, exact.x, 1e-10);
        EXPECT_NEAR(slipped.y, exact.y, 1e-10);
    }

    TEST(TreadedVehicleTest, InverseMapRecoversTreadSpeedsForAnyIcrParameters)
    {
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> speed(-0.7, 0.7), left(0.05, 1.0), right(-1.0, -0.05),
            longitudinal(-0.5, 0.5);
        for (int i = 0; i < 1000; ++i)
        {
            TreadedVehicleParameters params;
            if (i > 0)  // case 0: the defaults
            {
                params.icrLeft = left(rng);
                params.icrRight = right(rng);
                params.icrLongitudinal = longitudinal(rng);
            }
            const double vLeft = speed(rng), vRight = speed(rng);
            const BodyVelocity b = bodyVelocity(params, vLeft, vRight);
            EXPECT_NEAR(b.forward - b.yawRate * params.icrLeft, vLeft, 1e-14);
            EXPECT_NEAR(b.forward - b.yawRate * params.icrRight, vRight, 1e-14);
            EXPECT_NEAR(b.yawRate, (vRight - vLeft) / (params.icrLeft - params.icrRight), 1e-14);
            EXPECT_NEAR(b.lateral, -b.yawRate * params.icrLongitudinal, 1e-15);
        }
    }

    TEST(TreadedVehicleTest, ConstantSpeedMotionMatchesClosedFormForNonDefaultIcrParameters)
    {
        // The integrator must use y_l, y_r and x_v exactly as the kinematic map does (signs included).
        std::mt19937 rng(11);
        std::uniform_real_distribution<double> speed(-0.7, 0.7), left(0.1, 0.6), right(-0.6, -0.1),
            longitudinal(-0.3, 0.3), angle(-M_PI, M_PI);
        for (int i = 0; i < 50; ++i)
        {
            TreadedVehicleParameters params;
            params.icrLeft = left(rng);
            params.icrRight = right(rng);
            params.icrLongitudinal = longitudinal(rng);
            const TreadedState start{1.0, 2.0, angle(rng), speed(rng), speed(rng)};
            const TreadedState end = integrateTreaded(params, start, 0.0, 0.0, 3.0, 1e-3);
            const TreadedState exact = constantSpeedClosedForm(params, start, 3.0);
            EXPECT_NEAR(end.x, exact.x, 1e-9) << "case " << i;
            EXPECT_NEAR(end.y, exact.y, 1e-9) << "case " << i;
            EXPECT_NEAR(angleDifference(end.theta, exact.theta), 0.0, 1e-12) << "case " << i;
        }
    }

    // ---------------------------------------------------------------- tread speeds

    TEST(TreadedVehicleTest, TreadSpeedsAreExactUnderConstantAcceleration)
    {
        const TreadedVehicleParameters params;
        const TreadedState start{0.0, 0.0, 0.0, 0.1, -0.3};
        for (const double step : {0.0, 0.1, 0.01})
        {
            const TreadedState end = integrateTreaded(params, start, 0.2, 0.16, 1.5, step);
            EXPECT_NEAR(end.vLeft, 0.1 + 0.2 * 1.5, 1e-14) << "step " << step;
            EXPECT_NEAR(end.vRight, -0.3 + 0.16 * 1.5, 1e-14) << "step " << step;
        }
    }

    TEST(TreadedVehicleTest, TreadSpeedsSaturateAtTheBoundInsteadOfBeingRejected)
    {
        const TreadedVehicleParameters params;
        // 0.6 + 0.2 * 2 = 1.0 and -0.6 - 0.2 * 2 = -1.0 both saturate at 0.7 after 0.5 s.
        const TreadedState start{0.0, 0.0, 0.0, 0.6, -0.6};
        for (const double step : {0.0, 0.1, 0.01})
        {
            const TreadedState end = integrateTreaded(params, start, 0.2, -0.2, 2.0, step);
            EXPECT_EQ(end.vLeft, 0.7) << "step " << step;
            EXPECT_EQ(end.vRight, -0.7) << "step " << step;
            EXPECT_TRUE(std::isfinite(end.x) && std::isfinite(end.y) && std::isfinite(end.theta));
        }

        // Already at the top speed and still accelerating: the vehicle keeps going straight at exactly 0.7 m/s.
        const TreadedState top{0.0, 0.0, 0.0, 0.7, 0.7};
        const TreadedState end = integrateTreaded(params, top, 0.2, 0.2, 5.0, kStep);
        EXPECT_EQ(end.vLeft, 0.7);
        EXPECT_EQ(end.vRight, 0.7);
        EXPECT_NEAR(end.x, 3.5, 1e-12);
        EXPECT_NEAR(end.y, 0.0, 1e-15);

        // A non-default bound is honoured too.
        TreadedVehicleParameters slow;
        slow.maxTreadSpeed = 0.4;
        const TreadedState slowEnd = integrateTreaded(slow, {0, 0, 0, 0.0, 0.0}, 0.2, -0.2, 5.0, kStep);
        EXPECT_EQ(slowEnd.vLeft, 0.4);
        EXPECT_EQ(slowEnd.vRight, -0.4);
    }

    TEST(TreadedVehicleTest, PropagatedTreadSpeedsSaturateThroughOmpl)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const auto &si = problem.spaceInformation();
        ompl::base::ScopedState<> start(si->getStateSpace()), result(si->getStateSpace());
        TreadedStateSpace::write({0, 0, 0, 0.5, -0.5}, start.get());
        ompl::control::Control *control = si->allocControl();
        auto *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        u[0] = 0.2;
        u[1] = -0.2;
        si->propagate(start.get(), control, 20, result.get());  // 2 s: would reach +-0.9
        const TreadedState end = TreadedStateSpace::read(result.get());
        EXPECT_EQ(end.vLeft, 0.7);
        EXPECT_EQ(end.vRight, -0.7);
        EXPECT_TRUE(si->satisfiesBounds(result.get()));
        si->freeControl(control);
    }

    // ---------------------------------------------------------------- heading wrap

    TEST(TreadedVehicleTest, HeadingIsWrappedToMinusPiPi)
    {
        const TreadedVehicleParameters params;
        // Just below +pi and turning left: the result must come out near -pi.
        const TreadedState nearPi{0.0, 0.0, M_PI - 0.01, -0.3, 0.3};
        const TreadedState end = integrateTreaded(params, nearPi, 0.0, 0.0, 0.1, 0.0);
        EXPECT_LT(end.theta, 0.0);
        EXPECT_NEAR(angleDifference(end.theta, M_PI - 0.01 + 0.1), 0.0, 1e-12);

        // pi itself is outside the half-open range and maps to -pi; -pi stays.
        EXPECT_EQ(integrateTreaded(params, {0, 0, M_PI, 0, 0}, 0, 0, 0.1, 0.0).theta, -M_PI);
        EXPECT_EQ(integrateTreaded(params, {0, 0, -M_PI, 0, 0}, 0, 0, 0.1, 0.0).theta, -M_PI);
        // Several turns away.
        EXPECT_NEAR(integrateTreaded(params, {0, 0, 0.5 + 6 * M_PI, 0, 0}, 0, 0, 0.1, 0.0).theta, 0.5, 1e-12);
        EXPECT_NEAR(integrateTreaded(params, {0, 0, -0.5 - 8 * M_PI, 0, 0}, 0, 0, 0.1, 0.0).theta, -0.5, 1e-12);

        // Long spins from random states: always in range.
        for (const Maneuver &m : randomManeuvers(3, 500))
        {
            const TreadedState r = integrateTreaded(params, m.start, m.aLeft, m.aRight, kManeuver, kStep);
            EXPECT_GE(r.theta, -M_PI);
            EXPECT_LT(r.theta, M_PI);
        }
    }

    // ---------------------------------------------------------------- integrators

    TEST(TreadedVehicleTest, RungeKutta4AtThePropagationStepMatchesFineReference)
    {
        const TreadedVehicleParameters params;
        ASSERT_EQ(params.integrator, Integrator::RungeKutta4);  // the default
        WorstError worst;
        const std::vector<Maneuver> maneuvers = randomManeuvers(2024, 100);
        for (const Maneuver &m : maneuvers)
        {
            const TreadedState reference =
                integrateTreaded(params, m.start, m.aLeft, m.aRight, kManeuver, kReferenceStep);
            // 50 RK4 steps of 0.1 s, in one call ...
            const TreadedState coarse = integrateTreaded(params, m.start, m.aLeft, m.aRight, kManeuver, kStep);
            // ... and as 50 calls of one step each (what the propagator does).
            TreadedState stepped = m.start;
            for (int i = 0; i < 50; ++i) stepped = integrateTreaded(params, stepped, m.aLeft, m.aRight, kStep, 0.0);

            for (const TreadedState *candidate : {&coarse, static_cast<const TreadedState *>(&stepped)})
            {
                worst.add(*candidate, reference, m, 1e-6);
                // (The fine reference accumulates 50000 additions of rounding in the speeds: use the closed form.)
                EXPECT_NEAR(candidate->vLeft, exactSpeed(m.start.vLeft, m.aLeft, kManeuver), 1e-13);
                EXPECT_NEAR(candidate->vRight, exactSpeed(m.start.vRight, m.aRight, kManeuver), 1e-13);
            }
        }
        EXPECT_LT(worst.position, 1e-6) << "worst case " << worst.positionCase << "; " << worst.over << " of "
                                        << 2 * maneuvers.size() << " integrations over the tolerance";
        EXPECT_LT(worst.heading, 1e-6) << "worst case " << worst.headingCase;
        RecordProperty("worst_position_error", std::to_string(worst.position));
    }

    TEST(TreadedVehicleTest, RungeKutta4MatchesFineReferenceWithoutSaturation)
    {
        // Maneuvers whose tread speeds never reach the bound: the integrand is smooth, RK4 is 4th order.
        const TreadedVehicleParameters params;
        int checked = 0;
        for (const Maneuver &m : randomManeuvers(99, 400))
        {
            const double vl1 = m.start.vLeft + m.aLeft * kManeuver, vr1 = m.start.vRight + m.aRight * kManeuver;
            if (std::abs(vl1) > 0.7 || std::abs(vr1) > 0.7) continue;
            ++checked;
            const TreadedState reference =
                integrateTreaded(params, m.start, m.aLeft, m.aRight, kManeuver, kReferenceStep);
            const TreadedState coarse = integrateTreaded(params, m.start, m.aLeft, m.aRight, kManeuver, kStep);
            EXPECT_LT(positionError(coarse, reference), 1e-6);
        }
        EXPECT_GT(checked, 30);
    }

    TEST(TreadedVehicleTest, RungeKutta4StaysAccurateWhenATreadSaturatesMidStep)
    {
        // The left tread reaches 0.7 m/s at t = 0.25 s, in the middle of the third 0.1 s step: the speed has a
        // kink there. RK4 assumes a smooth integrand across the step, so the step must be split at the kink.
        const TreadedVehicleParameters params;
        const TreadedState start{0.0, 0.0, 0.0, 0.65, -0.2};
        const TreadedState reference = integrateTreaded(params, start, 0.2, 0.0, kManeuver, kReferenceStep);
        const TreadedState coarse = integrateTreaded(params, start, 0.2, 0.0, kManeuver, kStep);
        EXPECT_LT(positionError(coarse, reference), 1e-6);
        EXPECT_NEAR(angleDifference(coarse.theta, reference.theta), 0.0, 1e-7);
    }

    TEST(TreadedVehicleTest, PropagatorThroughSpaceInformationMatchesFineReference)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const auto &si = problem.spaceInformation();
        ASSERT_DOUBLE_EQ(si->getPropagationStepSize(), kStep);
        const TreadedVehicleParameters &params = problem.options().vehicle;
        ompl::base::ScopedState<> start(si->getStateSpace()), result(si->getStateSpace());
        ompl::control::Control *control = si->allocControl();
        auto *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
        WorstError worst;
        for (const Maneuver &m : randomManeuvers(555, 100))
        {
            TreadedStateSpace::write(m.start, start.get());
            u[0] = m.aLeft;
            u[1] = m.aRight;
            si->propagate(start.get(), control, 50, result.get());
            const TreadedState propagated = TreadedStateSpace::read(result.get());
            const TreadedState reference =
                integrateTreaded(params, m.start, m.aLeft, m.aRight, kManeuver, kReferenceStep);
            worst.add(propagated, reference, m, 1e-6);
            EXPECT_NEAR(propagated.vLeft, exactSpeed(m.start.vLeft, m.aLeft, kManeuver), 1e-13);
            EXPECT_NEAR(propagated.vRight, exactSpeed(m.start.vRight, m.aRight, kManeuver), 1e-13);
            EXPECT_GE(propagated.theta, -M_PI);
            EXPECT_LT(propagated.theta, M_PI);

            // The propagator is exactly the plain function, one call per step.
            TreadedState stepped = m.start;
            for (int i = 0; i < 50; ++i) stepped = integrateTreaded(params, stepped, m.aLeft, m.aRight, kStep, 0.0);
            EXPECT_EQ(propagated.x, stepped.x);
            EXPECT_EQ(propagated.y, stepped.y);
            EXPECT_EQ(propagated.theta, stepped.theta);
        }
        EXPECT_LT(worst.position, 1e-6) << "worst case " << worst.positionCase << "; " << worst.over
                                        << " of 100 maneuvers over the tolerance";
        EXPECT_LT(worst.heading, 1e-6) << "worst case " << worst.headingCase;
        si->freeControl(control);
    }

    TEST(TreadedVehicleTest, EulerDiffersFromRungeKutta4ButConverges)
    {
        TreadedVehicleParameters rk4;
        TreadedVehicleParameters euler;
        euler.integrator = Integrator::Euler;
        // A turning, accelerating maneuver without saturation.
        const TreadedState start{0.0, 0.0, 0.3, 0.1, 0.3};
        const double aLeft = 0.05, aRight = -0.04;
        const TreadedState reference = integrateTreaded(rk4, start, aLeft, aRight, kManeuver, kReferenceStep);
        const TreadedState rk4Coarse = integrateTreaded(rk4, start, aLeft, aRight, kManeuver, kStep);

        std::vector<double> errors;
        for (const double step : {0.1, 0.01, 0.001, 0.0001})
        {
            const TreadedState e = integrateTreaded(euler, start, aLeft, aRight, kManeuver, step);
            errors.push_back(positionError(e, reference));
            // Speeds are exact whatever the integrator.
            EXPECT_NEAR(e.vLeft, exactSpeed(start.vLeft, aLeft, kManeuver), 1e-12);
            EXPECT_NEAR(e.vRight, exactSpeed(start.vRight, aRight, kManeuver), 1e-12);
        }
        EXPECT_GT(errors[0], 1e-3);                                        // Euler at 0.1 s is visibly different ...
        EXPECT_GT(errors[0], 1000 * positionError(rk4Coarse, reference));  // ... and far worse than RK4
        for (std::size_t i = 1; i < errors.size(); ++i)
        {
            // First order: ten times smaller step, about ten times smaller error.
            EXPECT_LT(errors[i], errors[i - 1] / 5) << "step index " << i;
            EXPECT_GT(errors[i], errors[i - 1] / 20) << "step index " << i;
        }
        EXPECT_LT(errors.back(), 1e-4);

        // The Euler propagator is selectable through the problem options.
        ProblemOptions options;
        options.vehicle.integrator = Integrator::Euler;
        TreadedVehicleProblem problem(defaultWorld("Greedy"), options);
        const auto &si = problem.spaceInformation();
        ompl::base::ScopedState<> s(si->getStateSpace()), r(si->getStateSpace());
        TreadedStateSpace::write(start, s.get());
        ompl::control::Control *control = si->allocControl();
        control->as<ompl::control::RealVectorControlSpace::ControlType>()->values[0] = aLeft;
        control->as<ompl::control::RealVectorControlSpace::ControlType>()->values[1] = aRight;
        si->propagate(s.get(), control, 50, r.get());
        EXPECT_NEAR(positionError(TreadedStateSpace::read(r.get()), reference), errors[0], 1e-9);
        si->freeControl(control);
    }

    // ---------------------------------------------------------------- state space plumbing

    TEST(TreadedVehicleTest, StateSpaceReadWriteRoundTrip)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const auto &space = problem.spaceInformation()->getStateSpace();
        ompl::base::ScopedState<> state(space);
        const TreadedState values{1.25, -3.5, 2.0, -0.25, 0.625};
        TreadedStateSpace::write(values, state.get());
        const TreadedState back = TreadedStateSpace::read(state.get());
        EXPECT_EQ(back.x, values.x);
        EXPECT_EQ(back.y, values.y);
        EXPECT_EQ(back.theta, values.theta);
        EXPECT_EQ(back.vLeft, values.vLeft);
        EXPECT_EQ(back.vRight, values.vRight);
        EXPECT_EQ(space->getDimension(), 5u);
    }

    // ---------------------------------------------------------------- parameter validation

    TEST(TreadedVehicleTest, InvalidParametersThrowNamingTheField)
    {
        struct Case
        {
            const char *field;
            std::function<void(TreadedVehicleParameters &)> breakIt;
        };
        const std::vector<Case> cases = {
            {"icrLeft", [](auto &p) { p.icrLeft = 0.0; }},
            {"icrLeft", [](auto &p) { p.icrLeft = -0.3; }},
            {"icrLeft", [](auto &p) { p.icrLeft = kNaN; }},
            {"icrLeft", [](auto &p) { p.icrLeft = kInf; }},
            {"icrRight", [](auto &p) { p.icrRight = 0.0; }},
            {"icrRight", [](auto &p) { p.icrRight = 0.3; }},
            {"icrRight", [](auto &p) { p.icrRight = kNaN; }},
            {"icrRight", [](auto &p) { p.icrRight = -kInf; }},
            {"icrLongitudinal", [](auto &p) { p.icrLongitudinal = kNaN; }},
            {"icrLongitudinal", [](auto &p) { p.icrLongitudinal = kInf; }},
            {"maxTreadSpeed", [](auto &p) { p.maxTreadSpeed = 0.0; }},
            {"maxTreadSpeed", [](auto &p) { p.maxTreadSpeed = -0.7; }},
            {"maxTreadSpeed", [](auto &p) { p.maxTreadSpeed = kNaN; }},
            {"maxTreadAcceleration", [](auto &p) { p.maxTreadAcceleration = 0.0; }},
            {"maxTreadAcceleration", [](auto &p) { p.maxTreadAcceleration = kInf; }},
            {"bodyLength", [](auto &p) { p.bodyLength = 0.0; }},
            {"bodyLength", [](auto &p) { p.bodyLength = kNaN; }},
            {"bodyWidth", [](auto &p) { p.bodyWidth = -0.6; }},
            {"integrationStep", [](auto &p) { p.integrationStep = -0.01; }},
            {"integrationStep", [](auto &p) { p.integrationStep = kNaN; }},
        };
        EXPECT_NO_THROW(TreadedVehicleParameters{}.validate());
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        for (const Case &c : cases)
        {
            TreadedVehicleParameters params;
            c.breakIt(params);
            try
            {
                params.validate();
                ADD_FAILURE() << "validate() accepted a bad " << c.field;
            }
            catch (const ompl::Exception &e)
            {
                EXPECT_NE(std::string(e.what()).find(c.field), std::string::npos)
                    << "message '" << e.what() << "' does not name " << c.field;
            }
            EXPECT_THROW(TreadedVehiclePropagator(problem.spaceInformation(), params), ompl::Exception) << c.field;
            ProblemOptions options;
            options.vehicle = params;
            EXPECT_THROW(TreadedVehicleProblem(defaultWorld("Greedy"), options), ompl::Exception) << c.field;
        }
    }
}  // namespace ompl_dirt
