#pragma once

// The flags that set up a treaded-vehicle problem, the same in every tool that plans (ompl_dirt_plan,
// ompl_dirt_benchmark): the problem options --integrator, --min-steps, --max-steps; --world, --models and --sampler
// are read by the library's plan session (ompl_dirt/session/PlanSession.h).

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace ompl_dirt::cli
{
    /// The names of samplerCatalog(), in its order: what a --sampler list takes.
    std::vector<std::string> catalogSamplerNames();

    /// "rk4" or "euler" as an Integrator; UsageError "--<flag>: unknown integrator ..." for any other text.
    Integrator parseIntegrator(const std::string &flag, const std::string &text);

    /// A maneuver length in propagation steps, as --min-steps and --max-steps take it; UsageError naming `flag`.
    unsigned int parseControlSteps(const std::string &flag, const std::string &text);

    /// Appends --integrator, --min-steps and --max-steps, with their help, to `options`.
    void addProblemFlags(boost::program_options::options_description &options);

    /// Sets what those flags give in `problem` and keeps the rest; UsageError for a bad value or min > max steps.
    void readProblemFlags(const boost::program_options::variables_map &flags, ProblemOptions &problem);
}  // namespace ompl_dirt::cli
