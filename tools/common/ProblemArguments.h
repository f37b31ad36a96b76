#pragma once

// The flags that set up a treaded-vehicle problem, the same in every tool that plans (ompl_dirt_plan,
// ompl_dirt_benchmark): --world, --models, and the problem options --integrator, --min-steps, --max-steps.

#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/world/World.h"

#include <boost/program_options.hpp>

#include <string>
#include <vector>

namespace ompl_dirt::cli
{
    /// The world a --world argument names: a world file when one exists at `spec`, else the embedded world of that
    /// name (case-insensitive). Throws WorldFileError for a file that does not parse, UsageError when `spec` is
    /// neither.
    World loadWorldByPathOrName(const std::string &spec, const Footprint &footprint);

    /// The learned samplers' models from the --models directory, the shipped ones when `directory` is empty; each
    /// is read when a learned sampler first needs it (samplerAllocator(), selectSampler()).
    LearnedModels modelsFlag(const std::string &directory);

    /// The names of samplerCatalog(), in its order: what a --sampler list takes.
    std::vector<std::string> catalogSamplerNames();

    /// UsageError "--sampler: unknown sampler ..." unless `name` is in samplerCatalog().
    void requireCatalogSampler(const std::string &name);

    /// The allocator of the sampler `name` of `registry`, made now; a model file that does not load is a UsageError
    /// naming --models.
    ManeuverSamplerAllocator samplerAllocator(const ManeuverSamplerRegistry &registry, const std::string &name);

    /// Selects --sampler `name` in `dirt` (its "maneuver_sampler"), with samplerAllocator()'s errors.
    void selectSampler(DIRT &dirt, const std::string &name);

    /// "rk4" or "euler" as an Integrator; UsageError "--<flag>: unknown integrator ..." for any other text.
    Integrator parseIntegrator(const std::string &flag, const std::string &text);

    /// A maneuver length in propagation steps, as --min-steps and --max-steps take it; UsageError naming `flag`.
    unsigned int parseControlSteps(const std::string &flag, const std::string &text);

    /// Appends --integrator, --min-steps and --max-steps, with their help, to `options`.
    void addProblemFlags(boost::program_options::options_description &options);

    /// Sets what those flags give in `problem` and keeps the rest; UsageError for a bad value or min > max steps.
    void readProblemFlags(const boost::program_options::variables_map &flags, ProblemOptions &problem);
}  // namespace ompl_dirt::cli
