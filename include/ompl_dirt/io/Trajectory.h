#pragma once

// A treaded-vehicle solution as a robot follows it: timestamped poses with tread speeds at a fixed period, as CSV and
// as YAML laid out like ROS's nav_msgs/Path (docs/outputs.md, "Trajectories").

#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <ompl/control/PathControl.h>

#include <ostream>
#include <string>
#include <vector>

namespace ompl_dirt
{
    /// One sample of a trajectory: the time since the start (s) and the state then.
    struct TrajectoryPoint
    {
        double time = 0.0;
        TreadedState state;
    };

    /// The states of `path` (of a treaded-vehicle problem) every `period` s from its start, and its end: each one
    /// propagated from the start of its control segment by the path's own propagator (not interpolated between
    /// states), in whole propagation steps as the planners propagate and then the rest of one. Throws std::invalid_argument for a period that is not finite and > 0 or that would give more than
    /// 10^7 samples.
    std::vector<TrajectoryPoint> sampleTrajectory(const ompl::control::PathControl &path, double period);

    /// "time,x,y,theta,v_left,v_right" and a line per sample, 9 decimals.
    void writeTrajectoryCsv(const std::vector<TrajectoryPoint> &trajectory, std::ostream &out);

    /// The trajectory as a nav_msgs/Path message in YAML: header (frame_id `frame`, stamp 0) and one
    /// geometry_msgs/PoseStamped per sample (stamp = its time, position (x, y, 0), orientation the heading as a
    /// quaternion about z). The tread speeds, which the message has no field for, are in a comment per pose.
    void writeTrajectoryYaml(const std::vector<TrajectoryPoint> &trajectory, std::ostream &out,
                             const std::string &frame = "map");
}  // namespace ompl_dirt
