#include "ompl_dirt/learning/TrainingTargets.h"

#include <cmath>

namespace ompl_dirt
{
    std::array<float, 3> encodeTrainingTarget(const TreadManeuver &maneuver, const ManeuverScale &scale)
    {
        const double stepSpan = static_cast<double>(scale.maxSteps - scale.minSteps);
        return {static_cast<float>(maneuver.leftAcceleration / scale.maxAcceleration),
                static_cast<float>(maneuver.rightAcceleration / scale.maxAcceleration),
                stepSpan > 0 ? static_cast<float>((maneuver.steps - scale.minSteps) / stepSpan) : 0.0f};
    }

    TreadManeuver decodeTrainingTarget(const float *target, const ManeuverScale &scale)
    {
        const double stepSpan = static_cast<double>(scale.maxSteps - scale.minSteps);
        TreadManeuver maneuver;
        maneuver.leftAcceleration = target[0] * scale.maxAcceleration;
        maneuver.rightAcceleration = target[1] * scale.maxAcceleration;
        maneuver.steps = scale.minSteps + static_cast<std::uint32_t>(std::lround(target[2] * stepSpan));
        return maneuver;
    }
}  // namespace ompl_dirt
