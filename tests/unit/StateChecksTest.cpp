#include "ompl_dirt/control/StateChecks.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include <boost/math/constants/constants.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace ob = ompl::base;
using ompl_dirt::UsableStateCheck;

namespace
{
    /// A real the check must judge as OMPL does: in the interior, at a bound give or take machine epsilon, outside,
    /// or not finite.
    double edgeValue(ompl::RNG &rng, double low, double high)
    {
        constexpr double eps = std::numeric_limits<double>::epsilon();
        switch (rng.uniformInt(0, 9))
        {
            case 0:
                return std::numeric_limits<double>::quiet_NaN();
            case 1:
                return rng.uniformBool() ? std::numeric_limits<double>::infinity()
                                         : -std::numeric_limits<double>::infinity();
            case 2:
                return low;
            case 3:
                return high;
            case 4:
                return std::nextafter(high + eps, rng.uniformBool() ? 1e300 : -1e300);
            case 5:
                return std::nextafter(low - eps, rng.uniformBool() ? 1e300 : -1e300);
            case 6:
                return high + rng.uniformReal(0.0, 1.0);
            default:
                return rng.uniformReal(low, high);
        }
    }

    /// Sets every real of `state` (through the space's value locations) to an edge value of a wide range around
    /// [-4, 4]: SO(2)'s bounds are [-pi, pi), the spaces' real bounds are set within [-4, 4] by the tests.
    void setEdgeValues(const ob::StateSpace &space, ob::State *state, ompl::RNG &rng)
    {
        for (const ob::StateSpace::ValueLocation &location : space.getValueLocations())
        {
            const double pi = boost::math::constants::pi<double>();
            const bool angle = rng.uniformBool();
            *space.getValueAddressAtLocation(state, location) =
                angle ? edgeValue(rng, -pi, pi) : edgeValue(rng, -2.0, 3.0);
        }
    }

    /// Draws many edge states of the space and counts the disagreements between the check and the reference.
    int disagreements(const ob::StateSpacePtr &space, unsigned int draws, bool *anyUsable = nullptr)
    {
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        const UsableStateCheck check(si);
        ompl::RNG rng(11);
        ob::State *state = space->allocState();
        int differing = 0;
        for (unsigned int i = 0; i < draws; ++i)
        {
            setEdgeValues(*space, state, rng);
            const bool reference = ompl_dirt::finiteAndInBounds(*si, space->getValueLocations(), state);
            differing += check(state) != reference;
            if (anyUsable != nullptr)
                *anyUsable = *anyUsable || reference;
        }
        space->freeState(state);
        return differing;
    }

    ob::RealVectorBounds boundsOf(unsigned int dimension)
    {
        ob::RealVectorBounds bounds(dimension);
        bounds.setLow(-2.0);
        bounds.setHigh(3.0);
        return bounds;
    }

    /// A real-vector space whose bounds test differs from OMPL's: the check must not read it directly.
    class HalfOpenRealVectorSpace : public ob::RealVectorStateSpace
    {
    public:
        using ob::RealVectorStateSpace::RealVectorStateSpace;
        bool satisfiesBounds(const ob::State *state) const override
        {
            const double *values = state->as<StateType>()->values;
            for (unsigned int i = 0; i < getDimension(); ++i)
                if (!(values[i] >= getBounds().low[i] && values[i] < getBounds().high[i]))
                    return false;
            return true;
        }
    };
}  // namespace

TEST(UsableStateCheck, EqualsTheReferenceOnRealVectorSpaces)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(3);
    space->setBounds(boundsOf(3));
    bool anyUsable = false;
    EXPECT_EQ(disagreements(space, 20000, &anyUsable), 0);
    EXPECT_TRUE(anyUsable);  // the draws reach both answers
    auto si = std::make_shared<ob::SpaceInformation>(space);
    EXPECT_TRUE(UsableStateCheck(si).direct());
}

TEST(UsableStateCheck, EqualsTheReferenceOnSE2AndNestedCompounds)
{
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    se2->setBounds(boundsOf(2));
    EXPECT_EQ(disagreements(se2, 20000), 0);

    auto nested = std::make_shared<ob::CompoundStateSpace>();
    auto inner = std::make_shared<ob::SE2StateSpace>();
    inner->setBounds(boundsOf(2));
    auto speeds = std::make_shared<ob::RealVectorStateSpace>(2);
    speeds->setBounds(boundsOf(2));
    nested->addSubspace(inner, 1.0);
    nested->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.5);
    nested->addSubspace(speeds, 0.0);
    bool anyUsable = false;
    EXPECT_EQ(disagreements(nested, 40000, &anyUsable), 0);
    EXPECT_TRUE(anyUsable);
    EXPECT_TRUE(UsableStateCheck(std::make_shared<ob::SpaceInformation>(nested)).direct());
}

TEST(UsableStateCheck, EqualsTheReferenceOnTheTreadedSpace)
{
    ob::RealVectorBounds position = boundsOf(2);
    auto space = std::make_shared<ompl_dirt::TreadedStateSpace>(position, 0.7);
    bool anyUsable = false;
    EXPECT_EQ(disagreements(space, 40000, &anyUsable), 0);
    EXPECT_TRUE(anyUsable);
    EXPECT_TRUE(UsableStateCheck(std::make_shared<ob::SpaceInformation>(space)).direct());
}

TEST(UsableStateCheck, ASubclassOfAMarkedSpaceIsCheckedTheGenericWay)
{
    // The mark vouches for TreadedStateSpace itself; a subclass may override its bounds test.
    class NarrowTreadedSpace : public ompl_dirt::TreadedStateSpace
    {
    public:
        using TreadedStateSpace::TreadedStateSpace;
        bool satisfiesBounds(const ob::State *state) const override
        {
            return TreadedStateSpace::satisfiesBounds(state) && read(state).x < 0.0;
        }
    };
    auto space = std::make_shared<NarrowTreadedSpace>(boundsOf(2), 0.7);
    EXPECT_FALSE(UsableStateCheck(std::make_shared<ob::SpaceInformation>(space)).direct());
    EXPECT_EQ(disagreements(space, 20000), 0);
}

TEST(UsableStateCheck, ADefaultBuiltCheckFindsNothingUsable)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(1);
    space->setBounds(0.0, 1.0);
    ob::State *state = space->allocState();
    state->as<ob::RealVectorStateSpace::StateType>()->values[0] = 0.5;
    EXPECT_FALSE(UsableStateCheck()(state));
    space->freeState(state);
}

TEST(UsableStateCheck, SeesBoundsSetAfterItWasBuilt)
{
    auto space = std::make_shared<ob::RealVectorStateSpace>(1);
    space->setBounds(0.0, 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    const UsableStateCheck check(si);
    ob::State *state = space->allocState();
    state->as<ob::RealVectorStateSpace::StateType>()->values[0] = 1.5;
    EXPECT_FALSE(check(state));
    space->setBounds(0.0, 2.0);
    EXPECT_TRUE(check(state));
    space->freeState(state);
}

TEST(UsableStateCheck, FallsBackToTheReferenceForOtherSpaces)
{
    // A subclass that overrides the bounds test, and a component OMPL reads differently (SO(3)): the whole check is
    // then the generic one, and still agrees with it.
    auto halfOpen = std::make_shared<HalfOpenRealVectorSpace>(2);
    halfOpen->setBounds(boundsOf(2));
    EXPECT_FALSE(UsableStateCheck(std::make_shared<ob::SpaceInformation>(halfOpen)).direct());
    EXPECT_EQ(disagreements(halfOpen, 20000), 0);

    auto withRotation = std::make_shared<ob::CompoundStateSpace>();
    auto position = std::make_shared<ob::RealVectorStateSpace>(3);
    position->setBounds(boundsOf(3));
    withRotation->addSubspace(position, 1.0);
    withRotation->addSubspace(std::make_shared<ob::SO3StateSpace>(), 1.0);
    EXPECT_FALSE(UsableStateCheck(std::make_shared<ob::SpaceInformation>(withRotation)).direct());
    EXPECT_EQ(disagreements(withRotation, 20000), 0);
}
