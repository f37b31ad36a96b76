#include "common/ProblemArguments.h"

#include "common/CommandLineSupport.h"
#include "ompl_dirt/problem/VehicleFile.h"

#include <cmath>

namespace po = boost::program_options;

namespace ompl_dirt::cli
{
    namespace
    {
        constexpr unsigned long long kMaxSteps = 100000;
        constexpr double kMaxCoordinate = 1e9;  ///< m: far beyond any world (kMaxWorldSide), short of overflow

        /// The comma-separated numbers of `value`, `min` to `max` of them, each finite and at most kMaxCoordinate in
        /// magnitude; else badValue() with `expected`.
        std::vector<double> numberList(const std::string &flag, const std::string &value, std::size_t min,
                                       std::size_t max, const std::string &expected)
        {
            std::vector<double> numbers;
            std::size_t begin = 0;
            while (true)
            {
                const std::size_t comma = value.find(',', begin);
                const std::string part = value.substr(begin, comma == std::string::npos ? comma : comma - begin);
                const double number = parseNumberInRange(flag, part, -kMaxCoordinate, kMaxCoordinate);
                numbers.push_back(number);
                if (comma == std::string::npos)
                    break;
                begin = comma + 1;
            }
            if (numbers.size() < min || numbers.size() > max)
                badValue(flag, value, expected);
            return numbers;
        }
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
            ("vehicle", po::value<std::string>()->value_name("FILE.yaml"),
             "vehicle file: footprint, track width, tread limits, integrator, maneuver durations "
             "(docs/treaded-vehicle.md; default vehicles/paper.yaml, the paper's vehicle); the flags below override "
             "it")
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

    ProblemFlags readProblemFlags(const po::variables_map &flags)
    {
        ProblemFlags read;
        if (const auto vehicle = flagText(flags, "vehicle"))
            read.vehicleFile = requireNonEmpty("vehicle", *vehicle, "file name");
        if (const auto integrator = flagText(flags, "integrator"))
            read.integrator = parseIntegrator("integrator", *integrator);
        if (const auto steps = flagText(flags, "min-steps"))
            read.minControlSteps = parseControlSteps("min-steps", *steps);
        if (const auto steps = flagText(flags, "max-steps"))
            read.maxControlSteps = parseControlSteps("max-steps", *steps);
        // Whether min exceeds max is resolve()'s to say: one of the two may come from the vehicle file.
        return read;
    }

    ProblemOptions ProblemFlags::resolve(const ProblemOptions &base) const
    {
        ProblemOptions problem = base;
        if (!vehicleFile.empty())
        {
            try
            {
                problem = loadVehicleFile(vehicleFile, problem);
            }
            catch (const VehicleFileError &e)
            {
                throw UsageError(std::string("--vehicle: ") + e.what());
            }
        }
        problem.vehicle.integrator = integrator.value_or(problem.vehicle.integrator);
        problem.minControlSteps = minControlSteps.value_or(problem.minControlSteps);
        problem.maxControlSteps = maxControlSteps.value_or(problem.maxControlSteps);
        if (problem.minControlSteps > problem.maxControlSteps)
            throw UsageError("--min-steps (" + std::to_string(problem.minControlSteps) + ") exceeds --max-steps (" +
                             std::to_string(problem.maxControlSteps) + ")");
        return problem;
    }

    void addPoseFlags(po::options_description &options)
    {
        options.add_options()
            ("start", po::value<std::string>()->value_name("X,Y,THETA"),
             "start pose (m, m, rad) in place of the world's; a map has none of its own")
            ("goal", po::value<std::string>()->value_name("X,Y[,THETA]"),
             "goal position (m), and heading (rad) when given, in place of the world's; a map has none of its own")
            ("goal-radius", po::value<std::string>()->value_name("R"),
             "goal position tolerance: the radius of the goal disc (m; a world's own, else 0.5)")
            ("heading-tolerance", po::value<std::string>()->value_name("RAD"),
             "goal heading tolerance (rad, in (0, pi]; default 0.25) for a goal with a heading");
    }

    StartAndGoal readPoseFlags(const po::variables_map &flags)
    {
        StartAndGoal poses;
        if (const auto start = flagText(flags, "start"))
        {
            const std::vector<double> v = numberList("start", *start, 3, 3, "X,Y,THETA (three numbers)");
            poses.startX = v[0];
            poses.startY = v[1];
            poses.startTheta = v[2];
        }
        if (const auto goal = flagText(flags, "goal"))
        {
            const std::vector<double> v = numberList("goal", *goal, 2, 3, "X,Y or X,Y,THETA (two or three numbers)");
            poses.goalX = v[0];
            poses.goalY = v[1];
            if (v.size() == 3)
                poses.goalTheta = v[2];
        }
        if (const auto radius = flagText(flags, "goal-radius"))
            poses.goalRadius = parsePositiveNumber("goal-radius", *radius, kMaxCoordinate);
        if (const auto tolerance = flagText(flags, "heading-tolerance"))
            poses.goalHeadingTolerance = parsePositiveNumber("heading-tolerance", *tolerance, M_PI, "an angle");
        return poses;
    }
}  // namespace ompl_dirt::cli
