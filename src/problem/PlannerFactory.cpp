#include "ompl_dirt/problem/PlannerFactory.h"

namespace ompl_dirt
{
    std::shared_ptr<DIRT> makeDirt(const TreadedVehicleProblem &problem)
    {
        auto dirt = std::make_shared<DIRT>(problem.spaceInformation());
        dirt->setHeuristic([&problem](const ompl::base::State *s) { return problem.heuristic(s); });
        dirt->setPlanarRegionMetric([](const ompl::base::State *s) {
            const TreadedState t = TreadedStateSpace::read(s);
            return std::array<double, 2>{t.x, t.y};
        });
        return dirt;
    }
}  // namespace ompl_dirt
