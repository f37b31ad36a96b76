#include "common/PlanOutputs.h"

#include "common/CommandLineSupport.h"
#include "ompl_dirt/vehicle/TreadedVehicle.h"

#include <ompl/control/spaces/DiscreteControlSpace.h>

#include <limits>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace ompl_dirt::cli
{
    namespace
    {
        /// How many discrete components a control has: printAsMatrix() prints them before the real ones.
        unsigned int discreteComponents(const oc::ControlSpace &space)
        {
            if (space.isCompound())
            {
                const auto &compound = *space.as<oc::CompoundControlSpace>();
                unsigned int count = 0;
                for (unsigned int i = 0; i < compound.getSubspaceCount(); ++i)
                    count += discreteComponents(*compound.getSubspace(i));
                return count;
            }
            return dynamic_cast<const oc::DiscreteControlSpace *>(&space) != nullptr ? 1 : 0;
        }

        /// How many numbers printAsMatrix() prints for a state and for a control of `si`.
        std::pair<unsigned int, unsigned int> columnCounts(const oc::SpaceInformation &si)
        {
            std::vector<double> reals;
            ob::State *state = si.allocState();
            si.getStateSpace()->copyToReals(reals, state);
            si.freeState(state);

            const oc::ControlSpace &controlSpace = *si.getControlSpace();
            oc::Control *control = si.allocControl();
            unsigned int realComponents = 0;
            while (controlSpace.getValueAddressAtIndex(control, realComponents) != nullptr)
                ++realComponents;
            si.freeControl(control);
            return {static_cast<unsigned int>(reals.size()), discreteComponents(controlSpace) + realComponents};
        }

        std::vector<std::string> numbered(const std::string &prefix, unsigned int count)
        {
            std::vector<std::string> names;
            for (unsigned int i = 0; i < count; ++i)
                names.push_back(prefix + std::to_string(i));
            return names;
        }
    }  // namespace

    std::vector<std::string> pathColumnNames(const oc::SpaceInformation &si)
    {
        const auto [stateCount, controlCount] = columnCounts(si);
        // TreadedStateSpace::read() and TreadedControlSpace: (x, y, theta, v_l, v_r) and (a_l, a_r).
        std::vector<std::string> names = {"x", "y", "theta", "v_left", "v_right"};
        if (dynamic_cast<const TreadedStateSpace *>(si.getStateSpace().get()) == nullptr || names.size() != stateCount)
            names = numbered("s", stateCount);
        std::vector<std::string> controls = {"a_left", "a_right"};
        if (dynamic_cast<const TreadedControlSpace *>(si.getControlSpace().get()) == nullptr ||
            controls.size() != controlCount)
            controls = numbered("c", controlCount);
        names.insert(names.end(), controls.begin(), controls.end());
        names.push_back("duration");
        return names;
    }

    void writePathMatrix(const oc::PathControl &path, std::ostream &out)
    {
        // A PathControl is made only on an oc::SpaceInformation (its constructor checks).
        const auto &si = static_cast<const oc::SpaceInformation &>(*path.getSpaceInformation());
        out << "# " << join(pathColumnNames(si), " ") << "\n";
        const auto precision = out.precision(std::numeric_limits<double>::digits10);
        if (path.getControlCount() > 0)
            path.printAsMatrix(out);
        else if (path.getStateCount() > 0)
        {
            // printAsMatrix() writes a path without controls as the state alone, without the zeros nor a newline.
            std::vector<double> reals;
            si.getStateSpace()->copyToReals(reals, path.getState(0));
            for (double value : reals)
                out << value << ' ';
            for (unsigned int i = 0; i < columnCounts(si).second; ++i)
                out << "0 ";
            out << "0\n";
        }
        out.precision(precision);
    }
}  // namespace ompl_dirt::cli
