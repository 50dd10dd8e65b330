// The hand-derived model against the thesis's Jacobians and matrices (Tables 3.3, 3.4, appendix
// 7.2), against analytic responses, and against its own physics (rigid lift, dissipation, the
// controlled form reproducing the passive one).
#include "statespace/state_space_model.h"

#include <gtest/gtest.h>

#include <complex>

#include "model/free_free_beam.h"
#include "model/model_loader.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

// Config 1 data, Table 3.5.
constexpr double kKI = 2.4e6, kCI = 5000, kKII = 5e5, kCII = 4e4, kA = 9.5, kB = 1.25;
constexpr double kMA = 34250, kJA = 2e6, kMB = 3000, kJB = 2200, kL = 24.5;

class Config1Test : public ::testing::Test {
 protected:
  Config1Test()
      : vehicle_(loadVehicle(test::sourcePath("models/config1.urdf"))), model_(vehicle_) {}
  // Index in x = {x_C; x_F} of a coordinate of the thesis's eq. 3.3.1.
  enum X { zC11, zC12, zC21, zC22, zB1, thB1, zB2, thB2, zA, thA, G1, G2 };
  double phi(int mode, double x) const {
    return calcFreeFreeModeShape(calcFreeFreeRoot(mode), x / kL);
  }
  VehicleDescription vehicle_;
  StateSpaceModel model_;
};

TEST_F(Config1Test, CoordinatesInTheThesisOrder) {
  ASSERT_EQ(model_.getConstrainedCoordinates().size(), 4u);
  const std::vector<std::string> names = {"bogie_1.z",     "bogie_1.pitch", "bogie_2.z",
                                          "bogie_2.pitch", "carbody.z",     "carbody.pitch",
                                          "carbody.G1",    "carbody.G2"};
  ASSERT_EQ(model_.getFreeCoordinates().size(), names.size());
  for (size_t k = 0; k < names.size(); ++k)
    EXPECT_EQ(model_.getFreeCoordinates()[k].name, names[k]);
  EXPECT_EQ(model_.getNumStates(), 16);
}

TEST_F(Config1Test, JacobiansOfTables33And34) {
  const Eigen::MatrixXd& J = model_.getElongationJacobian();
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 12);
  // Primary, Table 3.3: dL_Iij = z_Bi -+ b theta_Bi - z_Cij.
  expected.row(0) << -1, 0, 0, 0, 1, -kB, 0, 0, 0, 0, 0, 0;
  expected.row(1) << 0, -1, 0, 0, 1, kB, 0, 0, 0, 0, 0, 0;
  expected.row(2) << 0, 0, -1, 0, 0, 0, 1, -kB, 0, 0, 0, 0;
  expected.row(3) << 0, 0, 0, -1, 0, 0, 1, kB, 0, 0, 0, 0;
  // Secondary, Table 3.4: dL_IIi = z_A -+ a theta_A + sum Phi_j G_j - z_Bi, rear at L/2 - a.
  const double xr = kL / 2 - kA, xf = kL / 2 + kA;
  expected.row(4) << 0, 0, 0, 0, -1, 0, 0, 0, 1, -kA, phi(1, xr), phi(2, xr);
  expected.row(5) << 0, 0, 0, 0, 0, 0, -1, 0, 1, kA, phi(1, xf), phi(2, xf);
  EXPECT_TRUE(J.isApprox(expected, 1e-12)) << J;
  EXPECT_NEAR(phi(2, xr), -phi(2, xf), 1e-9);  // even mode: opposite signs at the supports
}

TEST_F(Config1Test, MassMatrixIsDiagonalWithModalMasses) {
  Eigen::VectorXd expected(12);
  expected << 0, 0, 0, 0, kMB, kJB, kMB, kJB, kMA, kJA, kMA, kMA;  // m_M = lambda L = m_A
  EXPECT_TRUE(model_.getMassMatrix().diagonal().isApprox(expected, 1e-9));
  EXPECT_TRUE(model_.getMassMatrix().isDiagonal());
}

TEST_F(Config1Test, StiffnessMatrixOfAppendix722) {
  const Eigen::MatrixXd& K = model_.getStiffnessMatrix();
  EXPECT_DOUBLE_EQ(K(zC11, zC11), kKI);
  EXPECT_DOUBLE_EQ(K(zC11, zB1), -kKI);
  EXPECT_DOUBLE_EQ(K(zC11, thB1), kB * kKI);
  EXPECT_DOUBLE_EQ(K(zC12, thB1), -kB * kKI);
  EXPECT_DOUBLE_EQ(K(zB1, zB1), kKII + 2 * kKI);
  EXPECT_DOUBLE_EQ(K(thB1, thB1), 2 * kB * kB * kKI);
  EXPECT_DOUBLE_EQ(K(zB1, zA), -kKII);
  EXPECT_DOUBLE_EQ(K(zB1, thA), kA * kKII);
  EXPECT_DOUBLE_EQ(K(zB2, thA), -kA * kKII);
  EXPECT_DOUBLE_EQ(K(zA, zA), 2 * kKII);
  EXPECT_DOUBLE_EQ(K(thA, thA), 2 * kA * kA * kKII);
  const double pr = phi(1, kL / 2 - kA), pf = phi(1, kL / 2 + kA);
  EXPECT_NEAR(K(G1, G1), kKII * (pr * pr + pf * pf) + kMA * 53.2 * 53.2, 1e-3);
  EXPECT_NEAR(K(zA, G1), kKII * (pr + pf), 1e-6);
  EXPECT_TRUE(K.isApprox(K.transpose(), 1e-14));
}

TEST_F(Config1Test, DampingMatrixMirrorsStiffnessWithModalDamping) {
  const Eigen::MatrixXd& R = model_.getDampingMatrix();
  EXPECT_DOUBLE_EQ(R(zB1, zB1), kCII + 2 * kCI);
  EXPECT_DOUBLE_EQ(R(thA, thA), 2 * kA * kA * kCII);
  const double pr = phi(2, kL / 2 - kA), pf = phi(2, kL / 2 + kA);
  // R_m = 2 xi m omega (eq. 3.1.9).
  EXPECT_NEAR(R(G2, G2), kCII * (pr * pr + pf * pf) + 2 * 0.0498 * kMA * 146.6, 1e-6);
}

TEST_F(Config1Test, DampersDissipate) {
  // R is symmetric positive semi-definite, so x' R x' >= 0 for every velocity.
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(model_.getDampingMatrix());
  EXPECT_GE(solver.eigenvalues().minCoeff(), -1e-9 * solver.eigenvalues().maxCoeff());
  // And the passive vehicle is asymptotically stable.
  Eigen::EigenSolver<Eigen::MatrixXd> a(model_.getA());
  EXPECT_LT(a.eigenvalues().real().maxCoeff(), 0.0);
}

// A uniform lift of the whole track lifts the vehicle rigidly: no element stretches, so the
// lifted state is an equilibrium, A v + B_C u_C = 0.
void expectRigidLiftIsEquilibrium(const StateSpaceModel& model) {
  const int n_f = model.getNumFree(), n_c = model.getConstrainedCoordinates().size();
  Eigen::VectorXd v = Eigen::VectorXd::Zero(model.getNumStates());
  for (int k = 0; k < n_f; ++k)
    if (model.getFreeCoordinates()[k].kind == Coordinate::Kind::kBounce)
      v(model.displacementOffset() + k) = 1.0;
  Eigen::VectorXd u = Eigen::VectorXd::Zero(2 * n_c);
  u.tail(n_c).setOnes();
  EXPECT_LT((model.getA() * v + model.getBC() * u).norm(), 1e-9);
}

TEST_F(Config1Test, RigidLiftIsAnEquilibrium) {
  expectRigidLiftIsEquilibrium(model_);
}

TEST(Config2, RigidLiftIsAnEquilibrium) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  const StateSpaceModel model(v);
  EXPECT_EQ(model.getNumStates(), 18);
  expectRigidLiftIsEquilibrium(model);
}

// u_F = -c dL/dt, fed back through B_F, rebuilds the passive model's A and B_C (eq. 3.3.16 with
// the semi-active damper replaced by the passive one).
void expectPassiveFeedbackGivesPassiveModel(const std::string& file) {
  const VehicleDescription v = loadVehicle(test::sourcePath(file));
  const StateSpaceModel passive(v);
  const std::vector<int> primaries = {0, 1, 2, 3};
  const StateSpaceModel controlled(v, primaries);
  const int n_f = passive.getNumFree(), n_c = passive.getConstrainedCoordinates().size();
  Eigen::MatrixXd gain_x = Eigen::MatrixXd::Zero(4, passive.getNumStates());
  Eigen::MatrixXd gain_u = Eigen::MatrixXd::Zero(4, 2 * n_c);
  for (int k = 0; k < 4; ++k) {
    const double c = v.elements[primaries[k]].damping_N_s_per_m;
    const Eigen::RowVectorXd lambda = passive.getElongationJacobian().row(primaries[k]);
    gain_x.row(k).segment(passive.velocityOffset(), n_f) = -c * lambda.tail(n_f);
    gain_u.row(k).head(n_c) = -c * lambda.head(n_c);
  }
  EXPECT_TRUE((controlled.getA() + controlled.getBF() * gain_x).isApprox(passive.getA(), 1e-12));
  EXPECT_TRUE((controlled.getBC() + controlled.getBF() * gain_u).isApprox(passive.getBC(), 1e-12));
  EXPECT_FALSE(controlled.getA().isApprox(passive.getA(), 1e-6));
}

TEST(ControlledModel, PassiveFeedbackGivesThePassiveModelConfig1) {
  expectPassiveFeedbackGivesPassiveModel("models/config1.urdf");
}

TEST(ControlledModel, PassiveFeedbackGivesThePassiveModelConfig2) {
  expectPassiveFeedbackGivesPassiveModel("models/config2.urdf");
}

TEST(ControlledModel, RejectsAnAirSpringOrAnUnknownElement) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/config2.urdf"));
  EXPECT_THROW(StateSpaceModel(v, {4}), std::invalid_argument);
  EXPECT_THROW(StateSpaceModel(v, {17}), std::invalid_argument);
}

// One body on one Nishimura air spring over a wheelset. With the force law F = -H(W) dL,
// H = k + k_U (k_L + jWc) / (k_L + k_U + jWc) (eq. 3.4.5, derived in appendix 7.4), the bounce
// response to the wheelset is X/Z = H / (H - m W^2).
TEST(NishimuraAirSpring, SingleMassResponseMatchesTheTransferFunction) {
  const double m = 1000, k = 6e4, k_u = 2e6, k_l = 1e6, c = 5e4;
  const std::string xml = R"(<robot name="one" xmlns:rail="urn:railsim:vehicle:1">
  <link name="wheel"/>
  <link name="mass"><inertial><mass value="1000"/>
    <inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="j" type="floating"><parent link="mass"/><child link="wheel"/></joint>
  <rail:wheelset link="wheel"/>
  <rail:nishimura_air_spring name="air" stiffness="6e4" upper_stiffness="2e6"
      lower_stiffness="1e6" damping="5e4">
    <rail:upper link="mass"/><rail:lower link="wheel"/>
  </rail:nishimura_air_spring>
</robot>)";
  const VehicleDescription v = loadVehicleFromString(xml, "one.urdf");
  const StateSpaceModel model(v);
  ASSERT_EQ(model.getNumStates(), 5);  // z', pitch', z, pitch, y
  const std::complex<double> j(0.0, 1.0);
  for (double w : {1.0, 10.0, 50.0, 200.0}) {
    const Eigen::MatrixXcd lhs =
        j * w * Eigen::MatrixXcd::Identity(5, 5) - model.getA().cast<std::complex<double>>();
    Eigen::VectorXcd u(2);
    u << j * w, 1.0;  // {z_C'; z_C} for z_C = e^{jWt}
    const Eigen::VectorXcd v0 =
        lhs.partialPivLu().solve(model.getBC().cast<std::complex<double>>() * u);
    const std::complex<double> h = k + k_u * (k_l + j * w * c) / (k_l + k_u + j * w * c);
    const std::complex<double> expected = h / (h - m * w * w);
    EXPECT_LT(std::abs(v0(model.displacementOffset()) - expected), 1e-9 * std::abs(expected))
        << "omega " << w;
  }
}

}  // namespace
}  // namespace railsim
