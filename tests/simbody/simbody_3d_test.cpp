// The coupled 3-D vehicle on Simbody (issue 20, item 3): for a vehicle symmetric about the
// track's centre line the planes decouple, so the 3-D eigenvalues are the vertical plane's and
// the lateral plane's together; for an asymmetric one (centre of mass off the centre line, left
// and right stiffness different, one air spring failed) they couple, and the Simbody vehicle's
// linearisation agrees with the linear model's eigenvalue by eigenvalue (within 1e-8, measured
// about 1e-9; the issue asks 1e-6).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <utility>

#include "model/model_loader.h"
#include "run/sampled_control.h"
#include "simbody/simbody_linearization.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/linear_model.h"
#include "support/controlled_run.h"
#include "support/eigenvalues.h"
#include "support/energy_balance.h"
#include "support/lateral_vehicles.h"

namespace railsim {
namespace {

using test::calcEigenvalueMismatch;
using test::calcEigenvalues;

std::vector<std::complex<double>> calcSimbodyEigenvalues(const VehicleDescription& v, Plane plane,
                                                         double speed_m_s,
                                                         WeightTerms terms = WeightTerms::kRoll) {
  TrackExcitation straight;
  straight.speed_m_s = speed_m_s;
  const VehicleLayout layout(v, false, plane, terms);
  return calcEigenvalues(calcSimbodyStateMatrix(SimbodyVehicle(layout, straight)));
}

std::vector<std::complex<double>> calcLinearEigenvalues(const VehicleDescription& v, Plane plane,
                                                        double speed_m_s,
                                                        WeightTerms terms = WeightTerms::kRoll) {
  return calcEigenvalues(LinearModel(VehicleLayout(v, false, plane, terms)).calcA(speed_m_s));
}

struct Named {
  const char* name;
  VehicleDescription vehicle;
};

std::vector<Named> getSymmetricVehicles() {
  return {{"Manchester", loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"))},
          {"Manchester on air springs",
           loadVehicleFromString(test::makeManchesterOnAirSpringsText(), "air.urdf")},
          {"Manchester with a flexible carbody",
           loadVehicleFromString(test::makeFlexibleManchesterText(), "flexible.urdf")}};
}

TEST(Simbody3dTest, SymmetricVehiclesDecoupleIntoThePlanes) {
  for (const Named& v : getSymmetricVehicles())
    for (double speed : {10.0, 50.0}) {
      std::vector<std::complex<double>> planes =
          calcSimbodyEigenvalues(v.vehicle, Plane::kVertical, speed);
      for (const auto& e : calcSimbodyEigenvalues(v.vehicle, Plane::kLateral, speed))
        planes.push_back(e);
      EXPECT_LT(
          calcEigenvalueMismatch(calcSimbodyEigenvalues(v.vehicle, Plane::k3d, speed), planes),
          1e-9)
          << v.name << " at " << speed << " m/s";
    }
}

// The carbody's bounce-roll stiffness: zero when the vehicle is symmetric.
double getCarbodyBounceRoll(const VehicleDescription& v) {
  const LinearModel model(VehicleLayout(v, false, Plane::k3d));
  const VehicleLayout& layout = model.getLayout();
  int z = -1, roll = -1;
  for (int c = 0; c < layout.getNumFree(); ++c) {
    const std::string& name = layout.getFreeCoordinates()[c].name;
    if (name == "carbody.z") z = layout.getNumConstrained() + c;
    if (name == "carbody.roll") roll = layout.getNumConstrained() + c;
  }
  EXPECT_GE(z, 0);
  EXPECT_GE(roll, 0);
  return z < 0 || roll < 0 ? 0.0 : model.getStiffnessMatrix()(z, roll);
}

TEST(Simbody3dTest, BothEnginesAgreeOnSymmetricAndAsymmetricVehicles) {
  std::vector<Named> vehicles = getSymmetricVehicles();
  vehicles.push_back({"asymmetric Manchester", test::makeAsymmetricManchester(false)});
  vehicles.push_back({"Manchester with a failed air spring", test::makeAsymmetricManchester(true)});
  // The asymmetric ones couple the planes: K_z,phi = sum_i k_i (y_i - e) over the carbody's
  // secondary springs at y_i, e = 0.05 m the centre of mass's offset (an air spring's k + k_U).
  EXPECT_EQ(getCarbodyBounceRoll(vehicles[0].vehicle), 0.0);
  const double springs = 559000.0 * 0.95 - 301000.0 * 1.05 - 860000.0 * 0.05;
  EXPECT_NEAR(getCarbodyBounceRoll(vehicles[3].vehicle), springs, 1e-9 * 559000.0);
  const double air = 1403700.0 * 0.95 - 1200000.0 * 1.05 - 2807400.0 * 0.05;
  EXPECT_NEAR(getCarbodyBounceRoll(vehicles[4].vehicle), air, 1e-9 * 1403700.0);
  for (const Named& v : vehicles)
    for (WeightTerms terms : {WeightTerms::kRoll, WeightTerms::kAll, WeightTerms::kNone})
      for (double speed : {10.0, 50.0})
        EXPECT_LT(
            calcEigenvalueMismatch(calcSimbodyEigenvalues(v.vehicle, Plane::k3d, speed, terms),
                                   calcLinearEigenvalues(v.vehicle, Plane::k3d, speed, terms)),
            1e-8)
            << v.name << ", weight terms " << getWeightTermsName(terms) << ", " << speed << " m/s";
}

// Anti-roll bars in both pairs of a body whose centre of mass is 0.1 m off the centre plane: the
// bars carry part of the weight's roll moment at rest, a static couple the Simbody vehicle must
// apply too (without it the body is not at rest at q = 0 and its linearisation picks up a yaw
// term from pitch, 0.14 1/s^2). Its two identical wheelsets give double eigenvalues, which a
// 1e-13 difference in A moves by 1e-7, so A itself is compared: within 1e-10 of its largest
// entry.
TEST(Simbody3dTest, AntiRollBarsKeepTheVehicleAtRest) {
  test::BodyOnTwoPairs bars;
  bars.roll_stiffness_N_m_per_rad = 3e5;
  bars.centre_y_m = 0.1;
  const VehicleDescription v = test::makeBodyOnTwoPairs(bars);
  for (WeightTerms terms : {WeightTerms::kRoll, WeightTerms::kAll, WeightTerms::kNone})
    for (double speed : {10.0, 50.0}) {
      const VehicleLayout layout(v, false, Plane::k3d, terms);
      EXPECT_EQ(layout.getWeightCouples().empty(), terms == WeightTerms::kNone);
      TrackExcitation straight;
      straight.speed_m_s = speed;
      const Eigen::MatrixXd a = calcSimbodyStateMatrix(SimbodyVehicle(layout, straight));
      const Eigen::MatrixXd b = LinearModel(layout).calcA(speed);
      EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-10 * b.cwiseAbs().maxCoeff())
          << getWeightTermsName(terms) << ", " << speed << " m/s";
    }
}

// Two sines per wheelset from t = 0, a (sin(w1 t + i) + 0.3 sin(w2 t + 2 i)), 1.3 and 7.1 Hz.
class TwoSines : public WheelsetExcitation {
 public:
  explicit TwoSines(double amplitude) : a_(amplitude) {}
  WheelsetMotion calcMotion(int i, double t) const override {
    const double w1 = 2 * M_PI * 1.3, w2 = 2 * M_PI * 7.1;
    const double p1 = w1 * t + i, p2 = w2 * t + 2 * i;
    return {a_ * (std::sin(p1) + 0.3 * std::sin(p2)),
            a_ * (w1 * std::cos(p1) + 0.3 * w2 * std::cos(p2)),
            -a_ * (w1 * w1 * std::sin(p1) + 0.3 * w2 * w2 * std::sin(p2))};
  }

 private:
  double a_;
};

// With the lateral plane the work in is the prescribed motions' (bounce and cross-level) and the
// rails' through the contact; it equals the stored energy's change (every body's kinetic energy,
// the springs' and the weight forces' potential) plus the dampers' dissipation within 1e-6 of the
// work, on the lateral plane and in 3d, symmetric and asymmetric, on a track with every
// irregularity.
TEST(Simbody3dTest, TheEnergyBalanceClosesWithTheLateralPlane) {
  const TwoSines profile(1e-3), alignment(2e-3), cross_level(1e-3);
  const TrackExcitation track{&profile, &alignment, &cross_level, 30.0};
  std::vector<std::pair<Named, Plane>> cases;
  for (Named& v : getSymmetricVehicles()) cases.push_back({v, Plane::kLateral});
  for (Named& v : getSymmetricVehicles()) cases.push_back({v, Plane::k3d});
  cases.push_back({{"asymmetric Manchester", test::makeAsymmetricManchester(false)}, Plane::k3d});
  cases.push_back(
      {{"Manchester with a failed air spring", test::makeAsymmetricManchester(true)}, Plane::k3d});
  for (const auto& [v, plane] : cases) {
    const SimbodyVehicle simbody(VehicleLayout(v.vehicle, false, plane), track);
    SimulationOptions options;
    options.duration_s = 0.5;
    options.accuracy = 1e-8;
    test::EnergyBalanceWatch watch(simbody);
    simulateSimbody(simbody, options, [&](const SimTK::State& s) { watch(s); });
    ASSERT_GT(watch.getLargestWork(), 0.0) << v.name;
    EXPECT_LT(watch.getWorstImbalance(), 1e-6 * watch.getLargestWork())
        << v.name << " (" << getPlaneName(plane) << "): " << watch.getWorstImbalance() << " J of "
        << watch.getLargestWork() << " J";
    EXPECT_TRUE(watch.isDissipationMonotonic()) << v.name;
  }
}

// The 3-D coach with its 8 semi-active primary dampers and 2 secondary lateral ones under SkyHook
// in 3d (issue 20, item 5): the
// energy balance closes with the dampers' dissipation in it, every damper dissipates, and the
// roll term works: with gain_roll = 0 (and the bogie's bounce as the tested motion) the two sides
// of an axle, where both are switched on (each by its own dL'), ask the same force; with the
// default G_phi they differ by the roll term.
TEST(Simbody3dTest, EightSemiActiveDampersInThreeDimensions) {
  const VehicleLayout layout(loadVehicle(test::sourcePath("models/config1_3d.urdf")), true,
                             Plane::k3d);
  ASSERT_EQ(layout.getSemiActiveDampers().size(), 10u);  // the primaries' 8, then 2 lateral
  const TwoSines profile(1e-3), alignment(2e-3), cross_level(1e-3);
  const TrackExcitation track{&profile, &alignment, &cross_level, 30.0};
  double side_difference[2] = {0.0, 0.0};
  for (int roll = 0; roll < 2; ++roll) {
    SampledControl control(
        layout,
        test::makeControl("skyhook", roll ? std::map<std::string, double>{}
                                          : std::map<std::string, double>{{"gain_roll", 0.0}}),
        1e-3);
    const SimbodyVehicle simbody(layout, track, &control);
    SimulationOptions options;
    options.duration_s = 0.5;
    options.accuracy = 1e-8;
    test::EnergyBalanceWatch watch(simbody);
    test::SemiActiveDamperWatch dampers(simbody);
    simulateSimbody(simbody, options, [&](const SimTK::State& s) {
      watch(s);
      dampers(s);
      for (int d = 0; d < 8; d += 2) {  // the primaries: left, then right (file order)
        const double left = simbody.getDamper(d).getRequiredForce(s);
        const double right = simbody.getDamper(d + 1).getRequiredForce(s);
        if (left != 0.0 && right != 0.0)  // both switched on (each side has its own dL')
          side_difference[roll] = std::max(side_difference[roll], std::abs(left - right));
      }
    });
    EXPECT_TRUE(dampers.isDissipative()) << roll;
    EXPECT_GT(dampers.getLargestCurrent(), 0.1) << roll;
    EXPECT_GT(dampers.getDissipated(), 0.01 * watch.getDissipated()) << roll;
    EXPECT_TRUE(watch.isDissipationMonotonic()) << roll;
    EXPECT_LT(watch.getWorstImbalance(), 1e-6 * watch.getLargestWork())
        << roll << ": " << watch.getWorstImbalance() << " J of " << watch.getLargestWork() << " J";
  }
  EXPECT_EQ(side_difference[0], 0.0);
  EXPECT_GT(side_difference[1], 10.0);  // N
}

}  // namespace
}  // namespace railsim
