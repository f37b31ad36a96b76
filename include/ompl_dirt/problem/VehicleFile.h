#pragma once

// A vehicle file: the treaded vehicle and its maneuvers in YAML (docs/treaded-vehicle.md, "Vehicle files"). The
// shipped vehicles/paper.yaml is the paper's vehicle, the defaults of ProblemOptions.

#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include <stdexcept>
#include <string>

namespace ompl_dirt
{
    /// A vehicle file that cannot be used. what() is one line: "<source>: <key>: <problem>".
    class VehicleFileError : public std::runtime_error
    {
    public:
        using std::runtime_error::runtime_error;
    };

    /// The vehicle of the YAML text `text`: `base` with the file's footprint, track width, tread speed and
    /// acceleration limits, integrator and integration step, propagation step and maneuver duration range. Every
    /// key but the optional ones (icr_longitudinal, integrator, integration_step) is required; an unknown key, a
    /// missing one, a value of the wrong type or an impossible value (a negative size, a duration range that is not
    /// a whole number of propagation steps, ...) is a VehicleFileError naming `source` and the key.
    ProblemOptions parseVehicleFile(const std::string &text, const std::string &source,
                                    const ProblemOptions &base = {});
    /// parseVehicleFile() of the file at `path`.
    ProblemOptions loadVehicleFile(const std::string &path, const ProblemOptions &base = {});
    /// The text of a vehicle file that parseVehicleFile() reads back as `options` (its vehicle and maneuvers).
    std::string vehicleFileText(const ProblemOptions &options);
    /// The shipped vehicle files' directory: vehicles/ in the source tree, else the installed
    /// share/ompl_dirt/vehicles.
    std::string shippedVehicleDirectory();
}  // namespace ompl_dirt
