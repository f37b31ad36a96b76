#pragma once

// Private to src/session: how its messages list names.

#include <string>
#include <vector>

namespace ompl_dirt
{
    /// "a, b, c": the items separated by ", ".
    inline std::string joinedNames(const std::vector<std::string> &items)
    {
        std::string text;
        for (const std::string &item : items)
            text += (text.empty() ? "" : ", ") + item;
        return text;
    }
}  // namespace ompl_dirt
