// The loader's <rail:damper_curve> and <rail:semi_active_damper>: what it reads from a small
// vehicle and from the shipped files, and one test per kind of bad input, each checking the file,
// the line, the element and what was expected.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "support/model_mutation.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

// One bogie on two wheelsets under a carbody: two primary spring-dampers and a Nishimura air
// spring, one damper curve, a semi-active damper on each primary element.
constexpr const char* kSmallVehicle = R"(<?xml version="1.0"?>
<robot name="small" xmlns:rail="urn:railsim:vehicle:1">
  <link name="wheelset_1"/>
  <link name="wheelset_2"/>
  <link name="bogie">
    <inertial><mass value="3000"/><inertia ixx="2200" ixy="0" ixz="0" iyy="2200" iyz="0" izz="2200"/></inertial>
  </link>
  <link name="carbody">
    <inertial><mass value="17000"/><inertia ixx="1e6" ixy="0" ixz="0" iyy="1e6" iyz="0" izz="1e6"/></inertial>
  </link>
  <joint name="carbody_to_bogie" type="floating">
    <parent link="carbody"/><child link="bogie"/><origin xyz="0 0 0"/>
  </joint>
  <joint name="bogie_to_wheelset_1" type="floating">
    <parent link="bogie"/><child link="wheelset_1"/><origin xyz="-1.25 0 0"/>
  </joint>
  <joint name="bogie_to_wheelset_2" type="floating">
    <parent link="bogie"/><child link="wheelset_2"/><origin xyz="1.25 0 0"/>
  </joint>
  <rail:wheelset link="wheelset_1"/>
  <rail:wheelset link="wheelset_2"/>
  <rail:spring_damper name="primary_1" stiffness="2400000" damping="5000">
    <rail:upper link="bogie" xyz="-1.25 0 0"/><rail:lower link="wheelset_1"/>
  </rail:spring_damper>
  <rail:spring_damper name="primary_2" stiffness="2400000" damping="5000">
    <rail:upper link="bogie" xyz="1.25 0 0"/><rail:lower link="wheelset_2"/>
  </rail:spring_damper>
  <rail:nishimura_air_spring name="air" stiffness="67400" upper_stiffness="2740000" lower_stiffness="1150800" damping="58800">
    <rail:upper link="carbody"/><rail:lower link="bogie"/>
  </rail:nishimura_air_spring>
  <rail:damper_curve name="soft" min_damping="1000" knee_velocity="0.05" knee_force="5000" plateau_slope="10000" time_constant="0.02"/>
  <rail:semi_active_damper name="damper_1" element="primary_1" curve="soft"/>
  <rail:semi_active_damper name="damper_2" element="primary_2" curve="soft"/>
</robot>
)";

class SemiActiveDamperLoaderTest : public test::ModelMutationTest {
 protected:
  void SetUp() override { base_ = kSmallVehicle; }

  // A bad curve: `from` in the curve's attributes replaced by `to`.
  void expectCurveError(const std::string& from, const std::string& to,
                        std::initializer_list<std::string> parts) {
    const std::string text = mutate(from, to);
    EXPECT_EQ(line_, curveLine()) << from;
    expectError(text, parts);
    const std::string message = loadError(text);
    EXPECT_NE(message.find("<rail:damper_curve name=\"soft\">: "), std::string::npos) << message;
  }

  int curveLine() const {
    return 1 + static_cast<int>(std::count(base_.begin(),
                                           base_.begin() + base_.find("<rail:damper_curve"), '\n'));
  }
};

constexpr const char* kCurveAttributes =
    "min_damping=\"1000\" knee_velocity=\"0.05\" knee_force=\"5000\" plateau_slope=\"10000\"";

TEST_F(SemiActiveDamperLoaderTest, ReadsTheCurveAndTheDampers) {
  const VehicleDescription v = loadVehicleFromString(base_, "small.urdf");
  ASSERT_EQ(v.damper_curves.size(), 1u);
  const DamperCurve& curve = v.damper_curves[0];
  EXPECT_EQ(curve.name, "soft");
  EXPECT_EQ(curve.min_damping_N_s_per_m, 1000.0);
  EXPECT_EQ(curve.knee_velocity_m_s, 0.05);
  EXPECT_EQ(curve.knee_force_N, 5000.0);
  EXPECT_EQ(curve.plateau_slope_N_s_per_m, 10000.0);
  EXPECT_EQ(curve.time_constant_s, 0.02);
  EXPECT_EQ(curve.source_line, curveLine());
  ASSERT_EQ(v.semi_active_dampers.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const SemiActiveDamper& d = v.semi_active_dampers[i];
    EXPECT_EQ(d.name, "damper_" + std::to_string(i + 1));
    ASSERT_GE(d.element, 0);
    EXPECT_EQ(v.elements[d.element].name, "primary_" + std::to_string(i + 1));
    EXPECT_EQ(d.curve, 0);
    EXPECT_EQ(d.source_line, curveLine() + 1 + i);
  }
  // The element keeps its passive damping: only semi-active runs replace it.
  EXPECT_EQ(v.elements[v.semi_active_dampers[0].element].damping_N_s_per_m, 5000.0);
}

TEST_F(SemiActiveDamperLoaderTest, TimeConstantDefaultsTo25Ms) {
  const VehicleDescription v =
      loadVehicleFromString(mutate(" time_constant=\"0.02\"", ""), "small.urdf");
  EXPECT_EQ(v.damper_curves[0].time_constant_s, 0.025);
}

TEST_F(SemiActiveDamperLoaderTest, BoundaryShapesLoad) {
  // c_min = 0 and a flat plateau; c_min equal to the plateau slope.
  for (const char* attributes :
       {"min_damping=\"0\" knee_velocity=\"0.05\" knee_force=\"5000\" plateau_slope=\"0\"",
        "min_damping=\"10000\" knee_velocity=\"0.05\" knee_force=\"5000\" "
        "plateau_slope=\"10000\""}) {
    const VehicleDescription v =
        loadVehicleFromString(mutate(kCurveAttributes, attributes), "small.urdf");
    EXPECT_EQ(v.damper_curves.size(), 1u) << attributes;
  }
}

TEST_F(SemiActiveDamperLoaderTest, OrderInTheFileDoesNotMatter) {
  // The dampers ahead of the elements and the curve they name, a second curve at the end.
  std::string text = base_;
  const std::string dampers =
      "  <rail:semi_active_damper name=\"damper_1\" element=\"primary_1\" curve=\"soft\"/>\n"
      "  <rail:semi_active_damper name=\"damper_2\" element=\"primary_2\" curve=\"stiff\"/>\n";
  const std::string moved = "<rail:semi_active_damper name=\"damper_2\" element=\"primary_2\"";
  text.erase(text.find("  <rail:semi_active_damper"),
             text.find("</robot>") - text.find("  <rail:semi_active_damper"));
  text.insert(text.find("  <rail:spring_damper"), dampers);
  text.insert(text.find("</robot>"),
              "  <rail:damper_curve name=\"stiff\" min_damping=\"2000\" knee_velocity=\"0.1\" "
              "knee_force=\"20000\" plateau_slope=\"20000\"/>\n");
  ASSERT_NE(text.find(moved), std::string::npos);
  const VehicleDescription v = loadVehicleFromString(text, "small.urdf");
  ASSERT_EQ(v.semi_active_dampers.size(), 2u);
  EXPECT_EQ(v.elements[v.semi_active_dampers[1].element].name, "primary_2");
  EXPECT_EQ(v.damper_curves[v.semi_active_dampers[1].curve].name, "stiff");
  EXPECT_EQ(v.damper_curves[v.semi_active_dampers[0].curve].name, "soft");
}

TEST_F(SemiActiveDamperLoaderTest, ShippedVehiclesHaveFourSemiActivePrimaryDampers) {
  for (const char* config : {"models/config1.urdf", "models/config2.urdf"}) {
    const VehicleDescription v = loadVehicle(test::sourcePath(config));
    ASSERT_EQ(v.damper_curves.size(), 1u) << config;
    EXPECT_EQ(v.damper_curves[0].name, "axle_damper");
    EXPECT_EQ(v.damper_curves[0].knee_force_N, 5000.0);
    ASSERT_EQ(v.semi_active_dampers.size(), 4u) << config;
    for (const SemiActiveDamper& d : v.semi_active_dampers)
      EXPECT_EQ("primary" + d.name.substr(d.name.find('_')), v.elements[d.element].name);
  }
}

TEST_F(SemiActiveDamperLoaderTest, CurveMissingAttribute) {
  for (const char* attribute :
       {"min_damping", "knee_velocity", "knee_force", "plateau_slope", "name"}) {
    const std::string from = std::string(" ") + attribute + "=\"";
    const size_t at = base_.find(from, base_.find("<rail:damper_curve"));
    const std::string removed = base_.substr(at, base_.find('"', at + from.size()) + 1 - at);
    const std::string text = mutate(removed, "");
    const std::string message = loadError(text);
    EXPECT_EQ(message.rfind("bad.urdf:" + std::to_string(curveLine()) + ": <rail:damper_curve", 0),
              0u)
        << message;
    EXPECT_NE(message.find("missing attribute '" + std::string(attribute) + "'"), std::string::npos)
        << message;
  }
}

TEST_F(SemiActiveDamperLoaderTest, CurveUnknownAttribute) {
  expectCurveError("knee_force=", "knee_speed=\"1\" knee_force=",
                   {"unknown attribute 'knee_speed' (expected one of: name, min_damping, "
                    "knee_velocity, knee_force, plateau_slope, time_constant)"});
}

TEST_F(SemiActiveDamperLoaderTest, CurveNonNumericAttribute) {
  expectCurveError("knee_force=\"5000\"", "knee_force=\"5 kN\"",
                   {"attribute 'knee_force' must be a decimal number (no spaces, no hexadecimal), "
                    "got \"5 kN\""});
  expectCurveError("plateau_slope=\"10000\"", "plateau_slope=\"nan\"",
                   {"attribute 'plateau_slope' must be a decimal number (no spaces, no "
                    "hexadecimal), got \"nan\""});
}

TEST_F(SemiActiveDamperLoaderTest, CurveNonPositiveKnee) {
  expectCurveError("knee_velocity=\"0.05\"", "knee_velocity=\"0\"",
                   {"attribute 'knee_velocity' must be > 0, got \"0\""});
  expectCurveError("knee_velocity=\"0.05\"", "knee_velocity=\"-0.05\"",
                   {"attribute 'knee_velocity' must be > 0, got \"-0.05\""});
  expectCurveError("knee_force=\"5000\"", "knee_force=\"0\"",
                   {"attribute 'knee_force' must be > 0, got \"0\""});
  expectCurveError("knee_force=\"5000\"", "knee_force=\"-5000\"",
                   {"attribute 'knee_force' must be > 0, got \"-5000\""});
}

TEST_F(SemiActiveDamperLoaderTest, CurveNegativeMinDampingOrSlope) {
  expectCurveError("min_damping=\"1000\"", "min_damping=\"-1\"",
                   {"attribute 'min_damping' must be >= 0, got \"-1\""});
  expectCurveError("plateau_slope=\"10000\"", "plateau_slope=\"-1\"",
                   {"attribute 'plateau_slope' must be >= 0, got \"-1\""});
}

TEST_F(SemiActiveDamperLoaderTest, CurveNonPositiveTimeConstant) {
  expectCurveError("time_constant=\"0.02\"", "time_constant=\"0\"",
                   {"attribute 'time_constant' must be > 0, got \"0\""});
}

TEST_F(SemiActiveDamperLoaderTest, CurveNotConcave) {
  // The secant F_k / v_k is 100000 N s/m: a plateau slope at or above it is not concave.
  for (const char* slope : {"100000", "250000"})
    expectCurveError(
        "plateau_slope=\"10000\"", std::string("plateau_slope=\"") + slope + "\"",
        {"'plateau_slope' must be below knee_force / knee_velocity (100000", "concave"});
}

TEST_F(SemiActiveDamperLoaderTest, CurveMinDampingAbovePlateauSlope) {
  expectCurveError("min_damping=\"1000\"", "min_damping=\"10001\"",
                   {"'min_damping' must not exceed 'plateau_slope'"});
}

TEST_F(SemiActiveDamperLoaderTest, CurveMinDampingAtOrAboveTheSecant) {
  // F_max(v_k) = F_k would not exceed F_min(v_k) = c_min v_k.
  for (const char* damping : {"100000", "300000"})
    expectCurveError("min_damping=\"1000\"", std::string("min_damping=\"") + damping + "\"",
                     {"'min_damping' must be below knee_force / knee_velocity (100000",
                      "F_max must exceed F_min"});
}

TEST_F(SemiActiveDamperLoaderTest, DuplicateCurveName) {
  const std::string curve =
      "  <rail:damper_curve name=\"soft\" " + std::string(kCurveAttributes) + "/>\n</robot>";
  const std::string text = mutate("</robot>", curve);
  expectError(text, {"<rail:damper_curve name=\"soft\">",
                     "duplicate damper curve name \"soft\" (first on line " +
                         std::to_string(curveLine()) + ")"});
}

TEST_F(SemiActiveDamperLoaderTest, DamperMissingAttribute) {
  expectError(mutate(" curve=\"soft\"/>", "/>"),
              {"<rail:semi_active_damper name=\"damper_1\">", "missing attribute 'curve'"});
  expectError(mutate(" element=\"primary_1\"", ""),
              {"<rail:semi_active_damper name=\"damper_1\">", "missing attribute 'element'"});
  expectError(mutate("name=\"damper_1\" ", ""),
              {"<rail:semi_active_damper>", "missing attribute 'name'"});
  expectError(mutate("name=\"damper_1\"", "name=\"\""),
              {"<rail:semi_active_damper name=\"\">", "attribute 'name' is empty"});
}

TEST_F(SemiActiveDamperLoaderTest, DamperUnknownAttribute) {
  expectError(mutate("curve=\"soft\"/>", "curve=\"soft\" kpc=\"2\"/>"),
              {"<rail:semi_active_damper name=\"damper_1\">",
               "unknown attribute 'kpc' (expected one of: name, element, curve, direction)"});
}

TEST_F(SemiActiveDamperLoaderTest, DuplicateDamperName) {
  expectError(mutate("name=\"damper_2\"", "name=\"damper_1\""),
              {"<rail:semi_active_damper name=\"damper_1\">",
               "duplicate semi-active damper name \"damper_1\" (first on line " +
                   std::to_string(curveLine() + 1) + ")"});
}

TEST_F(SemiActiveDamperLoaderTest, DamperOnUnknownElement) {
  expectError(
      mutate("element=\"primary_1\"", "element=\"primary_9\""),
      {"<rail:semi_active_damper name=\"damper_1\">", "element \"primary_9\" does not exist"});
}

TEST_F(SemiActiveDamperLoaderTest, DamperOnAirSpring) {
  expectError(mutate("element=\"primary_2\"", "element=\"air\""),
              {"<rail:semi_active_damper name=\"damper_2\">",
               "element \"air\" is not a <rail:spring_damper>: only its damper can be replaced"});
}

// The controller commands a damper from the body at its upper end: a wheelset there is refused.
TEST_F(SemiActiveDamperLoaderTest, DamperWithItsUpperEndOnAWheelset) {
  base_ = mutate(R"(<rail:upper link="bogie" xyz="-1.25 0 0"/><rail:lower link="wheelset_1"/>)",
                 R"(<rail:upper link="wheelset_1"/><rail:lower link="bogie" xyz="-1.25 0 0"/>)");
  expectError(mutate(R"(<rail:semi_active_damper name="damper_1")",
                     R"(<rail:semi_active_damper name="damper_1")"),
              {"<rail:semi_active_damper name=\"damper_1\">", "upper end on a wheelset"});
}

TEST_F(SemiActiveDamperLoaderTest, TwoDampersOnOneElement) {
  expectError(mutate("element=\"primary_2\"", "element=\"primary_1\""),
              {"<rail:semi_active_damper name=\"damper_2\">",
               "element \"primary_1\" already has a vertical semi-active damper (\"damper_1\")"});
}

// direction="lateral" replaces the element's lateral damper: a second damper on the same element
// then, and any other word refused.
TEST_F(SemiActiveDamperLoaderTest, LateralDirection) {
  const VehicleDescription v = loadVehicleFromString(
      mutate("element=\"primary_2\" curve", "element=\"primary_1\" direction=\"lateral\" curve"),
      "lateral.urdf");
  ASSERT_EQ(v.semi_active_dampers.size(), 2u);
  EXPECT_EQ(v.semi_active_dampers[0].direction, DamperDirection::kVertical);
  EXPECT_EQ(v.semi_active_dampers[1].direction, DamperDirection::kLateral);
  EXPECT_EQ(v.semi_active_dampers[1].element, v.semi_active_dampers[0].element);
  expectError(mutate("curve=\"soft\"/>", "curve=\"soft\" direction=\"sideways\"/>"),
              {"<rail:semi_active_damper name=\"damper_1\">",
               "attribute 'direction' must be vertical or lateral, got \"sideways\""});
}

TEST_F(SemiActiveDamperLoaderTest, DamperWithUnknownCurve) {
  expectError(mutate("curve=\"soft\"/>", "curve=\"hard\"/>"),
              {"<rail:semi_active_damper name=\"damper_1\">",
               "damper curve \"hard\" does not exist (expected the name of a "
               "<rail:damper_curve>)"});
}

TEST_F(SemiActiveDamperLoaderTest, UnknownExtensionElementListsTheNewOnes) {
  expectError(mutate("</robot>", "<rail:semi_active name=\"x\"/>\n</robot>"),
              {"<rail:semi_active name=\"x\">", "unknown element", "<rail:damper_curve>",
               "<rail:semi_active_damper>"});
}

TEST_F(SemiActiveDamperLoaderTest, AnyNamespacePrefix) {
  std::string text = base_;
  for (size_t at; (at = text.find("rail:")) != std::string::npos;) text.replace(at, 5, "v:");
  text.replace(text.find("xmlns:rail"), 10, "xmlns:v");
  const VehicleDescription v = loadVehicleFromString(text, "small.urdf");
  EXPECT_EQ(v.semi_active_dampers.size(), 2u);
  const std::string bad = text.replace(text.find("element=\"primary_1\""), 19, "element=\"air\"");
  try {
    loadVehicleFromString(bad, "bad.urdf");
    ADD_FAILURE() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("is not a <v:spring_damper>"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace railsim
