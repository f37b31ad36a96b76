#pragma once

// The solution path as data for other programs (docs/outputs.md). The search tree needs nothing of its own:
// ompl::base::PlannerData::printGraphML() writes it.

#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>

#include <ostream>
#include <string>
#include <vector>

namespace ompl_dirt::cli
{
    /// The columns of PathControl::printAsMatrix() for the paths of `si`: the state's reals (as
    /// StateSpace::copyToReals() lists them), the control's components (discrete ones first, as printAsMatrix()
    /// prints them), and "duration". For the treaded vehicle: x y theta v_left v_right a_left a_right duration;
    /// other spaces get s0 s1 ... and c0 c1 ... `si` must be set up (SpaceInformation::setup(), which planning
    /// does): before, a state space lists none of its reals, and printAsMatrix() prints none.
    std::vector<std::string> pathColumnNames(const ompl::control::SpaceInformation &si);

    /// `path` as a table: the line "# " + pathColumnNames() joined with blanks, then one line per state in OMPL's
    /// PathControl::printAsMatrix() layout, numbers with 15 significant digits (a duration of 2.6 s reads "2.6", not
    /// "2.6000000000000001"). Line k (from 0) holds state k, then the control and the duration (s) that took state
    /// k-1 to state k; the start state has zeros there. A path of one state is the start line alone.
    void writePathMatrix(const ompl::control::PathControl &path, std::ostream &out);
}  // namespace ompl_dirt::cli
