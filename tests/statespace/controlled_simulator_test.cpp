// The controlled state-space engine (thesis eq. 4.2.4, 4.2.5): the block structure of its state
// matrices, and the error of its 1 ms steps against the same run stepped 8 times finer.
#include "statespace/controlled_simulator.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "run/engine.h"
#include "support/controlled_run.h"

namespace railsim {
namespace {

struct MatricesCase {
  std::string file;
  int states;  // thesis: 20 for configuration 1, 22 for configuration 2
};
void PrintTo(const MatricesCase& c, std::ostream* os) {
  *os << c.file;
}

class ControlledStateMatricesTest : public ::testing::TestWithParam<MatricesCase> {};

TEST_P(ControlledStateMatricesTest, HaveTheBlocksOfEq424And425) {
  const VehicleLayout layout = test::loadSemiActiveLayout(GetParam().file);
  const StateSpaceModel model(layout);
  ASSERT_EQ(model.getControlledElements().size(), 4u);
  // A different tau per damper, so that a permuted diagonal would show.
  const std::vector<double> tau = {0.01, 0.02, 0.025, 0.04};
  const ControlledStateMatrices m =
      calcControlledStateMatrices(makeControlledPlant(model, 1e-3), tau);
  const int n = model.getNumStates(), d = 4, total = GetParam().states;
  ASSERT_EQ(n + d, total);
  ASSERT_EQ(m.a.rows(), total);
  ASSERT_EQ(m.a.cols(), total);
  ASSERT_EQ(m.b_c.rows(), total);
  ASSERT_EQ(m.b_i.rows(), total);
  ASSERT_EQ(m.b_f.rows(), total);
  ASSERT_EQ(m.b_i.cols(), d);
  ASSERT_EQ(m.b_f.cols(), d);
  ASSERT_EQ(m.b_c.cols(), model.getBC().cols());

  // The vehicle's rows: the model's own A, B_C and B_F; the currents act only through u_F.
  EXPECT_EQ(m.a.topLeftCorner(n, n), model.getA());
  EXPECT_TRUE(m.a.topRightCorner(n, d).isZero(0.0));
  EXPECT_EQ(m.b_c.topRows(n), model.getBC());
  EXPECT_EQ(m.b_f.topRows(n), model.getBF());
  EXPECT_TRUE(m.b_i.topRows(n).isZero(0.0));
  // The current rows: tau I' + I = I_R alone, D = -diag(1/tau), B_I = diag(1/tau).
  EXPECT_TRUE(m.a.bottomLeftCorner(d, n).isZero(0.0));
  EXPECT_TRUE(m.b_c.bottomRows(d).isZero(0.0));
  EXPECT_TRUE(m.b_f.bottomRows(d).isZero(0.0));
  for (int i = 0; i < d; ++i)
    for (int j = 0; j < d; ++j) {
      EXPECT_EQ(m.a(n + i, n + j), i == j ? -1.0 / tau[i] : 0.0) << i << "," << j;
      EXPECT_EQ(m.b_i(n + i, j), i == j ? 1.0 / tau[i] : 0.0) << i << "," << j;
    }
}

INSTANTIATE_TEST_SUITE_P(ShippedVehicles, ControlledStateMatricesTest,
                         ::testing::Values(MatricesCase{"models/config1.urdf", 20},
                                           MatricesCase{"models/config2.urdf", 22}),
                         [](const auto& info) {
                           return "config" + std::to_string(info.index + 1);
                         });

}  // namespace
}  // namespace railsim

namespace railsim {
namespace {

struct AccuracyCase {
  std::string file, controller;
};
void PrintTo(const AccuracyCase& c, std::ostream* os) {
  *os << c.file << " " << c.controller;
}

// The worst error of `a` against `b` (every `stride`-th sample) relative to the channel's peak
// in `b`, over the channels `select` picks; the channel's name into `name`.
template <class Select>
double calcWorstRelativeError(const TimeHistory& a, const TimeHistory& b, int stride, Select select,
                              std::string& name) {
  double worst = 0.0;
  for (size_t c = 1; c < a.names.size(); ++c) {
    if (!select(c)) continue;
    const std::vector<double>& x = a.columns[c];
    const std::vector<double>& y = b.columns[c];
    double peak = 0.0, error = 0.0;
    for (double v : y) peak = std::max(peak, std::abs(v));
    for (size_t k = 0; k < x.size(); ++k) error = std::max(error, std::abs(x[k] - y[stride * k]));
    if (peak > 0.0 && error / peak > worst) worst = error / peak, name = a.names[c];
  }
  return worst;
}

class ControlledStateSpaceAccuracy : public ::testing::TestWithParam<AccuracyCase> {};

// Issue 8 item 5: the controlled engine's error against a fine reference. The same 20 s run
// (ORE B176 low, 230 km/h, from rest) stepped at 1 ms and at 0.125 ms, both sampling the
// controller every 1 ms, compared at the common times, each channel relative to its peak.
//
// The step is exact for the linear part and the current lag; the error is the cubic Hermite
// hold of u_F, whose second derivative jumps where dL' changes sign (-sgn(v) F(|v|) is C1 only
// in v), so it falls about 8 times per halving of the step (measured: 2.8e-6, 4.2e-7, 5.3e-8,
// 5.8e-9 on config1's coordinates at 1, 1/2, 1/4, 1/8 ms against 1/16 ms): the 0.125 ms run is
// a reference some 500 times better than the 1 ms one, and the difference is the 1 ms error.
// Measured at 1 ms (worst of both vehicles and both laws, config2 in the start transient):
// coordinates 4.8e-5, every continuous channel 2.6e-4 (a damper's u_F); the bounds, about three
// times that, keep the engine well inside railsim validate's 1e-3 of the peak. I_R is a quotient
// by the band F_max - F_min, small at small |dL'|, so it is held to 1e-2 only (measured 1.0e-3):
// enough to catch a switching decision that differs between the runs.
TEST_P(ControlledStateSpaceAccuracy, OneMillisecondStepsAgainstEightTimesFiner) {
  const VehicleLayout layout = test::loadSemiActiveLayout(GetParam().file);
  const auto engine = makeEngine(EngineKind::kStateSpace, layout);
  const ProfileExcitation track = test::makeRandomExcitation(layout.getVehicle(), 230.0);
  const ControlOptions control = test::makeControl(GetParam().controller);
  SimulationOptions options;
  options.duration_s = 20.0;
  const auto run = [&](double step_s) {
    options.output_interval_s = step_s;
    const auto start = std::chrono::steady_clock::now();
    TimeHistory h = engine->simulate(track, options, &control);
    std::printf("  %g ms steps: %.2f s\n", step_s * 1e3,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return h;
  };
  const TimeHistory coarse = run(1e-3), fine = run(1.25e-4);
  ASSERT_EQ(coarse.names, fine.names);
  ASSERT_EQ((coarse.getNumSamples() - 1) * 8 + 1, fine.getNumSamples());
  const std::vector<Channel>& channels = layout.getChannels();
  std::string coordinate, continuous, held;
  const double coordinates = calcWorstRelativeError(
      coarse, fine, 8, [&](size_t c) { return channels[c].kind == ChannelKind::kCoordinate; },
      coordinate);
  const double all = calcWorstRelativeError(
      coarse, fine, 8, [&](size_t c) { return !channels[c].isHeld(); }, continuous);
  const double currents = calcWorstRelativeError(
      coarse, fine, 8, [&](size_t c) { return channels[c].isHeld(); }, held);
  std::printf(
      "  1 ms error / peak: coordinates %.3g (%s), all continuous %.3g (%s), held %.3g (%s)\n",
      coordinates, coordinate.c_str(), all, continuous.c_str(), currents, held.c_str());
  EXPECT_LT(coordinates, 1.5e-4) << coordinate;
  EXPECT_LT(all, 1e-3) << continuous;
  EXPECT_LT(currents, 1e-2) << held;
}

INSTANTIATE_TEST_SUITE_P(OreB176Low230kmh, ControlledStateSpaceAccuracy,
                         ::testing::Values(AccuracyCase{"models/config1.urdf", "skyhook"},
                                           AccuracyCase{"models/config2.urdf", "skyhook"},
                                           AccuracyCase{"models/config1.urdf", "add"},
                                           AccuracyCase{"models/config2.urdf", "add"}),
                         [](const auto& info) {
                           return info.param.file.substr(7, 7) + "_" + info.param.controller;
                         });

}  // namespace
}  // namespace railsim
