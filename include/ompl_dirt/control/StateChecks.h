#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <array>
#include <cmath>
#include <typeinfo>
#include <vector>

namespace ompl_dirt
{
    /// True when every real of `state` (at `locations`, the space's getValueLocations()) is finite and the state is
    /// within the space's bounds: what a planner checks before a metric, a heuristic or a goal test sees a
    /// propagated state (a space's distance may assert on it, SO(2)'s does). UsableStateCheck gives the same answer
    /// faster; this is its reference.
    inline bool finiteAndInBounds(const ompl::base::SpaceInformation &si,
                                  const std::vector<ompl::base::StateSpace::ValueLocation> &locations,
                                  const ompl::base::State *state)
    {
        const ompl::base::StateSpace &space = *si.getStateSpace();
        for (const ompl::base::StateSpace::ValueLocation &location : locations)
            if (!std::isfinite(*space.getValueAddressAtLocation(state, location)))
                return false;
        return si.satisfiesBounds(state);
    }

    /// The mark of a compound state space whose values and bounds are exactly its components' (it overrides
    /// neither satisfiesBounds() nor the value access of ompl::base::CompoundStateSpace), so that UsableStateCheck
    /// may check it component by component. OMPL's CompoundStateSpace and SE2StateSpace need no mark.
    class ComponentwiseBoundsSpace
    {
    public:
        virtual ~ComponentwiseBoundsSpace() = default;
        /// The class the mark is for (typeid of it): a subclass, which may override what the mark vouches for,
        /// inherits the mark but is not that class, so it is checked the generic way.
        virtual const std::type_info &markedType() const = 0;
    };

    /// finiteAndInBounds() resolved once for a state space: OMPL's RealVectorStateSpace and SO2StateSpace, and
    /// compounds of them (CompoundStateSpace, SE2StateSpace, a ComponentwiseBoundsSpace), are read directly, with
    /// the bounds tests of OMPL 1.5.2's satisfiesBounds(); a space of any other type (a subclass too, which may
    /// override satisfiesBounds()) makes the whole check finiteAndInBounds(). The answers are the same; the direct
    /// check saves the virtual calls and the per-value address walk, which dominate a per-step goal test.
    /// Copyable; reads the space's bounds when called, so a later setBounds() is seen. Built after the space has all
    /// its components (a planner's setup()); a default-built check finds no state usable.
    class UsableStateCheck
    {
    public:
        UsableStateCheck() = default;
        explicit UsableStateCheck(const ompl::base::SpaceInformationPtr &si);

        bool operator()(const ompl::base::State *state) const;

        /// Whether the direct check applies (false: the generic finiteAndInBounds()).
        bool direct() const
        {
            return direct_;
        }

    private:
        /// Compounds nested deeper than this are checked the generic way.
        static constexpr unsigned int kMaxDepth = 4;

        /// One real-vector or SO(2) component, reached from the root state through `path[0 .. depth)` (component
        /// indices).
        struct Leaf
        {
            std::array<unsigned int, kMaxDepth> path{};
            unsigned int depth = 0;
            const ompl::base::RealVectorStateSpace *realVector = nullptr;  ///< null: an SO(2) component
        };

        bool collectLeaves(const ompl::base::StateSpace &space, Leaf &at);

        const ompl::base::SpaceInformation *si_ = nullptr;
        std::vector<ompl::base::StateSpace::ValueLocation> locations_;  ///< for the generic check
        std::vector<Leaf> leaves_;
        bool direct_ = false;
    };
}  // namespace ompl_dirt
