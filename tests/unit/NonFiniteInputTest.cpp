// Non-finite and absurd numbers handed to the public API: the propagator, the validity checker, DIRT's setters and
// its heuristic, and every sampler of the catalog. Each gives an OMPL error or its documented result; the sanitizer
// stage of the test command runs this file under UBSan, which fails on any undefined conversion or overflow.

#include "ompl_dirt/planner/dirt/DIRT.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;
using namespace ompl_dirt;

namespace
{
    constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::array<double, 4> kBadNumbers = {kNan, kInf, -kInf, 1e300};

    bool allNan(const TreadedState &s)
    {
        return std::isnan(s.x) && std::isnan(s.y) && std::isnan(s.theta) && std::isnan(s.vLeft) && std::isnan(s.vRight);
    }

    /// The Greedy world's problem with a start state, a control and a result state to fill.
    struct ProblemFixture
    {
        ProblemFixture() : problem(defaultWorld("Greedy"))
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
            const oc::SpaceInformationPtr &si = problem.spaceInformation();
            si->setup();  // as a planner's setup() does before it samples
            state = si->allocState();
            result = si->allocState();
            control = si->allocControl();
            TreadedStateSpace::write(start(), state);
            setControl(0.1, -0.1);
        }
        ~ProblemFixture()
        {
            const oc::SpaceInformationPtr &si = problem.spaceInformation();
            si->freeState(state);
            si->freeState(result);
            si->freeControl(control);
        }
        TreadedState start() const
        {
            const World &w = problem.world();
            return {w.startX, w.startY, w.startTheta, 0.0, 0.0};
        }
        void setControl(double aLeft, double aRight)
        {
            double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
            u[0] = aLeft;
            u[1] = aRight;
        }
        TreadedState propagate(double duration)
        {
            problem.spaceInformation()->getStatePropagator()->propagate(state, control, duration, result);
            return TreadedStateSpace::read(result);
        }
        /// The start state with component `k` (x, y, theta, v_l, v_r) replaced by `value`.
        void writeStartWith(int k, double value)
        {
            TreadedState s = start();
            std::array<double *, 5> components = {&s.x, &s.y, &s.theta, &s.vLeft, &s.vRight};
            *components[k] = value;
            TreadedStateSpace::write(s, state);
        }

        TreadedVehicleProblem problem;
        ob::State *state = nullptr;
        ob::State *result = nullptr;
        oc::Control *control = nullptr;
    };
}  // namespace

TEST(NonFiniteInputTest, PropagatorTurnsABadStateIntoANanStateThatNoCheckAccepts)
{
    ProblemFixture f;
    for (int k = 0; k < 5; ++k)
        for (const double bad : {kNan, kInf, -kInf})
        {
            f.writeStartWith(k, bad);
            EXPECT_TRUE(allNan(f.propagate(1.0))) << "component " << k << " = " << bad;
            EXPECT_FALSE(f.problem.spaceInformation()->isValid(f.result));
            EXPECT_FALSE(f.problem.spaceInformation()->satisfiesBounds(f.result));
        }
}

TEST(NonFiniteInputTest, PropagatorTurnsABadControlOrDurationIntoANanState)
{
    ProblemFixture f;
    for (const double bad : {kNan, kInf, -kInf})
    {
        f.setControl(bad, 0.1);
        EXPECT_TRUE(allNan(f.propagate(1.0))) << "a_left = " << bad;
        f.setControl(0.1, bad);
        EXPECT_TRUE(allNan(f.propagate(1.0))) << "a_right = " << bad;
    }
    f.setControl(0.1, -0.1);
    // Not finite, or negative (no backward propagation).
    for (const double duration : {kNan, kInf, -kInf, -0.1})
        EXPECT_TRUE(allNan(f.propagate(duration))) << "duration " << duration;
    EXPECT_FALSE(f.problem.spaceInformation()->getStatePropagator()->canPropagateBackward());
}

TEST(NonFiniteInputTest, IntegrationRefusesMoreThanItsMostSteps)
{
    const TreadedVehicleParameters vehicle;
    const TreadedState start{0, 0, 0, 0.1, 0.2};
    const double step = 0.01;
    const TreadedState longest = integrateTreaded(vehicle, start, 0.1, 0.1, kMaxIntegrationSteps * step, step);
    EXPECT_TRUE(std::isfinite(longest.x));
    // One step more would take seconds or, at 1e300 s, forever: the answer is a NaN state instead.
    for (const double duration : {(kMaxIntegrationSteps + 1) * step, 1e12, 1e300})
        EXPECT_TRUE(allNan(integrateTreaded(vehicle, start, 0.1, 0.1, duration, step))) << duration;
    // Without a sub-step (the default), every call is one step, of any finite length.
    EXPECT_TRUE(std::isfinite(integrateTreaded(vehicle, start, 0.1, 0.1, 1e12, 0.0).x));
}

TEST(NonFiniteInputTest, PropagatorKeepsFiniteInputsFinite)
{
    ProblemFixture f;
    const TreadedState still = f.propagate(0.0);
    EXPECT_DOUBLE_EQ(still.x, f.start().x);
    EXPECT_DOUBLE_EQ(still.y, f.start().y);
    // Accelerations far outside the control bounds, a long duration: the treads saturate, the result is finite.
    f.setControl(1e300, -1e300);
    const TreadedState far = f.propagate(100.0);
    for (const double v : {far.x, far.y, far.theta, far.vLeft, far.vRight})
        EXPECT_TRUE(std::isfinite(v));
    EXPECT_LE(std::abs(far.vLeft), f.problem.options().vehicle.maxTreadSpeed);
}

TEST(NonFiniteInputTest, ValidityCheckerRejectsEveryBadComponent)
{
    ProblemFixture f;
    ASSERT_TRUE(f.problem.spaceInformation()->isValid(f.state));
    for (int k = 0; k < 5; ++k)
        for (const double bad : kBadNumbers)
        {
            f.writeStartWith(k, bad);
            EXPECT_FALSE(f.problem.spaceInformation()->isValid(f.state)) << "component " << k << " = " << bad;
        }
}

TEST(NonFiniteInputTest, DirtSettersRejectNonFiniteValuesWithAnOmplError)
{
    ProblemFixture f;
    const auto dirt = makeDirt(f.problem);
    for (const double bad : {kNan, kInf, -kInf, -0.5, 1.5})
    {
        EXPECT_THROW(dirt->setGoalBias(bad), ompl::Exception) << bad;
        EXPECT_THROW(dirt->setCheapestSelection(bad), ompl::Exception) << bad;
    }
    EXPECT_DOUBLE_EQ(dirt->getGoalBias(), makeDirt(f.problem)->getGoalBias());
    for (const double cell : {kNan, kInf, -kInf, 0.0, -1.0})
        EXPECT_THROW(dirt->setPlanarRegionMetric(treadedPosition, cell), ompl::Exception) << cell;
    EXPECT_THROW(dirt->setBlossomNumber(0), ompl::Exception);
    // Through OMPL's ParamSet, as benchmarks and tools set them: an error, never a stored NaN.
    for (const std::string text : {"nan", "inf", "-inf", "1e400", "x"})
    {
        bool accepted = true;
        try
        {
            accepted = dirt->params().setParam("goal_bias", text);
        }
        catch (const std::exception &)  // the setter's ompl::Exception, or OMPL's own conversion error
        {
            accepted = false;
        }
        EXPECT_FALSE(accepted) << text;
        EXPECT_TRUE(std::isfinite(dirt->getGoalBias()));
    }
}

TEST(NonFiniteInputTest, DirtRefusesANanStartState)
{
    ProblemFixture f;
    oc::SimpleSetup &setup = f.problem.setup();
    setup.setPlanner(makeDirt(f.problem));
    f.writeStartWith(0, kNan);
    setup.getProblemDefinition()->clearStartStates();
    setup.getProblemDefinition()->addStartState(f.state);
    EXPECT_EQ(setup.solve(1.0), ob::PlannerStatus::INVALID_START);
}

TEST(NonFiniteInputTest, DirtKeepsNoStateWhoseHeuristicIsNan)
{
    ProblemFixture f;
    reseedOmpl(1);
    const auto dirt = makeDirt(f.problem);
    dirt->setHeuristic([](const ob::State *) { return kNan; });
    dirt->setMaxIterations(2000);
    f.problem.setup().setPlanner(dirt);
    EXPECT_NE(f.problem.setup().solve(60.0), ob::PlannerStatus::EXACT_SOLUTION);
    ob::PlannerData data(f.problem.spaceInformation());
    dirt->getPlannerData(data);
    EXPECT_EQ(data.numVertices(), 1u);  // the root alone
}

TEST(NonFiniteInputTest, DirtSearchesOnWithAnInfiniteOrNegativeInfiniteHeuristic)
{
    for (const double value : {kInf, -kInf})
    {
        ProblemFixture f;
        reseedOmpl(1);
        const auto dirt = makeDirt(f.problem);
        dirt->setHeuristic([value](const ob::State *) { return value; });
        dirt->setMaxIterations(2000);
        f.problem.setup().setPlanner(dirt);
        const ob::PlannerStatus status = f.problem.setup().solve(60.0);
        ob::PlannerData data(f.problem.spaceInformation());
        dirt->getPlannerData(data);
        EXPECT_GT(data.numVertices(), 1u) << value;
        for (unsigned int i = 0; i < data.numVertices(); ++i)
            ASSERT_TRUE(f.problem.spaceInformation()->isValid(data.getVertex(i).getState())) << value;
        if (status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            EXPECT_TRUE(f.problem.setup().getSolutionPath().check()) << value;
        }
    }
}

TEST(NonFiniteInputTest, EverySamplerGivesNoManeuversFromABadState)
{
    ProblemFixture f;
    const oc::SpaceInformationPtr &si = f.problem.spaceInformation();
    const ManeuverSamplerRegistry registry =
        treadedSamplerRegistry(f.problem, loadLearnedModels(std::string(OMPL_DIRT_SOURCE_DIR) + "/models"));
    std::vector<oc::Control *> controls;
    std::vector<Maneuver> slots;
    for (int k = 0; k < 5; ++k)
    {
        controls.push_back(si->allocControl());
        slots.push_back({controls.back(), 0});
    }
    ob::State *dest = si->allocState();
    for (const std::string &name : registry.names())
    {
        const ManeuverSamplerPtr sampler = registry.allocator(name)(si.get());
        sampler->setLocalSeed(1);
        f.writeStartWith(0, f.start().x);
        EXPECT_GT(sampler->sampleManeuverSet(f.state, slots), 0u) << name << " from the start state";
        // A good source and a bad target: nothing to steer to, dest becomes the source.
        TreadedStateSpace::write({kNan, 0, 0, 0, 0}, dest);
        EXPECT_EQ(sampler->sampleTo(controls[0], f.state, dest), 0u) << name;
        EXPECT_TRUE(si->equalStates(dest, f.state)) << name;
        for (int k = 0; k < 5; ++k)
            for (const double bad : kBadNumbers)
            {
                f.writeStartWith(k, bad);
                EXPECT_EQ(sampler->sampleManeuverSet(f.state, slots), 0u) << name << ": component " << k << " = " << bad;
                si->copyState(dest, f.result);
                EXPECT_EQ(sampler->sampleTo(controls[0], f.state, dest), 0u) << name;
            }
    }
    si->freeState(dest);
    for (oc::Control *c : controls)
        si->freeControl(c);
}
