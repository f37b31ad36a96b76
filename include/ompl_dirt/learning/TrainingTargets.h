#pragma once

#include <array>
#include <cstdint>

namespace ompl_dirt
{
    /// What scales a maneuver into the network's units: recorded in data files (DatasetHeader) and model files
    /// (ModelConfig), so the collector's encoding and the sampler's decoding agree.
    struct ManeuverScale
    {
        double maxAcceleration = 0.2;  ///< a_max (m/s^2): a target of 1 is this tread acceleration
        std::uint32_t minSteps = 1;    ///< a duration fraction of 0 is this many propagation steps
        std::uint32_t maxSteps = 50;   ///< a duration fraction of 1 is this many propagation steps
    };

    /// A maneuver in the problem's units: constant tread accelerations for a number of propagation steps.
    struct TreadManeuver
    {
        double leftAcceleration = 0, rightAcceleration = 0;  ///< a_l, a_r (m/s^2)
        std::uint32_t steps = 0;                             ///< propagation steps
    };

    /// The network's target triple of a maneuver (docs/learning.md): (a_l / a_max, a_r / a_max, duration
    /// fraction), the fraction (steps - minSteps) / (maxSteps - minSteps), 0 when the range is one step count.
    std::array<float, 3> encodeTrainingTarget(const TreadManeuver &maneuver, const ManeuverScale &scale);

    /// The maneuver of a target triple: accelerations target x a_max (not clamped: the caller clamps them to
    /// its control bounds), minSteps + round(fraction x (maxSteps - minSteps)) steps. `target` holds 3 values,
    /// the fraction in [0, 1].
    TreadManeuver decodeTrainingTarget(const float *target, const ManeuverScale &scale);
}  // namespace ompl_dirt
