// Frequency sweeps: the wheelbase filtering behind the lobes of Fig. 3.9 (Table 3.8), the quasi-
// static limit, and the Nishimura air spring's dynamic stiffness limits.
#include "analysis/frequency_sweeps.h"

#include <gtest/gtest.h>

#include <cmath>

#include "model/model_loader.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

class Config1Sweep : public ::testing::Test {
 protected:
  Config1Sweep()
      : vehicle_(loadVehicle(test::sourcePath("models/config1.urdf"))), model_(vehicle_) {}
  std::complex<double> response(double speed_m_s, double wavelength_m, const std::string& channel) {
    const FrequencySweep s = calcFrequencySweep(model_, vehicle_, {{speed_m_s, wavelength_m}});
    for (size_t c = 0; c < s.channels.size(); ++c)
      if (s.channels[c] == channel) return s.response[0][c];
    ADD_FAILURE() << "no channel " << channel;
    return 0.0;
  }
  VehicleDescription vehicle_;
  StateSpaceModel model_;
};

TEST_F(Config1Sweep, BogieSpacingIs2a) {
  EXPECT_DOUBLE_EQ(calcBogieSpacing(vehicle_), 19.0);
}

TEST_F(Config1Sweep, InPhaseBogiesLeaveNoCarbodyPitch) {
  // 2a / lambda = 5 (Table 3.8, 7.31 Hz at 100 km/h): the bogies see the same input, the
  // symmetric vehicle cannot pitch or bend antisymmetrically.
  const double v = 100 / 3.6, lambda = 19.0 / 5;
  const double bounce = std::abs(response(v, lambda, "carbody.z"));
  EXPECT_GT(bounce, 1e-4);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.pitch")), 1e-9 * bounce);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.G2")), 1e-9 * bounce);
}

TEST_F(Config1Sweep, CounterPhaseBogiesLeaveNoCarbodyBounce) {
  // 2a / lambda = 5.5: the bogies see opposite inputs; no bounce, no first bending.
  const double v = 100 / 3.6, lambda = 19.0 / 5.5;
  const double pitch = std::abs(response(v, lambda, "carbody.pitch"));
  EXPECT_GT(pitch, 1e-6);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.z")), 1e-9 * pitch * 9.5);
  EXPECT_LT(std::abs(response(v, lambda, "carbody.G1")), 1e-9 * pitch * 9.5);
}

TEST_F(Config1Sweep, VeryLongWavelengthLiftsTheVehicleRigidly) {
  const double v = 10.0, lambda = 1e6;  // 1e-5 Hz
  for (const char* channel : {"bogie_1.z", "bogie_2.z", "carbody.z", "secondary_1.upper.z"})
    EXPECT_NEAR(std::abs(response(v, lambda, channel)), 1.0, 1e-6) << channel;
}

TEST_F(Config1Sweep, SweepsSpanTheirFrequencies) {
  const std::vector<SweepPoint> a = makeSpeedSweep(10.86, 1.0, 30.0, 30);
  EXPECT_NEAR(a.front().speed_m_s / a.front().wavelength_m, 1.0, 1e-12);
  EXPECT_NEAR(a.back().speed_m_s / a.back().wavelength_m, 30.0, 1e-12);
  const std::vector<SweepPoint> b = makeWavelengthSweep(100 / 3.6, 0.5, 20.0, 3);
  EXPECT_NEAR(b[1].speed_m_s / b[1].wavelength_m, 10.25, 1e-12);
}

TEST(AirSpringStiffness, QuasiStaticAndLockedLimits) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  const SuspensionElement& air = v.elements[4];
  const double k = 67400, k_u = 2.74e6, k_l = 1150800, c = 58800;
  const std::complex<double> slow = calcAirSpringStiffness(air, 1e-6);
  EXPECT_NEAR(slow.real(), k + k_u * k_l / (k_u + k_l), 1e-3);
  EXPECT_NEAR(slow.imag() / 1e-6, k_u * k_u * c / std::pow(k_u + k_l, 2), 1e-3);  // c_eq at 0
  EXPECT_NEAR(calcAirSpringStiffness(air, 1e7).real(), k + k_u, 1.0);
  EXPECT_NEAR(calcAirSpringEquivalentDamping(air, 0.0), slow.imag() / 1e-6, 1e-3);
}

}  // namespace
}  // namespace railsim
