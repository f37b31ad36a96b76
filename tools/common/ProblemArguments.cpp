#include "common/ProblemArguments.h"

#include "common/CommandLineSupport.h"

#include <algorithm>
#include <cctype>
#include <exception>
#include <filesystem>

namespace po = boost::program_options;

namespace ompl_dirt::cli
{
    namespace
    {
        constexpr unsigned long long kMaxSteps = 100000;

        bool equalsIgnoringCase(const std::string &a, const std::string &b)
        {
            return a.size() == b.size() &&
                   std::equal(a.begin(), a.end(), b.begin(),
                              [](unsigned char x, unsigned char y) { return std::tolower(x) == std::tolower(y); });
        }
    }  // namespace

    World loadWorldByPathOrName(const std::string &spec, const Footprint &footprint)
    {
        std::error_code error;
        const std::filesystem::file_status status = std::filesystem::status(spec, error);
        if (std::filesystem::exists(status))
        {
            if (std::filesystem::is_directory(status))
                throw UsageError("--world: '" + spec + "' is a directory, not a world file");
            return loadWorld(spec, footprint);
        }
        for (const std::string &name : defaultWorldNames())
            if (equalsIgnoringCase(name, spec))
                return defaultWorld(name);
        throw UsageError("--world: no world file '" + spec +
                         "' (nor an embedded world of that name: " + join(defaultWorldNames()) + ")");
    }

    LearnedModels modelsFlag(const std::string &directory)
    {
        return LearnedModels::fromDirectory(directory.empty() ? shippedModelDirectory() : directory);
    }

    std::vector<std::string> catalogSamplerNames()
    {
        std::vector<std::string> names;
        for (const SamplerDescription &sampler : samplerCatalog())
            names.push_back(sampler.name);
        return names;
    }

    void requireCatalogSampler(const std::string &name)
    {
        for (const SamplerDescription &sampler : samplerCatalog())
            if (sampler.name == name)
                return;
        throw UsageError("--sampler: unknown sampler '" + name + "' (expected one of: " + samplerCatalogNames() + ")");
    }

    ManeuverSamplerAllocator samplerAllocator(const ManeuverSamplerRegistry &registry, const std::string &name)
    {
        try
        {
            return registry.allocator(name);
        }
        catch (const ModelFileError &e)
        {
            throw UsageError(std::string("--models: ") + e.what());
        }
    }

    void selectSampler(DIRT &dirt, const std::string &name)
    {
        samplerAllocator(dirt.maneuverSamplerRegistry(), name);  // made once, here, for its errors
        dirt.setManeuverSamplerName(name);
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
