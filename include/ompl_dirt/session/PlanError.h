#pragma once

#include <stdexcept>
#include <string>

namespace ompl_dirt
{
    /// Input that a plan cannot use and that its caller has to fix: an unknown planner or sampler, a planner
    /// parameter its planner refuses, a world or a model directory that does not load. `option` names the input as
    /// a PlanRequest calls it ("planner", "sampler", "param", "models", "world"); what() is "<option>: <detail>".
    /// The command-line tools print it as "--<option>: <detail>" and exit with their usage code; Python raises it as
    /// a ValueError.
    class PlanError : public std::invalid_argument
    {
    public:
        PlanError(const std::string &option, const std::string &detail)
          : std::invalid_argument(option + ": " + detail), option_(option), detail_(detail)
        {
        }

        const std::string &option() const
        {
            return option_;
        }
        /// The message without the option.
        const std::string &detail() const
        {
            return detail_;
        }

    private:
        std::string option_;
        std::string detail_;
    };
}  // namespace ompl_dirt
