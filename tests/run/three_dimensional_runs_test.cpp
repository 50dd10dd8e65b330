// The coupled 3-D runs on both engines (issue 20, item 3): for a vehicle symmetric about the
// track's centre line, a 3-D run on a vertical-only track equals the vertical plane's run, and
// on a lateral-only track (alignment and cross-level) the lateral plane's, within 1e-9 of every
// shared channel's peak; for an asymmetric vehicle the two engines' 3-D runs agree within 1e-4 of
// every channel's peak.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "model/model_loader.h"
#include "run/engine.h"
#include "support/controlled_run.h"
#include "support/lateral_vehicles.h"

namespace railsim {
namespace {

// An irregularity smooth at every order that starts at rest: z_i(t) = a g(t) (sin(w1 t + i) +
// 0.3 sin(w2 t + 2 i)), 1.3 Hz and 7.1 Hz, with the onset g = 1 - exp(-(t / 0.1 s)^2). (A delay
// or an onset with a kink would put one into the prescribed wheelsets' accelerations, which the
// Simbody engine's resampling between step ends meets at different steps in two runs.)
class SmoothTrack : public WheelsetExcitation {
 public:
  explicit SmoothTrack(double amplitude) : a_(amplitude) {}
  WheelsetMotion calcMotion(int wheelset, double t) const override {
    const double w1 = 2 * M_PI * 1.3, w2 = 2 * M_PI * 7.1, tau = 0.1;
    const double p1 = w1 * t + wheelset, p2 = w2 * t + 2 * wheelset;
    const double s = std::sin(p1) + 0.3 * std::sin(p2);
    const double ds = w1 * std::cos(p1) + 0.3 * w2 * std::cos(p2);
    const double dds = -w1 * w1 * std::sin(p1) - 0.3 * w2 * w2 * std::sin(p2);
    const double e = std::exp(-t * t / (tau * tau));
    const double g = 1 - e, dg = 2 * t / (tau * tau) * e;
    const double ddg = (2 / (tau * tau) - 4 * t * t / (tau * tau * tau * tau)) * e;
    return {a_ * g * s, a_ * (dg * s + g * ds), a_ * (ddg * s + 2 * dg * ds + g * dds)};
  }

 private:
  double a_;
};

// Simbody's kinematics are exact, so the planes decouple in the small-amplitude limit only: at
// 1 mrad of cross-level the wheelsets' roll lifts the primary springs' ends by r (1 - cos phi)
// on both sides, a bounce the lateral plane alone does not have (1.1e-5 of the bogie's roll
// acceleration's peak; docs/validation.md). The runs are at 1 um and 1 urad, with the
// integrator's error far below the 1e-9 asked.
constexpr double kAmplitude = 1e-6;

TimeHistory run(const VehicleDescription& v, EngineKind kind, Plane plane,
                const TrackExcitation& track, double accuracy) {
  SimulationOptions options;
  options.duration_s = 2.0;
  options.amplitude_scale_m = kAmplitude;
  options.accuracy = accuracy;
  return makeEngine(kind, VehicleLayout(v, false, plane))->simulate(track, options);
}

bool isAcceleration(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".acc") == 0;
}

// The largest difference of the channels `b` shares with `a`, relative to each channel's peak in
// `a` (absolute where the peak is zero), over the accelerations or over the other channels.
double calcSharedMismatch(const TimeHistory& a, const TimeHistory& b, bool accelerations,
                          std::string* worst_name) {
  std::map<std::string, size_t> in_b;
  for (size_t c = 0; c < b.names.size(); ++c) in_b[b.names[c]] = c;
  double worst = 0.0;
  for (size_t c = 0; c < a.names.size(); ++c) {
    if (isAcceleration(a.names[c]) != accelerations) continue;
    const auto found = in_b.find(a.names[c]);
    EXPECT_NE(found, in_b.end()) << a.names[c];
    if (found == in_b.end()) return INFINITY;
    const std::vector<double>& x = a.columns[c];
    const std::vector<double>& y = b.columns[found->second];
    EXPECT_EQ(x.size(), y.size());
    double peak = 0.0, difference = 0.0;
    for (size_t k = 0; k < x.size() && k < y.size(); ++k) {
      peak = std::max(peak, std::abs(x[k]));
      difference = std::max(difference, std::abs(x[k] - y[k]));
    }
    const double relative = peak > 0.0 ? difference / peak : difference;
    if (relative > worst) worst = relative, *worst_name = a.names[c];
  }
  return worst;
}

const VehicleDescription& getManchester() {
  static const VehicleDescription v =
      loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"));
  return v;
}

// Every channel within 1e-9 of its peak on both engines (Simbody at an accuracy of 1e-11 of the
// amplitude, so that its two runs' integration errors are below that).
TEST(ThreeDimensionalRunsTest, VerticalTrackGivesTheVerticalPlanesRun) {
  const SmoothTrack profile(kAmplitude);
  TrackExcitation vertical;
  vertical.vertical = &profile;
  vertical.speed_m_s = 30.0;
  for (EngineKind kind : {EngineKind::kStateSpace, EngineKind::kSimbody}) {
    const double accuracy = kind == EngineKind::kSimbody ? 1e-11 : 1e-4;
    const TimeHistory one = run(getManchester(), kind, Plane::kVertical, vertical, accuracy);
    const TimeHistory both = run(getManchester(), kind, Plane::k3d, vertical, accuracy);
    for (bool accelerations : {false, true}) {
      std::string worst;
      EXPECT_LT(calcSharedMismatch(one, both, accelerations, &worst), 1e-9)
          << getEngineName(kind) << ": " << worst;
    }
  }
}

// The state-space engine: every channel within 1e-9. Simbody: every displacement and input within
// 1e-9, the accelerations within 1e-6. The wheelsets' and bogies' yaw accelerations of the two
// runs differ by 4e-7 to 8e-7 of their peaks at an accuracy of 1e-9, and by 6e-7 at 1e-10 (seven
// times the run time): the integrator's error on the stiff yaw modes (longitudinal primary
// springs, the creep's 2 f11 l0^2 / V), amplified from the displacements' 1e-15 m by omega^2 into
// the accelerations, with steps that differ between the runs because Simbody's error norm is an
// RMS over the states, of which the 3-D run has more.
TEST(ThreeDimensionalRunsTest, LateralTrackGivesTheLateralPlanesRun) {
  const SmoothTrack alignment(2 * kAmplitude), cross_level(kAmplitude);
  TrackExcitation lateral;
  lateral.alignment = &alignment;
  lateral.cross_level = &cross_level;
  lateral.speed_m_s = 30.0;
  for (EngineKind kind : {EngineKind::kStateSpace, EngineKind::kSimbody}) {
    const bool simbody = kind == EngineKind::kSimbody;
    const TimeHistory one = run(getManchester(), kind, Plane::kLateral, lateral, 1e-9);
    const TimeHistory both = run(getManchester(), kind, Plane::k3d, lateral, 1e-9);
    for (bool accelerations : {false, true}) {
      std::string worst;
      EXPECT_LT(calcSharedMismatch(one, both, accelerations, &worst),
                simbody && accelerations ? 1e-6 : 1e-9)
          << getEngineName(kind) << ": " << worst;
    }
  }
}

// The largest difference between the engines' 3-D runs of `v` over every channel, relative to
// each channel's peak, on a track with every irregularity at `amplitude` (m and rad; the
// alignment twice that).
double calcEngineMismatch(const VehicleDescription& v, double amplitude, std::string* worst) {
  const SmoothTrack profile(amplitude), alignment(2 * amplitude), cross_level(amplitude);
  const TrackExcitation track{&profile, &alignment, &cross_level, 30.0};
  SimulationOptions options;
  options.duration_s = 2.0;
  options.accuracy = 1e-6;
  options.amplitude_scale_m = amplitude;
  const VehicleLayout layout(v, false, Plane::k3d);
  const TimeHistory linear = makeEngine(EngineKind::kStateSpace, layout)->simulate(track, options);
  const TimeHistory simbody = makeEngine(EngineKind::kSimbody, layout)->simulate(track, options);
  std::string other;
  const double d = calcSharedMismatch(linear, simbody, false, worst);
  const double a = calcSharedMismatch(linear, simbody, true, &other);
  if (a > d) *worst = other;
  return std::max(a, d);
}

// An asymmetric vehicle couples the planes: both engines' 3-D runs agree within 1e-4 of every
// channel's peak in the small-amplitude limit (10 um and 10 urad). Simbody's kinematics are exact,
// so the two differ by the second-order terms the linear model leaves out, in proportion to the
// amplitude: ten times the amplitude gives ten times the difference (4.7e-3 of the peak at 1 mm, in
// a primary damper's force; docs/validation.md).
TEST(ThreeDimensionalRunsTest, AsymmetricVehiclesRunAlikeOnBothEngines) {
  for (bool air_springs : {false, true}) {
    const VehicleDescription v = test::makeAsymmetricManchester(air_springs);
    const char* what = air_springs ? "failed air spring" : "asymmetric";
    std::string worst, at_tenth, at_mm;
    EXPECT_LT(calcEngineMismatch(v, 1e-5, &worst), 1e-4) << what << ": " << worst;
    // Where the second-order terms stand above the integrator's error (0.1 mm and 1 mm).
    const double tenth = calcEngineMismatch(v, 1e-4, &at_tenth);
    const double mm = calcEngineMismatch(v, 1e-3, &at_mm);
    EXPECT_NEAR(mm / tenth, 10.0, 0.5) << what << ": " << at_tenth << ", " << at_mm;
    EXPECT_EQ(at_tenth, at_mm) << what;
  }
}

const VehicleDescription& getCoach3d() {
  static const VehicleDescription v = loadVehicle(test::sourcePath("models/config1_3d.urdf"));
  return v;
}

TimeHistory runControlled(EngineKind kind, Plane plane, const TrackExcitation& track,
                          double amplitude, const ControlOptions& control) {
  SimulationOptions options;
  options.duration_s = 2.0;
  options.amplitude_scale_m = amplitude;
  options.accuracy = 1e-6;
  return makeEngine(kind, VehicleLayout(getCoach3d(), true, plane))
      ->simulate(track, options, &control);
}

// The 3-D coach's 8 semi-active dampers under SkyHook (its roll term on) on the state-space
// engine at 1 mm: on a vertical-only track the 3-D run is the vertical plane's within 1e-9 of
// every channel's peak, and the lateral channels stay zero (the two sides of each axle move alike,
// so their roll terms vanish). (Simbody's controlled 3-D runs are checked against this engine in
// ControlledRunsAgreeOnBothEngines and by their energy balance in simbody_3d_test.cpp.)
TEST(ThreeDimensionalRunsTest, ControlledVerticalTrackGivesTheVerticalPlanesRun) {
  const ControlOptions control = test::makeControl("skyhook", {{"reference", 1.0}});
  const double amplitude = 1e-3;
  const SmoothTrack profile(amplitude);
  TrackExcitation vertical;
  vertical.vertical = &profile;
  vertical.speed_m_s = 30.0;
  const TimeHistory one =
      runControlled(EngineKind::kStateSpace, Plane::kVertical, vertical, amplitude, control);
  const TimeHistory both =
      runControlled(EngineKind::kStateSpace, Plane::k3d, vertical, amplitude, control);
  const std::vector<double>& current = test::column(one, "damper_11_left.I");
  ASSERT_GT(*std::max_element(current.begin(), current.end()), 0.1);
  for (bool accelerations : {false, true}) {
    std::string worst;
    EXPECT_LT(calcSharedMismatch(one, both, accelerations, &worst), 1e-9) << worst;
  }
  // The lateral motions and the lateral dampers' forces; not their currents, which are the
  // ratio of rounding-level velocities (1e-22 m/s), any number in [0, 1].
  double lateral = 0.0;
  for (size_t c = 0; c < both.names.size(); ++c) {
    const std::string& name = both.names[c];
    if (one.findChannel(name) >= 0 || name.find(".I") != std::string::npos) continue;
    for (double x : both.columns[c]) lateral = std::max(lateral, std::abs(x));
  }
  EXPECT_LT(lateral, 1e-12 * amplitude);  // rounding
}

// Both engines' controlled 3-D runs of the coach on a track with every irregularity at 10 um
// (alignment 20 um, cross-level 10 urad), SkyHook on the dampers' upper ends: every channel but
// the held u_R and I_R within 1e-4 of its peak (measured 6.1e-5 in a damper's current, 3.3e-5 in
// the carbody's second bending acceleration), the secondary lateral dampers included. They differ
// by the second-order terms the linear model leaves out (as the passive runs above) and by the
// switching they cause: a damper that switches one sample later on one engine holds another I_R for
// a millisecond, which the held channels show in full (6.5e-4 of I_R's range here, 1 at 1 mm).
TEST(ThreeDimensionalRunsTest, ControlledRunsAgreeOnBothEngines) {
  const ControlOptions control = test::makeControl("skyhook", {{"reference", 1.0}});
  const double amplitude = 1e-5;
  const SmoothTrack profile(amplitude), alignment(2 * amplitude), cross_level(amplitude);
  const TrackExcitation track{&profile, &alignment, &cross_level, 30.0};
  TimeHistory linear =
      runControlled(EngineKind::kStateSpace, Plane::k3d, track, amplitude, control);
  TimeHistory simbody = runControlled(EngineKind::kSimbody, Plane::k3d, track, amplitude, control);
  for (TimeHistory* h : {&linear, &simbody})
    for (size_t c = h->names.size(); c-- > 0;) {
      const std::string& name = h->names[c];
      if (name.find(".u_R") != std::string::npos || name.find(".I_R") != std::string::npos) {
        h->names.erase(h->names.begin() + c);
        h->columns.erase(h->columns.begin() + c);
      }
    }
  for (const char* damper : {"damper_11_left.I", "lateral_damper_1.I"}) {
    const std::vector<double>& current = test::column(linear, damper);
    EXPECT_GT(*std::max_element(current.begin(), current.end()), 0.1) << damper;
  }
  for (bool accelerations : {false, true}) {
    std::string worst;
    EXPECT_LT(calcSharedMismatch(linear, simbody, accelerations, &worst), 1e-4) << worst;
  }
}

}  // namespace
}  // namespace railsim
