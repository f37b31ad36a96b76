#pragma once

// The flags that set up a treaded-vehicle problem, the same in every tool that plans (ompl_dirt_plan,
// ompl_dirt_benchmark): --world, --models, and the problem options --integrator, --min-steps, --max-steps.

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <boost/program_options.hpp>

#include <string>

namespace ompl_dirt::cli
{
    /// The world a --world argument names: a world file when one exists at `spec`, else the embedded world of that
    /// name (case-insensitive). Throws WorldFileError for a file that does not parse, UsageError when `spec` is
    /// neither.
    World loadWorldByPathOrName(const std::string &spec, const Footprint &footprint);

    /// The learned samplers' models from the --models directory, the shipped ones when `directory` is empty.
    /// A missing or bad model file is a UsageError naming --models.
    LearnedModels loadModelsFlag(const std::string &directory);

    /// Appends --integrator, --min-steps and --max-steps, with their help, to `options`.
    void addProblemFlags(boost::program_options::options_description &options);

    /// Sets what those flags give in `problem` and keeps the rest; UsageError for a bad value or min > max steps.
    void readProblemFlags(const boost::program_options::variables_map &flags, ProblemOptions &problem);
}  // namespace ompl_dirt::cli
