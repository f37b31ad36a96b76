// The learned sampler's collision screen (LearnedSamplerOptions::collisionScreen): a network maneuver that puts a point
// of the body into an occupied cell of o_local is replaced by a random one, which then counts as random and comes
// after the network's members; facing free space the screened sampler gives the unscreened sampler's sets.

#include <gtest/gtest.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "ompl_dirt/learning/ModelFile.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/LearnedManeuverSampler.h"
#include "ompl_dirt/samplers/ManeuverSamplerRegistry.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"

namespace oc = ompl::control;
namespace ob = ompl::base;
using namespace ompl_dirt;

namespace
{
    /// The start (0, 0) facing +x at 0.7 m/s, and a wall from x = 0.5 to 1.0 m, y from -2 to 2 m: at that speed
    /// the vehicle is in the wall within a second whatever it does (accelerations of at most 0.2 m/s^2). Turned a
    /// quarter to the left: facing +y, the wall from y = 0.5 to 1.0 m.
    World wallAhead(bool turned = false)
    {
        World world;
        world.name = "wall_ahead";
        world.startVLeft = world.startVRight = 0.7;
        world.obstacles.push_back(turned ? OrientedBox{{0, 0.75}, 4, 0.5, 0} : OrientedBox{{0.75, 0}, 0.5, 4, 0});
        return world;
    }

    struct ScreenFixture
    {
        /// `forwardOffset`, `robotFrame`: the model's window (LocalMapParameters); `turned`: wallAhead(turned).
        explicit ScreenFixture(LearnedMode mode, double forwardOffset = 0, bool robotFrame = true,
                               bool turned = false)
          : problem(wallAhead(turned)), turned(turned)
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
            ModelConfig config;
            config.architecture = NetworkArchitecture::FC;
            config.maps.forwardOffset = forwardOffset;
            config.maps.robotFrame = robotFrame;
            model = std::make_shared<const ManeuverNetworkModel>(randomModel(config, 11));
            for (bool screen : {false, true})
            {
                LearnedSamplerOptions options;
                options.collisionScreen = screen;
                samplers.push_back(
                    std::make_unique<LearnedManeuverSampler>(problem.spaceInformation().get(), problem.world(), model,
                                                             mode, maxPlanarSpeed(problem.options().vehicle), options));
                samplers.back()->setLocalSeed(3);
            }
            for (auto &c : controls) c = problem.spaceInformation()->allocControl();
            for (std::size_t k = 0; k < slots.size(); ++k) slots[k] = {controls[k], 0};
            state = problem.spaceInformation()->allocState();
        }
        ~ScreenFixture()
        {
            for (auto *c : controls) problem.spaceInformation()->freeControl(c);
            problem.spaceInformation()->freeState(state);
        }

        /// The set of `sampler` from (0, 0, theta) at 0.7 m/s as (a_l, a_r, steps).
        std::vector<std::array<double, 3>> sample(LearnedManeuverSampler &sampler, double theta)
        {
            TreadedStateSpace::write({0, 0, theta, 0.7, 0.7}, state);
            const std::size_t count = sampler.sampleManeuverSet(state, slots);
            std::vector<std::array<double, 3>> set;
            for (std::size_t k = 0; k < count; ++k)
            {
                const double *u = slots[k].control->as<oc::RealVectorControlSpace::ControlType>()->values;
                set.push_back({u[0], u[1], static_cast<double>(slots[k].steps)});
            }
            return set;
        }

        /// The largest x (y when turned) any point of the 0.9 m x 0.6 m body reaches (at its corners) in the steps
        /// of `maneuver` (a_l, a_r, steps) from the last state sampled, while its position is within 2 m of the start.
        double reach(const std::array<double, 3> &maneuver)
        {
            const auto &si = problem.spaceInformation();
            ob::State *a = si->allocState(), *b = si->allocState();
            oc::Control *control = si->allocControl();
            double *u = control->as<oc::RealVectorControlSpace::ControlType>()->values;
            u[0] = maneuver[0];
            u[1] = maneuver[1];
            si->copyState(a, state);
            double most = -1e9;
            for (unsigned int i = 0; i < static_cast<unsigned int>(maneuver[2]); ++i)
            {
                si->getStatePropagator()->propagate(a, control, si->getPropagationStepSize(), b);
                std::swap(a, b);
                const TreadedState p = TreadedStateSpace::read(a);
                if (std::abs(p.x) >= 2 || std::abs(p.y) >= 2) break;
                const double along = turned ? p.y : p.x, heading = turned ? p.theta - M_PI_2 : p.theta;
                most = std::max(most, along + 0.45 * std::abs(std::cos(heading)) + 0.3 * std::abs(std::sin(heading)));
            }
            si->freeControl(control);
            si->freeState(a);
            si->freeState(b);
            return most;
        }

        TreadedVehicleProblem problem;
        bool turned;
        std::shared_ptr<const ManeuverNetworkModel> model;
        std::vector<std::unique_ptr<LearnedManeuverSampler>> samplers;  ///< unscreened, screened
        std::array<oc::Control *, 5> controls{};
        std::vector<Maneuver> slots{5};
        ob::State *state = nullptr;
    };
}  // namespace

void expectWallMembersScreened(double offset, bool robotFrame, bool turned);

TEST(CollisionScreenTest, NamesTheScreenedSamplers)
{
    ScreenFixture f(LearnedMode::All);
    EXPECT_EQ(f.samplers[0]->name(), "FC-All");
    EXPECT_EQ(f.samplers[1]->name(), "FC-All-Screened");
    EXPECT_EQ(learnedSamplerLabel(NetworkArchitecture::Conv, LearnedMode::Exploit, true), "Conv-Exploit-Screened");
    const std::vector<SamplerDescription> &catalog = samplerCatalog();
    for (const char *name : {"fc-exploit-screened", "fc-all-screened", "conv-exploit-screened", "conv-all-screened"})
        EXPECT_TRUE(std::any_of(catalog.begin(), catalog.end(),
                                [&](const SamplerDescription &d) { return d.name == name && d.learned; }))
            << name;
}

TEST(CollisionScreenTest, FacingFreeSpaceTheSetIsTheUnscreenedOne)
{
    for (LearnedMode mode : {LearnedMode::Exploit, LearnedMode::All})
    {
        ScreenFixture f(mode);
        const auto plain = f.sample(*f.samplers[0], 3.0);  // the wall behind: nothing within a second ahead
        const auto screened = f.sample(*f.samplers[1], 3.0);
        ASSERT_EQ(plain.size(), 5u);
        EXPECT_EQ(plain, screened);
        EXPECT_EQ(f.samplers[1]->screenedOut(), 0u);
        EXPECT_EQ(f.samplers[1]->informedMembers(5), mode == LearnedMode::Exploit ? 1u : 5u);
    }
}

TEST(CollisionScreenTest, MembersThatRunIntoTheWallBecomeRandomAndComeLast)
{
    // Centred on the robot, and centred 1.5 m ahead (the wall's cells are in both windows, with an edge at 0.5 m);
    // and a world-aligned window 1.5 m ahead of a robot facing +y, whose centre moves along y, not x.
    expectWallMembersScreened(0.0, true, false);
    expectWallMembersScreened(1.5, true, false);
    expectWallMembersScreened(1.5, false, true);
}

void expectWallMembersScreened(double offset, bool robotFrame, bool turned)
{
    SCOPED_TRACE("window offset " + std::to_string(offset) + (robotFrame ? ", robot frame" : ", world frame") +
                 (turned ? ", facing +y" : ", facing +x"));
    ScreenFixture f(LearnedMode::All, offset, robotFrame, turned);
    const double towardsWall = turned ? M_PI_2 : 0.0;
    const auto plain = f.sample(*f.samplers[0], towardsWall);
    EXPECT_EQ(f.samplers[0]->informedMembers(5), 5u) << "without the screen every network member is informed";
    const auto screened = f.sample(*f.samplers[1], towardsWall);
    ASSERT_EQ(screened.size(), 5u);
    const std::size_t informed = f.samplers[1]->informedMembers(5);
    EXPECT_EQ(informed + f.samplers[1]->screenedOut(), 5u);
    EXPECT_GT(f.samplers[1]->screenedOut(), 0u) << "at 0.7 m/s some network maneuver reaches the wall";
    // The informed members that are left keep the body short of the wall (x >= 0.5 m, the edge of its cells), and
    // they are network maneuvers of the unscreened set, in its order.
    const auto end = screened.begin() + static_cast<long>(informed);
    std::size_t next = 0;
    for (std::size_t k = 0; k < informed; ++k)
    {
        EXPECT_LT(f.reach(screened[k]), 0.5) << "informed member " << k;
        const auto it = std::find(plain.begin() + static_cast<long>(next), plain.end(), screened[k]);
        ASSERT_NE(it, plain.end()) << "informed member " << k << " is not one of the network's";
        next = static_cast<std::size_t>(it - plain.begin()) + 1;
    }
    // The network's members that were screened out put the body into the wall's cells.
    for (const auto &member : plain)
    {
        if (std::find(screened.begin(), end, member) == end)
        {
            EXPECT_GE(f.reach(member), 0.5) << "a screened maneuver of " << member[2] << " steps";
        }
    }
    // The members after the informed ones are random: none is one of the network's.
    for (auto it = end; it != screened.end(); ++it)
        EXPECT_EQ(std::find(plain.begin(), plain.end(), *it), plain.end()) << "member " << it - screened.begin();
    // The slots keep their own controls, only in another order.
    std::vector<oc::Control *> held;
    for (const Maneuver &slot : f.slots) held.push_back(slot.control);
    EXPECT_TRUE(std::is_permutation(held.begin(), held.end(), f.controls.begin(), f.controls.end()));
}

TEST(CollisionScreenTest, ExploitModeCountsAScreenedFirstMemberAsRandom)
{
    ScreenFixture f(LearnedMode::Exploit);
    const auto set = f.sample(*f.samplers[1], 0);
    const std::size_t informed = f.samplers[1]->informedMembers(5);
    EXPECT_LE(informed, 1u);
    EXPECT_EQ(informed + f.samplers[1]->screenedOut(), 1u);
    if (informed == 1)
    {
        EXPECT_LT(f.reach(set[0]), 0.5);
    }
    else
    {
        EXPECT_GE(f.reach(f.sample(*f.samplers[0], 0)[0]), 0.5) << "the network's u^0 was screened out";
    }
}
