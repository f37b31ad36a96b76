// Tests of the library's planner parameters (ompl_dirt/session/PlannerParameters.h), with their errors as the tools'
// --param prints them, on a planner that declares one parameter of each type the planners here use, and of the
// tools' --path (PlanOutputs.h) on the treaded-vehicle problem.

#include "common/CommandLineSupport.h"
#include "common/PlanOutputs.h"
#include "ompl_dirt/problem/TreadedVehicleProblem.h"
#include "ompl_dirt/session/PlanError.h"
#include "ompl_dirt/session/PlannerParameters.h"
#include "ompl_dirt/world/World.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

namespace ompl_dirt::cli
{
    namespace
    {
        namespace ob = ompl::base;
        namespace oc = ompl::control;

        /// A planner with a bool, an unsigned, a double whose setter throws outside [0, 1], a double whose setter
        /// clamps to [0, 1], and a string parameter.
        class KnobPlanner : public ob::Planner
        {
        public:
            KnobPlanner() : ob::Planner(makeSpaceInformation(), "Knobs")
            {
                ob::ParamSet &set = params();
                set.declareParam<bool>("flag", [this](bool v) { flag = v; }, [this] { return flag; });
                set.declareParam<unsigned int>(
                    "count", [this](unsigned int v) { count = v; }, [this] { return count; });
                set.declareParam<double>(
                    "checked",
                    [this](double v) {
                        if (!(v >= 0 && v <= 1))
                            throw ompl::Exception(getName(), "checked must be in [0, 1]");
                        checked = v;
                    },
                    [this] { return checked; });
                set.declareParam<double>(
                    "clamped", [this](double v) { clamped = std::min(std::max(v, 0.0), 1.0); },
                    [this] { return clamped; });
                set.declareParam<std::string>(
                    "label", [this](const std::string &v) { label = v; }, [this] { return label; });
            }

            ob::PlannerStatus solve(const ob::PlannerTerminationCondition &) override
            {
                return ob::PlannerStatus::ABORT;
            }

            bool flag = false;
            unsigned int count = 0;
            double checked = 0, clamped = 0;
            std::string label;

        private:
            static ob::SpaceInformationPtr makeSpaceInformation()
            {
                auto space = std::make_shared<ob::RealVectorStateSpace>(1);
                space->setBounds(0, 1);
                return std::make_shared<ob::SpaceInformation>(space);
            }
        };

        const std::vector<std::string> kKinds = {"knobs", "other"};

        std::vector<PlannerParameter> parsed(const std::vector<std::string> &texts, bool requireKind = false)
        {
            return parsePlannerParameters(texts, kKinds, requireKind);
        }

        /// The message of the PlanError `apply` throws as the tools print it ("--" + what()), "" when it throws none.
        template <class F>
        std::string usageError(F apply)
        {
            try
            {
                apply();
            }
            catch (const PlanError &e)
            {
                return "--" + std::string(e.what());
            }
            return "";
        }

        std::string applyError(KnobPlanner &planner, const std::string &text,
                               const std::vector<ReservedParameter> &reserved = {})
        {
            return usageError([&] { applyPlannerParameters(planner, "knobs", parsed({text}), reserved); });
        }
    }  // namespace

    TEST(PlannerParametersTest, ParsesBareAndQualifiedNames)
    {
        const auto parameters = parsed({"count=3", "knobs.flag=true", "label=a=b", "unknown.x=1"});
        ASSERT_EQ(parameters.size(), 4u);
        EXPECT_EQ(parameters[0].text(), "count=3");
        EXPECT_EQ(parameters[1].kind, "knobs");
        EXPECT_EQ(parameters[1].name, "flag");
        EXPECT_EQ(parameters[2].value, "a=b");  // the first '=' ends the name
        EXPECT_EQ(parameters[3].kind, "");      // not a kind: a bare (dotted) name
        EXPECT_EQ(parameters[3].name, "unknown.x");
        EXPECT_EQ(describePlannerParameters(parameters), "count=3, knobs.flag=true, label=a=b, unknown.x=1");
        EXPECT_EQ(describePlannerParameters({}), "none");
    }

    TEST(PlannerParametersTest, RejectsMalformedText)
    {
        EXPECT_EQ(usageError([] { parsed({"count"}); }), "--param: 'count' is not NAME=VALUE");
        EXPECT_EQ(usageError([] { parsed({"=3"}); }), "--param: '=3' is not NAME=VALUE");
        EXPECT_EQ(usageError([] { parsed({"knobs.=3"}); }), "--param: 'knobs.=3' is not knobs.NAME=VALUE");
        EXPECT_EQ(usageError([] { parsed({"count=3"}, true); }),
                  "--param: 'count=3' names no planner (expected knobs.NAME=VALUE or other.NAME=VALUE)");
        EXPECT_EQ(usageError([] { requireRunningKinds(parsed({"other.x=1"}), {"knobs"}, "--planner"); }),
                  "--param: 'other.x=1' is for other, but --planner runs knobs");
        EXPECT_EQ(usageError([] { requireRunningKinds(parsed({"x=1", "knobs.y=2"}), {"knobs"}, "--planner"); }), "");
    }

    TEST(PlannerParametersTest, AppliesTheBareAndTheOwnKindOnly)
    {
        KnobPlanner planner;
        const auto applied = applyPlannerParameters(
            planner, "knobs", parsed({"count=7", "other.count=9", "knobs.flag=false", "flag=true", "checked=0.25"}));
        EXPECT_EQ(planner.count, 7u);
        EXPECT_TRUE(planner.flag);  // in order: the last one wins
        EXPECT_DOUBLE_EQ(planner.checked, 0.25);
        // As the planner reports them, with the kind.
        EXPECT_EQ(describePlannerParameters(applied), "knobs.count=7, knobs.flag=0, knobs.flag=1, knobs.checked=0.25");
    }

    TEST(PlannerParametersTest, ChecksValuesByType)
    {
        KnobPlanner planner;
        for (const char *text : {"flag=maybe", "flag=yes", "flag=2", "flag=", "flag=TRUE"})
            EXPECT_NE(applyError(planner, text).find("is not 0, 1, true or false"), std::string::npos) << text;
        EXPECT_EQ(applyError(planner, "flag=maybe"), "--param: Knobs's flag: 'maybe' is not 0, 1, true or false");
        for (const char *text : {"count=-5", "count=1.5", "count=1e3", "count= 3", "count=4294967296", "count=x"})
            EXPECT_NE(applyError(planner, text).find("is not an integer from 0 to 4294967295"), std::string::npos)
                << text;
        for (const char *text : {"checked=0.5x", "checked=nan", "checked=inf", "checked=", "checked= 1"})
            EXPECT_NE(applyError(planner, text).find("is not a finite number"), std::string::npos) << text;
        EXPECT_EQ(planner.count, 0u);
        EXPECT_FALSE(planner.flag);

        EXPECT_EQ(applyError(planner, "count=4294967295"), "");
        EXPECT_EQ(planner.count, 4294967295u);
        EXPECT_EQ(applyError(planner, "checked=1e-1"), "");
        EXPECT_DOUBLE_EQ(planner.checked, 0.1);
        EXPECT_EQ(applyError(planner, "label=any text"), "");
        EXPECT_EQ(planner.label, "any text");
    }

    TEST(PlannerParametersTest, RejectsUnknownReservedRefusedAndChangedValues)
    {
        KnobPlanner planner;
        const std::vector<ReservedParameter> reserved = {{"knobs", "label", "label"}, {"other", "count", "n"}};
        EXPECT_EQ(applyError(planner, "nosuch=1", reserved),
                  "--param: unknown parameter 'nosuch' for Knobs (valid: checked, clamped, count, flag)");
        EXPECT_EQ(applyError(planner, "label=x", reserved), "--param: Knobs's label is set by the label option, not by a parameter");
        EXPECT_EQ(applyError(planner, "checked=2"),
                  "--param: Knobs's checked: '2' is rejected (Knobs: checked must be in [0, 1])");
        EXPECT_EQ(applyError(planner, "clamped=2"),
                  "--param: Knobs's clamped: '2' is not taken (the planner reports '1')");
        EXPECT_EQ(applyError(planner, "clamped=0.5"), "");
    }

    TEST(PlannerParametersTest, KeepsOmplQuietAndItsLogLevel)
    {
        KnobPlanner planner;
        ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
        testing::internal::CaptureStderr();
        testing::internal::CaptureStdout();
        applyError(planner, "nosuch=1");
        applyError(planner, "checked=2");
        applyPlannerParameters(planner, "knobs", parsed({"count=2"}));
        // OMPL would say "Parameter 'nosuch' was not found" and "The value of parameter 'count' is now: '2'".
        EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
        EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
        EXPECT_EQ(ompl::msg::getLogLevel(), ompl::msg::LOG_DEBUG);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    }

    TEST(PlanOutputsTest, NamesTheTreadedVehicleColumns)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        problem.spaceInformation()->setup();  // as planning does: the state space lists its reals from then on
        EXPECT_EQ(join(pathColumnNames(*problem.spaceInformation()), " "),
                  "x y theta v_left v_right a_left a_right duration");
    }

    TEST(PlanOutputsTest, WritesPrintAsMatrixUnderAHeader)
    {
        TreadedVehicleProblem problem(defaultWorld("Greedy"));
        const oc::SpaceInformationPtr &si = problem.spaceInformation();
        si->setup();
        ob::State *start = si->allocState(), *next = si->allocState();
        TreadedStateSpace::write({1, 2, 0.5, 0.1, 0.2}, start);
        oc::Control *control = si->allocControl();
        double *accelerations = control->as<oc::RealVectorControlSpace::ControlType>()->values;
        accelerations[0] = 0.1;
        accelerations[1] = -0.2;
        si->propagate(start, control, 26, next);

        oc::PathControl single(si);
        single.append(start);
        std::ostringstream one;
        writePathMatrix(single, one);
        EXPECT_EQ(one.str(), "# x y theta v_left v_right a_left a_right duration\n1 2 0.5 0.1 0.2 0 0 0\n");

        oc::PathControl path(single);
        path.append(next, control, 2.6);
        std::ostringstream two, matrix;
        writePathMatrix(path, two);
        matrix.precision(15);
        path.printAsMatrix(matrix);
        EXPECT_EQ(two.str(), "# x y theta v_left v_right a_left a_right duration\n" + matrix.str());
        EXPECT_NE(two.str().find(" 0.1 -0.2 2.6\n"), std::string::npos) << two.str();
        EXPECT_EQ(two.precision(), 6);  // the stream's own precision again

        si->freeState(start);
        si->freeState(next);
        si->freeControl(control);
    }
}  // namespace ompl_dirt::cli
