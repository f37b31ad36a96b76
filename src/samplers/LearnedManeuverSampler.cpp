#include "ompl_dirt/samplers/LearnedManeuverSampler.h"

#include "ompl_dirt/learning/TrainingTargets.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt
{
    namespace
    {
        bool nearlyEqual(double a, double b)
        {
            return std::abs(a - b) <= 1e-9 * std::max(std::abs(a), std::abs(b));
        }

        std::string number(double v)
        {
            std::ostringstream out;
            out << v;
            return out.str();
        }

        [[noreturn]] void mismatch(const std::string &problem)
        {
            throw ompl::Exception("LearnedManeuverSampler: the model does not fit the problem: " + problem);
        }

        /// Checks the model first, so that a mismatch is reported before the world is rasterised.
        std::shared_ptr<const LocalMapExtractor> checkedExtractor(const oc::SpaceInformation *si, const World &world,
                                                                  const ManeuverNetworkModel *model, double topSpeed,
                                                                  const LearnedSamplerOptions &options)
        {
            if (si == nullptr || model == nullptr)
                throw ompl::Exception("LearnedManeuverSampler: needs a space information and a model");
            checkLearnedModel(*si, *model, options);
            return std::make_shared<const LocalMapExtractor>(world, model->config.maps, topSpeed,
                                                             options.rasterResolution);
        }
        const std::shared_ptr<const ManeuverNetworkModel> &nonNull(const std::shared_ptr<const ManeuverNetworkModel> &m)
        {
            if (!m)
                throw ompl::Exception("LearnedManeuverSampler: needs a model");
            return m;
        }
    }  // namespace

    std::string learnedModeName(LearnedMode mode)
    {
        return mode == LearnedMode::Exploit ? "Exploit" : "All";
    }

    void checkLearnedModel(const oc::SpaceInformation &si, const ManeuverNetworkModel &model,
                           const LearnedSamplerOptions &options)
    {
        const ModelConfig &c = model.config;
        if (c.minSteps != si.getMinControlDuration() || c.maxSteps != si.getMaxControlDuration())
            mismatch("it was trained for " + std::to_string(c.minSteps) + ".." + std::to_string(c.maxSteps) +
                     " steps per maneuver, the problem uses " + std::to_string(si.getMinControlDuration()) + ".." +
                     std::to_string(si.getMaxControlDuration()));
        if (!nearlyEqual(c.propagationStep, si.getPropagationStepSize()))
            mismatch("its propagation step is " + number(c.propagationStep) + " s, the problem's is " +
                     number(si.getPropagationStepSize()) + " s");
        const auto *controls = dynamic_cast<const oc::RealVectorControlSpace *>(si.getControlSpace().get());
        if (controls == nullptr || controls->getDimension() != 2)
            mismatch("the problem's controls are not two tread accelerations");
        const ob::RealVectorBounds &bounds = controls->getBounds();
        for (std::size_t i = 0; i < 2; ++i)
            if (!nearlyEqual(bounds.high[i], c.maxAcceleration) || !nearlyEqual(bounds.low[i], -c.maxAcceleration))
                mismatch("its acceleration scale is +-" + number(c.maxAcceleration) + " m/s^2, the problem's control " +
                         std::to_string(i) + " ranges over [" + number(bounds.low[i]) + ", " + number(bounds.high[i]) +
                         "]");
        if (c.stateFeatures != kStateFeatureCount)
            mismatch("it takes " + std::to_string(c.stateFeatures) + " state features, this build extracts " +
                     std::to_string(kStateFeatureCount));
        if (options.requiredMaps && *options.requiredMaps != c.maps)
            mismatch("its local maps are " + describeLocalMaps(c.maps) + ", required are " +
                     describeLocalMaps(*options.requiredMaps));
        try
        {
            c.maps.validate();
        }
        catch (const std::invalid_argument &e)
        {
            mismatch(std::string("its map parameters are invalid: ") + e.what());
        }
    }

    LearnedManeuverSampler::LearnedManeuverSampler(const oc::SpaceInformation *si, const World &world,
                                                   std::shared_ptr<const ManeuverNetworkModel> model,
                                                   LearnedMode mode, double topSpeed,
                                                   const LearnedSamplerOptions &options)
      : LearnedManeuverSampler(si, checkedExtractor(si, world, model.get(), topSpeed, options), model, mode, options)
    {
    }

    LearnedManeuverSampler::LearnedManeuverSampler(const oc::SpaceInformation *si,
                                                   std::shared_ptr<const LocalMapExtractor> maps,
                                                   std::shared_ptr<const ManeuverNetworkModel> model,
                                                   LearnedMode mode, const LearnedSamplerOptions &options)
      : ManeuverSampler(si)
      , mode_(mode)
      , maps_(std::move(maps))
      , network_(nonNull(model))
      , screen_(options.collisionScreen)
    {
        if (!maps_)
            throw ompl::Exception("LearnedManeuverSampler: needs a local map extractor");
        checkLearnedModel(*si, *model, options);
        if (maps_->parameters() != model->config.maps)
            mismatch("its local maps are " + describeLocalMaps(model->config.maps) + ", the extractor's are " +
                     describeLocalMaps(maps_->parameters()));
        const ModelConfig &c = network_.config();
        features_.assign(c.stateFeatures, 0.0f);
        occupancy_.assign(c.mapCells(), 0.0f);
        heuristic_.assign(c.mapCells(), 0.0f);
        predicted_.assign(3 * c.setSize, 0.0f);
        if (screen_)
        {
            const Footprint &body = options.screenFootprint;
            if (!(body.length > 0 && body.width > 0 && std::isfinite(body.length) && std::isfinite(body.width)))
                throw ompl::Exception("LearnedManeuverSampler: the collision screen's footprint must be > 0");
            const double cell = maps_->parameters().resolution;
            const int along = static_cast<int>(std::ceil(body.length / cell)) + 1;
            const int across = static_cast<int>(std::ceil(body.width / cell)) + 1;
            for (int i = 0; i < along; ++i)
                for (int j = 0; j < across; ++j)
                    bodyPoints_.push_back({body.length * (static_cast<double>(i) / (along - 1) - 0.5),
                                           body.width * (static_cast<double>(j) / (across - 1) - 0.5)});
            bodyReach_ = static_cast<int>(std::ceil(std::hypot(body.length, body.width) / 2 / cell));
            nearOccupied_.assign(c.mapCells(), 0);
            rowFiltered_.assign(c.mapCells(), 0);
            rollouts_ = std::make_unique<RolloutBuffers>(si, c.setSize, si->getMaxControlDuration());
        }
    }

    LearnedManeuverSampler::~LearnedManeuverSampler() = default;

    std::string LearnedManeuverSampler::name() const
    {
        return learnedSamplerLabel(network_.config().architecture, mode_, screen_);
    }

    double LearnedManeuverSampler::cellCoordinate(double offset) const
    {
        const LocalMapParameters &maps = maps_->parameters();
        return std::floor(offset / maps.resolution + 0.5 * maps.size);
    }

    bool LearnedManeuverSampler::occupiedAt(double forward, double left) const
    {
        const double size = maps_->parameters().size, row = cellCoordinate(forward), column = cellCoordinate(left);
        if (!(row >= 0 && column >= 0 && row < size && column < size)) return false;
        return occupancy_[static_cast<std::size_t>(row * size + column)] > 0.5f;
    }

    void LearnedManeuverSampler::markNearOccupied()
    {
        // The square max filter as a running count of the occupied cells in the window [j - reach, j + reach] of
        // each row, then of the marked cells in the window of rows of each column: two passes of N x N cells,
        // whatever the reach (the filter cell by cell cost a sixth of a screened set).
        const int n = static_cast<int>(maps_->parameters().size), reach = bodyReach_;
        const auto at = [n](int i, int j) { return static_cast<std::size_t>(i) * n + j; };
        for (int i = 0; i < n; ++i)
        {
            const auto occupied = [this, &at, i](int j) { return occupancy_[at(i, j)] > 0.5f ? 1 : 0; };
            int count = 0;
            for (int k = 0; k <= std::min(reach, n - 1); ++k)
                count += occupied(k);
            for (int j = 0; j < n; ++j)
            {
                rowFiltered_[at(i, j)] = count > 0 ? 1 : 0;
                if (j + reach + 1 < n) count += occupied(j + reach + 1);
                if (j - reach >= 0) count -= occupied(j - reach);
            }
        }
        for (int j = 0; j < n; ++j)
        {
            int count = 0;
            for (int k = 0; k <= std::min(reach, n - 1); ++k)
                count += rowFiltered_[at(k, j)];
            for (int i = 0; i < n; ++i)
            {
                nearOccupied_[at(i, j)] = count > 0 ? 1 : 0;
                if (i + reach + 1 < n) count += rowFiltered_[at(i + reach + 1, j)];
                if (i - reach >= 0) count -= rowFiltered_[at(i - reach, j)];
            }
        }
    }

    bool LearnedManeuverSampler::hitsOccupiedCell(const ob::State *state, const TreadedState &start,
                                                  const Maneuver &maneuver, ob::State *const *states)
    {
        const LocalMapParameters &maps = maps_->parameters();
        const double halfWindow = 0.5 * maps.size * maps.resolution;
        // Window coordinates of a world point: its offset from the window's centre, along the start heading (robot
        // frame) or world x and y.
        const Point2 centre = maps_->windowCentre(start);
        const double cosine = maps.robotFrame ? std::cos(start.theta) : 1.0;
        const double sine = maps.robotFrame ? std::sin(start.theta) : 0.0;
        const ompl::control::StatePropagator &propagator = *si_->getStatePropagator();
        const double step = si_->getPropagationStepSize();
        const unsigned int steps = std::min(maneuver.steps, si_->getMaxControlDuration());
        // The cell of a coordinate inside the window, which may round onto its far edge: clamped to the last cell.
        const auto cell = [&](double offset) {
            return std::min(std::max(cellCoordinate(offset), 0.0), maps.size - 1.0);
        };
        bool inWindow = true;
        const ob::State *previous = state;
        for (unsigned int k = 0; k < steps; previous = states[k++])
        {
            // The planner takes these states as its own propagation's: the same propagator calls, out of place.
            propagator.propagate(previous, maneuver.control, step, states[k]);
            if (!inWindow) continue;  // beyond the window o_local knows nothing: the rest is only rolled out
            const TreadedState p = TreadedStateSpace::read(states[k]);
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta)) return true;
            const double dx = p.x - centre.x, dy = p.y - centre.y;
            const double forward = cosine * dx + sine * dy, left = -sine * dx + cosine * dy;
            inWindow = std::abs(forward) < halfWindow && std::abs(left) < halfWindow;
            if (!inWindow) continue;
            if (nearOccupied_[static_cast<std::size_t>(cell(forward) * maps.size + cell(left))] == 0)
                continue;  // no occupied cell within the body's reach
            // The body's heading in the window's frame.
            const double heading = maps.robotFrame ? p.theta - start.theta : p.theta;
            const double c = std::cos(heading), s = std::sin(heading);
            for (const Point2 &b : bodyPoints_)
                if (occupiedAt(forward + c * b.x - s * b.y, left + s * b.x + c * b.y)) return true;
        }
        return false;
    }

    std::size_t LearnedManeuverSampler::doSampleManeuverSet(const ob::State *state, std::vector<Maneuver> &maneuvers)
    {
        const ModelConfig &c = network_.config();
        const std::size_t fromNetwork =
            mode_ == LearnedMode::Exploit ? 1 : std::min<std::size_t>(maneuvers.size(), c.setSize);
        const TreadedState s = TreadedStateSpace::read(state);
        maps_->stateFeatures(s, features_.data());
        maps_->extract(s, occupancy_.data(), heuristic_.data());
        network_.forward(features_.data(), occupancy_.data(), heuristic_.data(), predicted_.data(), fromNetwork);

        const ManeuverScale scale{c.maxAcceleration, c.minSteps, c.maxSteps};
        if (screen_) markNearOccupied();
        lastInformed_ = 0;
        for (std::size_t i = 0; i < fromNetwork; ++i)
        {
            const TreadManeuver m = decodeTrainingTarget(predicted_.data() + 3 * i, scale);
            double *u = maneuvers[i].control->as<oc::RealVectorControlSpace::ControlType>()->values;
            u[0] = std::min(std::max(m.leftAcceleration, controlLow_[0]), controlHigh_[0]);
            u[1] = std::min(std::max(m.rightAcceleration, controlLow_[1]), controlHigh_[1]);
            maneuvers[i].steps = m.steps;
            if (screen_)
            {
                ob::State *const *states = rollouts_->states(i);
                if (hitsOccupiedCell(state, s, maneuvers[i], states))
                {
                    sampleRandom(maneuvers[i]);  // a random member now: behind the informed ones
                    ++screenedOut_;
                    continue;
                }
                maneuvers[i].rollout = states;  // moves with the slot
            }
            std::swap(maneuvers[lastInformed_++], maneuvers[i]);  // the slots keep their controls, in a new order
        }
        for (std::size_t i = fromNetwork; i < maneuvers.size(); ++i)
            sampleRandom(maneuvers[i]);
        return maneuvers.size();
    }

    std::string learnedSamplerLabel(NetworkArchitecture architecture, LearnedMode mode, bool screened)
    {
        return architectureName(architecture) + "-" + learnedModeName(mode) + (screened ? "-Screened" : "");
    }

    ManeuverSamplerAllocator learnedSamplerAllocator(const oc::SpaceInformation &si, const World &world,
                                                     double topSpeed, std::shared_ptr<const ManeuverNetworkModel> model,
                                                     LearnedMode mode, const LearnedSamplerOptions &options)
    {
        if (!model)
            throw ompl::Exception("learnedSamplerAllocator: no model");
        checkLearnedModel(si, *model);
        auto maps = std::make_shared<const LocalMapExtractor>(world, model->config.maps, topSpeed);
        return [maps, model, mode, options](const oc::SpaceInformation *si) -> ManeuverSamplerPtr {
            return std::make_shared<LearnedManeuverSampler>(si, maps, model, mode, options);
        };
    }
}  // namespace ompl_dirt
