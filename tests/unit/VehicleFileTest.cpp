// Vehicle files (problem/VehicleFile.h): the shipped paper vehicle is the defaults, every key round-trips, and each
// kind of bad file is refused with its key named.

#include "ompl_dirt/problem/VehicleFile.h"

#include <gtest/gtest.h>

#include <string>

using namespace ompl_dirt;

namespace
{
    const std::string kSourceDir = OMPL_DIRT_SOURCE_DIR;

    const std::string kValid = "footprint: {length: 1.2, width: 0.8}\ntrack_width: 0.7\nmax_tread_speed: 1.5\n"
                               "max_tread_acceleration: 0.5\npropagation_step: 0.05\n"
                               "maneuver_duration: {min: 0.05, max: 2.0}\n";

    /// The VehicleFileError message of `text`; "" when it parses.
    std::string errorOf(const std::string &text)
    {
        try
        {
            parseVehicleFile(text, "v.yaml");
        }
        catch (const VehicleFileError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(VehicleFileTest, ThePaperVehicleIsTheDefault)
{
    const ProblemOptions paper = loadVehicleFile(kSourceDir + "/vehicles/paper.yaml");
    const ProblemOptions defaults;
    EXPECT_EQ(paper.vehicle.bodyLength, defaults.vehicle.bodyLength);
    EXPECT_EQ(paper.vehicle.bodyWidth, defaults.vehicle.bodyWidth);
    EXPECT_EQ(paper.vehicle.icrLeft, defaults.vehicle.icrLeft);
    EXPECT_EQ(paper.vehicle.icrRight, defaults.vehicle.icrRight);
    EXPECT_EQ(paper.vehicle.icrLongitudinal, defaults.vehicle.icrLongitudinal);
    EXPECT_EQ(paper.vehicle.maxTreadSpeed, defaults.vehicle.maxTreadSpeed);
    EXPECT_EQ(paper.vehicle.maxTreadAcceleration, defaults.vehicle.maxTreadAcceleration);
    EXPECT_EQ(paper.vehicle.integrator, defaults.vehicle.integrator);
    EXPECT_EQ(paper.vehicle.integrationStep, defaults.vehicle.integrationStep);
    EXPECT_EQ(paper.propagationStep, defaults.propagationStep);
    EXPECT_EQ(paper.minControlSteps, defaults.minControlSteps);
    EXPECT_EQ(paper.maxControlSteps, defaults.maxControlSteps);
}

TEST(VehicleFileTest, ReadsEveryKeyAndWritesItBack)
{
    const ProblemOptions v = parseVehicleFile(kValid + "integrator: euler\nicr_longitudinal: 0.1\n", "v.yaml");
    EXPECT_EQ(v.vehicle.bodyLength, 1.2);
    EXPECT_EQ(v.vehicle.bodyWidth, 0.8);
    EXPECT_DOUBLE_EQ(v.vehicle.icrLeft, 0.35);
    EXPECT_DOUBLE_EQ(v.vehicle.icrRight, -0.35);
    EXPECT_EQ(v.vehicle.icrLongitudinal, 0.1);
    EXPECT_EQ(v.vehicle.maxTreadSpeed, 1.5);
    EXPECT_EQ(v.vehicle.maxTreadAcceleration, 0.5);
    EXPECT_EQ(v.vehicle.integrator, Integrator::Euler);
    EXPECT_EQ(v.propagationStep, 0.05);
    EXPECT_EQ(v.minControlSteps, 1u);
    EXPECT_EQ(v.maxControlSteps, 40u);
    const ProblemOptions back = parseVehicleFile(vehicleFileText(v), "back.yaml");
    EXPECT_DOUBLE_EQ(back.vehicle.icrLeft, v.vehicle.icrLeft);
    EXPECT_EQ(back.vehicle.integrator, v.vehicle.integrator);
    EXPECT_EQ(back.maxControlSteps, v.maxControlSteps);
    EXPECT_EQ(back.vehicle.icrLongitudinal, v.vehicle.icrLongitudinal);
}

TEST(VehicleFileTest, RefusesMissingUnknownAndImpossibleValuesNamingTheKey)
{
    EXPECT_EQ(errorOf(kValid), "");
    EXPECT_EQ(errorOf("footprint: {length: 1.2}\ntrack_width: 0.7\n"), "v.yaml: footprint.width: missing");
    EXPECT_NE(errorOf(kValid + "wheel_base: 2\n").find("v.yaml: wheel_base: unknown key"), std::string::npos);
    EXPECT_NE(errorOf(kValid + "footprint_extra: {a: 1}\n").find("footprint_extra: unknown key"),
              std::string::npos);
    std::string negative = kValid;
    negative.replace(negative.find("track_width: 0.7"), 16, "track_width: -1");
    EXPECT_EQ(errorOf(negative), "v.yaml: track_width: '-1' is not above 0 to 100");
    std::string text = kValid;
    text.replace(text.find("max_tread_speed: 1.5"), 20, "max_tread_speed: fast");
    EXPECT_EQ(errorOf(text), "v.yaml: max_tread_speed: 'fast' is not a finite number");
    text = kValid;
    text.replace(text.find("max: 2.0"), 8, "max: 2.03");
    EXPECT_NE(errorOf(text).find("maneuver_duration.max: 2.03 s is not a whole number of propagation steps"),
              std::string::npos);
    text = kValid;
    text.replace(text.find("max: 2.0"), 8, "max: .nan");
    EXPECT_EQ(errorOf(text), "v.yaml: maneuver_duration.max: '.nan' is not a finite number");
    EXPECT_NE(errorOf(kValid + "integrator: midpoint\n").find("integrator: 'midpoint' is not rk4 or euler"),
              std::string::npos);
    EXPECT_NE(errorOf("[1, 2").find("v.yaml: not a vehicle file's YAML"), std::string::npos);
    EXPECT_NE(errorOf(kValid + "? [a, b]\n: 1\n").find("v.yaml: not a vehicle file's YAML"), std::string::npos);
    EXPECT_EQ(errorOf("- 1\n- 2\n"), "v.yaml: the file is not a map of keys to values");
    EXPECT_EQ(errorOf(""), "v.yaml: the file is not a map of keys to values");
    EXPECT_THROW(loadVehicleFile(kSourceDir + "/no/such.yaml"), VehicleFileError);
    EXPECT_THROW(loadVehicleFile(kSourceDir + "/vehicles"), VehicleFileError);
}
