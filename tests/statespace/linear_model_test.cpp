// The linear model of any plane (issue 20): in the vertical plane it is the thesis's model
// (StateSpaceModel, assembled separately), and in 3d the union of the vertical and the lateral
// plane for a vehicle symmetric about its centre plane; an asymmetric vehicle couples bounce and
// roll as the closed form of a body on two unequal springs says. (Its lateral plane is checked by
// the closed forms of linear_model_lateral_test.cpp and by the Simbody vehicle's lateral plane;
// before the hand-assembled lateral model of issue 13 was retired, the two agreed to 1e-14 in A
// on five vehicles.)
#include "statespace/linear_model.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <vector>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "statespace/state_space_model.h"
#include "support/eigenvalues.h"
#include "support/lateral_vehicles.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

double calcRelativeDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols()) return INFINITY;
  if (a.size() == 0) return 0.0;
  return (a - b).cwiseAbs().maxCoeff() / std::max(a.cwiseAbs().maxCoeff(), 1e-300);
}

using test::calcEigenvalueMismatch;
using test::calcEigenvalues;

VehicleDescription loadModel(const std::string& name) {
  return loadVehicle(test::sourcePath("models/" + name));
}

TEST(LinearModelTest, VerticalPlaneIsTheThesisModel) {
  for (const char* file : {"config1.urdf", "config2.urdf"})
    for (bool semi_active : {false, true}) {
      const VehicleLayout layout(loadModel(file), semi_active);
      const StateSpaceModel thesis(layout);
      const LinearModel model(layout);
      const std::string what = std::string(file) + (semi_active ? " semi-active" : " passive");
      EXPECT_LT(calcRelativeDifference(model.calcA(0.0), thesis.getA()), 1e-14) << what;
      EXPECT_LT(calcRelativeDifference(model.calcB(0.0), thesis.getBC()), 1e-14) << what;
      EXPECT_LT(calcRelativeDifference(model.calcBF(), thesis.getBF()), 1e-14) << what;
      EXPECT_EQ(model.getNumInternalStates(), thesis.getNumAirSpringStates()) << what;
      EXPECT_EQ(model.calcBF().cols(), semi_active ? 4 : 0) << what;
    }
}

// A semi-active damper on an element with no vertical spring or damper of its own (a damper
// alone between bogie and wheelset) keeps its input: the element's vertical part stays.
TEST(LinearModelTest, ASemiActiveDamperWithoutASpringKeepsItsInput) {
  std::string text = test::readText(test::sourcePath("models/config1.urdf"));
  const std::string from = "name=\"primary_11\" stiffness=\"2400000\" damping=\"5000\"";
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(), "name=\"primary_11\" lateral_stiffness=\"0\"");
  const VehicleLayout layout(loadVehicleFromString(text, "damper_alone.urdf"), true);
  const StateSpaceModel thesis(layout);
  const LinearModel model(layout);
  ASSERT_GT(thesis.getBF().col(0).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT(calcRelativeDifference(model.calcBF(), thesis.getBF()), 1e-14);
  EXPECT_LT(calcRelativeDifference(model.calcA(0.0), thesis.getA()), 1e-14);
}

// A vehicle symmetric about its centre plane: the 3d model's eigenvalues are the vertical
// plane's and the lateral plane's together, and its inputs do not cross planes.
void expectPlanesDecouple(const VehicleDescription& vehicle, const std::string& what,
                          WeightTerms terms = WeightTerms::kRoll) {
  const LinearModel vertical{VehicleLayout(vehicle, false, Plane::kVertical, terms)};
  const LinearModel lateral{VehicleLayout(vehicle, false, Plane::kLateral, terms)};
  const LinearModel both{VehicleLayout(vehicle, false, Plane::k3d, terms)};
  ASSERT_EQ(both.getNumStates(), vertical.getNumStates() + lateral.getNumStates()) << what;
  for (double v : {10.0, 50.0, 100.0}) {
    std::vector<std::complex<double>> expected = calcEigenvalues(vertical.calcA(v));
    for (const auto& e : calcEigenvalues(lateral.calcA(v))) expected.push_back(e);
    EXPECT_LT(calcEigenvalueMismatch(calcEigenvalues(both.calcA(v)), expected), 1e-9)
        << what << " at " << v << " m/s";
  }
  // The vertical profile moves no lateral coordinate and the cross-level no vertical one.
  const Eigen::MatrixXd b = both.calcB(50.0);
  const VehicleLayout& layout = both.getLayout();
  const int n_c = layout.getNumConstrained(), n_f = layout.getNumFree();
  for (int input = 0; input < 2 * n_c; ++input) {
    const Coordinate& c = layout.getConstrainedCoordinates()[input % n_c];
    const bool vertical_input = c.kind == Coordinate::Kind::kWheelsetBounce;
    for (int k = 0; k < n_f; ++k) {
      const Coordinate::Kind kind = layout.getFreeCoordinates()[k].kind;
      const bool vertical_coordinate = kind == Coordinate::Kind::kBounce ||
                                       kind == Coordinate::Kind::kPitch ||
                                       kind == Coordinate::Kind::kBending;
      if (vertical_input == vertical_coordinate) continue;
      EXPECT_EQ(b(k, input), 0.0) << what << ": " << c.name << " moves "
                                  << layout.getFreeCoordinates()[k].name;
    }
  }
}

TEST(LinearModelTest, SymmetricVehicleDecouplesIntoThePlanes) {
  // With the weight's terms in roll (the default), in roll and pitch, and without.
  for (WeightTerms terms : {WeightTerms::kRoll, WeightTerms::kAll, WeightTerms::kNone})
    expectPlanesDecouple(loadModel("manchester_benchmark_1.urdf"),
                         std::string("Manchester, weight terms ") + getWeightTermsName(terms),
                         terms);
  const std::string air = test::makeManchesterOnAirSpringsText();
  ASSERT_FALSE(air.empty());
  expectPlanesDecouple(loadVehicleFromString(air, "air.urdf"), "Manchester on air springs");
}

// A body (m, I_x) on two vertical springs k_1 at y = +s and k_2 at y = -s from a wheelset, at
// the height of its centre of mass:
//   m z'' + (k_1 + k_2) z + (k_1 - k_2) s phi = 0,  I_x phi'' + (k_1 - k_2) s z + (k_1 + k_2) s^2
//   phi = 0,
// whose frequencies are the roots of det(K - w^2 M) = 0. Equal springs decouple them.
TEST(LinearModelTest, UnequalSidesCoupleBounceAndRollAsTheClosedFormSays) {
  const double m = 2000.0, i_x = 900.0, s = 0.9, h = 0.8;
  for (const auto& [k1, k2] : {std::pair<double, double>{4e5, 4e5}, {6e5, 2e5}}) {
    const test::WheelsetData w;
    std::string text = test::openRobot("two_springs") + test::formatWheelsetLink("wheelset", w) +
                       test::formatContact("wheelset", w) +
                       "<link name=\"body\"><inertial><origin xyz=\"0 0 " + formatNumber(h) +
                       "\"/><mass value=\"" + formatNumber(m) + "\"/><inertia ixx=\"" +
                       formatNumber(i_x) +
                       "\" ixy=\"0\" ixz=\"0\" iyy=\"700\" iyz=\"0\" izz=\"800\"/></inertial>"
                       "</link>\n<joint name=\"j\" type=\"floating\"><parent link=\"body\"/>"
                       "<child link=\"wheelset\"/></joint>\n";
    for (const auto& [name, k, y] : {std::tuple<const char*, double, double>{"left", k1, s},
                                     {"right", k2, -s}})
      text += std::string("<rail:spring_damper name=\"") + name + "\" stiffness=\"" +
              formatNumber(k) + "\" damping=\"0\"><rail:upper link=\"body\" xyz=\"0 " +
              formatNumber(y) + " " + formatNumber(h) + "\"/><rail:lower link=\"wheelset\" xyz=\"0 " +
              formatNumber(y) + " " + formatNumber(h) + "\"/></rail:spring_damper>\n";
    const LinearModel model{
        VehicleLayout(loadVehicleFromString(text + "</robot>\n", "two.urdf"), false, Plane::k3d)};
    Eigen::Matrix2d mass, stiffness;
    mass << m, 0, 0, i_x;
    stiffness << k1 + k2, (k1 - k2) * s, (k1 - k2) * s, (k1 + k2) * s * s;
    // The coupling's sign: the spring at +s lifts the body's left side, z + s phi.
    const VehicleLayout& layout = model.getLayout();
    int z = -1, roll = -1;
    for (int c = 0; c < layout.getNumFree(); ++c) {
      const Coordinate& coordinate = layout.getFreeCoordinates()[c];
      if (coordinate.name == "body.z") z = layout.getNumConstrained() + c;
      if (coordinate.name == "body.roll") roll = layout.getNumConstrained() + c;
    }
    ASSERT_GE(z, 0);
    ASSERT_GE(roll, 0);
    EXPECT_NEAR(model.getStiffnessMatrix()(z, roll), (k1 - k2) * s, 1e-6 * k1 * s);
    const Eigen::Vector2d w2 =
        Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d>(stiffness, mass).eigenvalues();
    const std::vector<std::complex<double>> eigenvalues = calcEigenvalues(model.calcA(20.0));
    for (int r = 0; r < 2; ++r) {
      const std::complex<double> expected(0.0, std::sqrt(w2(r)));
      double nearest = INFINITY;
      for (const auto& e : eigenvalues) nearest = std::min(nearest, std::abs(e - expected));
      EXPECT_LT(nearest / std::abs(expected), 1e-9) << "k1 " << k1 << " k2 " << k2;
    }
  }
}

// The nearest eigenvalue of `a` to i w, relative to w.
double calcDistanceToFrequency(const Eigen::MatrixXd& a, double w2) {
  const std::complex<double> expected(0.0, std::sqrt(w2));
  double nearest = INFINITY;
  for (const auto& e : calcEigenvalues(a)) nearest = std::min(nearest, std::abs(e - expected));
  return nearest / std::abs(expected);
}

// The weight terms' closed forms (issue 20, item 4) on a body (m, I_x, I_y) over two wheelsets
// at x = +-a through a vertical pair each (k, +-s), the pairs' ends h below its centre of mass:
// bounce w^2 = 2k/m; roll (2k s^2 - W h)/I_x with the weight's roll terms, 2k s^2/I_x without;
// pitch (2k a^2 - W h)/I_y with "all", 2k a^2/I_y otherwise. In the lateral plane and in 3d.
TEST(LinearModelTest, TheWeightTermsMeetTheClosedForms) {
  const test::BodyOnTwoPairs p;
  const VehicleDescription v = test::makeBodyOnTwoPairs(p);
  const double k = p.stiffness_N_per_m, s = p.half_spacing_m, a = p.half_base_m;
  const double wh = p.mass_kg * kGravity_m_s2 * p.drop_m;
  for (WeightTerms terms : {WeightTerms::kNone, WeightTerms::kRoll, WeightTerms::kAll}) {
    const double roll =
        (2 * k * s * s - (terms == WeightTerms::kNone ? 0.0 : wh)) / p.roll_inertia_kg_m2;
    const double pitch =
        (2 * k * a * a - (terms == WeightTerms::kAll ? wh : 0.0)) / p.pitch_inertia_kg_m2;
    const std::string what = getWeightTermsName(terms);
    const LinearModel lateral{VehicleLayout(v, false, Plane::kLateral, terms)};
    EXPECT_LT(calcDistanceToFrequency(lateral.calcA(20.0), roll), 1e-9) << what;
    const LinearModel both{VehicleLayout(v, false, Plane::k3d, terms)};
    const Eigen::MatrixXd a3 = both.calcA(20.0);
    EXPECT_LT(calcDistanceToFrequency(a3, roll), 1e-9) << what;
    EXPECT_LT(calcDistanceToFrequency(a3, pitch), 1e-9) << what;
    EXPECT_LT(calcDistanceToFrequency(a3, 2 * k / p.mass_kg), 1e-9) << what;
  }
  // The thesis's files have every point at one height: no weight term at all in the vertical
  // plane, even with "all".
  for (const char* file : {"config1.urdf", "config2.urdf"}) {
    const VehicleDescription thesis = loadModel(file);
    EXPECT_EQ(calcRelativeDifference(
                  LinearModel(VehicleLayout(thesis, false, Plane::kVertical, WeightTerms::kAll))
                      .calcA(1.0),
                  LinearModel(VehicleLayout(thesis, false, Plane::kVertical)).calcA(1.0)),
              0.0)
        << file;
  }
}

// A pair across the track (half_spacing) is its two sides: primary_11 of the Manchester vehicle
// written as a left and a right element with half its values each gives the same eigenvalues in
// every plane; the lateral plane takes the two sides as mirror images, but not a third one.
TEST(LinearModelTest, APairIsItsTwoSides) {
  const std::string text = test::readManchesterText();
  const std::string pair =
      "<rail:spring_damper name=\"primary_11\" stiffness=\"2440000\" damping=\"8000\" "
      "lateral_stiffness=\"7768000\" longitudinal_stiffness=\"62782000\" half_spacing=\"1.0\">\n"
      "    <rail:upper link=\"bogie_1\" xyz=\"-1.28 0 0.46\"/><rail:lower link=\"wheelset_11\" "
      "xyz=\"0 0 0.46\"/>\n  </rail:spring_damper>";
  const size_t at = text.find(pair);
  ASSERT_NE(at, std::string::npos);
  const auto side = [](const std::string& name, const std::string& y) {
    return "<rail:spring_damper name=\"" + name +
           "\" stiffness=\"1220000\" damping=\"4000\" lateral_stiffness=\"3884000\" "
           "longitudinal_stiffness=\"31391000\"><rail:upper link=\"bogie_1\" xyz=\"-1.28 " +
           y + " 0.46\"/><rail:lower link=\"wheelset_11\" xyz=\"0 " + y +
           " 0.46\"/></rail:spring_damper>\n";
  };
  std::string sides = text;
  sides.replace(at, pair.size(), side("primary_11_left", "1.0") + side("primary_11_right", "-1.0"));
  const VehicleDescription paired = loadVehicleFromString(text, "pair.urdf");
  const VehicleDescription split = loadVehicleFromString(sides, "sides.urdf");
  for (Plane plane : {Plane::kVertical, Plane::kLateral, Plane::k3d}) {
    const LinearModel a{VehicleLayout(paired, false, plane)};
    const LinearModel b{VehicleLayout(split, false, plane)};
    EXPECT_LT(calcEigenvalueMismatch(calcEigenvalues(b.calcA(50.0)), calcEigenvalues(a.calcA(50.0))),
              1e-9)
        << getPlaneName(plane);
  }
  std::string third = sides;
  third.replace(at, 0, side("primary_11_extra", "1.0"));
  try {
    VehicleLayout layout(loadVehicleFromString(third, "third.urdf"), false, Plane::kLateral);
    ADD_FAILURE() << "a third side without its mirror image";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("has no mirror image"), std::string::npos) << e.what();
  }
}

TEST(LinearModelTest, RefusesWhatThePlanesCannotTake) {
  const VehicleDescription manchester = loadModel("manchester_benchmark_1.urdf");
  // The vertical plane alone has no contact to need; the lateral one does.
  const VehicleDescription config1 = loadModel("config1.urdf");
  EXPECT_NO_THROW(VehicleLayout(config1, false, Plane::kVertical));
  try {
    VehicleLayout layout(config1, false, Plane::k3d);
    ADD_FAILURE() << "config1 has no contact";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("needs its contact"), std::string::npos) << e.what();
  }
  // One side of a pair alone is not symmetric: refused in the lateral plane, taken in 3d (at
  // y = 0.5 m, inside the wheels' 0.75 m, so that the right wheel keeps a load).
  std::string text = test::readManchesterText();
  const std::string from = "half_spacing=\"1.0\">\n    <rail:upper link=\"bogie_1\" xyz=\"-1.28 0 ";
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, from.size(),
               "half_spacing=\"0\">\n    <rail:upper link=\"bogie_1\" xyz=\"-1.28 0.5 ");
  const std::string lower = "<rail:lower link=\"wheelset_11\" xyz=\"0 0 ";
  const size_t lower_at = text.find(lower, at);
  ASSERT_NE(lower_at, std::string::npos);
  text.replace(lower_at, lower.size(), "<rail:lower link=\"wheelset_11\" xyz=\"0 0.5 ");
  const VehicleDescription one_sided = loadVehicleFromString(text, "one_sided.urdf");
  try {
    VehicleLayout layout(one_sided, false, Plane::kLateral);
    ADD_FAILURE() << "an element off the centre plane without its mirror image";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("element \"primary_11\": the lateral model takes the "
                                         "vehicle symmetric"),
              std::string::npos)
        << e.what();
  }
  EXPECT_NO_THROW(LinearModel(VehicleLayout(one_sided, false, Plane::k3d)));
  EXPECT_THROW(LinearModel(VehicleLayout(manchester, false, Plane::k3d)).calcA(0.0),
               std::invalid_argument);
  EXPECT_EQ(parsePlane("3d"), Plane::k3d);
  EXPECT_THROW(parsePlane("3D"), std::invalid_argument);
}

}  // namespace
}  // namespace railsim
