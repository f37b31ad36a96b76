// The network's target triple (a_l / a_max, a_r / a_max, duration fraction): the collector encodes with
// encodeTrainingTarget, the learned sampler decodes with decodeTrainingTarget; they must be inverse.

#include "ompl_dirt/learning/TrainingTargets.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ompl_dirt;

TEST(TrainingTargets, EncodeScalesAccelerationsAndDuration)
{
    const ManeuverScale scale{0.2, 1, 50};
    const std::array<float, 3> t = encodeTrainingTarget({0.1, -0.2, 50}, scale);
    EXPECT_FLOAT_EQ(t[0], 0.5f);
    EXPECT_FLOAT_EQ(t[1], -1.0f);
    EXPECT_FLOAT_EQ(t[2], 1.0f);
    EXPECT_FLOAT_EQ(encodeTrainingTarget({0.0, 0.0, 1}, scale)[2], 0.0f);
    EXPECT_FLOAT_EQ(encodeTrainingTarget({0.0, 0.0, 25}, {0.2, 1, 49})[2], 0.5f);
}

TEST(TrainingTargets, OneStepCountGivesFractionZero)
{
    const ManeuverScale scale{0.3, 7, 7};
    EXPECT_EQ(encodeTrainingTarget({0.1, 0.1, 7}, scale)[2], 0.0f);
    const float target[3] = {0.0f, 0.0f, 0.8f};
    EXPECT_EQ(decodeTrainingTarget(target, scale).steps, 7u);
}

TEST(TrainingTargets, DecodeOfEncodeIsTheManeuver)
{
    std::mt19937 rng(11);
    for (const ManeuverScale scale : {ManeuverScale{0.2, 1, 50}, ManeuverScale{0.35, 3, 17}, ManeuverScale{1.5, 1, 2}})
    {
        std::uniform_real_distribution<double> a(-scale.maxAcceleration, scale.maxAcceleration);
        for (std::uint32_t steps = scale.minSteps; steps <= scale.maxSteps; ++steps)
        {
            const TreadManeuver m{a(rng), a(rng), steps};
            const std::array<float, 3> t = encodeTrainingTarget(m, scale);
            EXPECT_GE(t[2], 0.0f);
            EXPECT_LE(t[2], 1.0f);
            EXPECT_LE(std::abs(t[0]), 1.0f);
            const TreadManeuver back = decodeTrainingTarget(t.data(), scale);
            EXPECT_EQ(back.steps, steps) << "steps survive float rounding exactly";
            // float32 targets: relative precision 2^-24 of a_max.
            EXPECT_NEAR(back.leftAcceleration, m.leftAcceleration, 1e-7 * scale.maxAcceleration);
            EXPECT_NEAR(back.rightAcceleration, m.rightAcceleration, 1e-7 * scale.maxAcceleration);
        }
    }
}

TEST(TrainingTargets, EncodeOfDecodeIsTheTargetOnTheStepGrid)
{
    const ManeuverScale scale{0.2, 1, 50};
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (int trial = 0; trial < 200; ++trial)
    {
        // A network output between two step counts rounds to the nearer one.
        const float target[3] = {u(rng), u(rng), 0.5f * (u(rng) + 1.0f)};
        const TreadManeuver m = decodeTrainingTarget(target, scale);
        ASSERT_GE(m.steps, scale.minSteps);
        ASSERT_LE(m.steps, scale.maxSteps);
        const std::array<float, 3> again = encodeTrainingTarget(m, scale);
        EXPECT_FLOAT_EQ(again[0], target[0]);
        EXPECT_FLOAT_EQ(again[1], target[1]);
        EXPECT_LE(std::abs(again[2] - target[2]), 0.5f / 49.0f + 1e-6f);
        EXPECT_EQ(decodeTrainingTarget(again.data(), scale).steps, m.steps);
    }
}

TEST(TrainingTargets, DecodeDoesNotClamp)
{
    // Clamping to the control bounds is the sampler's: it knows the control space.
    const float target[3] = {1.5f, -2.0f, 1.0f};
    const TreadManeuver m = decodeTrainingTarget(target, {0.2, 1, 50});
    EXPECT_NEAR(m.leftAcceleration, 0.3, 1e-7);
    EXPECT_NEAR(m.rightAcceleration, -0.4, 1e-7);
    EXPECT_EQ(m.steps, 50u);
}
