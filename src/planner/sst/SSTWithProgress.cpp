#include "ompl_dirt/planner/sst/SSTWithProgress.h"

#include "ompl_dirt/planner/RunProperties.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    SSTWithProgress::SSTWithProgress(const oc::SpaceInformationPtr &si) : oc::SST(si)
    {
        addPlannerProgressProperty(properties::kBestCost.logName(),
                                   [this] { return std::to_string(bestDuration_.load()); });
    }

    SSTWithProgress::~SSTWithProgress()
    {
        freeWitnessMemory();
    }

    void SSTWithProgress::freeWitnessMemory()
    {
        if (!witnesses_)
            return;
        std::vector<Motion *> witnesses;
        witnesses_->list(witnesses);
        for (Motion *witness : witnesses)
        {
            if (witness->state_ != nullptr)
                si_->freeState(witness->state_);
            if (witness->control_ != nullptr)
                siC_->freeControl(witness->control_);
            witness->state_ = nullptr;
            witness->control_ = nullptr;
        }
    }

    void SSTWithProgress::clear()
    {
        freeWitnessMemory();
        oc::SST::clear();
        stats_ = SstStatistics();
        observedCost_ = std::numeric_limits<double>::infinity();
        bestDuration_.store(std::numeric_limits<double>::infinity());
    }

    void SSTWithProgress::observeSolution()
    {
        // prevSolutionCost_ stays infinite until SST has an exact solution (approximate ones leave it alone) and
        // changes exactly when SST replaces its solution.
        const double cost = prevSolutionCost_.value();
        if (cost == observedCost_ || !std::isfinite(cost))
            return;
        observedCost_ = cost;
        const unsigned long long steps =
            std::accumulate(prevSolutionSteps_.begin(), prevSolutionSteps_.end(), 0ULL);
        const double duration = static_cast<double>(steps) * siC_->getPropagationStepSize();
        const double now = stats_.planningTime + ompl::time::seconds(ompl::time::now() - solveStart_);
        // The solution was found in the iteration counted last (iterations are counted when they start).
        stats_.recordSolution(std::max(1ULL, stats_.iterations), now, duration);
        bestDuration_.store(duration);
    }

    ob::PlannerStatus SSTWithProgress::solve(const ob::PlannerTerminationCondition &ptc)
    {
        solveStart_ = ompl::time::now();
        // SST evaluates this once at the head of every loop iteration: between iterations, on this thread.
        const ob::PlannerTerminationCondition observed([this, &ptc] {
            observeSolution();
            if (ptc)
                return true;
            ++stats_.iterations;
            return false;
        });
        const ob::PlannerStatus status = oc::SST::solve(observed);
        observeSolution();  // SST leaves its loop without asking again when the objective is satisfied
        stats_.planningTime += ompl::time::seconds(ompl::time::now() - solveStart_);
        return status;
    }

    void SSTWithProgress::getPlannerData(ob::PlannerData &data) const
    {
        oc::SST::getPlannerData(data);
        stats_.writeProperties(data.properties);
    }
}  // namespace ompl_dirt
