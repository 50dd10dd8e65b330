// Semi-active dampers left and right (issue 20, item 5). In the vertical plane the two sides of an
// axle stand at one point of the side view: config 1 with each primary element split into a left
// and a right one (half its k and c, 1 m either side) and each damper into two on half its curve
// gives config 1's run on both engines, SkyHook and ADD, since the hook laws share a bogie's force
// among the n dampers on it (each side asks half). And what a controller measures: the bodies'
// lateral motions, the bending modes and the points, each the small-angle motion over the
// layout's coordinates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/engine.h"
#include "run/sampled_control.h"
#include "support/controlled_run.h"

namespace railsim {
namespace {

constexpr double kHalfSpacing_m = 1.0;

// Each semi-active damper's element and curve split into two sides at +-kHalfSpacing_m with half
// the values: "<name>_left" and "<name>_right".
VehicleDescription splitIntoSides(VehicleDescription v) {
  const std::vector<SemiActiveDamper> centre = v.semi_active_dampers;
  const size_t num_curves = v.damper_curves.size();
  for (size_t c = 0; c < num_curves; ++c) {
    DamperCurve half = v.damper_curves[c];
    half.name += "_half";
    half.min_damping_N_s_per_m *= 0.5;
    half.knee_force_N *= 0.5;
    half.plateau_slope_N_s_per_m *= 0.5;
    v.damper_curves.push_back(half);
  }
  v.semi_active_dampers.clear();
  for (const SemiActiveDamper& d : centre) {
    SuspensionElement& right = v.elements[d.element];
    right.stiffness_N_per_m *= 0.5;
    right.damping_N_s_per_m *= 0.5;
    SuspensionElement left = right;
    left.name += "_left";
    right.name += "_right";
    left.upper.offset_from_com_m[1] = left.lower.offset_from_com_m[1] = kHalfSpacing_m;
    right.upper.offset_from_com_m[1] = right.lower.offset_from_com_m[1] = -kHalfSpacing_m;
    v.elements.push_back(left);
    const int curve = d.curve + static_cast<int>(num_curves);
    v.semi_active_dampers.push_back({d.name + "_left", static_cast<int>(v.elements.size()) - 1,
                                     curve, d.direction, d.source_line});
    v.semi_active_dampers.push_back(
        {d.name + "_right", d.element, curve, d.direction, d.source_line});
  }
  return v;
}

double peakOf(const std::vector<double>& x) {
  double peak = 0.0;
  for (double value : x) peak = std::max(peak, std::abs(value));
  return peak;
}

// max |a - b| over the peak of |a| (absolute when a is zero throughout).
double mismatch(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (size_t k = 0; k < a.size(); ++k) worst = std::max(worst, std::abs(a[k] - b[k]));
  const double peak = peakOf(a);
  return peak > 0.0 ? worst / peak : worst;
}

class SideDampers : public ::testing::TestWithParam<EngineKind> {};

TEST_P(SideDampers, GiveTheCentreDampersRunInTheVerticalPlane) {
  const VehicleDescription config1 = loadVehicle(test::sourcePath("models/config1.urdf"));
  const VehicleLayout centre(config1, true), sides(splitIntoSides(config1), true);
  ASSERT_EQ(sides.getSemiActiveDampers().size(), 8u);
  const ProfileExcitation track = test::makeRandomExcitation(config1, 230.0);
  SimulationOptions options;
  options.duration_s = 2.0;
  for (const char* law : {"skyhook", "add"}) {
    const ControlOptions control = test::makeControl(law, {{"reference", 1.0}});
    const TimeHistory a = makeEngine(GetParam(), centre)->simulate(track, options, &control);
    const TimeHistory b = makeEngine(GetParam(), sides)->simulate(track, options, &control);
    int compared = 0;
    for (size_t c = 0; c < a.names.size(); ++c) {
      const int other = b.findChannel(a.names[c]);
      if (other < 0) continue;
      ++compared;
      EXPECT_LT(mismatch(a.columns[c], b.columns[other]), 1e-9) << law << " " << a.names[c];
    }
    EXPECT_GE(compared, 29) << "bodies, modes, support points, secondary forces";
    for (const SemiActiveDamper& d : config1.semi_active_dampers) {
      const std::vector<double>& u_f = test::column(a, d.name + ".u_F");
      ASSERT_GT(peakOf(u_f), 100.0) << d.name << ": the damper must work for the test to mean it";
      std::vector<double> sum(u_f.size());
      for (size_t k = 0; k < sum.size(); ++k)
        sum[k] =
            test::column(b, d.name + "_left.u_F")[k] + test::column(b, d.name + "_right.u_F")[k];
      EXPECT_LT(mismatch(u_f, sum), 1e-9) << law << " " << d.name << ": the sides' u_F";
      std::vector<double> half = test::column(a, d.name + ".u_R");
      for (double& value : half) value *= 0.5;
      for (const char* side : {"_left", "_right"}) {
        EXPECT_LT(mismatch(half, test::column(b, d.name + side + ".u_R")), 1e-9)
            << law << " " << d.name << side << ": half the centre damper's u_R";
        EXPECT_LT(mismatch(test::column(a, d.name + ".I"), test::column(b, d.name + side + ".I")),
                  1e-9)
            << law << " " << d.name << side << ": the centre damper's current";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothEngines, SideDampers,
                         ::testing::Values(EngineKind::kStateSpace, EngineKind::kSimbody),
                         [](const ::testing::TestParamInfo<EngineKind>& info) {
                           return std::string(getEngineName(info.param));
                         });

// A vertical semi-active damper on an element on the centre line has nothing to damp in the
// lateral plane alone (its element's vertical motion is 3d's and the vertical plane's): one line
// naming it, not a run with a damper that acts on nothing.
TEST(SideDampers, ACentreDamperIsRefusedInTheLateralPlaneAlone) {
  std::string text = test::readText(test::sourcePath("models/manchester_benchmark_1.urdf"));
  text.replace(text.find("</robot>"), 8,
               "  <rail:spring_damper name=\"extra\" stiffness=\"1000\" damping=\"100\">\n"
               "    <rail:upper link=\"bogie_1\" xyz=\"-1.28 0 0.46\"/><rail:lower "
               "link=\"wheelset_11\"/>\n  </rail:spring_damper>\n"
               "  <rail:damper_curve name=\"c\" min_damping=\"500\" knee_velocity=\"0.05\" "
               "knee_force=\"2500\" plateau_slope=\"5000\"/>\n"
               "  <rail:semi_active_damper name=\"d\" element=\"extra\" curve=\"c\"/>\n</robot>\n");
  const VehicleDescription v = loadVehicleFromString(text, "centre.urdf");
  try {
    VehicleLayout(v, true, Plane::kLateral);
    ADD_FAILURE() << "a centre damper was taken in the lateral plane";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find(
                  "<rail:semi_active_damper name=\"d\">: its element \"extra\" stands on the "
                  "centre line, where the lateral plane has no vertical motion to damp"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(VehicleLayout(v, true, Plane::k3d).getSemiActiveDampers().size(), 1u);
  EXPECT_EQ(VehicleLayout(v, false, Plane::kLateral).getSemiActiveDampers().size(), 0u);
}

// A controller that keeps the last sample it was given (names and values copied).
struct Recorded {
  RailsimSample sample{};
  std::vector<RailsimBodySample> bodies;
  std::vector<RailsimDamperSample> dampers;
  std::vector<RailsimModeSample> modes;
  std::vector<RailsimPointSample> points;
  std::vector<std::string> body_names, mode_names, point_names;
};

class RecordingPlugin : public ControllerPlugin {
 public:
  explicit RecordingPlugin(std::shared_ptr<Recorded> recorded) : recorded_(std::move(recorded)) {}
  const std::string& getName() const override { return name_; }
  const std::string& getPath() const override { return name_; }
  const std::string& getDescription() const override { return name_; }
  const std::vector<ControllerParameter>& getDefaults() const override { return defaults_; }
  std::unique_ptr<Controller> create(const std::vector<ControllerParameter>&, int,
                                     int) const override {
    return std::make_unique<Recorder>(recorded_);
  }

 private:
  struct Recorder : Controller {
    explicit Recorder(std::shared_ptr<Recorded> r) : recorded(std::move(r)) {}
    void calcRequiredForces(const RailsimSample& s, std::vector<double>& force) override {
      Recorded& r = *recorded;
      r.sample = s;
      r.bodies.assign(s.bodies, s.bodies + s.num_bodies);
      r.dampers.assign(s.dampers, s.dampers + s.num_dampers);
      r.modes.assign(s.modes, s.modes + s.num_modes);
      r.points.assign(s.points, s.points + s.num_points);
      r.body_names.assign(s.body_names, s.body_names + s.num_bodies);
      r.mode_names.assign(s.mode_names, s.mode_names + s.num_modes);
      r.point_names.assign(s.point_names, s.point_names + s.num_points);
      force.assign(s.num_dampers, 0.0);
    }
    std::shared_ptr<Recorded> recorded;
  };
  std::shared_ptr<Recorded> recorded_;
  std::string name_ = "recorder";
  std::vector<ControllerParameter> defaults_;
};

// The index in x of `body`'s coordinate of `kind`.
int indexOf(const VehicleLayout& layout, int body, Coordinate::Kind kind) {
  const std::vector<Coordinate>& free = layout.getFreeCoordinates();
  for (size_t k = 0; k < free.size(); ++k)
    if (free[k].body == body && free[k].kind == kind)
      return layout.getNumConstrained() + static_cast<int>(k);
  return -1;
}

// The shipped 3-D coach in 3d: every body's five motions, the carbody's bending modes and its
// support points as the small-angle formulas give them from arbitrary coordinates, and each
// damper's side and the number sharing its bogie.
TEST(SampledControl, MeasuresTheLateralMotionsTheModesAndThePoints) {
  const VehicleLayout layout(loadVehicle(test::sourcePath("models/config1_3d.urdf")), true,
                             Plane::k3d);
  auto recorded = std::make_shared<Recorded>();
  ControlOptions options;
  options.plugin = std::make_shared<RecordingPlugin>(recorded);
  SampledControl control(layout, options, 1e-3);
  const int n = layout.getNumCoordinates();
  std::vector<double> x(n), rates(n);
  for (int k = 0; k < n; ++k) x[k] = 1e-3 * (k + 1), rates[k] = -2e-2 * (k + 1);
  control.sample(0.0, x, rates, std::vector<DamperKinematics>(10));

  const Recorded& r = *recorded;
  EXPECT_EQ(r.sample.plane, RAILSIM_PLANE_3D);
  const VehicleDescription& v = layout.getVehicle();
  const int carbody = v.findBody("carbody");
  ASSERT_EQ(r.body_names, (std::vector<std::string>{"bogie_1", "bogie_2", "carbody"}));
  using Kind = Coordinate::Kind;
  const auto at = [&](int body, Kind kind) { return x[indexOf(layout, body, kind)]; };
  const auto rate = [&](int body, Kind kind) { return rates[indexOf(layout, body, kind)]; };
  for (int b = 0; b < 3; ++b) {
    const int body = v.findBody(r.body_names[b]);
    const RailsimBodySample& s = r.bodies[b];
    EXPECT_EQ(s.z_m, at(body, Kind::kBounce));
    EXPECT_EQ(s.pitch_rate_rad_s, rate(body, Kind::kPitch));
    EXPECT_EQ(s.y_m, at(body, Kind::kLateral));
    EXPECT_EQ(s.y_rate_m_s, rate(body, Kind::kLateral));
    EXPECT_EQ(s.roll_rad, at(body, Kind::kRoll));
    EXPECT_EQ(s.yaw_rate_rad_s, rate(body, Kind::kYaw));
  }
  ASSERT_EQ(r.mode_names, (std::vector<std::string>{"carbody.G1", "carbody.G2"}));
  EXPECT_EQ(r.modes[1].body, 2);
  EXPECT_EQ(r.modes[1].mode, 2);
  EXPECT_EQ(r.modes[1].q_rate_m_s, rates[layout.getBendingIndex(0, 1)]);

  // secondary_1's upper end: (-9.5, 0, 1.0 - 2.0) from the carbody's centre.
  ASSERT_EQ(r.point_names, (std::vector<std::string>{"secondary_1.upper", "secondary_2.upper"}));
  const RailsimPointSample& p = r.points[0];
  EXPECT_EQ(p.body, 2);
  EXPECT_EQ(p.dx_m, -9.5);
  EXPECT_EQ(p.dz_m, -1.0);
  const std::vector<double>& shapes = layout.getEnd(v.elements.size() - 2, true).mode_shapes;
  ASSERT_EQ(shapes.size(), 2u);
  const double z = at(carbody, Kind::kBounce) - 9.5 * at(carbody, Kind::kPitch) +
                   shapes[0] * x[layout.getBendingIndex(0, 0)] +
                   shapes[1] * x[layout.getBendingIndex(0, 1)];
  const double y_rate = rate(carbody, Kind::kLateral) - 9.5 * rate(carbody, Kind::kYaw) +
                        1.0 * rate(carbody, Kind::kRoll);
  EXPECT_NEAR(p.z_m, z, 1e-15);
  EXPECT_NEAR(p.y_rate_m_s, y_rate, 1e-15);

  ASSERT_EQ(r.dampers.size(), 10u);  // 8 primary, then the 2 secondary lateral dampers
  for (int j = 0; j < 8; ++j) {
    const RailsimDamperSample& d = r.dampers[j];
    EXPECT_EQ(d.direction, RAILSIM_DIRECTION_VERTICAL);
    EXPECT_EQ(std::abs(d.lateral_offset_m), kHalfSpacing_m);
    EXPECT_EQ(d.num_sharing, 4);
    EXPECT_EQ(d.spring_stiffness_N_per_m, 1.2e6);
  }
  EXPECT_EQ(r.dampers[0].lateral_offset_m, 1.0);  // damper_11_left
  EXPECT_EQ(r.dampers[1].lateral_offset_m, -1.0);
  for (int j : {8, 9}) {  // lateral_damper_1 and _2, on the carbody at -9.5 and +9.5 m
    const RailsimDamperSample& d = r.dampers[j];
    EXPECT_EQ(d.direction, RAILSIM_DIRECTION_LATERAL);
    EXPECT_EQ(d.body, 2);
    EXPECT_EQ(d.lever_arm_m, j == 8 ? -9.5 : 9.5);
    EXPECT_EQ(d.num_sharing, 2);
    EXPECT_EQ(d.spring_stiffness_N_per_m, 320000.0);
  }
}

// In the vertical plane a controller sees no lateral motion: every lateral field is zero.
TEST(SampledControl, LateralFieldsAreZeroInTheVerticalPlane) {
  const VehicleLayout layout(loadVehicle(test::sourcePath("models/config1_3d.urdf")), true);
  auto recorded = std::make_shared<Recorded>();
  ControlOptions options;
  options.plugin = std::make_shared<RecordingPlugin>(recorded);
  SampledControl control(layout, options, 1e-3);
  const int n = layout.getNumCoordinates();
  std::vector<double> x(n, 1e-3), rates(n, 1e-2);
  control.sample(0.0, x, rates, std::vector<DamperKinematics>(8));
  EXPECT_EQ(recorded->sample.plane, RAILSIM_PLANE_VERTICAL);
  for (const RailsimBodySample& s : recorded->bodies) {
    EXPECT_NE(s.z_m, 0.0);
    EXPECT_EQ(s.y_m, 0.0);
    EXPECT_EQ(s.roll_rate_rad_s, 0.0);
    EXPECT_EQ(s.yaw_acc_rad_s2, 0.0);
  }
  for (const RailsimPointSample& p : recorded->points) {
    EXPECT_NE(p.z_rate_m_s, 0.0);
    EXPECT_EQ(p.y_m, 0.0);
  }
  EXPECT_EQ(recorded->modes.size(), 2u);
}

}  // namespace
}  // namespace railsim
