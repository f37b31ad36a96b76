#include "ompl_dirt/problem/VehicleFile.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <set>
#include <sstream>

namespace ompl_dirt
{
    namespace
    {
        /// The longest maneuver a vehicle file may ask for, in propagation steps (ProblemOptions' own limit is the
        /// tools' 100000).
        constexpr double kMaxControlSteps = 100000;

        class VehicleYaml
        {
        public:
            VehicleYaml(const YAML::Node &root, std::string source) : root_(root), source_(std::move(source))
            {
                if (!root_.IsMap())
                    fail("", "the file is not a map of keys to values");
            }

            [[noreturn]] void fail(const std::string &key, const std::string &problem) const
            {
                throw VehicleFileError(source_ + ": " + (key.empty() ? "" : key + ": ") + problem);
            }

            /// The node at `path` ("footprint.length"); an undefined node when it is absent.
            YAML::Node find(const std::string &path) const
            {
                YAML::Node node = YAML::Clone(root_);
                std::size_t begin = 0;
                while (true)
                {
                    const std::size_t dot = path.find('.', begin);
                    const std::string part = path.substr(begin, dot == std::string::npos ? dot : dot - begin);
                    if (!node.IsMap() || !node[part])
                        return YAML::Node(YAML::NodeType::Undefined);
                    node = node[part];
                    if (dot == std::string::npos)
                        return node;
                    begin = dot + 1;
                }
            }

            /// The finite number at `key`, from `min` to `max` (`minIncluded`: min itself allowed).
            double number(const std::string &key, double min, double max, bool minIncluded, bool required,
                          double fallback = 0.0) const
            {
                const YAML::Node node = find(key);
                if (!node.IsDefined())
                {
                    if (required)
                        fail(key, "missing");
                    return fallback;
                }
                double value = 0.0;
                if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value))
                    fail(key, "'" + text(node) + "' is not a finite number");
                if (value < min || (!minIncluded && value == min) || value > max)
                {
                    std::ostringstream range;
                    range << (minIncluded ? "from " : "above ") << min << " to " << max;
                    fail(key, "'" + text(node) + "' is not " + range.str());
                }
                return value;
            }

            std::string word(const std::string &key, const std::string &fallback) const
            {
                const YAML::Node node = find(key);
                if (!node.IsDefined())
                    return fallback;
                if (!node.IsScalar())
                    fail(key, "not a word");
                return node.Scalar();
            }

            /// Refuses every key outside `known` (paths with '.' for nested maps).
            void requireKnownKeys(const std::set<std::string> &known) const
            {
                checkKeys(root_, "", known);
            }

        private:
            static std::string text(const YAML::Node &node)
            {
                return node.IsScalar() ? node.Scalar() : std::string("(not a number)");
            }

            void checkKeys(const YAML::Node &map, const std::string &prefix, const std::set<std::string> &known) const
            {
                for (const auto &entry : map)
                {
                    const std::string key = prefix + entry.first.as<std::string>();
                    if (known.count(key) != 0)
                        continue;
                    if (entry.second.IsMap() && std::any_of(known.begin(), known.end(), [&key](const std::string &k) {
                            return k.compare(0, key.size() + 1, key + ".") == 0;
                        }))
                        checkKeys(entry.second, key + ".", known);
                    else
                        fail(key, std::string("unknown key (known: footprint.length, footprint.width, track_width, "
                                              "icr_longitudinal, max_tread_speed, max_tread_acceleration, integrator, "
                                              "integration_step, propagation_step, maneuver_duration.min, "
                                              "maneuver_duration.max)"));
                }
            }

            YAML::Node root_;
            std::string source_;
        };

        /// `seconds` as a whole number of steps of `step` s; a VehicleFileError naming `key` otherwise.
        unsigned int wholeSteps(const VehicleYaml &file, const std::string &key, double seconds, double step)
        {
            const double steps = std::round(seconds / step);
            if (std::abs(steps * step - seconds) > 1e-9 * std::max(1.0, seconds) || steps < 1 ||
                steps > kMaxControlSteps)
            {
                std::ostringstream problem;
                problem << seconds << " s is not a whole number of propagation steps of " << step << " s (1 to "
                        << kMaxControlSteps << " of them)";
                file.fail(key, problem.str());
            }
            return static_cast<unsigned int>(steps);
        }

        /// parseVehicleFile() of the YAML document `root`.
        ProblemOptions readVehicle(const YAML::Node &root, const std::string &source, const ProblemOptions &base)
        {
            const VehicleYaml file(root, source);
            file.requireKnownKeys({"footprint.length", "footprint.width", "track_width", "icr_longitudinal",
                                   "max_tread_speed", "max_tread_acceleration", "integrator", "integration_step",
                                   "propagation_step", "maneuver_duration.min", "maneuver_duration.max"});
            constexpr double kMaxSize = 100.0;  // m: a vehicle, not a building
            ProblemOptions options = base;
            TreadedVehicleParameters &v = options.vehicle;
            v.bodyLength = file.number("footprint.length", 0.0, kMaxSize, false, true);
            v.bodyWidth = file.number("footprint.width", 0.0, kMaxSize, false, true);
            const double track = file.number("track_width", 0.0, kMaxSize, false, true);
            v.icrLeft = track / 2.0;
            v.icrRight = -track / 2.0;
            v.icrLongitudinal = file.number("icr_longitudinal", -kMaxSize, kMaxSize, true, false, 0.0);
            v.maxTreadSpeed = file.number("max_tread_speed", 0.0, 1000.0, false, true);
            v.maxTreadAcceleration = file.number("max_tread_acceleration", 0.0, 1000.0, false, true);
            const std::string integrator = file.word("integrator", "rk4");
            if (integrator == "rk4")
                v.integrator = Integrator::RungeKutta4;
            else if (integrator == "euler")
                v.integrator = Integrator::Euler;
            else
                file.fail("integrator", "'" + integrator + "' is not rk4 or euler");
            options.propagationStep = file.number("propagation_step", 0.0, 10.0, false, true);
            v.integrationStep = file.number("integration_step", 0.0, options.propagationStep, true, false, 0.0);
            const double shortest = file.number("maneuver_duration.min", 0.0, 1e6, false, true);
            const double longest = file.number("maneuver_duration.max", 0.0, 1e6, false, true);
            options.minControlSteps = wholeSteps(file, "maneuver_duration.min", shortest, options.propagationStep);
            options.maxControlSteps = wholeSteps(file, "maneuver_duration.max", longest, options.propagationStep);
            if (options.maxControlSteps < options.minControlSteps)
                file.fail("maneuver_duration.max", "shorter than maneuver_duration.min");
            try
            {
                options.validate();
            }
            catch (const std::exception &e)
            {
                file.fail("", e.what());
            }
            return options;
        }
    }  // namespace

    ProblemOptions parseVehicleFile(const std::string &text, const std::string &source, const ProblemOptions &base)
    {
        try
        {
            return readVehicle(YAML::Load(text), source, base);
        }
        catch (const YAML::Exception &e)
        {
            // Text that is not YAML, and YAML that reads as something else (a key that is not a word, ...).
            throw VehicleFileError(source + ": not a vehicle file's YAML (" + e.what() + ")");
        }
    }

    ProblemOptions loadVehicleFile(const std::string &path, const ProblemOptions &base)
    {
        constexpr std::uintmax_t kMaxBytes = 1 << 20;  // a vehicle file is a few hundred bytes
        std::error_code error;
        if (!std::filesystem::is_regular_file(path, error))
            throw VehicleFileError(path + ": no such vehicle file");
        if (std::filesystem::file_size(path, error) > kMaxBytes)
            throw VehicleFileError(path + ": larger than 1 MiB, not a vehicle file");
        std::ifstream in(path, std::ios::binary);
        if (!in)
            throw VehicleFileError(path + ": cannot open vehicle file");
        std::ostringstream text;
        text << in.rdbuf();
        return parseVehicleFile(text.str(), path, base);
    }

    std::string vehicleFileText(const ProblemOptions &options)
    {
        const TreadedVehicleParameters &v = options.vehicle;
        std::ostringstream out;
        out << std::setprecision(17);
        out << "footprint:\n  length: " << v.bodyLength << "\n  width: " << v.bodyWidth << "\n"
            << "track_width: " << v.icrLeft - v.icrRight << "\n"
            << "icr_longitudinal: " << v.icrLongitudinal << "\n"
            << "max_tread_speed: " << v.maxTreadSpeed << "\n"
            << "max_tread_acceleration: " << v.maxTreadAcceleration << "\n"
            << "integrator: " << (v.integrator == Integrator::Euler ? "euler" : "rk4") << "\n"
            << "integration_step: " << v.integrationStep << "\n"
            << "propagation_step: " << options.propagationStep << "\n"
            << "maneuver_duration:\n  min: " << options.minControlSteps * options.propagationStep
            << "\n  max: " << options.maxControlSteps * options.propagationStep << "\n";
        return out.str();
    }

    std::string shippedVehicleDirectory()
    {
        std::error_code error;
        if (*OMPL_DIRT_SOURCE_VEHICLE_DIR != '\0' && std::filesystem::is_directory(OMPL_DIRT_SOURCE_VEHICLE_DIR, error))
            return OMPL_DIRT_SOURCE_VEHICLE_DIR;
        return OMPL_DIRT_INSTALLED_VEHICLE_DIR;
    }
}  // namespace ompl_dirt
