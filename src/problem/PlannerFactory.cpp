#include "ompl_dirt/problem/PlannerFactory.h"

namespace ompl_dirt
{
    std::shared_ptr<DIRT> makeDirt(const TreadedVehicleProblem &problem)
    {
        auto dirt = std::make_shared<DIRT>(problem.spaceInformation());
        dirt->setHeuristic([&problem](const ompl::base::State *s) { return problem.heuristic(s); });
        dirt->setPlanarRegionMetric(treadedPosition);
        dirt->registerManeuverSampler("curated", curatedSamplerAllocator(problem));
        return dirt;
    }

    std::array<double, 2> treadedPosition(const ompl::base::State *state)
    {
        const TreadedState t = TreadedStateSpace::read(state);
        return {t.x, t.y};
    }

    ManeuverSamplerAllocator curatedSamplerAllocator(const TreadedVehicleProblem &problem,
                                                     const CuratedSamplerOptions &options)
    {
        return curatedSamplerAllocator([&problem](const ompl::base::State *s) { return problem.heuristic(s); },
                                       treadedPosition, options);
    }
}  // namespace ompl_dirt
