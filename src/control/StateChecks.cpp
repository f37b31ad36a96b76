#include "ompl_dirt/control/StateChecks.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>

#include <boost/math/constants/constants.hpp>

#include <limits>
#include <typeinfo>

namespace ob = ompl::base;

namespace ompl_dirt
{
    namespace
    {
        bool isPlainCompound(const ob::StateSpace &space)
        {
            if (typeid(space) == typeid(ob::CompoundStateSpace) || typeid(space) == typeid(ob::SE2StateSpace))
                return true;
            const auto *mark = dynamic_cast<const ComponentwiseBoundsSpace *>(&space);
            return mark != nullptr && mark->markedType() == typeid(space) &&
                   dynamic_cast<const ob::CompoundStateSpace *>(&space) != nullptr;
        }

        // RealVectorStateSpace::satisfiesBounds() of OMPL 1.5.2, with the finiteness test in the same pass (a NaN
        // passes those comparisons, so it is tested on its own).
        bool realVectorUsable(const ob::RealVectorStateSpace &space, const ob::State *state)
        {
            const double *values = state->as<ob::RealVectorStateSpace::StateType>()->values;
            const ob::RealVectorBounds &bounds = space.getBounds();
            const unsigned int dimension = space.getDimension();
            constexpr double eps = std::numeric_limits<double>::epsilon();
            for (unsigned int i = 0; i < dimension; ++i)
                if (!std::isfinite(values[i]) || values[i] - eps > bounds.high[i] || values[i] + eps < bounds.low[i])
                    return false;
            return true;
        }

        // SO2StateSpace::satisfiesBounds() of OMPL 1.5.2: [-pi, pi); a NaN or infinity fails it.
        bool so2Usable(const ob::State *state)
        {
            const double value = state->as<ob::SO2StateSpace::StateType>()->value;
            constexpr double pi = boost::math::constants::pi<double>();
            return value < pi && value >= -pi;
        }
    }  // namespace

    UsableStateCheck::UsableStateCheck(const ob::SpaceInformationPtr &si)
      : si_(si.get()), locations_(si->getStateSpace()->getValueLocations())
    {
        Leaf root;
        direct_ = collectLeaves(*si->getStateSpace(), root);
        if (!direct_)
            leaves_.clear();
    }

    bool UsableStateCheck::collectLeaves(const ob::StateSpace &space, Leaf &at)
    {
        if (typeid(space) == typeid(ob::RealVectorStateSpace))
        {
            at.realVector = static_cast<const ob::RealVectorStateSpace *>(&space);
            leaves_.push_back(at);
            return true;
        }
        if (typeid(space) == typeid(ob::SO2StateSpace))
        {
            at.realVector = nullptr;
            leaves_.push_back(at);
            return true;
        }
        if (!isPlainCompound(space) || at.depth == kMaxDepth)
            return false;
        const auto &compound = static_cast<const ob::CompoundStateSpace &>(space);
        for (unsigned int i = 0; i < compound.getSubspaceCount(); ++i)
        {
            Leaf child = at;
            child.path[child.depth++] = i;
            if (!collectLeaves(*compound.getSubspace(i), child))
                return false;
        }
        return true;
    }

    bool UsableStateCheck::operator()(const ob::State *state) const
    {
        if (si_ == nullptr)
            return false;
        if (!direct_)
            return finiteAndInBounds(*si_, locations_, state);
        for (const Leaf &leaf : leaves_)
        {
            const ob::State *component = state;
            for (unsigned int d = 0; d < leaf.depth; ++d)
                component = component->as<ob::CompoundState>()->components[leaf.path[d]];
            if (leaf.realVector != nullptr ? !realVectorUsable(*leaf.realVector, component) : !so2Usable(component))
                return false;
        }
        return true;
    }
}  // namespace ompl_dirt
