// The linear model's lateral plane against closed forms (issue 13): Klingel's kinematic frequency
// of a free wheelset, the kinematic wavelength of a rigid two-axle bogie, and the critical speed
// and frequency of a wheelset held by lateral and yaw springs (derived in docs/validation.md).
#include "statespace/linear_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "analysis/stability.h"
#include "model/model_error.h"
#include "support/lateral_vehicles.h"

namespace railsim {
namespace {

LinearModel makeLateralModel(VehicleDescription v) {
  return LinearModel(VehicleLayout(std::move(v), false, Plane::kLateral));
}

LocusPoint calcPoint(const LinearModel& model, double speed_m_s) {
  return calcLocusPoint([&](double v) { return model.calcA(v); }, speed_m_s);
}

double calcKlingelFrequency_Hz(const test::WheelsetData& w, double speed_m_s) {
  return speed_m_s / (2 * M_PI) * std::sqrt(w.conicity / (w.r0_m * w.l0_m));
}

// Klingel's frequency is the kinematic limit, where the creep forces outweigh the wheelset's
// inertia: m V omega / (2 f) -> 0. The hunting mode's frequency departs from it as V^4 (1.5e-8
// at 1 m/s, 1e-5 at 5 m/s, 1.5e-4 at 10 m/s for this wheelset).
TEST(LateralModelTest, FreeWheelsetHuntsAtKlingelsFrequencyAndIsAlwaysUnstable) {
  const test::WheelsetData w;
  const LinearModel model = makeLateralModel(test::makeFreeWheelset(w));
  ASSERT_EQ(model.getNumFree(), 2);  // y, yaw
  const auto departure = [&](double v) {
    return std::abs(
        calcPoint(model, v).getLeastStable()->frequency_Hz / calcKlingelFrequency_Hz(w, v) - 1.0);
  };
  for (double v : {1.0, 3.0, 5.0}) EXPECT_LT(departure(v), 1e-4) << v << " m/s";
  EXPECT_NEAR(departure(5.0) / departure(2.5), 16.0, 0.5);  // V^4
  double previous = 0.0;
  for (double v : {0.5, 5.0, 20.0, 50.0, 100.0, 200.0, 400.0}) {
    const LocusMode hunting = *calcPoint(model, v).getLeastStable();
    EXPECT_GT(hunting.eigenvalue.real(), 0.0) << v << " m/s";
    EXPECT_LT(hunting.damping_ratio, 0.0) << v << " m/s";
    const double departure = std::abs(hunting.frequency_Hz / calcKlingelFrequency_Hz(w, v) - 1);
    EXPECT_GE(departure, previous) << v << " m/s";  // the kinematic limit is the low speed one
    previous = departure;
  }
}

// A rigid bogie (two wheelsets welded at +-b): L = 2 pi sqrt(r0 (f11 l0^2 + f22 b^2) /
// (f11 l0 lambda)), reached where inertia is negligible (low speed).
TEST(LateralModelTest, RigidBogieHasTheKinematicWavelength) {
  for (const auto& [f11, f22] : {std::pair<double, double>{6e6, 6e6}, {9e6, 5e6}}) {
    test::WheelsetData w;
    w.f11_N = f11, w.f22_N = f22;
    const double b = 1.25;
    const LinearModel model = makeLateralModel(test::makeRigidBogie(w, b));
    ASSERT_EQ(model.getNumFree(), 3);  // the frame's y, roll, yaw
    const double expected =
        2 * M_PI *
        std::sqrt(w.r0_m * (f11 * w.l0_m * w.l0_m + f22 * b * b) / (f11 * w.l0_m * w.conicity));
    const double v = 2.0;
    const LocusPoint point = calcPoint(model, v);
    // The kinematic mode: the oscillatory one nearest the kinematic frequency V / L.
    double best = INFINITY;
    for (const LocusMode& m : point.modes)
      best = std::min(best, std::abs(v / m.frequency_Hz / expected - 1.0));
    EXPECT_LT(best, 1e-4) << "f11 " << f11 << " f22 " << f22;
  }
}

// m y'' + 2 f22 (y'/V - psi) + k_y y = 0, I psi'' + 2 f11 l0 (l0 psi'/V + lambda y / r0) +
// k_psi psi = 0: at V_c a pair of eigenvalues is +-j omega_c with
//   omega_c^2 = (f11 l0^2 k_y + f22 k_psi) / P,  P = I f22 + m f11 l0^2,
//   V_c^2 = 4 l0 r0 (f11 l0^2 k_y + f22 k_psi) P / (4 lambda P^2 - l0 r0 (I k_y - m k_psi)^2).
TEST(LateralModelTest, SprungWheelsetLosesStabilityAtTheClosedFormSpeed) {
  const test::WheelsetData w;
  for (const auto& [k_y, k_psi] : {std::pair<double, double>{1e6, 5e6}, {3e6, 1e6}}) {
    const LinearModel model = makeLateralModel(test::makeSprungWheelset(w, k_y, k_psi));
    const double m = w.mass_kg, i = w.yaw_inertia_kg_m2, l0 = w.l0_m, r0 = w.r0_m;
    const double p = i * w.f22_N + m * w.f11_N * l0 * l0;
    const double q = w.f11_N * l0 * l0 * k_y + w.f22_N * k_psi;
    const double d = i * k_y - m * k_psi;
    const double v_c = std::sqrt(4 * l0 * r0 * q * p / (4 * w.conicity * p * p - l0 * r0 * d * d));
    const double f_c = std::sqrt(q / p) / (2 * M_PI);
    const StateMatrixAtSpeed calc_a = [&](double v) { return model.calcA(v); };
    std::vector<LocusPoint> locus;
    for (double v = 5.0; v <= 300.0; v += 5.0) locus.push_back(calcLocusPoint(calc_a, v));
    const CriticalSpeed critical = findCriticalSpeed(calc_a, locus, 1e-8 * v_c);
    ASSERT_TRUE(critical.found) << "k_y " << k_y;
    EXPECT_NEAR(critical.speed_m_s / v_c, 1.0, 1e-6) << "k_y " << k_y;
    EXPECT_NEAR(critical.frequency_Hz / f_c, 1.0, 1e-6) << "k_y " << k_y;
  }
}

// k_y / m = k_psi / I = w0^2 reduces the closed form to V_c = w0 sqrt(r0 l0 / lambda).
TEST(LateralModelTest, MatchedSpringsGiveTheSimpleCriticalSpeed) {
  const test::WheelsetData w;
  const double w0 = 2 * M_PI * 6.0;
  const LinearModel model = makeLateralModel(
      test::makeSprungWheelset(w, w.mass_kg * w0 * w0, w.yaw_inertia_kg_m2 * w0 * w0));
  const double v_c = w0 * std::sqrt(w.r0_m * w.l0_m / w.conicity);
  const StateMatrixAtSpeed calc_a = [&](double v) { return model.calcA(v); };
  const LocusMode below = *calcLocusPoint(calc_a, 0.999 * v_c).getLeastStable();
  const LocusMode above = *calcLocusPoint(calc_a, 1.001 * v_c).getLeastStable();
  EXPECT_LT(below.eigenvalue.real(), 0.0);
  EXPECT_GT(above.eigenvalue.real(), 0.0);
}

// A rigid bogie held to a fixed frame by lateral and yaw springs but free to roll (no spring holds
// its roll): stable at low speed, with a double zero eigenvalue that rounding splits; it is
// neutral, neither a mode nor an instability.
TEST(LateralModelTest, ZeroEigenvaluesAreNeitherModesNorInstabilities) {
  VehicleDescription v = test::makeRigidBogie(test::WheelsetData(), 1.25);
  Body rig;
  rig.name = "rig", rig.role = BodyRole::kGround;
  v.bodies.push_back(rig);
  SuspensionElement guide;
  guide.name = "guide";
  guide.upper.body = 0, guide.lower.body = static_cast<int>(v.bodies.size()) - 1;
  guide.lateral_stiffness_N_per_m = 1e6, guide.longitudinal_stiffness_N_per_m = 5e6;
  guide.half_spacing_m = 1.0;
  v.elements.push_back(guide);
  const LinearModel model = makeLateralModel(v);
  const StateMatrixAtSpeed calc_a = [&](double speed) { return model.calcA(speed); };
  const LocusPoint point = calcLocusPoint(calc_a, 1.0);
  EXPECT_FALSE(point.unstable);
  ASSERT_FALSE(point.modes.empty());
  for (const LocusMode& m : point.modes) EXPECT_GT(m.frequency_Hz, 1e-3);
}

TEST(LateralModelTest, RefusesWhatItCannotModel) {
  test::WheelsetData w;
  // A wheelset without contact data.
  const std::string text = test::openRobot("x") + test::formatWheelsetLink("wheelset", w) +
                           "<link name=\"body\"><inertial><mass value=\"100\"/><inertia ixx=\"1\" "
                           "ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/></inertial></link>"
                           "<joint name=\"j\" type=\"floating\"><parent link=\"body\"/><child "
                           "link=\"wheelset\"/></joint><rail:wheelset link=\"wheelset\"/></robot>";
  try {
    VehicleLayout layout(loadVehicleFromString(text, "x.urdf"), false, Plane::kLateral);
    FAIL() << "accepted a wheelset without contact";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("x.urdf:2: <link name=\"wheelset\">: a wheelset of the "
                                         "lateral model needs its contact"),
              std::string::npos)
        << e.what();
  }
  // A body off the centre plane (the lateral model is of a symmetric vehicle).
  std::string off = test::openRobot("off") + test::formatWheelsetLink("wheelset", w) +
                    test::formatContact("wheelset", w) +
                    "<link name=\"box\"><inertial><origin xyz=\"0 0.1 0\"/><mass value=\"100\"/>"
                    "<inertia ixx=\"1\" ixy=\"0\" ixz=\"0\" iyy=\"1\" iyz=\"0\" izz=\"1\"/>"
                    "</inertial></link><joint name=\"j\" type=\"fixed\"><parent link=\"box\"/>"
                    "<child link=\"wheelset\"/></joint></robot>";
  try {
    VehicleLayout layout(loadVehicleFromString(off, "off.urdf"), false, Plane::kLateral);
    FAIL() << "accepted a body off the centre plane";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("centre of mass is at y = 0.1 m, expected 0"),
              std::string::npos)
        << e.what();
  }
  const LinearModel model = makeLateralModel(test::makeFreeWheelset(w));
  EXPECT_THROW(model.calcA(0.0), std::invalid_argument);
  EXPECT_THROW(model.calcA(std::nan("")), std::invalid_argument);
}

}  // namespace
}  // namespace railsim
