#pragma once

// The one integer parser of this project: every flag, configuration value, planner parameter and log field that is
// an integer is read with it.

#include <charconv>
#include <optional>
#include <string_view>
#include <system_error>

namespace ompl_dirt
{
    /// `text` as an integer of type T when it is all of the text: decimal digits, with a leading '-' only for a
    /// signed T, within T's range. nullopt otherwise: no blanks, no '+', no wrap-around of "-5" into an unsigned.
    template <class T>
    std::optional<T> parseWholeInteger(std::string_view text)
    {
        T value{};
        const char *first = text.data(), *last = text.data() + text.size();
        const auto [end, error] = std::from_chars(first, last, value);
        if (text.empty() || error != std::errc() || end != last)
            return std::nullopt;
        return value;
    }
}  // namespace ompl_dirt
