// The model loader: what it reads from the shipped files, and one test per kind of bad input,
// each checking the file, the line, the element and what was expected.
#include "model/model_loader.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "model/model_error.h"
#include "support/model_mutation.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

class ModelLoaderTest : public test::ModelMutationTest {
 protected:
  void SetUp() override { base_ = test::readText(test::sourcePath("models/config1.urdf")); }
};

TEST_F(ModelLoaderTest, ReadsConfig1) {
  const VehicleDescription v = loadVehicleFromString(base_, "config1.urdf");
  ASSERT_EQ(v.bodies.size(), 7u);
  EXPECT_EQ(v.bodies[0].role, BodyRole::kWheelset);
  const Body& carbody = v.bodies[v.findBody("carbody")];
  EXPECT_EQ(carbody.mass_kg, 34250.0);
  EXPECT_EQ(carbody.pitch_inertia_kg_m2, 2e6);
  const Body& bogie_2 = v.bodies[v.findBody("bogie_2")];
  EXPECT_EQ(bogie_2.com_position_m[0], 9.5);  // a = 19 / 2
  EXPECT_EQ(v.bodies[v.findBody("wheelset_21")].com_position_m[0], 9.5 - 1.25);
  ASSERT_EQ(v.elements.size(), 6u);
  EXPECT_EQ(v.elements[0].name, "primary_11");
  EXPECT_EQ(v.elements[0].upper.offset_from_com_m[0], -1.25);
  EXPECT_EQ(v.elements[4].upper.offset_from_com_m[0], -9.5);
  ASSERT_EQ(v.flexible_bodies.size(), 1u);
  ASSERT_EQ(v.flexible_bodies[0].modes.size(), 2u);
  EXPECT_EQ(v.flexible_bodies[0].modes[1].angular_frequency_rad_s, 146.6);
  EXPECT_NEAR(v.flexible_bodies[0].modes[0].modal_mass_kg, 34250.0, 1e-6);
}

TEST_F(ModelLoaderTest, ReadsConfig2AirSprings) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  const SuspensionElement& air = v.elements[4];
  EXPECT_EQ(air.kind, ElementKind::kNishimuraAirSpring);
  EXPECT_EQ(air.stiffness_N_per_m, 67400.0);
  EXPECT_EQ(air.upper_stiffness_N_per_m, 2740000.0);
  EXPECT_EQ(air.lower_stiffness_N_per_m, 1150800.0);
  EXPECT_EQ(air.damping_N_s_per_m, 58800.0);
}

TEST_F(ModelLoaderTest, ModeCountFromOptionsUsesBendingStiffnessForHigherModes) {
  LoadOptions options;
  options.bending_modes = 6;
  const VehicleDescription v = loadVehicleFromString(base_, "config1.urdf", options);
  const std::vector<BendingMode>& modes = v.flexible_bodies[0].modes;
  ASSERT_EQ(modes.size(), 6u);
  EXPECT_EQ(modes[0].angular_frequency_rad_s, 53.2);  // given in the file
  // Mode 3 from EJ: omega_3 = omega_1 (gL_3 / gL_1)^2 for the EJ derived from omega_1.
  EXPECT_NEAR(modes[2].angular_frequency_rad_s, 53.2 * std::pow(10.9956 / 4.7300, 2), 0.05);
}

TEST_F(ModelLoaderTest, MissingFile) {
  try {
    loadVehicle("/nonexistent/vehicle.urdf");
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_STREQ(e.what(),
                 "/nonexistent/vehicle.urdf:0: cannot open the model file: No such file or "
                 "directory");
  }
}

TEST_F(ModelLoaderTest, MalformedXml) {
  const std::string text = mutate("</rail:spring_damper>", "</rail:spring>");
  line_ -= 2;  // tinyxml2 names the line of the element left open
  expectError(text, {"malformed XML (XML_ERROR_MISMATCHED_ELEMENT)", "rail:spring_damper"});
}

TEST_F(ModelLoaderTest, MissingAttribute) {
  expectError(mutate("stiffness=\"2400000\" damping", "damping"),
              {"<rail:spring_damper name=\"primary_11\">", "missing attribute 'stiffness'"});
}

TEST_F(ModelLoaderTest, NonNumericAttribute) {
  expectError(mutate("stiffness=\"2400000\"", "stiffness=\"stiff\""),
              {"<rail:spring_damper name=\"primary_11\">",
               "attribute 'stiffness' must be a decimal number (no spaces, no hexadecimal), got "
               "\"stiff\""});
}

TEST_F(ModelLoaderTest, NanAttribute) {
  expectError(
      mutate("damping=\"5000\"", "damping=\"nan\""),
      {"primary_11",
       "attribute 'damping' must be a decimal number (no spaces, no hexadecimal), got \"nan\""});
}

TEST_F(ModelLoaderTest, InfiniteAttribute) {
  expectError(mutate("<mass value=\"3000\"/>", "<mass value=\"inf\"/>"),
              {"<mass> in <link name=\"bogie_1\">",
               "must be a decimal number (no spaces, no hexadecimal), got \"inf\""});
}

// urdfdom reads "0x10" and " 3000 " as 0: the loader refuses what urdfdom would misread.
TEST_F(ModelLoaderTest, HexadecimalOrPaddedNumber) {
  expectError(mutate("iyy=\"2200\"", "iyy=\"0x10\""),
              {"<inertia> in <link name=\"bogie_1\">", "'iyy' must be a decimal number", "0x10"});
  expectError(mutate("<mass value=\"3000\"/>", "<mass value=\" 3000 \"/>"),
              {"<mass> in <link name=\"bogie_1\">", "must be a decimal number"});
}

TEST_F(ModelLoaderTest, NumberOutOfTheModelRange) {
  expectError(mutate("<mass value=\"3000\"/>", "<mass value=\"1e-300\"/>"),
              {"<mass> in <link name=\"bogie_1\">", "must be 0 or of magnitude 1e-09 to 1e+12"});
  expectError(mutate("stiffness=\"2400000\"", "stiffness=\"1e308\""),
              {"primary_11", "'stiffness' must be 0 or of magnitude"});
  expectError(mutate("stiffness=\"2400000\"", "stiffness=\"1e400\""),
              {"primary_11", "'stiffness' must be 0 or of magnitude"});
}

// bogie_1 and wheelset_11 each other's parent: the cycle is named at its joint, before urdfdom
// (which would leave both off its tree and leak them) sees it.
TEST_F(ModelLoaderTest, JointCycle) {
  const std::string message =
      loadError(mutate("<parent link=\"carbody\"/><child link=\"bogie_1\"/>",
                       "<parent link=\"wheelset_11\"/><child link=\"bogie_1\"/>"));
  EXPECT_THAT(message, ::testing::HasSubstr("<joint name=\"carbody_to_bogie_1\">: closes a cycle"));
}

TEST_F(ModelLoaderTest, TwoParents) {
  const std::string message =
      loadError(mutate("<parent link=\"bogie_1\"/><child link=\"wheelset_11\"/>",
                       "<parent link=\"bogie_1\"/><child link=\"bogie_2\"/>"));
  EXPECT_THAT(message, ::testing::HasSubstr("<joint name=\"bogie_1_to_wheelset_11\">: link "
                                            "\"bogie_2\" already has a parent (joint "
                                            "\"carbody_to_bogie_2\")"));
}

TEST_F(ModelLoaderTest, NonPositiveMass) {
  expectError(mutate("<mass value=\"3000\"/>", "<mass value=\"0\"/>"),
              {"<mass> in <link name=\"bogie_1\">", "attribute 'value' must be > 0, got \"0\""});
}

TEST_F(ModelLoaderTest, NonPositiveInertia) {
  expectError(mutate("iyy=\"2200\"", "iyy=\"-2200\""),
              {"<inertia> in <link name=\"bogie_1\">", "attribute 'iyy' must be > 0"});
}

TEST_F(ModelLoaderTest, NonPositiveStiffness) {
  expectError(mutate("stiffness=\"500000\"", "stiffness=\"0\""),
              {"<rail:spring_damper name=\"secondary_1\">", "attribute 'stiffness' must be > 0"});
}

TEST_F(ModelLoaderTest, NonPositiveLength) {
  expectError(mutate("length=\"24.5\"", "length=\"-24.5\""),
              {"<rail:flexible_body link=\"carbody\">", "attribute 'length' must be > 0"});
}

TEST_F(ModelLoaderTest, NegativeDamping) {
  expectError(mutate("damping=\"40000\"", "damping=\"-1\""),
              {"secondary_1", "attribute 'damping' must be >= 0, got \"-1\""});
}

TEST_F(ModelLoaderTest, UnknownExtensionElement) {
  expectError(mutate("</robot>", "<rail:spring name=\"x\"/>\n</robot>"),
              {"<rail:spring name=\"x\">", "unknown element"});
}

TEST_F(ModelLoaderTest, UnknownPlainElement) {
  expectError(mutate("</robot>", "<bogie name=\"x\"/>\n</robot>"),
              {"<bogie name=\"x\">", "unknown element"});
}

TEST_F(ModelLoaderTest, UnknownAttribute) {
  expectError(mutate("stiffness=\"2400000\"", "stifness=\"2400000\""),
              {"primary_11", "unknown attribute 'stifness'"});
}

TEST_F(ModelLoaderTest, EndOnMissingLink) {
  expectError(mutate("<rail:lower link=\"wheelset_11\"/>", "<rail:lower link=\"wheelset_99\"/>"),
              {"<rail:lower link=\"wheelset_99\">", "link \"wheelset_99\" does not exist"});
}

TEST_F(ModelLoaderTest, JointOnMissingLink) {
  expectError(mutate("<child link=\"wheelset_11\"/>", "<child link=\"wheelset_99\"/>"),
              {"<child link=\"wheelset_99\">",
               "link \"wheelset_99\" of joint \"bogie_1_to_wheelset_11\" does not exist"});
}

TEST_F(ModelLoaderTest, DuplicateElementName) {
  expectError(mutate("name=\"primary_12\"", "name=\"primary_11\""),
              {"duplicate element name \"primary_11\""});
}

TEST_F(ModelLoaderTest, DuplicateLinkName) {
  expectError(mutate("<link name=\"wheelset_12\"/>", "<link name=\"wheelset_11\"/>"),
              {"duplicate link name \"wheelset_11\""});
}

TEST_F(ModelLoaderTest, BothEndsOnOneLink) {
  expectError(mutate("<rail:lower link=\"wheelset_11\"/>", "<rail:lower link=\"bogie_1\"/>"),
              {"both ends of \"primary_11\" are on the same link"});
}

TEST_F(ModelLoaderTest, MissingNamespace) {
  expectError(mutate(" xmlns:rail=\"urn:railsim:vehicle:1\"", ""),
              {"<robot name=\"config1\">", "xmlns:rail=\"urn:railsim:vehicle:1\""});
}

TEST_F(ModelLoaderTest, RotatedJointOrigin) {
  expectError(mutate("<origin xyz=\"-9.5 0 0\"/>", "<origin xyz=\"-9.5 0 0\" rpy=\"0 0.1 0\"/>"),
              {"attribute 'rpy' must be \"0 0 0\""});
}

TEST_F(ModelLoaderTest, TooFewModesDefined) {
  const std::string text = mutate("modes=\"2\"", "modes=\"7\"");
  expectError(text, {"uses 7 bending modes but has no <rail:mode number=\"7\">"});
}

TEST_F(ModelLoaderTest, ModeWithoutFrequencyNeedsBendingStiffness) {
  const std::string text = mutate(" bending_stiffness=\"2.848e9\" modes=\"2\"", " modes=\"3\"");
  line_ += 3;  // the third <rail:mode>, below the flexible body
  expectError(text, {"<rail:mode>", "missing attribute 'angular_frequency'"});
}

TEST_F(ModelLoaderTest, FreeBodyWithoutInertial) {
  expectError(
      mutate("<link name=\"carbody\">",
             "<link name=\"spare\"/><joint name=\"j\" type=\"floating\"><parent "
             "link=\"carbody\"/><child link=\"spare\"/></joint>\n  <link name=\"carbody\">"),
      {"<link name=\"spare\">", "a free body needs <inertial>"});
}

}  // namespace
}  // namespace railsim
