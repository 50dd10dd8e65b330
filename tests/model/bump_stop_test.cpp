// The bump stop, a registered element law (issue 20, item 2): its force and energy against the
// closed form, the loader's checks, and the linear models' refusal by name.
#include <gtest/gtest.h>

#include <string>

#include "model/element_law.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/vehicle_layout.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"
#include "support/bump_stop_vehicle.h"

namespace railsim {
namespace {

// Open while dL >= -c; beyond, with p = -dL - c: F = k p + k3 p^3 up on the upper end, energy
// k p^2/2 + k3 p^4/4 (its derivative is -F), nothing dissipated.
TEST(BumpStopTest, ForceAndEnergyAreTheClosedForm) {
  const test::BumpStopData b;
  const VehicleDescription v = test::loadConfig1WithStop(b);
  ASSERT_EQ(v.elements.size(), 7u);
  const SuspensionElement& stop = v.elements.back();
  EXPECT_EQ(stop.name, "stop_11");
  ASSERT_EQ(stop.kind, ElementKind::kNonlinear);
  const ElementLaw& law = *stop.law;
  EXPECT_STREQ(law.getKindName(), "bump stop");
  for (double dl : {0.0, 0.05, -0.5 * b.clearance_m, -b.clearance_m})
    EXPECT_EQ(law.calcForce(dl, 0.3), 0.0) << dl;
  for (double p : {1e-4, 1e-3, 5e-3}) {
    const double dl = -b.clearance_m - p;
    const double k = b.stiffness_N_per_m, k3 = b.cubic_stiffness_N_per_m3;
    EXPECT_NEAR(law.calcForce(dl, -0.2), k * p + k3 * p * p * p, 1e-9 * k * p) << p;
    EXPECT_NEAR(law.calcPotentialEnergy(dl), 0.5 * k * p * p + 0.25 * k3 * p * p * p * p,
                1e-12 * k * p * p)
        << p;
    const double h = 1e-7;
    EXPECT_NEAR(-(law.calcPotentialEnergy(dl + h) - law.calcPotentialEnergy(dl - h)) / (2 * h),
                law.calcForce(dl, 0.0), 1e-6 * law.calcForce(dl, 0.0))
        << p;
    EXPECT_EQ(law.calcDissipatedPower(dl, -0.2), 0.0);
  }
}

TEST(BumpStopTest, TheLoaderChecksItsAttributes) {
  const struct {
    std::string element, message;
  } cases[] = {
      {test::makeBumpStopElement({0.0, 5e6, 0.0}), "attribute 'clearance' must be > 0"},
      {test::makeBumpStopElement({2e-3, -1.0, 0.0}), "attribute 'stiffness' must be > 0"},
      {test::makeBumpStopElement({2e-3, 5e6, -1.0}), "attribute 'cubic_stiffness' must be >= 0"},
      {test::makeBumpStopElement({}, " damping=\"100\""), "damping"},
      {"  <rail:bump_stop name=\"s\" clearance=\"0.01\"><rail:upper link=\"bogie_1\"/><rail:lower "
       "link=\"wheelset_11\"/></rail:bump_stop>\n",
       "missing attribute 'stiffness'"},
      {"  <rail:bump_stop name=\"primary_11\" clearance=\"0.01\" stiffness=\"1e6\"><rail:upper "
       "link=\"bogie_1\"/><rail:lower link=\"wheelset_11\"/></rail:bump_stop>\n",
       "duplicate element name \"primary_11\""},
  };
  for (const auto& c : cases) {
    try {
      loadVehicleFromString(test::addToConfig1(c.element), "stop.urdf");
      ADD_FAILURE() << c.element;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find("stop.urdf:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

// The linear models cannot hold it and say so, naming the element and the engine that can.
TEST(BumpStopTest, TheLinearModelsRefuseItByName) {
  const VehicleDescription v = test::loadConfig1WithStop({});
  const VehicleLayout layout(v);
  EXPECT_EQ(layout.getComponents().size(), 6u);  // the six linear elements' vertical parts
  try {
    StateSpaceModel model(layout);
    ADD_FAILURE() << "a nonlinear element in the state-space model";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("element \"stop_11\": a bump stop is nonlinear, and the "
                                         "state-space model is linear (only railsim simulate and "
                                         "study on the Simbody engine take it)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(LinearModel{layout}, ModelError);
}

}  // namespace
}  // namespace railsim
