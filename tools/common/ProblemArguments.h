#pragma once

// The flags that set up a treaded-vehicle problem, the same in every tool that plans (ompl_dirt_plan,
// ompl_dirt_benchmark, ompl_dirt_collect, ompl_dirt_longrun): the vehicle file --vehicle and the problem options --integrator, --min-steps, --max-steps, and
// the start and goal (--start, --goal, --goal-radius, --heading-tolerance); --world, --models and --sampler are read
// by the library's plan session (ompl_dirt/session/PlanSession.h).

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <boost/program_options.hpp>

#include <optional>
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

    /// What the problem flags give, read without opening a file: the vehicle file's name and the flags that
    /// override what it says.
    struct ProblemFlags
    {
        std::string vehicleFile;  ///< --vehicle; empty: keep the base vehicle
        std::optional<Integrator> integrator;
        std::optional<unsigned int> minControlSteps, maxControlSteps;

        /// `base` with the vehicle file (read now) and then the flags; UsageError "--vehicle: ..." for a file that
        /// does not load, and for min > max steps.
        ProblemOptions resolve(const ProblemOptions &base = {}) const;
    };

    /// The problem flags; UsageError for a bad value (min steps above max steps is found by ProblemFlags::resolve()).
    ProblemFlags readProblemFlags(const boost::program_options::variables_map &flags);

    /// Appends --start X,Y,THETA, --goal X,Y[,THETA], --goal-radius R and --heading-tolerance RAD, with their help.
    void addPoseFlags(boost::program_options::options_description &options);

    /// What those flags give (empty fields for the flags not given); UsageError for a bad value, or a heading
    /// tolerance out of (0, pi]. Whether a tolerance has a heading to go with is withStartAndGoal()'s to check.
    StartAndGoal readPoseFlags(const boost::program_options::variables_map &flags);
}  // namespace ompl_dirt::cli
