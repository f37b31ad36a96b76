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

        std::string mapsText(const LocalMapParameters &p)
        {
            return std::to_string(p.size) + "x" + std::to_string(p.size) + " cells of " + number(p.resolution) +
                   " m, " + (p.robotFrame ? "robot" : "world") + " frame";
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
            mismatch("its local maps are " + mapsText(c.maps) + ", required are " + mapsText(*options.requiredMaps));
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
      , screenSteps_(options.screenSteps)
    {
        if (!maps_)
            throw ompl::Exception("LearnedManeuverSampler: needs a local map extractor");
        checkLearnedModel(*si, *model, options);
        if (maps_->parameters() != model->config.maps)
            mismatch("its local maps are " + mapsText(model->config.maps) + ", the extractor's are " +
                     mapsText(maps_->parameters()));
        const ModelConfig &c = network_.config();
        features_.assign(c.stateFeatures, 0.0f);
        occupancy_.assign(c.mapCells(), 0.0f);
        heuristic_.assign(c.mapCells(), 0.0f);
        predicted_.assign(3 * c.setSize, 0.0f);
        if (screenSteps_ > 0)
            for (ob::State *&state : rollout_) state = si_->allocState();
    }

    LearnedManeuverSampler::~LearnedManeuverSampler()
    {
        for (ob::State *state : rollout_)
            if (state != nullptr) si_->freeState(state);
    }

    std::string LearnedManeuverSampler::name() const
    {
        return learnedSamplerLabel(network_.config().architecture, mode_, screenSteps_ > 0);
    }

    bool LearnedManeuverSampler::hitsOccupiedCell(const ob::State *state, const TreadedState &start,
                                                  const Maneuver &maneuver)
    {
        const LocalMapParameters &maps = maps_->parameters();
        const int size = static_cast<int>(maps.size);
        const double half = 0.5 * maps.size, cosine = std::cos(start.theta), sine = std::sin(start.theta);
        const ompl::control::StatePropagator &propagator = *si_->getStatePropagator();
        const double step = si_->getPropagationStepSize();
        si_->copyState(rollout_[0], state);
        for (unsigned int k = 0; k < std::min(maneuver.steps, screenSteps_); ++k)
        {
            propagator.propagate(rollout_[0], maneuver.control, step, rollout_[1]);
            std::swap(rollout_[0], rollout_[1]);
            const TreadedState p = TreadedStateSpace::read(rollout_[0]);
            if (!std::isfinite(p.x) || !std::isfinite(p.y)) return true;
            const double dx = p.x - start.x, dy = p.y - start.y;
            const double forward = maps.robotFrame ? cosine * dx + sine * dy : dx;
            const double left = maps.robotFrame ? -sine * dx + cosine * dy : dy;
            const double row = std::floor(forward / maps.resolution + half);
            const double column = std::floor(left / maps.resolution + half);
            if (row < 0 || column < 0 || row >= size || column >= size)
                return false;  // beyond the window o_local knows nothing
            // The cell and its 8 neighbours: the body reaches about a cell (0.25 m) beyond its centre.
            for (int i = std::max(0, static_cast<int>(row) - 1); i <= std::min(size - 1, static_cast<int>(row) + 1);
                 ++i)
                for (int j = std::max(0, static_cast<int>(column) - 1);
                     j <= std::min(size - 1, static_cast<int>(column) + 1); ++j)
                    if (occupancy_[static_cast<std::size_t>(i) * maps.size + static_cast<std::size_t>(j)] > 0.5f)
                        return true;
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
        lastInformed_ = 0;
        for (std::size_t i = 0; i < fromNetwork; ++i)
        {
            const TreadManeuver m = decodeTrainingTarget(predicted_.data() + 3 * i, scale);
            double *u = maneuvers[i].control->as<oc::RealVectorControlSpace::ControlType>()->values;
            u[0] = std::min(std::max(m.leftAcceleration, controlLow_[0]), controlHigh_[0]);
            u[1] = std::min(std::max(m.rightAcceleration, controlLow_[1]), controlHigh_[1]);
            maneuvers[i].steps = m.steps;
            if (screenSteps_ > 0 && hitsOccupiedCell(state, s, maneuvers[i]))
            {
                sampleRandom(maneuvers[i]);  // a random member now: behind the informed ones
                ++screenedOut_;
                continue;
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
