#pragma once

// A maneuver sampler written in Python: DIRT's informed set (or RRT's directed control) from a callable that gets
// the state as a numpy array and returns a list of (control, steps). Part of the Python module only.

#include "ompl_dirt/samplers/ManeuverSampler.h"

#include <pybind11/pybind11.h>

#include <memory>
#include <string>

namespace ompl_dirt::python
{
    /// A Python callable whose last reference is dropped with the GIL held, wherever the C++ side lets it go
    /// (samplers are made and destroyed inside solve(), where the GIL is released). Shared by the samplers of one
    /// plan.
    class PythonCallable
    {
    public:
        explicit PythonCallable(pybind11::object callable);
        ~PythonCallable();
        PythonCallable(const PythonCallable &) = delete;
        PythonCallable &operator=(const PythonCallable &) = delete;

        /// Calls it with the GIL acquired; the caller holds no GIL.
        const pybind11::object &object() const
        {
            return *callable_;
        }

        /// One call done: its wall time (s) from before the GIL was acquired to the converted result.
        void recordCall(double seconds)
        {
            ++calls_;
            seconds_ += seconds;
        }
        /// Calls so far, by every sampler of this callable, and their time (s).
        unsigned long long calls() const
        {
            return calls_;
        }
        double seconds() const
        {
            return seconds_;
        }

    private:
        std::unique_ptr<pybind11::object> callable_;
        unsigned long long calls_ = 0;  ///< updated with the GIL held
        double seconds_ = 0;
    };

    /// "DIRT - Python": calls `callable(state)` (state: a float64 numpy array of the state's reals, (x, y, theta,
    /// v_left, v_right) for the treaded vehicle) for every maneuver set; it returns an iterable of (control,
    /// steps) pairs, control a sequence of the control space's dimension within its bounds and steps an integer
    /// in the problem's duration range. The first len(slots) pairs are used; more are ignored, fewer allowed.
    /// Anything else, or a control out of bounds, raises ValueError in plan() (the exception is carried out of
    /// solve()); an exception of the callable itself is re-raised as it was.
    class PythonManeuverSampler : public ManeuverSampler
    {
    public:
        static constexpr const char *kName = "Python";

        PythonManeuverSampler(const ompl::control::SpaceInformation *si, std::shared_ptr<PythonCallable> callable);

        bool informed() const override
        {
            return true;
        }
        std::string name() const override
        {
            return kName;
        }

    protected:
        std::size_t doSampleManeuverSet(const ompl::base::State *state, std::vector<Maneuver> &maneuvers) override;

    private:
        std::shared_ptr<PythonCallable> callable_;
        unsigned int minSteps_, maxSteps_;
        std::vector<double> reals_;
    };

    /// An allocator for DIRT or RRT that makes PythonManeuverSamplers of `callable`.
    ManeuverSamplerAllocator pythonSamplerAllocator(std::shared_ptr<PythonCallable> callable);
}  // namespace ompl_dirt::python
