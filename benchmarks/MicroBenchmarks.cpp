// Kernels of the planning loop on the treaded vehicle: one propagation step, one 27-step maneuver,
// one validity check (FCL alone and with the distance-grid pre-check; on the box worlds and on two maps, at random
// poses within their free space).
// Run: build/benchmarks/ompl_dirt_microbenchmarks [--benchmark_min_time=0.2]
#include "ompl_dirt/learning/LocalMaps.h"
#include "ompl_dirt/learning/ManeuverNetwork.h"
#include "ompl_dirt/problem/PlannerFactory.h"
#include "ompl_dirt/problem/Seeding.h"
#include "ompl_dirt/problem/TreadedTimeBounds.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/samplers/CuratedManeuverSampler.h"
#include "ompl_dirt/samplers/LearnedManeuverSampler.h"
#include "ompl_dirt/world/RandomWorldGenerator.h"

#include <benchmark/benchmark.h>
#include <ompl/util/Console.h>

#include <random>
#include <vector>

namespace
{
    using namespace ompl_dirt;

    World worldByIndex(int index)
    {
        switch (index)
        {
            case 0:
                return defaultWorld("Greedy");
            case 1:
                return defaultWorld("Explore");
            case 2:
                return generateRandomWorld(7, 0);
            case 4:
            {
                // nav2's tb3_sandbox test map: an arena of 4 x 4 m amid unknown cells (blocked).
                World sandbox = loadWorld(std::string(OMPL_DIRT_SOURCE_DIR) + "/tests/data/maps/tb3_sandbox.yaml");
                setStart(sandbox, -1.7, 0.55, 0.0);
                setGoal(sandbox, {1.9, 0.55}, 0.4);
                return sandbox;
            }
            default:
            {
                // The shipped map, from its west aisle to its east end (the same as the unit tests').
                World depot = loadWorld(std::string(OMPL_DIRT_SOURCE_DIR) + "/maps/depot.yaml");
                setStart(depot, 2.5, 7.5, 0.0);
                setGoal(depot, {27.5, 7.5}, 0.5);
                return depot;
            }
        }
    }

    const char *worldLabel(int index)
    {
        return index == 0 ? "Greedy" : index == 1 ? "Explore" : index == 2 ? "Random(7,0)" : index == 3 ? "depot map"
                                                                                                : "tb3_sandbox map";
    }

    /// A problem, a random control and a start state moving at a typical speed.
    struct PropagationFixture
    {
        TreadedVehicleProblem problem{defaultWorld("Greedy")};
        ompl::base::State *from = problem.spaceInformation()->allocState();
        ompl::base::State *to = problem.spaceInformation()->allocState();
        ompl::control::Control *control = problem.spaceInformation()->allocControl();

        PropagationFixture()
        {
            TreadedStateSpace::write({0, 0, 0.3, 0.4, 0.5}, from);
            double *u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
            u[0] = 0.13;
            u[1] = -0.07;
        }
        ~PropagationFixture()
        {
            problem.spaceInformation()->freeState(from);
            problem.spaceInformation()->freeState(to);
            problem.spaceInformation()->freeControl(control);
        }
    };

    void BM_PropagateOneStep(benchmark::State &bm)
    {
        PropagationFixture f;
        const auto &propagator = f.problem.spaceInformation()->getStatePropagator();
        for (auto _ : bm)
        {
            propagator->propagate(f.from, f.control, 0.1, f.to);
            benchmark::DoNotOptimize(f.to);
        }
    }
    BENCHMARK(BM_PropagateOneStep);

    void BM_PropagateManeuver27Steps(benchmark::State &bm)
    {
        PropagationFixture f;
        for (auto _ : bm)
        {
            f.problem.spaceInformation()->propagate(f.from, f.control, 27, f.to);
            benchmark::DoNotOptimize(f.to);
        }
    }
    BENCHMARK(BM_PropagateManeuver27Steps);

    void BM_PropagateManeuver27StepsWhileValid(benchmark::State &bm)
    {
        PropagationFixture f;
        for (auto _ : bm)
        {
            benchmark::DoNotOptimize(f.problem.spaceInformation()->propagateWhileValid(f.from, f.control, 27, f.to));
        }
    }
    BENCHMARK(BM_PropagateManeuver27StepsWhileValid);

    /// Where a world's free space lies: its bounds, or on a map the smallest rectangle holding its free cells (the
    /// depot's is the whole map; the sandbox's the arena within the unknown cells around it).
    AxisAlignedBounds freeSpaceBounds(const World &world)
    {
        if (!world.grid)
            return {world.xMin, world.yMin, world.xMax, world.yMax};
        const OccupancyGrid &grid = *world.grid;
        AxisAlignedBounds area{world.xMax, world.yMax, world.xMin, world.yMin};
        for (int j = 0; j < grid.height(); ++j)
            for (int i = 0; i < grid.width(); ++i)
                if (!grid.blocked(i, j))
                {
                    const double x = grid.origin().x + i * grid.resolution(), y = grid.origin().y + j * grid.resolution();
                    area = {std::min(area.xMin, x), std::min(area.yMin, y), std::max(area.xMax, x + grid.resolution()),
                            std::max(area.yMax, y + grid.resolution())};
                }
        return area;
    }

    /// Poses uniformly in the world's free space bounds, fixed seed.
    std::vector<std::array<double, 3>> randomPoses(const World &world, std::size_t count)
    {
        const AxisAlignedBounds area = freeSpaceBounds(world);
        std::mt19937 rng(42);
        std::uniform_real_distribution<double> ux(area.xMin, area.xMax), uy(area.yMin, area.yMax), ut(-M_PI, M_PI);
        std::vector<std::array<double, 3>> poses(count);
        for (auto &p : poses)
            p = {ux(rng), uy(rng), ut(rng)};
        return poses;
    }

    template <bool withGrid>
    void BM_ValidityCheck(benchmark::State &bm)
    {
        const World world = worldByIndex(static_cast<int>(bm.range(0)));
        TreadedVehicleProblem problem(world);
        const WorldValidityChecker &checker = problem.validityChecker();
        const auto poses = randomPoses(world, 4096);
        std::size_t i = 0, valid = 0;
        for (auto _ : bm)
        {
            const auto &p = poses[i++ & 4095];
            valid += withGrid ? checker.isPoseValid(p[0], p[1], p[2]) : checker.isPoseValidFclOnly(p[0], p[1], p[2]);
        }
        benchmark::DoNotOptimize(valid);
        bm.SetLabel(worldLabel(static_cast<int>(bm.range(0))));
        if (withGrid)
        {
            const auto &c = checker.counters();
            bm.counters["grid_decided"] = static_cast<double>(c.gridFree + c.gridCollision) / c.calls;
        }
    }
    // range(0) = 3 and 4 are the depot and tb3_sandbox maps: "FclOnly" is then the exact rectangle-versus-cells test
    // alone.
    BENCHMARK_TEMPLATE(BM_ValidityCheck, false)->Name("BM_ValidityCheck_FclOnly")->DenseRange(0, 4);
    BENCHMARK_TEMPLATE(BM_ValidityCheck, true)->Name("BM_ValidityCheck_GridThenFcl")->DenseRange(0, 4);
    /// One curated set (M = 1000, N = 4) from random valid states of a world; range(0) picks the world,
    /// range(1) = 1 for exact step-by-step rollouts. Reports the per-phase breakdown as counters (us per set).
    void BM_CuratedSet(benchmark::State &bm)
    {
        const World world = worldByIndex(static_cast<int>(bm.range(0)));
        TreadedVehicleProblem problem(world);
        const auto &si = problem.spaceInformation();
        CuratedSamplerOptions options;
        options.exactRollouts = bm.range(1) != 0;
        CuratedManeuverSampler sampler(si.get(), [&problem](const ompl::base::State *s) { return problem.heuristic(s); },
                                       treadedPosition, options);
        sampler.setLocalSeed(3);
        std::vector<ompl::base::State *> states;
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> ux(world.xMin, world.xMax), uy(world.yMin, world.yMax),
            ut(-M_PI, M_PI), uv(-0.7, 0.7);
        while (states.size() < 64)
        {
            ompl::base::State *s = si->allocState();
            TreadedStateSpace::write({ux(rng), uy(rng), ut(rng), uv(rng), uv(rng)}, s);
            if (si->isValid(s))
                states.push_back(s);
            else
                si->freeState(s);
        }
        std::vector<ompl::control::Control *> controls(5);
        std::vector<Maneuver> slots(5);
        for (std::size_t k = 0; k < 5; ++k)
            slots[k] = {controls[k] = si->allocControl(), 0};
        std::size_t i = 0, total = 0;
        sampler.setTimingEnabled(true);
        for (auto _ : bm)
            total += sampler.sampleManeuverSet(states[i++ % states.size()], slots);
        const CurationTimings &t = sampler.timings();
        const double perSet = 1e6 / static_cast<double>(t.sets);
        bm.counters["set_size"] = static_cast<double>(total) / static_cast<double>(t.sets);
        bm.counters["sampling_us"] = t.sampling * perSet;
        bm.counters["propagation_us"] = t.propagation * perSet;
        bm.counters["validity_us"] = t.validity * perSet;
        bm.counters["dispersion_us"] = t.dispersion * perSet;
        bm.counters["validity_checks"] = static_cast<double>(t.validityChecks) / static_cast<double>(t.sets);
        bm.SetLabel(std::string(worldLabel(static_cast<int>(bm.range(0)))) + (options.exactRollouts ? " exact" : ""));
        for (auto *c : controls)
            si->freeControl(c);
        for (auto *s : states)
            si->freeState(s);
    }
    BENCHMARK(BM_CuratedSet)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMicrosecond);

    /// One local-map extraction (o_local and h_local, N x N each, robot frame, 0.25 m cells) at random poses of
    /// the random world; range(0) = N. The raster is built once, outside the timed loop.
    void BM_LocalMapExtract(benchmark::State &bm)
    {
        const World world = worldByIndex(2);
        LocalMapParameters parameters;
        parameters.size = static_cast<std::uint32_t>(bm.range(0));
        const LocalMapExtractor extractor(world, parameters, maxPlanarSpeed(TreadedVehicleParameters{}));
        const auto poses = randomPoses(world, 4096);
        std::vector<float> occupancy(parameters.size * parameters.size), heuristic(occupancy.size());
        std::size_t i = 0;
        for (auto _ : bm)
        {
            const auto &p = poses[i++ & 4095];
            extractor.extract({p[0], p[1], p[2], 0.3, 0.4}, occupancy.data(), heuristic.data());
            benchmark::DoNotOptimize(occupancy.data());
            benchmark::DoNotOptimize(heuristic.data());
            benchmark::ClobberMemory();
        }
        bm.SetLabel(worldLabel(2));
        bm.counters["time_per_cell"] = benchmark::Counter(static_cast<double>(occupancy.size()),
                                                        benchmark::Counter::kIsIterationInvariantRate |
                                                            benchmark::Counter::kInvert);
    }
    BENCHMARK(BM_LocalMapExtract)->Arg(16)->Arg(32)->Unit(benchmark::kMicrosecond);

    /// Inference of a whole set of 5 maneuvers, one sample, one thread, random weights (the cost does not depend
    /// on them): range(0) = 0 FC / 1 Conv, range(1) = N. Inputs cycle through 64 random samples.
    void BM_NetworkForward(benchmark::State &bm)
    {
        ModelConfig config;
        config.architecture = bm.range(0) == 0 ? NetworkArchitecture::FC : NetworkArchitecture::Conv;
        config.maps.size = static_cast<std::uint32_t>(bm.range(1));
        ManeuverNetwork network(std::make_shared<const ManeuverNetworkModel>(randomModel(config, 1)));
        std::mt19937 rng(3);
        std::uniform_real_distribution<float> unit(-1, 1);
        std::vector<float> inputs(64 * (config.stateFeatures + 2 * config.mapCells())), out(15);
        for (float &v : inputs)
            v = unit(rng);
        const std::size_t stride = config.stateFeatures + 2 * config.mapCells();
        std::size_t i = 0;
        for (auto _ : bm)
        {
            const float *in = inputs.data() + stride * (i++ & 63);
            network.forward(in, in + config.stateFeatures, in + config.stateFeatures + config.mapCells(), out.data(),
                            5);
            benchmark::DoNotOptimize(out.data());
            benchmark::ClobberMemory();
        }
        bm.SetLabel(architectureName(config.architecture) + " N=" + std::to_string(config.maps.size));
    }
    BENCHMARK(BM_NetworkForward)
        ->ArgsProduct({{0, 1}, {16, 24, 32}})
        ->Repetitions(5)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMicrosecond);

    /// What the sampler costs for one learned set on Greedy: local maps + forward + controls (+ the screen).
    /// range(0) = 0 FC / 1 Conv, range(1) = 0 Exploit / 1 All, range(2) = 1 with the collision screen, range(3) = the
    /// maps of model format 1's shipped models (0: 16 x 16 cells of 0.25 m about the robot) or of the v2 models (1:
    /// 24 x 24 cells of 0.25 m centred 1.5 m ahead, models/README.md).
    void runLearnedSet(benchmark::State &bm, bool endStates)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        ModelConfig config;
        config.architecture = bm.range(0) == 0 ? NetworkArchitecture::FC : NetworkArchitecture::Conv;
        if (bm.range(3) != 0)
        {
            config.maps.size = 24;
            config.maps.forwardOffset = 1.5;
            config.maps.heuristicCap = 80;
        }
        LearnedSamplerOptions options;
        options.collisionScreen = bm.range(2) != 0;  // the collision screen's roll-outs
        LearnedManeuverSampler sampler(problem.spaceInformation().get(), problem.world(),
                                       std::make_shared<const ManeuverNetworkModel>(randomModel(config, 1)),
                                       bm.range(1) == 0 ? LearnedMode::Exploit : LearnedMode::All,
                                       maxPlanarSpeed(problem.options().vehicle), options);
        sampler.setHandsRollouts(!endStates || bm.range(4) != 0);
        const auto &si = problem.spaceInformation();
        std::vector<ompl::control::Control *> controls;
        std::vector<Maneuver> slots;
        for (int k = 0; k < 5; ++k)
        {
            controls.push_back(si->allocControl());
            slots.push_back({controls.back(), 0});
        }
        ompl::base::State *state = si->allocState(), *end = si->allocState();
        const auto poses = randomPoses(problem.world(), 4096);
        std::size_t i = 0;
        for (auto _ : bm)
        {
            const auto &p = poses[i++ & 4095];
            TreadedStateSpace::write({p[0], p[1], p[2], 0.3, 0.4}, state);
            const std::size_t count = sampler.sampleManeuverSet(state, slots);
            benchmark::DoNotOptimize(count);
            for (std::size_t k = 0; endStates && k < count; ++k)
            {
                // DIRT's giveManeuverSet(): a handed member's end state is read, any other one's propagated.
                if (slots[k].rollout != nullptr)
                    si->copyState(end, slots[k].rollout[slots[k].steps - 1]);
                else
                    si->propagate(state, slots[k].control, static_cast<int>(slots[k].steps), end);
                benchmark::DoNotOptimize(end);
            }
        }
        bm.SetLabel(sampler.name() + " N=" + std::to_string(config.maps.size));
        for (auto *c : controls)
            si->freeControl(c);
        si->freeState(state);
        si->freeState(end);
    }

    void BM_LearnedSet(benchmark::State &bm)
    {
        runLearnedSet(bm, false);
    }
    BENCHMARK(BM_LearnedSet)->ArgsProduct({{0, 1}, {0, 1}, {0, 1}, {0, 1}})->Unit(benchmark::kMicrosecond);

    /// BM_LearnedSet and the end states DIRT then needs: propagated for every member the sampler did not roll out,
    /// read from the roll-outs the collision screen hands (Maneuver::rollout). What a set costs DIRT. range(4) = 0:
    /// the sampler hands no roll-out (setHandsRollouts(false)), every member is propagated again.
    void BM_LearnedSetWithEndStates(benchmark::State &bm)
    {
        runLearnedSet(bm, true);
    }
    BENCHMARK(BM_LearnedSetWithEndStates)
        ->ArgsProduct({{0, 1}, {1}, {0, 1}, {1}, {0, 1}})
        ->Unit(benchmark::kMicrosecond);
    /// 20,000 DIRT-Random iterations on a world, with the planar grid index (range(1) = 0) or OMPL's GNAT under
    /// the same planar metric (range(1) = 1): what node removal on pruning costs in each.
    void BM_DirtIterations(benchmark::State &bm)
    {
        const World world = worldByIndex(static_cast<int>(bm.range(0)));
        const bool gnat = bm.range(1) != 0;
        unsigned long long iterations = 0, freed = 0;
        double planning = 0;
        for (auto _ : bm)
        {
            reseedOmpl(1);
            TreadedVehicleProblem problem(world);
            auto dirt = makeDirt(problem);
            if (gnat)
                dirt->setRegionMetric(TreadedVehicleProblem::planarDistance);
            dirt->setMaxIterations(20000);
            problem.setup().setPlanner(dirt);
            problem.setup().solve(ompl::base::plannerNonTerminatingCondition());
            iterations += dirt->statistics().iterations;
            freed += dirt->statistics().freedNodes + dirt->statistics().inactiveNodes;
            planning += dirt->statistics().planningTime;
        }
        bm.counters["iterations_per_s"] = static_cast<double>(iterations) / planning;
        bm.counters["removed_nodes_per_run"] = static_cast<double>(freed) / static_cast<double>(bm.iterations());
        bm.SetLabel(std::string(worldLabel(static_cast<int>(bm.range(0)))) + (gnat ? " GNAT" : " planar grid"));
    }
    BENCHMARK(BM_DirtIterations)->ArgsProduct({{0, 1}, {0, 1}})->Unit(benchmark::kMillisecond)->Iterations(3);

    /// The wavefront of the treaded vehicle's heuristic: built once per problem, before planning.
    void BM_WavefrontDistance(benchmark::State &bm)
    {
        const World world = worldByIndex(static_cast<int>(bm.range(0)));
        std::size_t cells = 0;
        for (auto _ : bm)
        {
            const WavefrontDistance wave(world, world.goalCentre, world.goalRadius);
            cells = wave.cells();
            benchmark::DoNotOptimize(wave.distance(world.startX, world.startY));
        }
        bm.counters["cells"] = static_cast<double>(cells);
        bm.SetLabel(worldLabel(static_cast<int>(bm.range(0))));
    }
    BENCHMARK(BM_WavefrontDistance)->DenseRange(0, 2)->Unit(benchmark::kMillisecond);

    /// One evaluation of DIRT's heuristic on the treaded vehicle: the paper's, and the wavefront and acceleration
    /// bounds, at random states of the world.
    void BM_TimeBoundsCostToGo(benchmark::State &bm)
    {
        const World world = worldByIndex(1);
        TreadedVehicleProblem problem(world);
        const TreadedTimeBounds bounds(problem, {bm.range(0) != 0, bm.range(1) != 0});
        auto sampler = problem.spaceInformation()->allocStateSampler();
        std::vector<ompl::base::State *> states(256);
        reseedOmpl(3);
        for (auto &s : states)
        {
            s = problem.spaceInformation()->allocState();
            sampler->sampleUniform(s);
        }
        std::size_t i = 0;
        for (auto _ : bm)
            benchmark::DoNotOptimize(bounds.costToGo(states[i++ & 255]));
        for (auto *s : states)
            problem.spaceInformation()->freeState(s);
        bm.SetLabel(std::string(bm.range(0) ? "wavefront" : "straight line") + (bm.range(1) ? " + acceleration" : ""));
    }
    BENCHMARK(BM_TimeBoundsCostToGo)->ArgsProduct({{0, 1}, {0, 1}});
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
