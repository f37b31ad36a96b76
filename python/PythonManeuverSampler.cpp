#include "PythonManeuverSampler.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace py = pybind11;
namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::python
{
    PythonCallable::PythonCallable(py::object callable) : callable_(std::make_unique<py::object>(std::move(callable)))
    {
    }

    PythonCallable::~PythonCallable()
    {
        if (Py_IsInitialized() == 0)
        {
            (void)callable_.release();  // the interpreter is gone: nothing left to release
            return;
        }
        py::gil_scoped_acquire gil;
        callable_.reset();
    }

    PythonManeuverSampler::PythonManeuverSampler(const oc::SpaceInformation *si,
                                                 std::shared_ptr<PythonCallable> callable)
      : ManeuverSampler(si)
      , callable_(std::move(callable))
      , minSteps_(si->getMinControlDuration())
      , maxSteps_(si->getMaxControlDuration())
    {
        if (controlLow_.empty())
            throw std::invalid_argument("a Python maneuver sampler needs a real-vector control space");
    }

    namespace
    {
        [[noreturn]] void badMember(std::size_t index, const std::string &problem)
        {
            throw py::value_error("Python maneuver sampler: maneuver " + std::to_string(index) + " " + problem);
        }
    }  // namespace

    std::size_t PythonManeuverSampler::doSampleManeuverSet(const ob::State *state, std::vector<Maneuver> &maneuvers)
    {
        const auto start = std::chrono::steady_clock::now();
        siC_->getStateSpace()->copyToReals(reals_, state);
        const std::size_t dimension = controlLow_.size();
        py::gil_scoped_acquire gil;
        py::array_t<double> stateArray(static_cast<py::ssize_t>(reals_.size()), reals_.data());
        const py::object result = callable_->object()(stateArray);
        if (!py::isinstance<py::iterable>(result) || py::isinstance<py::str>(result))
            throw py::value_error("Python maneuver sampler: expected a list of (control, steps), got " +
                                  std::string(py::str(py::type::of(result))));
        std::size_t count = 0;
        for (const py::handle item : result)
        {
            if (count == maneuvers.size())
                break;
            if (!py::isinstance<py::sequence>(item) || py::len(item) != 2)
                badMember(count, "is not a (control, steps) pair");
            const py::sequence pair = py::reinterpret_borrow<py::sequence>(item);
            std::vector<double> control;
            try
            {
                control = pair[0].cast<std::vector<double>>();
            }
            catch (const py::cast_error &)
            {
                badMember(count, "has a control that is not a sequence of numbers");
            }
            if (control.size() != dimension)
                badMember(count, "has " + std::to_string(control.size()) + " control values, the control space " +
                                     std::to_string(dimension));
            double *values = maneuvers[count].control->as<oc::RealVectorControlSpace::ControlType>()->values;
            for (std::size_t i = 0; i < dimension; ++i)
            {
                if (!(control[i] >= controlLow_[i] && control[i] <= controlHigh_[i]))
                {
                    std::ostringstream why;
                    why << "has control value " << i << " = " << control[i] << " outside [" << controlLow_[i]
                        << ", " << controlHigh_[i] << "]";
                    badMember(count, why.str());
                }
                values[i] = control[i];
            }
            const py::object steps = pair[1];
            const bool integer = py::isinstance<py::int_>(steps) || py::hasattr(steps, "__index__");
            if (py::isinstance<py::bool_>(steps) || !integer)
                badMember(count, "has steps that are not an integer");
            long long n = 0;
            try
            {
                n = steps.cast<long long>();
            }
            catch (const py::cast_error &)
            {
                badMember(count, "has steps outside " + std::to_string(minSteps_) + ".." + std::to_string(maxSteps_));
            }
            if (n < minSteps_ || n > maxSteps_)
                badMember(count, "has " + std::to_string(n) + " steps, outside " + std::to_string(minSteps_) + ".." +
                                     std::to_string(maxSteps_));
            maneuvers[count].steps = static_cast<unsigned int>(n);
            ++count;
        }
        callable_->recordCall(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
        return count;
    }

    ManeuverSamplerAllocator pythonSamplerAllocator(std::shared_ptr<PythonCallable> callable)
    {
        return [callable](const oc::SpaceInformation *si) -> ManeuverSamplerPtr {
            return std::make_shared<PythonManeuverSampler>(si, callable);
        };
    }
}  // namespace ompl_dirt::python
