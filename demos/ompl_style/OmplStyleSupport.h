#pragma once

// What the OMPL-style problems share (private to demos/ompl_style, included by their sources only): box obstacles,
// control spaces, bounds, SE(2) starts, a disc-of-positions goal and the planar projection of compound states.

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>
#include <memory>
#include <vector>

namespace ompl_dirt::ompl_style
{
    /// An axis-aligned box obstacle in the plane.
    struct Box
    {
        double xMin, yMin, xMax, yMax;
        bool contains(double x, double y) const
        {
            return x >= xMin && x <= xMax && y >= yMin && y <= yMax;
        }
    };

    inline const double *controlValues(const ompl::control::Control *control)
    {
        return control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    }

    inline std::shared_ptr<ompl::control::RealVectorControlSpace> controlSpace(const ompl::base::StateSpacePtr &space,
                                                                               const std::vector<double> &low,
                                                                               const std::vector<double> &high)
    {
        auto cspace =
            std::make_shared<ompl::control::RealVectorControlSpace>(space, static_cast<unsigned int>(low.size()));
        ompl::base::RealVectorBounds bounds(static_cast<unsigned int>(low.size()));
        bounds.low = low;
        bounds.high = high;
        cspace->setBounds(bounds);
        return cspace;
    }

    inline ompl::base::RealVectorBounds squareBounds(unsigned int dimension, double low, double high)
    {
        ompl::base::RealVectorBounds bounds(dimension);
        bounds.setLow(low);
        bounds.setHigh(high);
        return bounds;
    }

    inline void setSe2Start(ompl::control::SimpleSetup &ss, double x, double y, double yaw)
    {
        ompl::base::ScopedState<ompl::base::SE2StateSpace> start(ss.getStateSpace());
        start->setXY(x, y);
        start->setYaw(yaw);
        ss.setStartState(start);
    }

    /// A disc of positions in the plane, any heading: distanceGoal is the distance to the disc's centre, the
    /// threshold its radius. Works on SE(2) states and on compound states whose first component is SE(2).
    class PositionDiscGoal : public ompl::base::GoalRegion
    {
    public:
        PositionDiscGoal(const ompl::base::SpaceInformationPtr &si, double x, double y, double radius)
            : ompl::base::GoalRegion(si), x_(x), y_(y)
        {
            setThreshold(radius);
        }
        double distanceGoal(const ompl::base::State *st) const override
        {
            const auto *se2 = st->as<ompl::base::SE2StateSpace::StateType>();
            return std::hypot(se2->getX() - x_, se2->getY() - y_);
        }

    private:
        double x_, y_;
    };

    /// (x, y) of a compound state whose first component is SE(2), for KPIECE1's grid.
    class PlanarProjection : public ompl::base::ProjectionEvaluator
    {
    public:
        explicit PlanarProjection(const ompl::base::StateSpace *space) : ompl::base::ProjectionEvaluator(space) {}
        unsigned int getDimension() const override
        {
            return 2;
        }
        void defaultCellSizes() override
        {
            cellSizes_ = {0.5, 0.5};
        }
        void project(const ompl::base::State *state, Eigen::Ref<Eigen::VectorXd> projection) const override
        {
            const auto *se2 = state->as<ompl::base::CompoundState>()->as<ompl::base::SE2StateSpace::StateType>(0);
            projection(0) = se2->getX();
            projection(1) = se2->getY();
        }
    };
}  // namespace ompl_dirt::ompl_style
