#include "ompl_dirt/problem/TreadedVehicleProblem.h"

#include "ompl_dirt/world/TimeHeuristic.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/util/Exception.h>

#include <cmath>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    void ProblemOptions::validate() const
    {
        if (!(std::isfinite(propagationStep) && propagationStep > 0))
            throw ompl::Exception("ProblemOptions", "propagationStep must be finite and > 0");
        if (minControlSteps < 1 || maxControlSteps < minControlSteps)
            throw ompl::Exception("ProblemOptions", "need 1 <= minControlSteps <= maxControlSteps");
        if (!(validity.gridResolution > 0))
            throw ompl::Exception("ProblemOptions", "validity.gridResolution must be > 0");
        vehicle.validate();
    }

    namespace
    {
        Point2 planarPosition(const ob::State *state)
        {
            const TreadedState s = TreadedStateSpace::read(state);
            return {s.x, s.y};
        }
    }  // namespace

    GoalDisc::GoalDisc(const ob::SpaceInformationPtr &si, Point2 centre, double radius, std::optional<double> heading,
                       double headingTolerance, double metresPerRadian)
      : ob::GoalSampleableRegion(si), centre_(centre), radius_(radius), heading_(heading),
        headingTolerance_(headingTolerance), metresPerRadian_(metresPerRadian)
    {
        setThreshold(0.0);
    }

    double GoalDisc::headingExcess(const ob::State *state) const
    {
        if (!heading_)
            return 0.0;
        const double error = std::remainder(TreadedStateSpace::read(state).theta - *heading_, 2.0 * M_PI);
        return std::max(0.0, std::abs(error) - headingTolerance_);
    }

    double GoalDisc::distanceGoal(const ob::State *state) const
    {
        const double planar = distanceToDisc(planarPosition(state), centre_, radius_);
        return heading_ ? std::max(planar, headingExcess(state) * metresPerRadian_) : planar;
    }

    bool GoalDisc::isSatisfied(const ob::State *state) const
    {
        return isSatisfied(state, nullptr);
    }

    bool GoalDisc::isSatisfied(const ob::State *state, double *distanceToGoal) const
    {
        const double d = distance(planarPosition(state), centre_);
        const double excess = headingExcess(state);
        if (distanceToGoal != nullptr)
            *distanceToGoal = std::isnan(d) || std::isnan(excess)
                                  ? std::numeric_limits<double>::infinity()
                                  : std::max(std::max(0.0, d - radius_), excess * metresPerRadian_);
        return d <= radius_ && excess == 0.0;
    }

    void GoalDisc::sampleGoal(ob::State *state) const
    {
        const std::lock_guard<std::mutex> lock(samplingMutex_);
        if (!stateSampler_)
            stateSampler_ = si_->getStateSpace()->allocDefaultStateSampler();
        stateSampler_->sampleUniform(state);
        TreadedState s = TreadedStateSpace::read(state);
        const double r = radius_ * std::sqrt(rng_.uniform01()), a = rng_.uniformReal(-M_PI, M_PI);
        s.x = centre_.x + r * std::cos(a);
        s.y = centre_.y + r * std::sin(a);
        if (heading_)
            s.theta = std::remainder(*heading_ + rng_.uniformReal(-headingTolerance_, headingTolerance_), 2.0 * M_PI);
        TreadedStateSpace::write(s, state);
    }

    unsigned int GoalDisc::maxSampleCount() const
    {
        return std::numeric_limits<unsigned int>::max();
    }

    MinimumDurationObjective::MinimumDurationObjective(const ob::SpaceInformationPtr &si, double topSpeed)
      : ob::OptimizationObjective(si), topSpeed_(topSpeed)
    {
        description_ = "Minimum duration";
        setCostToGoHeuristic([this](const ob::State *s, const ob::Goal *g) { return timeToGo(s, g); });
    }

    ob::Cost MinimumDurationObjective::stateCost(const ob::State *) const
    {
        return identityCost();
    }

    ob::Cost MinimumDurationObjective::motionCost(const ob::State *s1, const ob::State *s2) const
    {
        return ob::Cost(distance(planarPosition(s1), planarPosition(s2)) / topSpeed_);
    }

    ob::Cost MinimumDurationObjective::timeToGo(const ob::State *state, const ob::Goal *goal) const
    {
        const auto *region = dynamic_cast<const ob::GoalRegion *>(goal);
        if (region == nullptr)
            return identityCost();
        return ob::Cost(timeHeuristic(region->distanceGoal(state), topSpeed_));
    }

    TreadedVehicleProblem::TreadedVehicleProblem(const World &world, const ProblemOptions &options)
      : world_(world), options_(options), topSpeed_(maxPlanarSpeed(options.vehicle))
    {
        options_.validate();
        const Footprint footprint{options.vehicle.bodyLength, options.vehicle.bodyWidth};
        // A world read from a map has neither (setStart() and setGoal() in world/World.h give them).
        if (!world_.hasStart())
            throw WorldFileError(world_.name + ": the world has no start pose; give one");
        if (!world_.hasGoal())
            throw WorldFileError(world_.name + ": the world has no goal; give one");
        try
        {
            validateWorld(world_, world_.name, footprint);
        }
        catch (const WorldFileError &e)
        {
            throw ompl::Exception(e.what());
        }

        const double vmax = options.vehicle.maxTreadSpeed;
        if (std::abs(world.startVLeft) > vmax || std::abs(world.startVRight) > vmax)
            throw ompl::Exception(world_.name + ": start tread speeds exceed the vehicle's limit of " +
                                  std::to_string(vmax) + " m/s");

        ob::RealVectorBounds bounds(2);
        bounds.setLow(0, world.xMin);
        bounds.setHigh(0, world.xMax);
        bounds.setLow(1, world.yMin);
        bounds.setHigh(1, world.yMax);
        auto stateSpace = std::make_shared<TreadedStateSpace>(bounds, options.vehicle.maxTreadSpeed);
        auto controlSpace = std::make_shared<TreadedControlSpace>(stateSpace, options.vehicle.maxTreadAcceleration);
        setup_ = std::make_shared<oc::SimpleSetup>(controlSpace);
        const oc::SpaceInformationPtr &si = setup_->getSpaceInformation();
        si->setPropagationStepSize(options.propagationStep);
        si->setMinMaxControlDuration(options.minControlSteps, options.maxControlSteps);
        setup_->setStatePropagator(std::make_shared<TreadedVehiclePropagator>(si, options.vehicle));
        validity_ = std::make_shared<WorldValidityChecker>(si, world, footprint, options.validity);
        setup_->setStateValidityChecker(validity_);

        ob::ScopedState<> start(stateSpace);
        TreadedStateSpace::write({world.startX, world.startY, world.startTheta, world.startVLeft, world.startVRight},
                                 start.get());
        // Any heading is accepted in a world file; the state space wants it in [-pi, pi].
        stateSpace->as<ob::SE2StateSpace>(0)->getSubspace(1)->enforceBounds(
            start->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0)->as<ob::SO2StateSpace::StateType>(1));
        setup_->setStartState(start);
        goal_ = std::make_shared<GoalDisc>(si, world.goalCentre, world.goalRadius, world.goalTheta,
                                           world.goalHeadingTolerance,
                                           maxPlanarSpeed(options.vehicle) / maxYawRate(options.vehicle));
        setup_->setGoal(goal_);
        setup_->setOptimizationObjective(
            std::make_shared<MinimumDurationObjective>(si, maxPlanarSpeed(options.vehicle)));
    }

    double TreadedVehicleProblem::heuristic(const ob::State *state) const
    {
        return heuristic(state, topSpeed_);
    }

    double TreadedVehicleProblem::heuristic(const ob::State *state, double speed) const
    {
        return timeToGoalDisc(planarPosition(state), goal_->centre(), goal_->radius(), speed);
    }

    std::shared_ptr<const WavefrontDistance> TreadedVehicleProblem::goalWavefront(bool clearance) const
    {
        std::lock_guard<std::mutex> lock(wavefrontMutex_);
        std::shared_ptr<const WavefrontDistance> &kept = clearance ? clearedWavefront_ : wavefront_;
        if (!kept)
            kept = std::make_shared<const WavefrontDistance>(world_, goal_->centre(), goal_->radius(), 0.0,
                                                             clearance ? wavefrontClearance() : 0.0);
        return kept;
    }

    double TreadedVehicleProblem::wavefrontClearance() const
    {
        // The body holds the disc of half its width (or length) about the state's position, so a valid state's
        // position is that far from every obstacle; a point of the chord to the next step is at most half the
        // chord, at most the top planar speed times the step, from one of them.
        const TreadedVehicleParameters &vehicle = options_.vehicle;
        const double inscribed = 0.5 * std::min(vehicle.bodyLength, vehicle.bodyWidth);
        const double chord = maxPlanarSpeed(vehicle) * spaceInformation()->getPropagationStepSize();
        return std::max(0.0, inscribed - 0.5 * chord - 1e-3);
    }

    double TreadedVehicleProblem::planarDistance(const ob::State *a, const ob::State *b)
    {
        return distance(planarPosition(a), planarPosition(b));
    }
}  // namespace ompl_dirt
