#pragma once

// A planner's knobs by name and value, set through the ParamSet the planner declares (ompl::base::Planner::params()),
// the same from every tool, configuration file and Python. OMPL's own parsing takes almost anything (a bool parameter
// takes "maybe" as true, an unsigned one wraps "-5" around), so each value is checked against the parameter's type
// here first, and the planner must report back the value it was given.

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ompl_dirt
{
    /// One parameter value for the planners of a kind: KIND.NAME=VALUE, or NAME=VALUE for every planner.
    struct PlannerParameter
    {
        std::string kind;  ///< the kind of planner it is for ("dirt", "sst", ...); empty for all
        std::string name;
        std::string value;

        /// "[KIND.]NAME=VALUE".
        std::string text() const;
    };

    /// A parameter that a plan sets from an option of its own, e.g. DIRT's maneuver_sampler from the plan's sampler:
    /// no parameter list may set it too.
    struct ReservedParameter
    {
        std::string kind;
        std::string name;
        std::string option;  ///< the plan's option that sets it: "sampler"
    };

    /// Parameters from their text, "[KIND.]NAME=VALUE" (a command line's, a configuration file's, Python's). A NAME
    /// whose text up to the first '.' is one of `kinds` is qualified with that kind; any other NAME is for every
    /// kind, which `requireKind` forbids (where several planners run). PlanError "param" for a text without '=', an
    /// empty NAME, or an unqualified NAME when `requireKind`.
    std::vector<PlannerParameter> parsePlannerParameters(const std::vector<std::string> &texts,
                                                         const std::vector<std::string> &kinds, bool requireKind);

    /// PlanError "param" for a parameter qualified with a kind that is not in `runKinds`, the planners that run, as
    /// `chosenBy` (the caller's words for where they were chosen, e.g. its option's name) chose them.
    void requireRunningKinds(const std::vector<PlannerParameter> &parameters, const std::vector<std::string> &runKinds,
                             const std::string &chosenBy);

    /// The parameters for a planner of `kind`: the ones for every kind and those of `kind`, in order.
    std::vector<PlannerParameter> parametersFor(const std::vector<PlannerParameter> &parameters,
                                                const std::string &kind);

    /// Sets parametersFor(kind) in `planner`, in order; call it before the planner's setup(). Returns them with
    /// `kind` and the values the planner reports afterwards ("pruning=false" reads back as "0"). PlanError "param",
    /// naming the planner by getName() and the parameter, for a name the planner does not declare (listing the ones
    /// it does), one in `reserved`, a value its type does not parse (bool: 0, 1, true or false; integers and real
    /// numbers: all of the text), one the planner's setter rejects, or one the planner does not report back.
    std::vector<PlannerParameter> applyPlannerParameters(ompl::base::Planner &planner, const std::string &kind,
                                                         const std::vector<PlannerParameter> &parameters,
                                                         const std::vector<ReservedParameter> &reserved = {});

    /// "dirt.blossom_number=7, sst.selection_radius=0.5"; "none" for no parameters.
    std::string describePlannerParameters(const std::vector<PlannerParameter> &parameters);
}  // namespace ompl_dirt
