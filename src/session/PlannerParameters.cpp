#include "ompl_dirt/session/PlannerParameters.h"

#include "JoinedNames.h"

#include "ompl_dirt/session/PlanError.h"
#include "ompl_dirt/util/Integers.h"

#include <ompl/base/GenericParam.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <optional>

namespace ob = ompl::base;

namespace ompl_dirt
{
    namespace
    {
        std::string kindsText(const std::vector<std::string> &kinds, const std::string &suffix)
        {
            std::string text;
            for (std::size_t i = 0; i < kinds.size(); ++i)
                text += (i == 0 ? "" : i + 1 == kinds.size() ? " or " : ", ") + kinds[i] + suffix;
            return text;
        }

        /// Throws PlanError "param: <what>: '<value>' is not <expected>".
        [[noreturn]] void badValue(const std::string &what, const std::string &value, const std::string &expected)
        {
            throw PlanError("param", what + ": '" + value + "' is not " + expected);
        }

        /// What a parameter's value must look like, from the type it was declared with.
        enum class ValueType
        {
            Bool,
            Unsigned,
            Signed,
            Real,
            Text,
            Other  ///< a type OMPL supports but no planner here declares (char): OMPL parses it alone
        };

        struct ValueKind
        {
            ValueType type = ValueType::Other;
            long double min = 0, max = 0;  ///< the integer types' range
            std::string range;             ///< "from <min> to <max>"
        };

        template <class T>
        bool declaredAs(const ob::GenericParam &parameter)
        {
            return dynamic_cast<const ob::SpecificParam<T> *>(&parameter) != nullptr;
        }

        ValueKind plainKind(ValueType type)
        {
            ValueKind kind;
            kind.type = type;
            return kind;
        }

        template <class T>
        ValueKind integerKind(ValueType type)
        {
            return {type, static_cast<long double>(std::numeric_limits<T>::min()),
                    static_cast<long double>(std::numeric_limits<T>::max()),
                    "from " + std::to_string(std::numeric_limits<T>::min()) + " to " +
                        std::to_string(std::numeric_limits<T>::max())};
        }

        ValueKind valueKindOf(const ob::GenericParam &parameter)
        {
            if (declaredAs<bool>(parameter))
                return plainKind(ValueType::Bool);
            if (declaredAs<unsigned int>(parameter))
                return integerKind<unsigned int>(ValueType::Unsigned);
            if (declaredAs<unsigned long>(parameter))
                return integerKind<unsigned long>(ValueType::Unsigned);
            if (declaredAs<unsigned long long>(parameter))
                return integerKind<unsigned long long>(ValueType::Unsigned);
            if (declaredAs<int>(parameter))
                return integerKind<int>(ValueType::Signed);
            if (declaredAs<long>(parameter))
                return integerKind<long>(ValueType::Signed);
            if (declaredAs<long long>(parameter))
                return integerKind<long long>(ValueType::Signed);
            if (declaredAs<double>(parameter) || declaredAs<float>(parameter) || declaredAs<long double>(parameter))
                return plainKind(ValueType::Real);
            if (declaredAs<std::string>(parameter))
                return plainKind(ValueType::Text);
            return plainKind(ValueType::Other);
        }

        /// A real number that is all of `text`, finite; nullopt otherwise.
        std::optional<long double> parseReal(const std::string &text)
        {
            if (text.empty() || std::isspace(static_cast<unsigned char>(text.front())))
                return std::nullopt;
            try
            {
                std::size_t used = 0;
                const long double value = std::stold(text, &used);
                if (used == text.size() && std::isfinite(value))
                    return value;
            }
            catch (const std::exception &)
            {
            }
            return std::nullopt;
        }

        /// Whether `text` is an integer that is all of it (digits, a '-' first for a signed type) in the kind's range.
        bool isInteger(const std::string &text, const ValueKind &kind)
        {
            if (kind.type == ValueType::Signed)
            {
                const std::optional<long long> value = parseWholeInteger<long long>(text);
                return value && *value >= kind.min && *value <= kind.max;
            }
            const std::optional<unsigned long long> value = parseWholeInteger<unsigned long long>(text);
            return value && *value <= kind.max;
        }

        /// The text to hand to OMPL for `value`, which OMPL parses the same way; PlanError if it is no value of
        /// the kind.
        std::string checkedValue(const std::string &flag, const std::string &value, const ValueKind &kind)
        {
            switch (kind.type)
            {
                case ValueType::Bool:
                    if (value == "1" || value == "true")
                        return "1";
                    if (value == "0" || value == "false")
                        return "0";
                    badValue(flag, value, "0, 1, true or false");
                case ValueType::Unsigned:
                case ValueType::Signed:
                    if (!isInteger(value, kind))
                        badValue(flag, value, "an integer " + kind.range);
                    return value;
                case ValueType::Real:
                    if (!parseReal(value))
                        badValue(flag, value, "a finite number");
                    return value;
                case ValueType::Text:
                case ValueType::Other:
                    break;
            }
            return value;
        }

        /// Whether the value the planner reports, `reported`, is the one it was given, `given` (checkedValue()).
        bool reportsGiven(const std::string &given, const std::string &reported, const ValueKind &kind)
        {
            switch (kind.type)
            {
                case ValueType::Bool:
                case ValueType::Unsigned:
                case ValueType::Signed:
                {
                    // Exact: a long double holds every 64-bit integer.
                    const std::optional<long double> a = parseReal(given), b = parseReal(reported);
                    return a && b && *a == *b;
                }
                case ValueType::Real:
                {
                    const std::optional<long double> a = parseReal(given), b = parseReal(reported);
                    // Doubles are reported with 15 significant digits or so (ompl::toString).
                    return a && b && std::fabs(*a - *b) <= 1e-9L * std::max(1.0L, std::fabs(*a));
                }
                case ValueType::Text:
                    return given == reported;
                case ValueType::Other:
                    break;
            }
            return true;
        }

        /// OMPL logs its own complaints (an unknown name, a bad format) on the console; the tools promise one line.
        class QuietOmpl
        {
        public:
            QuietOmpl() : level_(ompl::msg::getLogLevel())
            {
                ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            }
            ~QuietOmpl()
            {
                ompl::msg::setLogLevel(level_);
            }
            QuietOmpl(const QuietOmpl &) = delete;
            QuietOmpl &operator=(const QuietOmpl &) = delete;

        private:
            ompl::msg::LogLevel level_;
        };

        const ReservedParameter *findReserved(const std::vector<ReservedParameter> &reserved, const std::string &kind,
                                              const std::string &name)
        {
            for (const ReservedParameter &entry : reserved)
                if (entry.kind == kind && entry.name == name)
                    return &entry;
            return nullptr;
        }
    }  // namespace

    std::string PlannerParameter::text() const
    {
        return (kind.empty() ? "" : kind + ".") + name + "=" + value;
    }

    std::vector<PlannerParameter> parsePlannerParameters(const std::vector<std::string> &texts,
                                                         const std::vector<std::string> &kinds, bool requireKind)
    {
        std::vector<PlannerParameter> parameters;
        for (const std::string &text : texts)
        {
            const std::size_t equals = text.find('=');
            if (equals == std::string::npos || equals == 0)
                throw PlanError("param", "'" + text + "' is not NAME=VALUE");
            PlannerParameter parameter{"", text.substr(0, equals), text.substr(equals + 1)};
            const std::size_t dot = parameter.name.find('.');
            if (dot != std::string::npos &&
                std::find(kinds.begin(), kinds.end(), parameter.name.substr(0, dot)) != kinds.end())
            {
                parameter.kind = parameter.name.substr(0, dot);
                parameter.name.erase(0, dot + 1);
                if (parameter.name.empty())
                    throw PlanError("param", "'" + text + "' is not " + parameter.kind + ".NAME=VALUE");
            }
            else if (requireKind)
                throw PlanError("param",
                                "'" + text + "' names no planner (expected " + kindsText(kinds, ".NAME=VALUE") + ")");
            parameters.push_back(parameter);
        }
        return parameters;
    }

    void requireRunningKinds(const std::vector<PlannerParameter> &parameters, const std::vector<std::string> &runKinds,
                             const std::string &chosenBy)
    {
        for (const PlannerParameter &parameter : parameters)
            if (!parameter.kind.empty() &&
                std::find(runKinds.begin(), runKinds.end(), parameter.kind) == runKinds.end())
                throw PlanError("param", "'" + parameter.text() + "' is for " + parameter.kind + ", but " +
                                             chosenBy + " runs " + joinedNames(runKinds));
    }

    std::vector<PlannerParameter> parametersFor(const std::vector<PlannerParameter> &parameters,
                                                const std::string &kind)
    {
        std::vector<PlannerParameter> selected;
        for (const PlannerParameter &parameter : parameters)
            if (parameter.kind.empty() || parameter.kind == kind)
                selected.push_back(parameter);
        return selected;
    }

    std::vector<PlannerParameter> applyPlannerParameters(ob::Planner &planner, const std::string &kind,
                                                         const std::vector<PlannerParameter> &parameters,
                                                         const std::vector<ReservedParameter> &reserved)
    {
        ob::ParamSet &params = planner.params();
        const std::string plannerName = planner.getName();
        std::vector<PlannerParameter> applied;
        for (const PlannerParameter &parameter : parametersFor(parameters, kind))
        {
            if (const ReservedParameter *entry = findReserved(reserved, kind, parameter.name))
                throw PlanError("param", plannerName + "'s " + parameter.name + " is set by the " + entry->option +
                                                     " option, not by a parameter");
            if (!params.hasParam(parameter.name))
            {
                std::vector<std::string> valid;
                for (const auto &declared : params.getParams())
                    if (findReserved(reserved, kind, declared.first) == nullptr)
                        valid.push_back(declared.first);
                throw PlanError("param", "unknown parameter '" + parameter.name + "' for " + plannerName + " (valid: " +
                                             (valid.empty() ? std::string("none") : joinedNames(valid)) + ")");
            }
            // "param: DIRT's pruning: 'maybe' is not 0, 1, true or false".
            const std::string flag = plannerName + "'s " + parameter.name;
            const ValueKind valueKind = valueKindOf(*params.getParam(parameter.name));
            const std::string value = checkedValue(flag, parameter.value, valueKind);
            bool taken = false;
            std::string reported;
            try
            {
                const QuietOmpl quiet;
                taken = params.setParam(parameter.name, value);
            }
            catch (const std::exception &e)
            {
                throw PlanError("param", flag + ": '" + parameter.value + "' is rejected (" + e.what() + ")");
            }
            if (!taken)
                throw PlanError("param", flag + ": '" + parameter.value + "' is rejected");
            params.getParam(parameter.name, reported);
            if (!reportsGiven(value, reported, valueKind))
                throw PlanError("param", flag + ": '" + parameter.value + "' is not taken (the planner reports '" +
                                                 reported + "')");
            applied.push_back({kind, parameter.name, reported});
        }
        return applied;
    }

    std::string describePlannerParameters(const std::vector<PlannerParameter> &parameters)
    {
        std::vector<std::string> texts;
        for (const PlannerParameter &parameter : parameters)
            texts.push_back(parameter.text());
        return texts.empty() ? "none" : joinedNames(texts);
    }
}  // namespace ompl_dirt
