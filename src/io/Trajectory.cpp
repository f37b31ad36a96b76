#include "ompl_dirt/io/Trajectory.h"

#include <ompl/control/SpaceInformation.h>

#include <cmath>
#include <iomanip>
#include <stdexcept>

namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        constexpr double kMaxSamples = 1e7;

        /// Seconds and nanoseconds of a stamp, as builtin_interfaces/Time holds them.
        void writeStamp(std::ostream &out, double time, const std::string &indent)
        {
            const long long nanoseconds = std::llround(time * 1e9);
            out << indent << "stamp: {sec: " << nanoseconds / 1000000000 << ", nanosec: " << nanoseconds % 1000000000
                << "}\n";
        }

        /// The states along one control segment at increasing times from its start: whole propagation steps as
        /// the planners take them (SpaceInformation::propagate()), carried on from the last sample's instead of
        /// from the segment's start, and then the rest of a step. Not copyable (it owns two states).
        class SegmentWalker
        {
        public:
            explicit SegmentWalker(const oc::SpaceInformation &si)
              : si_(si), wholeSteps_(si.allocState()), sample_(si.allocState())
            {
            }
            SegmentWalker(const SegmentWalker &) = delete;
            SegmentWalker &operator=(const SegmentWalker &) = delete;
            ~SegmentWalker()
            {
                si_.freeState(wholeSteps_);
                si_.freeState(sample_);
            }

            void start(const ompl::base::State *state, const oc::Control *control)
            {
                si_.copyState(wholeSteps_, state);
                control_ = control;
                stepsDone_ = 0;
            }

            /// The state `offset` s after the segment's start; offsets must not decrease.
            const ompl::base::State *at(double offset)
            {
                const double step = si_.getPropagationStepSize();
                const auto steps = static_cast<int>(std::floor(offset / step + 1e-9));
                if (steps > stepsDone_)
                {
                    si_.propagate(wholeSteps_, control_, steps - stepsDone_, wholeSteps_);
                    stepsDone_ = steps;
                }
                si_.copyState(sample_, wholeSteps_);
                const double rest = offset - steps * step;
                if (rest > 1e-12)
                    si_.getStatePropagator()->propagate(sample_, control_, rest, sample_);
                return sample_;
            }

        private:
            const oc::SpaceInformation &si_;
            ompl::base::State *wholeSteps_, *sample_;
            const oc::Control *control_ = nullptr;
            int stepsDone_ = 0;
        };
    }  // namespace

    std::vector<TrajectoryPoint> sampleTrajectory(const oc::PathControl &path, double period)
    {
        if (!(std::isfinite(period) && period > 0))
            throw std::invalid_argument("trajectory period must be finite and > 0");
        const double total = path.length();
        if (!(total / period <= kMaxSamples))
            throw std::invalid_argument("a trajectory period this short gives more than 10^7 samples");
        const auto *si = dynamic_cast<const oc::SpaceInformation *>(path.getSpaceInformation().get());
        if (si == nullptr)
            throw std::invalid_argument("a trajectory needs a path of a control problem");
        std::vector<TrajectoryPoint> samples;
        if (path.getStateCount() == 0)
            return samples;
        SegmentWalker walker(*si);
        double segmentStart = 0.0;
        std::size_t next = 0;  // index of the next sample time, next * period
        for (std::size_t k = 0; k < path.getControlCount(); ++k)
        {
            const double duration = path.getControlDuration(k);
            const double segmentEnd = segmentStart + duration;
            walker.start(path.getState(k), path.getControl(k));
            for (; next * period < segmentEnd - 1e-12; ++next)
            {
                const double t = next * period;
                samples.push_back({t, TreadedStateSpace::read(walker.at(t - segmentStart))});
            }
            segmentStart = segmentEnd;
        }
        samples.push_back({total, TreadedStateSpace::read(path.getState(path.getStateCount() - 1))});
        return samples;
    }

    void writeTrajectoryCsv(const std::vector<TrajectoryPoint> &trajectory, std::ostream &out)
    {
        out << "time,x,y,theta,v_left,v_right\n" << std::fixed << std::setprecision(9);
        for (const TrajectoryPoint &p : trajectory)
            out << p.time << ',' << p.state.x << ',' << p.state.y << ',' << p.state.theta << ',' << p.state.vLeft
                << ',' << p.state.vRight << '\n';
    }

    void writeTrajectoryYaml(const std::vector<TrajectoryPoint> &trajectory, std::ostream &out,
                             const std::string &frame)
    {
        out << "# nav_msgs/Path: the solution every sample period; each pose's tread speeds (m/s) in its comment\n"
            << "header:\n";
        writeStamp(out, 0.0, "  ");
        out << "  frame_id: " << frame << "\nposes:\n" << std::fixed << std::setprecision(9);
        for (const TrajectoryPoint &p : trajectory)
        {
            out << "  - header:  # v_left " << p.state.vLeft << ", v_right " << p.state.vRight << "\n";
            writeStamp(out, p.time, "      ");
            out << "      frame_id: " << frame << "\n"
                << "    pose:\n"
                << "      position: {x: " << p.state.x << ", y: " << p.state.y << ", z: 0.0}\n"
                << "      orientation: {x: 0.0, y: 0.0, z: " << std::sin(p.state.theta / 2.0)
                << ", w: " << std::cos(p.state.theta / 2.0) << "}\n";
        }
    }
}  // namespace ompl_dirt
