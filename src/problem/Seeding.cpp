#include "ompl_dirt/problem/Seeding.h"

#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace ompl_dirt
{
    void reseedOmpl(std::uint32_t seed)
    {
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        ompl::RNG::setSeed(seed == 0 ? 1 : seed);
        ompl::msg::setLogLevel(level);
    }
}  // namespace ompl_dirt
