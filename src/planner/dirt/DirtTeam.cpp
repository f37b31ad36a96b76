// DIRT with several trees (threads > 1): the trees of the team, the rounds they grow in, the best cost they share
// between rounds, and their statistics as one planner's.

#include "ompl_dirt/planner/dirt/DIRT.h"

#include "DirtTree.h"
#include "../Infinity.h"
#include "ompl_dirt/planner/ProcessMemory.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <functional>
#include <thread>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        /**
           Runs one task on n workers at once, round after round: worker 0 is the caller, the others are threads of
           its own that live as long as the object and wait between rounds. run() returns when every worker has
           finished the round. Not copyable.
        */
        class RoundRunner
        {
        public:
            using Task = std::function<void(unsigned int worker)>;

            explicit RoundRunner(unsigned int workers)
            {
                for (unsigned int k = 1; k < workers; ++k)
                    threads_.emplace_back([this, k] { serve(k); });
            }
            ~RoundRunner()
            {
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    stopping_ = true;
                }
                start_.notify_all();
                for (std::thread &thread : threads_)
                    thread.join();
            }
            RoundRunner(const RoundRunner &) = delete;
            RoundRunner &operator=(const RoundRunner &) = delete;

            /// `task` must not throw.
            void run(const Task &task)
            {
                {
                    std::lock_guard<std::mutex> lock(mutex_);
                    task_ = &task;
                    running_ = threads_.size();
                    ++round_;
                }
                start_.notify_all();
                task(0);
                std::unique_lock<std::mutex> lock(mutex_);
                done_.wait(lock, [this] { return running_ == 0; });
            }

        private:
            void serve(unsigned int worker)
            {
                unsigned long long served = 0;
                for (;;)
                {
                    const Task *task = nullptr;
                    {
                        std::unique_lock<std::mutex> lock(mutex_);
                        start_.wait(lock, [&] { return stopping_ || round_ != served; });
                        if (stopping_)
                            return;
                        served = round_;
                        task = task_;
                    }
                    (*task)(worker);
                    {
                        std::lock_guard<std::mutex> lock(mutex_);
                        --running_;
                    }
                    done_.notify_one();
                }
            }

            std::vector<std::thread> threads_;
            std::mutex mutex_;
            std::condition_variable start_, done_;
            const Task *task_ = nullptr;
            unsigned long long round_ = 0;
            std::size_t running_ = 0;
            bool stopping_ = false;
        };
    }  // namespace

    void DIRT::copySettingsTo(DIRT &member) const
    {
        // The settings a tree may change between two solve() calls without being cleared; copied as fields, since
        // several setters reset a choice flag. Not threads, nor the iteration budget, which the team divides.
        member.blossomNumber_ = blossomNumber_;
        member.pruning_ = pruning_;
        member.goalPruningExemption_ = goalPruningExemption_;
        member.goalBias_ = goalBias_;
        member.goalBiasChosen_ = goalBiasChosen_;
        member.informedSampling_ = informedSampling_;
        member.directInformedSampling_ = directInformedSampling_;
        member.cheapestSelection_ = cheapestSelection_;
        member.refinementShare_ = refinementShare_;
        member.stateCostSelection_ = stateCostSelection_;
        member.boundedCandidates_ = boundedCandidates_;
        member.fOrderedBlossoms_ = fOrderedBlossoms_;
        member.goalTruncation_ = goalTruncation_;
        member.goalReachTime_ = goalReachTime_;
        member.regionIndex_ = regionIndex_;
        member.costToCome_ = costToCome_;
        member.informedSampler_ = informedSampler_;
    }

    std::unique_ptr<DIRT> DIRT::makeTeamMember()
    {
        auto member = std::make_unique<DIRT>(std::static_pointer_cast<oc::SpaceInformation>(si_));
        member->setName(getName());  // the solutions it publishes are this planner's
        copySettingsTo(*member);
        // The settings whose setters clear the planner (and with it the team): the same for the tree's life.
        member->optimizeObjective_ = optimizeObjective_;
        member->optimizeObjectiveChosen_ = optimizeObjectiveChosen_;
        member->heuristic_ = heuristic_;
        member->regionMetric_ = regionMetric_;
        member->dominanceClass_ = dominanceClass_;
        member->projection_ = projection_;
        member->cellSize_ = cellSize_;
        member->samplerAllocator_ = samplerAllocator_;
        member->samplers_ = samplers_;
        member->samplerName_ = samplerName_;
        member->leader_ = this;
        member->setProblemDefinition(pdef_);
        member->setup();
        return member;
    }

    ob::PlannerStatus DIRT::solveWithTeam(const ob::PlannerTerminationCondition &ptc)
    {
        solveStart_ = ompl::time::now();
        if (team_.empty())
            for (unsigned int k = 0; k < threads_; ++k)
                team_.push_back(makeTeamMember());
        // One after another: each tree draws its random streams from OMPL's seed sequence in the same order in
        // every run, and times its solutions from this call's start, as this planner does.
        for (const auto &member : team_)
        {
            copySettingsTo(*member);
            member->solveStart_ = solveStart_;
            member->stats_.planningTime = stats_.planningTime;
            if (!member->beginSolve())
                return ob::PlannerStatus::INVALID_START;
        }
        costDescription_ = team_.front()->costDescription_;
        runTeamRounds(ptc);
        const ob::PlannerStatus status = finishTeam();
        stats_.planningTime += ompl::time::seconds(ompl::time::now() - solveStart_);
        stats_.peakResidentMemory = std::max(stats_.peakResidentMemory, peakResidentMemoryMiB().value_or(0.0));
        mergeTeamStatistics();
        return status;
    }

    void DIRT::runTeamRounds(const ob::PlannerTerminationCondition &ptc)
    {
        // This call's iteration budget, divided among the trees (0: none).
        std::vector<unsigned long long> budget(threads_, 0);
        for (unsigned int k = 0; k < threads_; ++k)
            budget[k] = maxIterations_ / threads_ + (k < maxIterations_ % threads_ ? 1 : 0);
        std::vector<std::exception_ptr> failures(threads_);
        // Only the calling thread evaluates the caller's condition (OMPL's conditions are not all safe to evaluate
        // from several threads); the other trees stop when it has fired.
        std::atomic<bool> stopped{false};
        const ob::PlannerTerminationCondition first([&] {
            if (!ptc())
                return false;
            stopped.store(true, std::memory_order_relaxed);
            return true;
        });
        const ob::PlannerTerminationCondition others([&] { return stopped.load(std::memory_order_relaxed); });
        const RoundRunner::Task round = [&](unsigned int k) {
            unsigned long long iterations = kTeamRoundIterations;
            if (maxIterations_ > 0)
            {
                iterations = std::min(iterations, budget[k]);
                budget[k] -= iterations;
                if (iterations == 0)
                    return;
            }
            try
            {
                team_[k]->iterate(k == 0 ? first : others, iterations);
            }
            catch (...)
            {
                failures[k] = std::current_exception();
            }
        };
        const ob::OptimizationObjectivePtr &objective = team_.front()->objective_;
        RoundRunner runner(threads_);
        for (;;)
        {
            runner.run(round);
            for (const std::exception_ptr &failure : failures)
                if (failure)
                    std::rethrow_exception(failure);
            double best = kInfinity;
            unsigned long long iterations = 0;
            for (const auto &member : team_)
            {
                best = std::min(best, member->bestCost_);
                iterations += member->stats_.iterations;
            }
            for (const auto &member : team_)
                member->shareBound(best);
            progressIterations_.store(iterations, std::memory_order_relaxed);
            const bool budgetLeft =
                maxIterations_ == 0 || std::any_of(budget.begin(), budget.end(), [](auto b) { return b > 0; });
            const bool satisfied = objective && best < kInfinity && objective->isSatisfied(ob::Cost(best));
            if (stopped.load(std::memory_order_relaxed) || ptc || !budgetLeft || satisfied)
                break;
        }
    }

    ob::PlannerStatus DIRT::finishTeam()
    {
        // An approximate solution only when no tree has an exact one: each tree offers its nearest node then.
        const bool exact = std::any_of(team_.begin(), team_.end(),
                                       [](const auto &member) { return member->tree_->bestGoal() != nullptr; });
        ob::PlannerStatus status = exact ? ob::PlannerStatus::EXACT_SOLUTION : ob::PlannerStatus::TIMEOUT;
        for (const auto &member : team_)
        {
            if (exact)
            {
                member->updateNodeCounts();
                continue;
            }
            if (member->finishSolve() == ob::PlannerStatus::APPROXIMATE_SOLUTION)
                status = ob::PlannerStatus::APPROXIMATE_SOLUTION;
        }
        return status;
    }

    void DIRT::shareBound(double bound)
    {
        // Called between rounds. A better cost of another tree bounds this one as its own would.
        if (!(bound < costBound()))
            return;
        sharedBound_ = bound;
        tree_->branchAndBound(bound);
    }

    void DIRT::recordTeamSolution(unsigned long long ownIterations, double time, double cost)
    {
        // Called by the team's trees, from their threads. The trees advance in step, so the team's iterations when
        // one tree is at ownIterations are about threads_ times that.
        std::lock_guard<std::mutex> lock(teamMutex_);
        if (!(cost < stats_.bestSolutionCost))
            return;
        stats_.recordSolution(ownIterations * threads_, time, cost);
        progressBestCost_.store(cost, std::memory_order_relaxed);
    }

    void DIRT::mergeTeamStatistics()
    {
        // The solution record is the team's own (recordTeamSolution()); the counts are the trees' sums.
        DirtStatistics merged;
        static_cast<SolutionStatistics &>(merged) = stats_;
        merged.peakResidentMemory = stats_.peakResidentMemory;
        merged.iterations = 0;
        for (const auto &member : team_)
            merged.addTreeCounts(member->stats_);
        stats_ = merged;
    }
}  // namespace ompl_dirt
