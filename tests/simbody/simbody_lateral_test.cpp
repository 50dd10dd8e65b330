// The lateral plane on both engines (issue 13; since issue 20 the one Simbody vehicle and the one
// linear model): Simbody's numerically linearised A(V) against the linear model's, eigenvalue by
// eigenvalue, on the closed-form vehicles and on the shipped Manchester benchmark vehicle
// (heights, roll, pairs across the track, welded and free bodies), and runs on a random track.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <memory>
#include <utility>

#include "model/model_loader.h"
#include "run/engine.h"
#include "statespace/linear_model.h"
#include "support/lateral_vehicles.h"
#include "support/test_paths.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

namespace railsim {
namespace {

std::vector<std::complex<double>> calcEigenvalues(const Eigen::MatrixXd& a) {
  const Eigen::VectorXcd values = Eigen::EigenSolver<Eigen::MatrixXd>(a, false).eigenvalues();
  std::vector<std::complex<double>> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end(), [](auto x, auto y) {
    return x.imag() != y.imag() ? x.imag() < y.imag() : x.real() < y.real();
  });
  return sorted;
}

// Every eigenvalue of one engine has the other's within 1e-6 of its modulus (of 1/s for the
// zero ones: the rigid bogie's roll has no stiffness).
void expectSameEigenvalues(const VehicleLayout& layout, double speed_m_s) {
  const Eigen::MatrixXd a = makeEngine(EngineKind::kStateSpace, layout)->calcStateMatrix(speed_m_s);
  const Eigen::MatrixXd b = makeEngine(EngineKind::kSimbody, layout)->calcStateMatrix(speed_m_s);
  ASSERT_EQ(a.rows(), b.rows());
  const auto x = calcEigenvalues(a), y = calcEigenvalues(b);
  for (const std::complex<double>& s : x) {
    double nearest = INFINITY;
    for (const std::complex<double>& t : y) nearest = std::min(nearest, std::abs(s - t));
    EXPECT_LT(nearest, 1e-6 * std::max(std::abs(s), 1.0)) << s << " at " << speed_m_s << " m/s";
  }
}

// Every channel of run b within 1e-4 of run a's peak, and none of a's at zero throughout.
void expectRunsAgree(const TimeHistory& a, const TimeHistory& b) {
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.getNumSamples(), b.getNumSamples());
  for (size_t c = 1; c < a.names.size(); ++c) {
    double peak = 0.0, worst = 0.0;
    for (size_t k = 0; k < a.getNumSamples(); ++k) {
      peak = std::max(peak, std::abs(a.columns[c][k]));
      worst = std::max(worst, std::abs(a.columns[c][k] - b.columns[c][k]));
    }
    EXPECT_GT(peak, 0.0) << a.names[c];
    EXPECT_LT(worst, 1e-4 * peak) << a.names[c] << " peak " << peak;
  }
}

VehicleLayout makeLateral(VehicleDescription v, WeightTerms terms = WeightTerms::kRoll) {
  return VehicleLayout(std::move(v), false, Plane::kLateral, terms);
}

TEST(LateralSimbodyTest, ClosedFormVehiclesAgreeOnBothEngines) {
  const test::WheelsetData w;
  for (double v : {5.0, 40.0, 120.0}) {
    expectSameEigenvalues(makeLateral(test::makeFreeWheelset(w)), v);
    expectSameEigenvalues(makeLateral(test::makeRigidBogie(w, 1.25)), v);
    expectSameEigenvalues(makeLateral(test::makeSprungWheelset(w, 1e6, 5e6)), v);
  }
}

TEST(LateralSimbodyTest, ManchesterVehicleAgreesOnBothEngines) {
  const VehicleDescription vehicle =
      loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"));
  for (WeightTerms terms : {WeightTerms::kRoll, WeightTerms::kNone}) {
    SCOPED_TRACE(getWeightTermsName(terms));
    const VehicleLayout layout = makeLateral(vehicle, terms);
    for (double v : {10.0, 50.0, 100.0}) expectSameEigenvalues(layout, v);
  }
}

// The weight's roll terms on Simbody come from constant vertical forces whose levers turn with
// the bodies (no term is written by hand): a body on two pairs h below its centre of mass rolls
// at w^2 = (2k s^2 - W h)/I_x on both engines.
TEST(LateralSimbodyTest, TheWeightsRollTermMeetsTheClosedFormOnBothEngines) {
  const test::BodyOnTwoPairs p;
  const VehicleLayout layout = makeLateral(test::makeBodyOnTwoPairs(p));
  expectSameEigenvalues(layout, 20.0);
  const double w2 = (2 * p.stiffness_N_per_m * p.half_spacing_m * p.half_spacing_m -
                     p.mass_kg * kGravity_m_s2 * p.drop_m) /
                    p.roll_inertia_kg_m2;
  double nearest = INFINITY;
  for (const auto& e :
       calcEigenvalues(makeEngine(EngineKind::kSimbody, layout)->calcStateMatrix(20.0)))
    nearest = std::min(nearest, std::abs(e - std::complex<double>(0.0, std::sqrt(w2))));
  EXPECT_LT(nearest / std::sqrt(w2), 1e-6);
}

// The Manchester vehicle on Nishimura air springs (configuration 2's, spread 1 m across the
// track): the air springs' roll states on both engines.
TEST(LateralSimbodyTest, AirSpringRollStatesAgreeOnBothEngines) {
  const std::string text = test::makeManchesterOnAirSpringsText();
  ASSERT_FALSE(text.empty());
  const VehicleLayout layout = makeLateral(loadVehicleFromString(text, "air.urdf"));
  EXPECT_EQ(LinearModel(layout).getNumInternalStates(), 2);
  for (double v : {20.0, 80.0}) expectSameEigenvalues(layout, v);
}

// A run on ERRI B176 low alignment and cross-level at 108 km/h: every channel of both engines
// within 1e-4 of its peak (Simbody at accuracy 1e-8); a level, straight track leaves the vehicle
// at rest.
TEST(LateralSimbodyTest, RunsOnARandomTrackAgreeOnBothEngines) {
  const VehicleDescription vehicle =
      loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"));
  const VehicleLayout layout = makeLateral(vehicle);
  ProfileSynthesis synthesis;
  synthesis.length_m = 1000.0;
  const LateralTrack track =
      synthesizeLateralTrack(findLateralTrackSpectrum("ore-b176-low"), synthesis);
  const double speed = 30.0;
  const ProfileExcitation alignment(std::make_shared<TabulatedProfile>(track.alignment), speed,
                                    calcWheelsetOffsets(vehicle), 50.0);
  const ProfileExcitation cross_level(std::make_shared<TabulatedProfile>(track.cross_level), speed,
                                      calcWheelsetOffsets(vehicle), 50.0);
  const TrackExcitation excitation{nullptr, &alignment, &cross_level, speed};
  SimulationOptions options;
  options.duration_s = 2.0;
  options.output_interval_s = 2e-3;
  options.accuracy = 1e-8;
  const TimeHistory a = makeEngine(EngineKind::kStateSpace, layout)->simulate(excitation, options);
  const TimeHistory b = makeEngine(EngineKind::kSimbody, layout)->simulate(excitation, options);
  ASSERT_EQ(a.names, layout.getChannelNames());
  ASSERT_EQ(a.names, b.names);
  ASSERT_EQ(a.getNumSamples(), 1001u);
  ASSERT_EQ(b.getNumSamples(), 1001u);
  expectRunsAgree(a, b);
  const NoExcitation level;
  const TimeHistory rest = makeEngine(EngineKind::kStateSpace, layout)
                               ->simulate(TrackExcitation{&level, &level, &level, speed}, options);
  for (size_t c = 1; c < rest.names.size(); ++c)
    for (double x : rest.columns[c]) ASSERT_EQ(x, 0.0) << rest.names[c];
}

// The track's index of a wheelset is its place among all wheelsets, welded ones included: a
// rigid bogie's two welded wheelsets, then a trailing wheelset on its own mobilizer, sprung to
// the frame, on an alignment and a cross-level different under each wheelset. Both engines
// within 1e-4 of every channel's peak (10 um and 10 urad: the small-amplitude limit).
TEST(LateralSimbodyTest, WeldedAndFreeWheelsetsReadTheirOwnTrack) {
  const test::WheelsetData w;
  std::string text =
      test::openRobot("bogie_and_trailer") +
      "<link name=\"frame\"><inertial><mass value=\"2000\"/><inertia ixx=\"1000\" "
      "ixy=\"0\" ixz=\"0\" iyy=\"1500\" iyz=\"0\" izz=\"1800\"/></inertial></link>\n";
  for (const auto& [name, x] : {std::pair<const char*, double>{"front", 1.25}, {"rear", -1.25}})
    text += test::formatWheelsetLink(name, w) + "<joint name=\"" + name +
            "_weld\" type=\"fixed\"><parent link=\"frame\"/><child link=\"" + name +
            "\"/><origin xyz=\"" + formatNumber(x) + " 0 0\"/></joint>\n" +
            test::formatContact(name, w);
  text += test::formatWheelsetLink("trailer", w) +
          "<joint name=\"t\" type=\"floating\"><parent link=\"frame\"/><child "
          "link=\"trailer\"/><origin xyz=\"-4 0 0\"/></joint>\n" +
          test::formatContact("trailer", w) +
          "<rail:spring_damper name=\"drawbar\" stiffness=\"1000000\" damping=\"0\" "
          "lateral_stiffness=\"1000000\" longitudinal_stiffness=\"5000000\" "
          "half_spacing=\"1\"><rail:upper link=\"frame\" xyz=\"-4 0 0\"/><rail:lower "
          "link=\"trailer\"/></rail:spring_damper>\n</robot>\n";
  const VehicleLayout layout = makeLateral(loadVehicleFromString(text, "trailer.urdf"));
  ASSERT_EQ(layout.getNumConstrained(), 1);  // the trailer's cross-level alone
  ASSERT_EQ(layout.getConstrainedCoordinates()[0].name, "trailer.cross_level");
  // Different under each wheelset: a phase per index.
  struct Phased : WheelsetExcitation {
    double a;
    explicit Phased(double amplitude) : a(amplitude) {}
    WheelsetMotion calcMotion(int i, double t) const override {
      const double w1 = 2 * M_PI * (1.1 + 0.7 * i);
      return {a * std::sin(w1 * t + i), a * w1 * std::cos(w1 * t + i),
              -a * w1 * w1 * std::sin(w1 * t + i)};
    }
  };
  const Phased alignment(1e-5), cross_level(1e-5);
  const TrackExcitation track{nullptr, &alignment, &cross_level, 20.0};
  SimulationOptions options;
  options.duration_s = 1.0;
  options.amplitude_scale_m = 1e-5;
  options.accuracy = 1e-8;
  const TimeHistory a = makeEngine(EngineKind::kStateSpace, layout)->simulate(track, options);
  const TimeHistory b = makeEngine(EngineKind::kSimbody, layout)->simulate(track, options);
  ASSERT_EQ(a.names, b.names);
  expectRunsAgree(a, b);
}

}  // namespace
}  // namespace railsim
