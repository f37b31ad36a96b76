#include "common/ProblemArguments.h"

#include "common/CommandLineSupport.h"


namespace po = boost::program_options;

namespace ompl_dirt::cli
{
    namespace
    {
        constexpr unsigned long long kMaxSteps = 100000;
    }  // namespace

    std::vector<std::string> catalogSamplerNames()
    {
        std::vector<std::string> names;
        for (const SamplerDescription &sampler : samplerCatalog())
            names.push_back(sampler.name);
        return names;
    }

    void addProblemFlags(po::options_description &options)
    {
        const ProblemOptions defaults;
        options.add_options()
            ("integrator", po::value<std::string>()->value_name("rk4|euler"),
             "pose integration over one propagation step (default rk4)")
            ("min-steps", po::value<std::string>()->value_name("N"),
             ("shortest maneuver, in propagation steps of " + formatNumber(defaults.propagationStep) +
              " s (default " + std::to_string(defaults.minControlSteps) + ")").c_str())
            ("max-steps", po::value<std::string>()->value_name("N"),
             ("longest maneuver, in propagation steps (default " + std::to_string(defaults.maxControlSteps) + ")")
                 .c_str());
    }

    Integrator parseIntegrator(const std::string &flag, const std::string &text)
    {
        if (text == "rk4")
            return Integrator::RungeKutta4;
        if (text == "euler")
            return Integrator::Euler;
        throw UsageError("--" + flag + ": unknown integrator '" + text + "' (expected rk4 or euler)");
    }

    unsigned int parseControlSteps(const std::string &flag, const std::string &text)
    {
        return static_cast<unsigned int>(parseInteger(flag, text, 1, kMaxSteps));
    }

    void readProblemFlags(const po::variables_map &flags, ProblemOptions &problem)
    {
        if (const auto integrator = flagText(flags, "integrator"))
            problem.vehicle.integrator = parseIntegrator("integrator", *integrator);
        if (const auto steps = flagText(flags, "min-steps"))
            problem.minControlSteps = parseControlSteps("min-steps", *steps);
        if (const auto steps = flagText(flags, "max-steps"))
            problem.maxControlSteps = parseControlSteps("max-steps", *steps);
        if (problem.minControlSteps > problem.maxControlSteps)
            throw UsageError("--min-steps (" + std::to_string(problem.minControlSteps) + ") exceeds --max-steps (" +
                             std::to_string(problem.maxControlSteps) + ")");
    }
}  // namespace ompl_dirt::cli
