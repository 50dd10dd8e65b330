// Design sweeps: the parameters as they change a vehicle, the sweep file's grid and its errors in
// one line with the file, the line and the key.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/vehicle_layout.h"
#include "study/design_parameters.h"
#include "study/study_results.h"
#include "study/sweep_file.h"
#include "support/test_directory.h"
#include "support/test_paths.h"
#include "track/track_profile.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

VehicleDescription loadConfig(int n) {
  return loadVehicle(test::sourcePath("models/config" + std::to_string(n) + ".urdf"));
}

TEST(DesignParametersTest, EachSetsWhatItNames) {
  VehicleDescription v = loadConfig(1);
  applyDesignParameter(v, "primary_stiffness", 5e6);
  applyDesignParameter(v, "secondary_damping", 1e4);
  int primaries = 0, secondaries = 0;
  for (const SuspensionElement& e : v.elements) {
    const bool primary = v.bodies[e.lower.body].role == BodyRole::kWheelset;
    if (primary) {
      EXPECT_EQ(e.stiffness_N_per_m, 5e6) << e.name;
      ++primaries;
    } else {
      EXPECT_EQ(e.damping_N_s_per_m, 1e4) << e.name;
      ++secondaries;
    }
  }
  EXPECT_EQ(primaries, 4);
  EXPECT_EQ(secondaries, 2);
  applyDesignParameter(v, "bogie_mass", 2500);
  applyDesignParameter(v, "bogie_pitch_inertia", 1800);
  for (int b : v.findBogies()) {
    EXPECT_EQ(v.bodies[b].mass_kg, 2500);
    EXPECT_EQ(v.bodies[b].pitch_inertia_kg_m2, 1800);
  }
  // The carbody's mass carries its beam's density and modal masses; frequencies are kept.
  const FlexibleBody before = v.flexible_bodies[0];
  const int carbody = findCarbody(v);
  const double ratio = 40000 / v.bodies[carbody].mass_kg;
  applyDesignParameter(v, "carbody_mass", 40000);
  EXPECT_EQ(v.bodies[carbody].mass_kg, 40000);
  EXPECT_NEAR(v.flexible_bodies[0].linear_density_kg_m, ratio * before.linear_density_kg_m, 1e-9);
  EXPECT_NEAR(v.flexible_bodies[0].modes[1].modal_mass_kg, ratio * before.modes[1].modal_mass_kg,
              1e-6);
  EXPECT_EQ(v.flexible_bodies[0].modes[0].angular_frequency_rad_s,
            before.modes[0].angular_frequency_rad_s);
  applyDesignParameter(v, "bending_frequency_1", 10.0);
  applyDesignParameter(v, "bending_damping_2", 0.03);
  EXPECT_DOUBLE_EQ(v.flexible_bodies[0].modes[0].angular_frequency_rad_s, 20 * M_PI);
  EXPECT_EQ(v.flexible_bodies[0].modes[1].damping_ratio, 0.03);
}

// An element for the lateral model alone (a yaw damper, no vertical stiffness) is in no stage.
TEST(DesignParametersTest, LateralOnlyElementsAreInNoStage) {
  VehicleDescription v = loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"));
  SuspensionElement yaw_damper = v.elements.back();
  yaw_damper.name = "yaw_damper";
  yaw_damper.stiffness_N_per_m = 0.0, yaw_damper.damping_N_s_per_m = 0.0;
  yaw_damper.longitudinal_damping_N_s_per_m = 2e5;
  v.elements.push_back(yaw_damper);
  applyDesignParameter(v, "secondary_stiffness", 9e5);
  applyDesignParameter(v, "secondary_damping", 3e4);
  EXPECT_EQ(v.elements.back().stiffness_N_per_m, 0.0);
  EXPECT_EQ(v.elements.back().damping_N_s_per_m, 0.0);
  EXPECT_EQ(v.elements[v.elements.size() - 2].stiffness_N_per_m, 9e5);
}

// The lateral parameters set the lateral model's values of their stage, the yaw dampers and
// every wheelset; a vehicle without them is refused.
TEST(DesignParametersTest, LateralParametersSetTheLateralModel) {
  VehicleDescription v = loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"));
  SuspensionElement yaw_damper = v.elements.back();  // a secondary: between two free bodies
  yaw_damper.name = "yaw_damper";
  yaw_damper.stiffness_N_per_m = 0.0, yaw_damper.damping_N_s_per_m = 0.0;
  yaw_damper.lateral_stiffness_N_per_m = 0.0, yaw_damper.half_spacing_m = 1.2;
  yaw_damper.longitudinal_damping_N_s_per_m = 2e5;
  v.elements.push_back(yaw_damper);
  applyDesignParameter(v, "primary_lateral_stiffness", 7e6);
  applyDesignParameter(v, "primary_longitudinal_stiffness", 8e6);
  applyDesignParameter(v, "secondary_lateral_damping", 3e4);
  applyDesignParameter(v, "yaw_damping", 5e5);
  applyDesignParameter(v, "conicity", 0.25);
  int primaries = 0, secondaries = 0, wheelsets = 0;
  for (const SuspensionElement& e : v.elements) {
    const bool primary = v.bodies[e.lower.body].role == BodyRole::kWheelset ||
                         v.bodies[e.upper.body].role == BodyRole::kWheelset;
    if (e.name == "yaw_damper") {
      EXPECT_EQ(e.longitudinal_damping_N_s_per_m, 5e5);
      EXPECT_EQ(e.lateral_damping_N_s_per_m, yaw_damper.lateral_damping_N_s_per_m);
    } else if (primary) {
      EXPECT_EQ(e.lateral_stiffness_N_per_m, 7e6) << e.name;
      EXPECT_EQ(e.longitudinal_stiffness_N_per_m, 8e6) << e.name;
      ++primaries;
    } else {
      EXPECT_EQ(e.lateral_damping_N_s_per_m, 3e4) << e.name;
      EXPECT_NE(e.longitudinal_damping_N_s_per_m, 5e5) << e.name;
      ++secondaries;
    }
  }
  for (const Body& b : v.bodies) {
    if (b.role != BodyRole::kWheelset) continue;
    EXPECT_EQ(b.contact.conicity, 0.25);
    ++wheelsets;
  }
  EXPECT_GT(primaries, 0);
  EXPECT_GT(secondaries, 0);
  EXPECT_EQ(wheelsets, 4);
  const auto message = [](VehicleDescription vehicle, const std::string& name, double value) {
    try {
      applyDesignParameter(vehicle, name, value);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(v, "conicity", 0.0),
            "conicity: expected a value in (0, 1] (equivalent conicity), got 0");
  EXPECT_EQ(message(loadConfig(1), "conicity", 0.2),
            "conicity: the vehicle has no wheelset with lateral data");
  EXPECT_EQ(message(loadConfig(1), "primary_lateral_stiffness", 1e6),
            "primary_lateral_stiffness: the vehicle's elements of that stage have no lateral data");
  EXPECT_NE(message(loadVehicle(test::sourcePath("models/config1_3d.urdf")), "yaw_damping", 1e5)
                .find("yaw_damping: the vehicle has no yaw damper"),
            std::string::npos);
}

TEST(DesignParametersTest, AirSpringsAreSecondaries) {
  VehicleDescription v = loadConfig(2);
  // Its damper is in series with the lower spring: 0 would make the model singular.
  EXPECT_THROW(applyDesignParameter(v, "secondary_damping", 0.0), std::invalid_argument);
  applyDesignParameter(v, "secondary_stiffness", 5e5);
  int air_springs = 0;
  for (const SuspensionElement& e : v.elements) {
    if (e.kind != ElementKind::kNishimuraAirSpring) continue;
    EXPECT_EQ(e.stiffness_N_per_m, 5e5);
    ++air_springs;
  }
  EXPECT_EQ(air_springs, 2);
}

TEST(DesignParametersTest, WrongNamesValuesAndVehiclesAreRefused) {
  VehicleDescription v = loadConfig(1);
  const auto message = [&](const std::string& name, double value) {
    try {
      applyDesignParameter(v, name, value);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("wheel_radius", 1),
            "wheel_radius: unknown design parameter; known: " + listDesignParameters());
  EXPECT_EQ(message("primary_stiffness", 0),
            "primary_stiffness: expected a value in (0, 1e+12] "
            "N/m, got 0");
  EXPECT_EQ(message("primary_damping", -1).rfind("primary_damping: expected a value in [0", 0), 0u);
  EXPECT_EQ(message("bending_damping_1", 1.0).rfind("bending_damping_1: expected", 0), 0u);
  EXPECT_EQ(message("bending_frequency_9", 10),
            "bending_frequency_9: the carbody has no bending "
            "mode 9");
  EXPECT_EQ(message("carbody_mass", std::nan("")).rfind("carbody_mass: expected", 0), 0u);
  EXPECT_FALSE(isDesignParameter("bending_frequency_0"));
  EXPECT_FALSE(isDesignParameter("bending_frequency_x"));
  EXPECT_TRUE(isDesignParameter("bending_frequency_12"));
}

// bogie_spacing is the model file with the bogies' joints and the secondary supports moved.
TEST(DesignParametersTest, BogieSpacingMovesTheBogiesAsTheModelFileWould) {
  VehicleDescription v = loadConfig(1);
  applyDesignParameter(v, "bogie_spacing", 16.0);
  std::string text = test::readText(test::sourcePath("models/config1.urdf"));
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"\"-9.5 0 0\"", "\"-8 0 0\""},
                                 {"\"9.5 0 0\"", "\"8 0 0\""}}) {
    for (size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + 1))
      text.replace(at, from.size(), to);
  }
  const VehicleDescription expected = loadVehicleFromString(text, "moved.urdf");
  ASSERT_EQ(v.bodies.size(), expected.bodies.size());
  for (size_t b = 0; b < v.bodies.size(); ++b)
    EXPECT_NEAR(v.bodies[b].com_position_m[0], expected.bodies[b].com_position_m[0], 1e-12)
        << v.bodies[b].name;
  for (size_t e = 0; e < v.elements.size(); ++e) {
    EXPECT_NEAR(v.elements[e].upper.offset_from_com_m[0],
                expected.elements[e].upper.offset_from_com_m[0], 1e-12)
        << v.elements[e].name;
    EXPECT_NEAR(v.elements[e].lower.offset_from_com_m[0],
                expected.elements[e].lower.offset_from_com_m[0], 1e-12)
        << v.elements[e].name;
  }
  const std::vector<ComfortPoint> points = findComfortPoints(VehicleLayout(v, false));
  EXPECT_DOUBLE_EQ(points.front().dx_m, -8.0);
  EXPECT_DOUBLE_EQ(points.back().dx_m, 8.0);
  EXPECT_EQ(calcWheelsetOffsets(v), calcWheelsetOffsets(expected));
}

TEST(DesignParametersTest, BogieSpacingMustKeepTheBogiesApartAndOnTheBeam) {
  VehicleDescription v = loadConfig(1);
  const auto message = [&](double value) {
    VehicleDescription copy = v;
    try {
      applyDesignParameter(copy, "bogie_spacing", value);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message(2.0), "bogie_spacing: 2 m puts the bogies' wheelsets on top of each other");
  EXPECT_EQ(message(25.0),
            "bogie_spacing: 25 m puts \"secondary_1\" off the carbody's 24.5 m beam");
  EXPECT_EQ(message(0.0).rfind("bogie_spacing: expected a value in (0, 1000] m", 0), 0u);
  EXPECT_EQ(message(24.0), "no error");
  // One bogie frame under the carbody: nothing to space.
  v = loadVehicleFromString(R"(<robot name="one" xmlns:rail="urn:railsim:vehicle:1">
  <link name="wheelset"/>
  <link name="bogie"><inertial><mass value="3000"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="2200" iyz="0" izz="1"/></inertial></link>
  <link name="carbody"><inertial><mass value="17000"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1e6" iyz="0" izz="1"/></inertial></link>
  <joint name="j1" type="floating"><parent link="carbody"/><child link="bogie"/></joint>
  <joint name="j2" type="floating"><parent link="bogie"/><child link="wheelset"/></joint>
  <rail:wheelset link="wheelset"/>
  <rail:spring_damper name="primary" stiffness="2400000" damping="5000">
    <rail:upper link="bogie"/><rail:lower link="wheelset"/></rail:spring_damper>
  <rail:spring_damper name="secondary" stiffness="500000" damping="5000">
    <rail:upper link="carbody"/><rail:lower link="bogie"/></rail:spring_damper>
</robot>)",
                            "one.urdf");
  EXPECT_EQ(message(19.0),
            "bogie_spacing: needs a carbody on exactly two bogie frames, the vehicle has 1");
}

class SweepFileTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTestDirectory("sweep_file"); }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& parameters) {
    std::ofstream(dir_ / "base.toml") << "vehicle = \"" << test::sourcePath("models/config1.urdf")
                                      << "\"\nspeeds_km_h = [100]\nduration_s = 3\n"
                                         "[track]\nspectrum = \"ore-b176-low\"\n";
    const fs::path path = dir_ / "s.toml";
    std::ofstream(path) << "study = \"base.toml\"\n" << parameters;
    return path.string();
  }
  std::string error(const std::string& parameters) {
    try {
      loadSweep(write(parameters));
    } catch (const ModelError& e) {
      return e.what();
    }
    return "no error";
  }
  fs::path dir_;
};

TEST_F(SweepFileTest, GridOfValuesAndRanges) {
  const SweepDescription sweep =
      loadSweep(write("[[parameter]]\nname = \"primary_stiffness\"\nvalues = [1e6, 2e6]\n"
                      "[[parameter]]\nname = \"bogie_mass\"\nfrom = 1000\nto = 4000\nsteps = 3\n"
                      "spacing = \"log\"\n"));
  EXPECT_EQ(sweep.study.vehicle_path, test::sourcePath("models/config1.urdf"));
  ASSERT_EQ(sweep.parameters.size(), 2u);
  EXPECT_EQ(sweep.parameters[0].line, 2);
  EXPECT_NEAR(sweep.parameters[1].values[1], 2000, 1e-9);  // log: the geometric mean
  EXPECT_EQ(sweep.parameters[1].values[2], 4000);
  EXPECT_EQ(sweep.getNumDesigns(), 6u);
  // The first parameter varies slowest.
  EXPECT_EQ(sweep.getDesignValues(0), (std::vector<double>{1e6, 1000}));
  EXPECT_EQ(sweep.getDesignValues(2), (std::vector<double>{1e6, 4000}));
  EXPECT_EQ(sweep.getDesignValues(3), (std::vector<double>{2e6, 1000}));
  const SweepDescription linear =
      loadSweep(write("[[parameter]]\nname = \"bogie_mass\"\nfrom = 1000\nto = 4000\nsteps = 4\n"));
  EXPECT_EQ(linear.parameters[0].values, (std::vector<double>{1000, 2000, 3000, 4000}));
}

TEST_F(SweepFileTest, ErrorsNameTheFileLineAndKey) {
  const std::string path = (dir_ / "s.toml").string();
  EXPECT_EQ(error("[[parameter]]\nname = \"wheel\"\nvalues = [1]\n")
                .rfind(path + ":3: parameter.name: unknown design parameter \"wheel\"", 0),
            0u);
  EXPECT_EQ(error("[[parameter]]\nname = \"bogie_mass\"\nvalues = [1]\nfrom = 1\n"),
            path + ":4: parameter.values: give values or from/to/steps, not both");
  EXPECT_NE(error("[[parameter]]\nname = \"bogie_mass\"\nfrom = 1\nto = 2\nsteps = 1\n")
                .find("parameter.steps"),
            std::string::npos);
  EXPECT_NE(error("[[parameter]]\nname = \"bogie_mass\"\nfrom = 0\nto = 2\nsteps = 3\n"
                  "spacing = \"log\"\n")
                .find("a log spacing needs positive from and to"),
            std::string::npos);
  EXPECT_NE(error("[[parameter]]\nname = \"bogie_mass\"\nvalues = [1]\n"
                  "[[parameter]]\nname = \"bogie_mass\"\nvalues = [2]\n")
                .find("\"bogie_mass\" is already swept (line 2)"),
            std::string::npos);
  EXPECT_NE(error("[[parameter]]\nname = \"bogie_mass\"\nfrom = 1\nto = 2\nsteps = 1000\n"
                  "[[parameter]]\nname = \"carbody_mass\"\nfrom = 1\nto = 2\nsteps = 1000\n")
                .find("at most 100000"),
            std::string::npos);
  EXPECT_NE(error("").find("parameter"), std::string::npos);  // at least one
  EXPECT_NE(
      error("colour = 1\n[[parameter]]\nname = \"bogie_mass\"\nvalues = [1]\n").find("colour"),
      std::string::npos);
}

}  // namespace
}  // namespace railsim
