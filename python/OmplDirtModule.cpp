// The Python module ompl_dirt (docs/python.md): worlds, one plan as ompl_dirt_plan runs it, data and model files
// as numpy arrays, and maneuver samplers written in Python. A front end like the tools: it converts arguments and
// results and calls the library (its plan session, runPlan(), so a plan is the same from Python and from
// ompl_dirt_plan); no planning logic lives here.

#include "PythonManeuverSampler.h"

#include "ompl_dirt/io/Trajectory.h"
#include "ompl_dirt/learning/Dataset.h"
#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/VehicleFile.h"
#include "ompl_dirt/session/PlanError.h"
#include "ompl_dirt/session/PlanSession.h"
#include "ompl_dirt/session/PlannerParameters.h"
#include "ompl_dirt/session/PlannerTable.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"
#include "ompl_dirt/world/World.h"

#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <exception>
#include <filesystem>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    // ---- Conversions -------------------------------------------------------------------------------------------

    /// A numpy array that owns `values` (moved, not copied) with `shape`.
    template <class T>
    py::array_t<T> ownedArray(std::vector<T> &&values, std::vector<py::ssize_t> shape)
    {
        auto *owned = new std::vector<T>(std::move(values));
        py::capsule free(owned, [](void *p) { delete static_cast<std::vector<T> *>(p); });
        return py::array_t<T>(shape, owned->data(), free);
    }

    /// FileNotFoundError (an OSError) for a path that does not exist.
    void requireFile(const std::string &path, const std::string &what)
    {
        std::error_code error;
        if (!fs::exists(path, error))
        {
            PyErr_SetString(PyExc_FileNotFoundError, (path + ": no such " + what).c_str());
            throw py::error_already_set();
        }
    }

    py::dict localMapsDict(const LocalMapParameters &maps)
    {
        py::dict d;
        d["size"] = maps.size;
        d["resolution"] = maps.resolution;
        d["frame"] = maps.robotFrame ? "robot" : "world";
        d["forward_offset"] = maps.forwardOffset;
        d["heuristic_cap"] = maps.heuristicCap;
        return d;
    }

    /// DIRT's statistics from its planner data, through dirtStatisticsSchema(): keyed by the properties' columns,
    /// the names of the benchmark database, integers as int and reals as float.
    py::dict statisticsDict(const ob::PlannerData &data)
    {
        py::dict d;
        for (const DirtStatisticsField &field : dirtStatisticsSchema())
        {
            const auto found = data.properties.find(field.property.logName());
            if (found == data.properties.end())
                continue;
            const std::string key = field.property.column();
            if (field.property.type() == PropertyType::Integer)
                d[key.c_str()] = std::stoull(found->second);
            else
                d[key.c_str()] = std::stod(found->second);
        }
        return d;
    }

    /// The reals of `states` (each of the space's dimension) as an N x dimension array.
    py::array_t<double> stateMatrix(const ob::StateSpacePtr &space, const std::vector<const ob::State *> &states)
    {
        const std::size_t dimension = space->getDimension();
        std::vector<double> values;
        values.reserve(states.size() * dimension);
        std::vector<double> reals;
        for (const ob::State *state : states)
        {
            space->copyToReals(reals, state);
            values.insert(values.end(), reals.begin(), reals.end());
        }
        return ownedArray(std::move(values), {static_cast<py::ssize_t>(states.size()),
                                              static_cast<py::ssize_t>(dimension)});
    }

    // ---- Results -----------------------------------------------------------------------------------------------

    /// The planner's tree: node states and, per node, the index of its parent (-1 for a root).
    struct Tree
    {
        py::array_t<double> states;
        py::array_t<long long> parents;
    };

    struct PythonPlanResult
    {
        bool solved = false;  ///< a path came back (exact or approximate), as OMPL's PlannerStatus converts to bool
        bool exact = false;
        std::string status;
        std::string planner;
        double cost = std::numeric_limits<double>::infinity();  ///< the path's duration (s)
        py::array_t<double> path, controls, durations;
        py::array_t<double> trajectory;  ///< N x 6: time, x, y, theta, v_left, v_right every `period` s
        py::dict stats;
        Tree tree;
    };

    Tree treeOf(const oc::PlannerData &data, const ob::StateSpacePtr &space)
    {
        const unsigned int n = data.numVertices();
        std::vector<const ob::State *> states(n);
        std::vector<long long> parents(n, -1);
        std::vector<unsigned int> incoming;
        for (unsigned int v = 0; v < n; ++v)
        {
            states[v] = data.getVertex(v).getState();
            if (data.getIncomingEdges(v, incoming) > 0)
                parents[v] = incoming.front();
        }
        return {stateMatrix(space, states), ownedArray(std::move(parents), {static_cast<py::ssize_t>(n)})};
    }

    PythonPlanResult resultOf(const PlanResult &run)
    {
        PythonPlanResult result;
        result.status = statusName(run.status);
        result.planner = run.planner->getName();
        result.exact = run.status == ob::PlannerStatus::EXACT_SOLUTION;
        result.solved = result.exact || run.status == ob::PlannerStatus::APPROXIMATE_SOLUTION;
        const ob::StateSpacePtr &space = run.problem->spaceInformation()->getStateSpace();
        const std::size_t controlDimension = run.problem->spaceInformation()->getControlSpace()->getDimension();
        std::vector<const ob::State *> pathStates;
        std::vector<double> controls, durations;
        if (run.path != nullptr)
        {
            oc::PathControl &path = *run.path;
            result.cost = path.length();
            pathStates.assign(path.getStates().begin(), path.getStates().end());
            std::vector<double> reals;
            for (const oc::Control *control : path.getControls())
                for (unsigned int i = 0; i < controlDimension; ++i)
                    controls.push_back(*run.problem->spaceInformation()->getControlSpace()->getValueAddressAtIndex(
                        const_cast<oc::Control *>(control), i));
            durations = path.getControlDurations();
        }
        result.path = stateMatrix(space, pathStates);
        const auto m = static_cast<py::ssize_t>(durations.size());
        result.controls = ownedArray(std::move(controls), {m, static_cast<py::ssize_t>(controlDimension)});
        result.durations = ownedArray(std::move(durations), {m});
        if (dynamic_cast<const DIRT *>(run.planner.get()) != nullptr)
            result.stats = statisticsDict(*run.tree);
        result.tree = treeOf(*run.tree, space);
        return result;
    }

    // ---- plan() ------------------------------------------------------------------------------------------------

    /// What ompl_dirt_plan's --time accepts at most; beyond it OMPL's seconds-to-chrono conversion overflows.
    constexpr double kMaxSeconds = 1e7;

    std::mutex &planningMutex()
    {
        static std::mutex mutex;
        return mutex;
    }

    /// Set while this thread plans (a Python sampler calling plan() would wait for itself).
    thread_local bool insidePlan = false;
    struct PlanningFlag
    {
        PlanningFlag()
        {
            insidePlan = true;
        }
        ~PlanningFlag()
        {
            insidePlan = false;
        }
        PlanningFlag(const PlanningFlag &) = delete;
        PlanningFlag &operator=(const PlanningFlag &) = delete;
    };

    /// A parameter value as the planners' text: Python's True/False as "1"/"0", numbers and strings as str().
    std::string parameterText(const py::handle &value)
    {
        if (py::isinstance<py::bool_>(value))
            return value.cast<bool>() ? "1" : "0";
        return py::str(value).cast<std::string>();
    }

    /// The numbers of `value`, a sequence of `min` to `max` of them; ValueError naming `what` otherwise.
    std::vector<double> numbersOf(const py::object &value, std::size_t min, std::size_t max, const std::string &what,
                                  const std::string &function = "plan()")
    {
        std::vector<double> numbers;
        try
        {
            numbers = value.cast<std::vector<double>>();
        }
        catch (const py::cast_error &)
        {
            throw py::value_error(function + ": " + what + " must be a sequence of numbers");
        }
        if (numbers.size() < min || numbers.size() > max)
            throw py::value_error(function + ": " + what + " must have " + std::to_string(min) +
                                  (min == max ? "" : " or " + std::to_string(max)) + " numbers");
        return numbers;
    }

    /// The start, goal and tolerance arguments of plan() as changes of the world's start and goal.
    StartAndGoal posesOf(const py::object &start, const py::object &goal, const py::object &tolerance)
    {
        StartAndGoal poses;
        if (!start.is_none())
        {
            const std::vector<double> v = numbersOf(start, 3, 3, "start (x, y, theta)");
            poses.startX = v[0];
            poses.startY = v[1];
            poses.startTheta = v[2];
        }
        if (!goal.is_none())
        {
            const std::vector<double> v = numbersOf(goal, 2, 3, "goal (x, y) or (x, y, theta)");
            poses.goalX = v[0];
            poses.goalY = v[1];
            if (v.size() == 3)
                poses.goalTheta = v[2];
        }
        if (!tolerance.is_none())
        {
            const std::vector<double> v = py::isinstance<py::float_>(tolerance) || py::isinstance<py::int_>(tolerance)
                                              ? std::vector<double>{tolerance.cast<double>()}
                                              : numbersOf(tolerance, 1, 2, "tolerance (radius, heading)");
            poses.goalRadius = v[0];
            if (v.size() == 2)
                poses.goalHeadingTolerance = v[1];
        }
        return poses;
    }

    /// plan()'s progress callback in the planning thread: callback(seconds, best_cost) with the GIL taken; planning
    /// stops when it returns False or raises, and the exception is raised again once planning has stopped.
    struct PythonProgress
    {
        py::object callback;
        std::exception_ptr error;

        bool operator()(double seconds, double bestCost)
        {
            const py::gil_scoped_acquire gil;
            try
            {
                const py::object answer = callback(seconds, bestCost);
                return answer.is_none() || answer.cast<bool>();
            }
            catch (...)
            {
                error = std::current_exception();
                return false;
            }
        }
    };

    /// The trajectory of `run`'s solution every `period` s as an N x 6 array (time, x, y, theta, v_left, v_right).
    py::array_t<double> trajectoryOf(const PlanResult &run, double period)
    {
        std::vector<double> values;
        if (run.path != nullptr)
            for (const TrajectoryPoint &p : sampleTrajectory(*run.path, period))
                values.insert(values.end(), {p.time, p.state.x, p.state.y, p.state.theta, p.state.vLeft,
                                             p.state.vRight});
        const auto n = static_cast<py::ssize_t>(values.size() / 6);
        return ownedArray(std::move(values), {n, 6});
    }

    PythonPlanResult plan(const World &world, const std::string &planner, const py::object &sampler,
                          std::optional<unsigned long long> iterations, std::optional<double> time, std::uint32_t seed,
                          const py::dict &params, const std::optional<std::string> &integrator,
                          const std::string &models, const py::object &start, const py::object &goal,
                          const py::object &tolerance, const std::optional<std::string> &vehicle,
                          const py::object &progress, double period)
    {
        if (iterations && time)
            throw py::value_error("plan(): give iterations or time, not both");
        if (iterations && *iterations == 0)
            throw py::value_error("plan(): iterations must be at least 1");
        if (time && !(*time > 0 && *time <= kMaxSeconds))
            throw py::value_error("plan(): time must be a number of seconds > 0 and <= 1e7");
        if (seed == 0)
            throw py::value_error("plan(): seed must be at least 1");
        if (!(std::isfinite(period) && period > 0))
            throw py::value_error("plan(): period must be a number of seconds > 0");
        PlanRequest request;
        request.planner = planner;
        request.models = models;
        request.iterations = iterations;
        request.seconds = time.value_or(10.0);
        request.poses = posesOf(start, goal, tolerance);
        if (vehicle)
        {
            requireFile(*vehicle, "vehicle file");
            request.problem = loadVehicleFile(*vehicle, request.problem);
        }
        if (integrator == "rk4")
            request.problem.vehicle.integrator = Integrator::RungeKutta4;
        else if (integrator == "euler")
            request.problem.vehicle.integrator = Integrator::Euler;
        else if (integrator)
            throw py::value_error("plan(): integrator '" + *integrator + "' is not rk4 or euler");
        std::shared_ptr<PythonProgress> progressCallback;
        if (!progress.is_none())
        {
            if (PyCallable_Check(progress.ptr()) == 0)
                throw py::type_error("plan(): progress must be a callable(seconds, best_cost)");
            progressCallback = std::make_shared<PythonProgress>(PythonProgress{progress, nullptr});
            request.progress = [progressCallback](double seconds, double bestCost) {
                return (*progressCallback)(seconds, bestCost);
            };
        }
        std::vector<std::string> assignments;
        for (const auto &item : params)
            assignments.push_back(py::str(item.first).cast<std::string>() + "=" + parameterText(item.second));
        request.parameters = parsePlannerParameters(assignments, plannerKindNames(), false);
        requireRunningKinds(request.parameters, {planner}, "planner=");
        std::shared_ptr<python::PythonCallable> callable;
        if (py::isinstance<py::str>(sampler))
        {
            request.sampler = sampler.cast<std::string>();
            requireCatalogSampler(request.sampler);
        }
        else if (PyCallable_Check(sampler.ptr()) != 0)
        {
            callable = std::make_shared<python::PythonCallable>(sampler);
            request.customSampler = python::pythonSamplerAllocator(callable);
            request.customSamplerLabel = python::PythonManeuverSampler::kName;
        }
        else
            throw py::type_error("plan(): sampler must be a sampler name or a callable");

        if (insidePlan)
            throw std::runtime_error("plan(): called from a sampler of a running plan()");
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        std::unique_ptr<PlanResult> run;
        {
            py::gil_scoped_release released;
            // One plan at a time: OMPL's seed is process-wide and the planner's RNGs draw from it inside runPlan,
            // so two threads planning at once would mix their seeds' streams.
            const std::lock_guard<std::mutex> lock(planningMutex());
            const PlanningFlag flag;
            reseedOmpl(seed);
            run = std::make_unique<PlanResult>(runPlan(world, request));
        }
        if (progressCallback && progressCallback->error)
            std::rethrow_exception(progressCallback->error);
        PythonPlanResult result = resultOf(*run);
        result.trajectory = trajectoryOf(*run, period);
        if (callable)
        {
            result.stats["python_calls"] = callable->calls();
            result.stats["python_seconds"] = callable->seconds();
        }
        {
            // The samplers (and the Python callable they hold) go with the planner; PythonCallable takes the GIL.
            py::gil_scoped_release released;
            run.reset();
        }
        return result;
    }

    // ---- Data and model files ----------------------------------------------------------------------------------

    py::dict readDataset(const std::string &path)
    {
        requireFile(path, "data file");
        Dataset data = readDatasets({path});
        const DatasetHeader &h = data.header;
        const auto k = static_cast<py::ssize_t>(h.sampleCount);
        const auto n = static_cast<py::ssize_t>(h.maps.size);
        py::dict header;
        header["format_version"] = h.formatVersion;
        header["maps"] = localMapsDict(h.maps);
        header["state_features"] = h.stateFeatures;
        header["set_size"] = h.setSize;
        header["min_steps"] = h.minSteps;
        header["max_steps"] = h.maxSteps;
        header["propagation_step"] = h.propagationStep;
        header["max_acceleration"] = h.maxAcceleration;
        header["samples"] = h.sampleCount;
        py::dict d;
        d["header"] = header;
        d["states"] = ownedArray(std::move(data.states), {k, static_cast<py::ssize_t>(h.stateFeatures)});
        d["occupancy"] = ownedArray(std::move(data.occupancy), {k, n, n});
        d["heuristic"] = ownedArray(std::move(data.heuristic), {k, n, n});
        d["maneuvers"] = ownedArray(std::move(data.maneuvers), {k, static_cast<py::ssize_t>(h.setSize), 3});
        return d;
    }

    py::dict readModel(const std::string &path)
    {
        requireFile(path, "model file");
        ManeuverNetworkModel model = loadModelFile(path);
        const ModelConfig &c = model.config;
        py::dict config;
        config["architecture"] = architectureName(c.architecture);
        config["maps"] = localMapsDict(c.maps);
        config["state_features"] = c.stateFeatures;
        config["set_size"] = c.setSize;
        config["min_steps"] = c.minSteps;
        config["max_steps"] = c.maxSteps;
        config["propagation_step"] = c.propagationStep;
        config["max_acceleration"] = c.maxAcceleration;
        config["state_encoder_width"] = c.stateEncoderWidth;
        config["map_encoder_width"] = c.mapEncoderWidth;
        config["head_hidden"] = c.headHidden;
        if (c.architecture == NetworkArchitecture::Conv)
        {
            config["conv_channels"] = py::make_tuple(c.convChannels1, c.convChannels2);
        }
        config["parameters"] = c.parameterCount();
        py::dict tensors;
        const std::vector<TensorSpec> specs = c.tensorSpecs();
        for (std::size_t i = 0; i < specs.size(); ++i)
        {
            std::vector<py::ssize_t> shape(specs[i].shape.begin(), specs[i].shape.end());
            tensors[py::str(specs[i].name)] = ownedArray(std::move(model.tensors[i]), shape);
        }
        py::dict d;
        d["config"] = config;
        d["tensors"] = tensors;
        return d;
    }

    // ---- Worlds ------------------------------------------------------------------------------------------------

    World gridWorldOf(const py::array &cells, double resolution, const py::object &origin, const std::string &name,
                      bool unknownIsFree)
    {
        const char kind = cells.dtype().kind();
        if (kind != 'i' && kind != 'u' && kind != 'b')
            throw py::value_error("grid_world(): cells must be an integer array of 0, 1 and 2, not of dtype " +
                                  py::str(cells.dtype()).cast<std::string>());
        if (cells.ndim() != 2)
            throw py::value_error("grid_world(): cells must be a 2-D array (height x width), not " +
                                  std::to_string(cells.ndim()) + "-D");
        const auto values = py::array_t<long long, py::array::c_style | py::array::forcecast>::ensure(cells);
        std::vector<std::uint8_t> codes;
        codes.reserve(static_cast<std::size_t>(values.size()));
        for (py::ssize_t i = 0; i < values.size(); ++i)
        {
            const long long v = values.data()[i];
            if (v < 0 || v > 2)
                throw py::value_error("grid_world(): cell " + std::to_string(i) + " is " + std::to_string(v) +
                                      ", not 0 (free), 1 (occupied) or 2 (unknown)");
            codes.push_back(static_cast<std::uint8_t>(v));
        }
        const std::vector<double> pose = numbersOf(origin, 2, 3, "origin (x, y) or (x, y, yaw)", "grid_world()");
        return gridWorld(codes, static_cast<int>(cells.shape(1)), static_cast<int>(cells.shape(0)), resolution,
                         {pose[0], pose[1]}, name, unknownIsFree, pose.size() == 3 ? pose[2] : 0.0);
    }

    World loadWorldArgument(const std::string &spec, bool unknownIsFree)
    {
        std::error_code error;
        const bool isFile = fs::exists(spec, error);
        if (!isFile && (spec.find('/') != std::string::npos || fs::path(spec).extension() == ".world"))
            requireFile(spec, "world file");
        return loadWorldByPathOrName(spec, Footprint{}, OccupancyMapOptions{unknownIsFree});
    }
}  // namespace

PYBIND11_MODULE(ompl_dirt, m)
{
    m.doc() = "ompl_dirt: DIRT and learned maneuver samplers for kinodynamic planning (docs/python.md)";

    // Errors of the library's inputs are ValueErrors with the library's message.
    py::register_exception_translator([](std::exception_ptr p) {
        try
        {
            if (p)
                std::rethrow_exception(p);
        }
        catch (const PlanError &e)
        {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
        catch (const WorldFileError &e)
        {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
        catch (const VehicleFileError &e)
        {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
        catch (const DatasetError &e)
        {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
        catch (const ModelFileError &e)
        {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
        catch (const ompl::Exception &e)
        {
            PyErr_SetString(PyExc_ValueError, e.what());
        }
    });

    py::class_<World>(m, "World",
                      "A planar world: bounds, obstacles (boxes, or an occupancy grid's blocked cells), start state and "
                      "goal (plain values; a map has no start or goal until plan() gets them)")
        .def_readonly("name", &World::name)
        .def_property_readonly("bounds",
                               [](const World &w) { return py::make_tuple(w.xMin, w.yMin, w.xMax, w.yMax); },
                               "(x_min, y_min, x_max, y_max) in m")
        .def_property_readonly(
            "boxes",
            [](const World &w) {
                py::list boxes;
                for (const OrientedBox &b : w.obstacles)
                    boxes.append(py::make_tuple(b.centre.x, b.centre.y, b.sizeX, b.sizeY, b.yaw));
                return boxes;
            },
            "list of (centre x, centre y, size x, size y, yaw) in m and rad")
        .def_property_readonly(
            "start",
            [](const World &w) {
                return py::make_tuple(w.startX, w.startY, w.startTheta, w.startVLeft, w.startVRight);
            },
            "(x, y, theta, v_left, v_right)")
        .def_property_readonly(
            "goal", [](const World &w) { return py::make_tuple(w.goalCentre.x, w.goalCentre.y, w.goalRadius); },
            "(centre x, centre y, radius) in m")
        .def_property_readonly("has_start", &World::hasStart, "False for a map, whose start plan() must get")
        .def_property_readonly("has_goal", &World::hasGoal, "False for a map, whose goal plan() must get")
        .def_property_readonly("has_grid", [](const World &w) { return w.grid != nullptr; },
                               "its obstacles include an occupancy grid")
        .def("__repr__", [](const World &w) {
            return "<ompl_dirt.World '" + w.name + "', " +
                   (w.grid ? std::string("an occupancy grid") : std::to_string(w.obstacles.size()) + " boxes") + ">";
        });

    py::class_<Tree>(m, "Tree", "The planner's tree: node states (N x 5) and parent indices (N, -1 for a root)")
        .def_readonly("states", &Tree::states)
        .def_readonly("parents", &Tree::parents);

    py::class_<PythonPlanResult>(m, "PlanResult", "What plan() returns")
        .def_readonly("solved", &PythonPlanResult::solved,
                      "a path came back, exact or approximate (OMPL's convention)")
        .def_readonly("exact", &PythonPlanResult::exact, "the path reaches the goal")
        .def_readonly("status", &PythonPlanResult::status, "OMPL's planner status, e.g. 'EXACT_SOLUTION'")
        .def_readonly("planner", &PythonPlanResult::planner, "the planner's name, e.g. 'DIRT-Random'")
        .def_readonly("cost", &PythonPlanResult::cost, "the path's duration in s (inf without a path)")
        .def_readonly("path", &PythonPlanResult::path, "the path's states, N x 5")
        .def_readonly("controls", &PythonPlanResult::controls, "the path's controls (tread accelerations), M x 2")
        .def_readonly("durations", &PythonPlanResult::durations, "each control's duration in s, M")
        .def_readonly("trajectory", &PythonPlanResult::trajectory,
                      "the solution every `period` s as a robot follows it: N x 6 (time, x, y, theta, v_left, "
                      "v_right), propagated from the controls")
        .def_readonly("stats", &PythonPlanResult::stats,
                      "DIRT's statistics, and python_calls and python_seconds with a Python sampler")
        .def_readonly("tree", &PythonPlanResult::tree)
        .def("__repr__", [](const PythonPlanResult &r) {
            return "<ompl_dirt.PlanResult " + r.planner + " " + r.status + ", cost " + std::to_string(r.cost) + ">";
        });

    m.def("load_world", &loadWorldArgument, py::arg("path_or_name"), py::arg("unknown_is_free") = false,
          "A world file, a ROS map_server map (.yaml, docs/world-format.md), or an embedded world by name ('Greedy', "
          "'Explore'); a map's unknown cells are obstacles unless unknown_is_free. OSError for a missing file, "
          "ValueError for one that does not parse or an unknown name.");
    m.def("grid_world", &gridWorldOf, py::arg("cells"), py::arg("resolution"), py::arg("origin") = py::make_tuple(0, 0),
          py::arg("name") = "map", py::arg("unknown_is_free") = false,
          "A world whose obstacles are an occupancy grid: `cells` a height x width array of 0 (free), 1 (occupied) "
          "and 2 (unknown; blocked unless unknown_is_free), row 0 the lowest (y smallest) as in a ROS "
          "OccupancyGrid (np.flipud() an image's rows); `resolution` the cell side (m), `origin` the (x, y) of "
          "cell (0, 0)'s lower-left corner, or (x, y, yaw) to turn the map about it by yaw (rad) as a ROS map's "
          "origin pose does. No start or goal: give them to plan().");
    m.def(
        "random_world", [](std::uint64_t seed, std::uint64_t index) { return generateRandomWorld(seed, index); },
        py::arg("seed"), py::arg("index"), "The random training world of that seed and index.");
    m.def("world_names", &defaultWorldNames, "The embedded worlds' names.");
    m.def("plan", &plan, py::arg("world"), py::arg("planner") = "dirt", py::arg("sampler") = "random",
          py::arg("iterations") = py::none(), py::arg("time") = py::none(), py::arg("seed") = 1,
          py::arg("params") = py::dict(), py::arg("integrator") = py::none(), py::arg("models") = "",
          py::arg("start") = py::none(), py::arg("goal") = py::none(), py::arg("tolerance") = py::none(),
          py::arg("vehicle") = py::none(), py::arg("progress") = py::none(), py::arg("period") = 0.1,
          "Plans the world as ompl_dirt_plan does (same seed and settings, same result): planner 'dirt', 'rrt', "
          "'sst' or 'sst-ompl'; sampler a name ('random', 'curated', 'fc-all', ...) or a callable(state) -> "
          "[(control, steps), ...]; a budget of iterations or time (s, default 10); params as planner "
          "parameters ({'blossom_number': 10} or {'dirt.blossom_number': 10}); start (x, y, theta) and goal "
          "(x, y) or (x, y, theta) in place of the world's; tolerance the goal radius, or (radius, heading "
          "tolerance); vehicle a vehicle file (YAML); integrator 'rk4' or 'euler' over the vehicle's; progress a "
          "callable(seconds, best_cost) called about every 0.1 s, planning stops when it returns False; period "
          "the sample period of the result's trajectory (s). The GIL is released while planning.");
    m.def("read_dataset", &readDataset, py::arg("path"),
          "A data file of ompl_dirt_collect as numpy arrays: states (K x F), occupancy and heuristic "
          "(K x N x N), maneuvers (K x S x 3), and its header.");
    m.def("read_model", &readModel, py::arg("path"),
          "A model file: its configuration and every tensor as a numpy array of its shape.");
    m.attr("planners") = plannerKindNames();
    m.attr("samplers") = [] {
        py::list names;
        for (const SamplerDescription &sampler : samplerCatalog())
            names.append(sampler.name);
        return names;
    }();
}
