// Modal analysis against thesis Tables 3.6, 3.7 (configuration 1) and 3.16 (configuration 2).
// Frequencies within 0.1 %, damping ratios within 2 % when estimated as the thesis does
// (xi = -Re/Im). See docs/validation.md for the rows of Table 3.16 that do not reproduce.
#include "analysis/modal_analysis.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/model_loader.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

struct Expected {
  std::string name;
  double frequency_Hz;
  double damping_ratio;
};

const Mode& findMode(const std::vector<Mode>& modes, const std::string& name) {
  for (const Mode& m : modes)
    if (m.name == name) return m;
  throw std::runtime_error("no mode named " + name);
}

void expectMatches(const Mode& mode, const Expected& e) {
  const double f = mode.damped_angular_frequency_rad_s / (2 * M_PI);
  EXPECT_NEAR(f, e.frequency_Hz, 1e-3 * e.frequency_Hz) << e.name;
  EXPECT_NEAR(mode.damping_ratio_thesis, e.damping_ratio, 0.02 * e.damping_ratio) << e.name;
}

class Config1Modes : public ::testing::Test {
 protected:
  Config1Modes()
      : vehicle_(loadVehicle(test::sourcePath("models/config1.urdf"))),
        model_(vehicle_),
        modes_(calcModes(model_, vehicle_)) {}
  VehicleDescription vehicle_;
  StateSpaceModel model_;
  std::vector<Mode> modes_;
};

TEST_F(Config1Modes, Table36Frequencies) {
  // The bogie bounce pair from Table 3.7; Table 3.6 prints their mean, 6.5277 Hz.
  const std::vector<Expected> table = {{"carbody bounce", 0.8065, 0.1880},
                                       {"carbody pitch", 0.9998, 0.2394},
                                       {"in-phase bogie bounce", 6.5790, 0.2103},
                                       {"counter-phase bogie bounce", 6.4763, 0.2122},
                                       {"bending 1", 8.3975, 0.0360},
                                       {"bending 2", 23.3095, 0.0505}};
  ASSERT_EQ(modes_.size(), 8u);
  for (const Expected& e : table) expectMatches(findMode(modes_, e.name), e);
  int bogie_pitch = 0;
  for (const Mode& m : modes_)
    if (m.name.rfind("bogie pitch", 0) == 0) {
      expectMatches(m, {"bogie pitch", 9.2754, 0.0609});
      ++bogie_pitch;
    }
  EXPECT_EQ(bogie_pitch, 2);
}

TEST_F(Config1Modes, Table37ModeShapeAmplitudes) {
  enum { zB1, thB1, zB2, thB2, zA, thA, G1, G2 };
  struct Row {
    std::string mode;
    int coordinate;
    double amplitude;
  };
  const std::vector<Row> rows = {{"in-phase bogie bounce", zB1, 0.7056},
                                 {"in-phase bogie bounce", zA, 0.0405},
                                 {"in-phase bogie bounce", G1, 0.0518},
                                 {"counter-phase bogie bounce", zB2, 0.7071},
                                 {"counter-phase bogie bounce", thA, 0.0066},
                                 {"carbody bounce", zB1, 0.0956},
                                 {"carbody bounce", zA, 0.9908},
                                 {"carbody bounce", G1, 0.0090},
                                 {"carbody pitch", zB2, 0.5650},
                                 {"carbody pitch", thA, 0.6012},
                                 {"carbody pitch", G2, 0.0020},
                                 {"bending 1", zB1, 0.4320},
                                 {"bending 1", zA, 0.0322},
                                 {"bending 1", G1, 0.7910},
                                 {"bending 2", zB1, 0.0274},
                                 {"bending 2", thA, 0.0007},
                                 {"bending 2", G2, 0.9992}};
  for (const Row& r : rows)
    EXPECT_NEAR(findMode(modes_, r.mode).amplitude[r.coordinate], r.amplitude, 1.5e-4)
        << r.mode << " coordinate " << r.coordinate;
  // Phases: the bogies bounce together in the in-phase mode and oppositely in the other.
  EXPECT_NEAR(findMode(modes_, "in-phase bogie bounce").phase_deg[zB1], 0.0, 1e-6);
  EXPECT_NEAR(std::abs(findMode(modes_, "counter-phase bogie bounce").phase_deg[zB2]), 180.0, 1e-6);
}

TEST(Config2Modes, Table16BogiePitchReproduces) {
  // Bogie pitch only involves the primary suspension and reproduces to the printed digits.
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  const StateSpaceModel model(v);
  const std::vector<Mode> modes = calcModes(model, v);
  int bogie_pitch = 0;
  for (const Mode& m : modes)
    if (m.name.rfind("bogie pitch", 0) == 0) {
      expectMatches(m, {"bogie pitch", 22.7716, 0.9877});
      EXPECT_NEAR(m.damped_angular_frequency_rad_s, 143.0784, 1e-4);
      ++bogie_pitch;
    }
  EXPECT_EQ(bogie_pitch, 2);
  // 8 oscillatory modes and the two real relaxations of the air springs' internal states.
  int real = 0;
  for (const Mode& m : modes) real += m.oscillatory ? 0 : 1;
  EXPECT_EQ(modes.size(), 10u);
  EXPECT_EQ(real, 2);
}

TEST(Config2Modes, CarbodyBounceLiesBetweenTheAirSpringLimits) {
  // Independent bounds: with the air-spring damper free the secondary stiffness per side is
  // k + k_U k_L / (k_U + k_L); locked, k + k_U. In series with two primaries, the carbody
  // bounce on rigid-mass bogies lies between the two limits (bogie mass lowers it slightly).
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  const StateSpaceModel model(v);
  const double k = 67400, k_u = 2.74e6, k_l = 1150800, k_p = 2 * 17.6e6, m = 27000;
  auto series = [&](double k_s) { return 1.0 / (1.0 / k_s + 1.0 / k_p); };
  const double w_free = std::sqrt(2 * series(k + k_u * k_l / (k_u + k_l)) / m);
  const double w_locked = std::sqrt(2 * series(k + k_u) / m);
  const std::vector<Mode> modes = calcModes(model, v);  // findMode refers into it
  const Mode& bounce = findMode(modes, "carbody bounce");
  EXPECT_GT(bounce.natural_angular_frequency_rad_s, 0.95 * w_free);
  EXPECT_LT(bounce.natural_angular_frequency_rad_s, w_locked);
}

TEST(RepeatedModes, IdenticalBogiesPitchOneAtATime) {
  // The two bogies' pitch share one eigenvalue; any combination is a mode, and the table should
  // show each bogie pitching alone, bogie_1 first, not the solver's arbitrary mixture.
  for (const char* path : {"models/config1.urdf", "models/config2.urdf"}) {
    const VehicleDescription v = loadVehicle(test::sourcePath(path));
    const StateSpaceModel model(v);
    const std::vector<Mode> modes = calcModes(model, v);
    const std::vector<Coordinate>& free = model.getFreeCoordinates();
    std::vector<int> pitch;  // free-coordinate index of each bogie's pitch
    for (int k = 0; k < static_cast<int>(free.size()); ++k)
      if (free[k].kind == Coordinate::Kind::kPitch && v.bodies[free[k].body].name != "carbody")
        pitch.push_back(k);
    ASSERT_EQ(pitch.size(), 2u);
    const Mode& first = findMode(modes, "bogie pitch (bogie_1)");
    const Mode& second = findMode(modes, "bogie pitch (bogie_2)");
    EXPECT_LT(&first, &second) << path;  // sorted by dominant coordinate within the pair
    EXPECT_NEAR(first.amplitude[pitch[0]], 1.0, 1e-9) << path;
    EXPECT_LT(first.amplitude[pitch[1]], 1e-9) << path;
    EXPECT_NEAR(second.amplitude[pitch[1]], 1.0, 1e-9) << path;
    EXPECT_LT(second.amplitude[pitch[0]], 1e-9) << path;
  }
}

TEST(ModeCount, OneToSixBendingModesWork) {
  for (int n = 1; n <= 6; ++n) {
    LoadOptions options;
    options.bending_modes = n;
    const VehicleDescription v = loadVehicle(test::sourcePath("models/config1.urdf"), options);
    const StateSpaceModel model(v);
    EXPECT_EQ(model.getNumStates(), 2 * (6 + n));
    const std::vector<Mode> modes = calcModes(model, v);
    for (int i = 1; i <= n; ++i) {
      const Mode& bending = findMode(modes, "bending " + std::to_string(i));
      // Coupled to the suspension, each mode stays near its free-free frequency.
      const double free = v.flexible_bodies[0].modes[i - 1].angular_frequency_rad_s;
      EXPECT_NEAR(bending.natural_angular_frequency_rad_s, free, 0.05 * free) << n << "/" << i;
    }
  }
}

}  // namespace
}  // namespace railsim
