#pragma once

// --param NAME=VALUE: a planner's knobs from the command line, set through the ParamSet the planner declares
// (ompl::base::Planner::params()), the same in every tool that plans. OMPL's own parsing takes almost anything
// (a bool parameter takes "maybe" as true, an unsigned one wraps "-5" around), so each value is checked against
// the parameter's type here first, and the planner must report back the value it was given.

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ompl_dirt::cli
{
    /// One --param value: [KIND.]NAME=VALUE.
    struct PlannerParameter
    {
        std::string kind;  ///< the kind of planner it is for ("dirt", "sst", ...); empty for all (a bare NAME)
        std::string name;
        std::string value;

        /// "[KIND.]NAME=VALUE".
        std::string text() const;
    };

    /// A parameter that a tool sets from a flag of its own, e.g. DIRT's maneuver_sampler from --sampler: --param
    /// may not set it too.
    struct ReservedParameter
    {
        std::string kind;
        std::string name;
        std::string flag;  ///< "--sampler"
    };

    /// The --param values. A NAME whose text up to the first '.' is one of `kinds` is qualified with that kind; any
    /// other NAME is bare, which `requireKind` forbids (a tool that runs several planners). UsageError for a value
    /// without '=', an empty NAME, or a bare NAME when `requireKind`.
    std::vector<PlannerParameter> parsePlannerParameters(const std::vector<std::string> &texts,
                                                         const std::vector<std::string> &kinds, bool requireKind);

    /// UsageError for a parameter qualified with a kind that is not in `runKinds`, the planners the tool runs, as
    /// `flag` (e.g. "--planner") chose them.
    void requireRunningKinds(const std::vector<PlannerParameter> &parameters, const std::vector<std::string> &runKinds,
                             const std::string &flag);

    /// The parameters for a planner of `kind`: the bare ones and those qualified with `kind`, in order.
    std::vector<PlannerParameter> parametersFor(const std::vector<PlannerParameter> &parameters,
                                                const std::string &kind);

    /// Sets parametersFor(kind) in `planner`, in order; call it before the planner's setup(). Returns them with
    /// `kind` and the values the planner reports afterwards ("pruning=false" reads back as "0"). UsageError,
    /// naming the planner by getName() and the parameter, for a name the planner does not declare (listing the
    /// ones it does), one in `reserved`, a value its type does not parse (bool: 0, 1, true or false; integers and
    /// real numbers: all of the text), one the planner's setter rejects, or one the planner does not report back.
    std::vector<PlannerParameter> applyPlannerParameters(ompl::base::Planner &planner, const std::string &kind,
                                                         const std::vector<PlannerParameter> &parameters,
                                                         const std::vector<ReservedParameter> &reserved = {});

    /// "dirt.blossom_number=7, sst.selection_radius=0.5"; "none" for no parameters.
    std::string describePlannerParameters(const std::vector<PlannerParameter> &parameters);
}  // namespace ompl_dirt::cli
