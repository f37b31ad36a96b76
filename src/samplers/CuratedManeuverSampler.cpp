#include "ompl_dirt/samplers/CuratedManeuverSampler.h"

#include <ompl/util/Exception.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        using Clock = std::chrono::steady_clock;

        /// Adds the time since `start` to `total` when timing is on, and restarts `start`.
        void lap(bool enabled, Clock::time_point &start, double &total)
        {
            if (!enabled)
                return;
            const Clock::time_point now = Clock::now();
            total += std::chrono::duration<double>(now - start).count();
            start = now;
        }
    }  // namespace

    void CuratedSamplerOptions::validate() const
    {
        if (candidates < 1)
            throw ompl::Exception("CuratedSamplerOptions", "candidates (M) must be at least 1");
        if (trajectoryPoints < 2)
            throw ompl::Exception("CuratedSamplerOptions", "trajectoryPoints must be at least 2");
        if (maxSteps != 0 && minSteps > maxSteps)
            throw ompl::Exception("CuratedSamplerOptions", "minSteps must not exceed maxSteps");
    }

    namespace
    {
        double length(double dx, double dy)
        {
            return std::sqrt(dx * dx + dy * dy);  // not hypot: no overflow at workspace scales, several times faster
        }

        /// Lengths of the n - 1 pieces between consecutive samples.
        void pieceLengths(const double *samples, unsigned int n, double *out)
        {
            for (unsigned int j = 1; j < n; ++j)
                out[j - 1] = length(samples[2 * j] - samples[2 * j - 2], samples[2 * j + 1] - samples[2 * j - 1]);
        }

        /// trajectoryDistance() with the piece lengths of both trajectories precomputed.
        double distanceWithPieces(const double *a, const double *piecesA, const double *b, const double *piecesB,
                                  unsigned int n)
        {
            double sum = 0.0;
            double gapPrevious = length(a[0] - b[0], a[1] - b[1]);
            for (unsigned int j = 1; j < n; ++j)
            {
                const double gap = length(a[2 * j] - b[2 * j], a[2 * j + 1] - b[2 * j + 1]);
                sum += (gap + gapPrevious) * (piecesA[j - 1] + piecesB[j - 1]);
                gapPrevious = gap;
            }
            return 0.25 * sum;
        }
    }  // namespace

    double trajectoryDistance(const double *a, const double *b, unsigned int n)
    {
        if (n < 2)
            return 0.0;
        std::vector<double> piecesA(n - 1), piecesB(n - 1);
        pieceLengths(a, n, piecesA.data());
        pieceLengths(b, n, piecesB.data());
        return distanceWithPieces(a, piecesA.data(), b, piecesB.data(), n);
    }

    CuratedManeuverSampler::CuratedManeuverSampler(const oc::SpaceInformation *si, HeuristicFn heuristic,
                                                   WorkspaceProjectionFn projection,
                                                   const CuratedSamplerOptions &options)
      : ManeuverSampler(si)
      , heuristic_(std::move(heuristic))
      , projection_(std::move(projection))
      , options_(options)
      , rollouts_(si, options.exploratory + 1, options.maxSteps != 0 ? options.maxSteps : si->getMaxControlDuration())
      , rolloutOwner_(options.exploratory + 1, 0)
    {
        options_.validate();
        if (!heuristic_ || !projection_)
            throw ompl::Exception("CuratedManeuverSampler", "needs a heuristic and a workspace projection");
        minSteps_ = options_.minSteps != 0 ? options_.minSteps : si->getMinControlDuration();
        maxSteps_ = options_.maxSteps != 0 ? options_.maxSteps : si->getMaxControlDuration();
        if (minSteps_ > maxSteps_ || minSteps_ < 1)
            throw ompl::Exception("CuratedManeuverSampler", "inconsistent candidate step range");
        const std::size_t m = options_.candidates;
        controls_.resize(m);
        for (oc::Control *&c : controls_)
            c = si->allocControl();
        steps_.resize(m);
        score_.resize(m);
        samples_.resize(m * options_.trajectoryPoints * 2);
        pieces_.resize(m * (options_.trajectoryPoints - 1));
        validity_.resize(m);
        minDistance_.resize(m);
        chosen_.reserve(options_.exploratory + 1);
        work_ = si->allocState();
        next_ = si->allocState();
        scratch_ = si->allocState();
    }

    CuratedManeuverSampler::~CuratedManeuverSampler()
    {
        for (oc::Control *c : controls_)
            siC_->freeControl(c);
        siC_->freeState(work_);
        siC_->freeState(next_);
        siC_->freeState(scratch_);
    }

    void CuratedManeuverSampler::rollOutCandidates(const ob::State *state, const ob::State *target)
    {
        Clock::time_point start = timing_ ? Clock::now() : Clock::time_point();
        const unsigned int n = options_.trajectoryPoints;
        for (std::size_t i = 0; i < controls_.size(); ++i)
        {
            sampleControl(controls_[i]);
            steps_[i] = static_cast<unsigned int>(rng_.uniformInt(static_cast<int>(minSteps_), static_cast<int>(maxSteps_)));
        }
        lap(timing_, start, timings_.sampling);

        const auto &propagator = siC_->getStatePropagator();
        const double dt = siC_->getPropagationStepSize();
        for (std::size_t i = 0; i < controls_.size(); ++i)
        {
            double *out = &samples_[i * n * 2];
            siC_->copyState(work_, state);
            auto record = [this](const ob::State *s, double *where) {
                const auto p = projection_(s);
                where[0] = p[0];
                where[1] = p[1];
            };
            record(work_, out);
            if (!options_.exactRollouts)
            {
                // n - 1 equal pieces: the samples fall on the piece boundaries, the last one is the end state.
                const double piece = steps_[i] * dt / (n - 1);
                for (unsigned int j = 1; j < n; ++j)
                {
                    propagator->propagate(work_, controls_[i], piece, next_);
                    std::swap(work_, next_);
                    record(work_, out + 2 * j);
                }
            }
            else
            {
                // Step by step; sample j lies at step j * steps / (n - 1), interpolated between steps.
                unsigned int done = 0;
                std::array<double, 2> before = projection_(work_);
                for (unsigned int j = 1; j < n; ++j)
                {
                    const double at = static_cast<double>(j) * steps_[i] / (n - 1);
                    while (done < at)
                    {
                        before = projection_(work_);
                        propagator->propagate(work_, controls_[i], dt, next_);
                        std::swap(work_, next_);
                        ++done;
                    }
                    const std::array<double, 2> after = projection_(work_);
                    const double w = 1.0 - (done - at);  // fraction of the last step covered at the sample
                    out[2 * j] = before[0] + w * (after[0] - before[0]);
                    out[2 * j + 1] = before[1] + w * (after[1] - before[1]);
                }
            }
            pieceLengths(out, n, &pieces_[i * (n - 1)]);
            score_[i] = target == nullptr ? heuristic_(work_) : siC_->distance(work_, target);
            validity_[i] = -1;
        }
        lap(timing_, start, timings_.propagation);

        if (!options_.lazyValidity)
            for (std::size_t i = 0; i < controls_.size(); ++i)
                candidateValid(state, i);
        lap(timing_, start, timings_.validity);
    }

    std::size_t CuratedManeuverSampler::bestScoringValid(const ob::State *state)
    {
        // Repeated arg-min scans: each invalid candidate found costs one more scan, far cheaper than a sort
        // when, as usual, the best few candidates are valid. Ties go to the lowest index.
        for (;;)
        {
            std::size_t best = controls_.size();
            double bestScore = std::numeric_limits<double>::infinity();
            for (std::size_t i = 0; i < controls_.size(); ++i)
                if (validity_[i] != 0 && score_[i] < bestScore)
                {
                    bestScore = score_[i];
                    best = i;
                }
            if (best == controls_.size() || candidateValid(state, best))
                return best;
        }
    }

    bool CuratedManeuverSampler::candidateValid(const ob::State *state, std::size_t i)
    {
        if (validity_[i] < 0)
        {
            ++timings_.validityChecks;
            if (keepRollouts_ && nextRollout_ < rollouts_.count())
            {
                // The states the planner would propagate: kept, in case the candidate is valid and chosen.
                const unsigned int valid =
                    rollOutWhileValid(*siC_, state, controls_[i], steps_[i], rollouts_.states(nextRollout_));
                validity_[i] = valid == steps_[i] ? 1 : 0;
                if (validity_[i] == 1)
                    rolloutOwner_[nextRollout_++] = i;
            }
            else
            {
                const unsigned int valid = propagateWhileValid(*siC_, state, controls_[i], steps_[i], next_, scratch_);
                validity_[i] = valid == steps_[i] ? 1 : 0;
            }
        }
        return validity_[i] == 1;
    }

    void CuratedManeuverSampler::handRollouts(std::vector<Maneuver> &maneuvers) const
    {
        for (std::size_t k = 0; k < chosen_.size(); ++k)
            for (std::size_t r = 0; r < nextRollout_; ++r)
                if (rolloutOwner_[r] == chosen_[k])
                    maneuvers[k].rollout = rollouts_.states(r);
    }

    std::size_t CuratedManeuverSampler::doSampleManeuverSet(const ob::State *state, std::vector<Maneuver> &maneuvers)
    {
        rollOutCandidates(state, nullptr);
        Clock::time_point start = timing_ ? Clock::now() : Clock::time_point();
        ++timings_.sets;
        chosen_.clear();
        nextRollout_ = 0;
        keepRollouts_ = options_.lazyValidity;

        const std::size_t exploit = bestScoringValid(state);
        lap(timing_, start, timings_.validity);
        if (exploit == controls_.size())
        {
            keepRollouts_ = false;
            return 0;
        }
        chosen_.push_back(exploit);

        // Explore: greedy max-min dispersion from the exploit trajectory.
        const unsigned int n = options_.trajectoryPoints;
        const std::size_t setSize = std::min<std::size_t>(maneuvers.size(), options_.exploratory + 1);
        const auto distanceTo = [this, n](std::size_t a, std::size_t b) {
            return distanceWithPieces(&samples_[a * n * 2], &pieces_[a * (n - 1)], &samples_[b * n * 2],
                                      &pieces_[b * (n - 1)], n);
        };
        for (std::size_t m = 0; m < controls_.size(); ++m)
            minDistance_[m] = distanceTo(m, exploit);
        while (chosen_.size() < setSize)
        {
            std::size_t best = controls_.size();
            double bestDistance = 0.0;
            for (std::size_t m = 0; m < controls_.size(); ++m)
                if (validity_[m] != 0 && minDistance_[m] > bestDistance)
                {
                    bestDistance = minDistance_[m];
                    best = m;
                }
            if (best == controls_.size())
                break;  // every remaining valid candidate repeats a chosen trajectory
            lap(timing_, start, timings_.dispersion);
            const bool valid = candidateValid(state, best);
            lap(timing_, start, timings_.validity);
            if (!valid)
                continue;
            chosen_.push_back(best);
            for (std::size_t m = 0; m < controls_.size(); ++m)
                minDistance_[m] = std::min(minDistance_[m], distanceTo(m, best));
        }
        lap(timing_, start, timings_.dispersion);

        keepRollouts_ = false;
        for (std::size_t k = 0; k < chosen_.size(); ++k)
        {
            siC_->copyControl(maneuvers[k].control, controls_[chosen_[k]]);
            maneuvers[k].steps = steps_[chosen_[k]];
        }
        handRollouts(maneuvers);
        return chosen_.size();
    }

    unsigned int CuratedManeuverSampler::doSampleTo(oc::Control *control, const ob::State *source, ob::State *dest)
    {
        rollOutCandidates(source, dest);
        const std::size_t i = bestScoringValid(source);
        if (i == controls_.size())
        {
            siC_->copyState(dest, source);
            return 0;
        }
        siC_->copyControl(control, controls_[i]);
        siC_->propagate(source, control, static_cast<int>(steps_[i]), dest);
        return steps_[i];
    }

    ManeuverSamplerAllocator curatedSamplerAllocator(HeuristicFn heuristic, WorkspaceProjectionFn projection,
                                                     const CuratedSamplerOptions &options)
    {
        options.validate();
        return [heuristic = std::move(heuristic), projection = std::move(projection),
                options](const oc::SpaceInformation *si) -> ManeuverSamplerPtr {
            return std::make_shared<CuratedManeuverSampler>(si, heuristic, projection, options);
        };
    }
}  // namespace ompl_dirt
