#pragma once

#include <cstdint>

namespace ompl_dirt
{
    /// Re-seeds OMPL's global seed generator, so that every RNG created afterwards (planners, samplers)
    /// draws from a stream fixed by `seed`. OMPL logs an error when this happens after the first RNG was
    /// made, although the reseeding works; this call silences that message for its duration.
    /// `seed` 0 is replaced by 1 (OMPL forbids 0).
    void reseedOmpl(std::uint32_t seed);
}  // namespace ompl_dirt
