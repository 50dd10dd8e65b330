// The vehicle at rest under its weight (issue 20, item 4): the weight forces balance on every
// body that has them, the wheel loads meet the statics of a body on two pairs with its centre of
// mass off the centre plane, and a vehicle statics cannot hold is refused by name.
#include "run/static_loads.h"

#include <gtest/gtest.h>

#include <string>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/element_components.h"
#include "support/lateral_vehicles.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

// Per body that has weight forces (none of these vehicles welds one to another, so each is its
// own rigid assembly): their sum, and their moments about its centre of mass (x and y levers),
// relative to its weight.
void expectBalanced(const VehicleDescription& v, const StaticLoads& loads,
                    const std::string& what) {
  std::vector<double> sum(v.bodies.size(), 0.0), pitch(v.bodies.size(), 0.0),
      roll(v.bodies.size(), 0.0);
  std::vector<bool> has(v.bodies.size(), false);
  for (const WeightForce& f : loads.forces) {
    has[f.body] = true;
    sum[f.body] += f.force_N;
    pitch[f.body] += f.force_N * f.offset_from_com_m[0];
    roll[f.body] += f.force_N * f.offset_from_com_m[1];
  }
  for (size_t b = 0; b < v.bodies.size(); ++b) {
    if (!has[b]) continue;
    const double weight = v.bodies[b].mass_kg * kGravity_m_s2;
    EXPECT_NEAR(sum[b], 0.0, 1e-9 * weight) << what << ": " << v.bodies[b].name;
    EXPECT_NEAR(pitch[b], 0.0, 1e-9 * weight) << what << ": " << v.bodies[b].name;
    EXPECT_NEAR(roll[b], 0.0, 1e-9 * weight) << what << ": " << v.bodies[b].name;
  }
}

double calcTotalWheelLoad(const StaticLoads& loads) {
  double total = 0.0;
  for (const WheelLoads& q : loads.wheels) total += q.left_N + q.right_N;
  return total;
}

double calcTotalWeight(const VehicleDescription& v) {
  double mass = 0.0;
  for (const Body& b : v.bodies) mass += b.role == BodyRole::kGround ? 0.0 : b.mass_kg;
  return mass * kGravity_m_s2;
}

TEST(StaticLoadsTest, TheManchesterVehicleRestsOnEightEqualWheels) {
  const VehicleDescription v = loadVehicle(test::sourcePath("models/manchester_benchmark_1.urdf"));
  const StaticLoads loads = calcStaticLoads(v);
  expectBalanced(v, loads, "Manchester");
  const double weight = calcTotalWeight(v);
  EXPECT_NEAR(calcTotalWheelLoad(loads), weight, 1e-9 * weight);
  for (const Body& body : v.bodies) {
    if (body.role != BodyRole::kWheelset) continue;
    const WheelLoads& q = loads.wheels[v.findBody(body.name)];
    EXPECT_NEAR(q.left_N, weight / 8, 1e-9 * weight) << body.name;
    EXPECT_NEAR(q.right_N, weight / 8, 1e-9 * weight) << body.name;
  }
  // Weight forces on the carbody and the bogies only: the wheelsets stand on the rails.
  for (const WeightForce& f : loads.forces)
    EXPECT_EQ(v.bodies[f.body].role, BodyRole::kFree) << v.bodies[f.body].name;
}

// Each wheelset of the body on two pairs carries N = W/2 + m_w g with the moment W e/2: its
// wheels N/2 +- W e/(4 l0).
void expectWheelLoads(const test::BodyOnTwoPairs& p, const VehicleDescription& v,
                      const StaticLoads& loads) {
  const double weight = p.mass_kg * kGravity_m_s2;
  const double n = weight / 2 + p.wheelset.mass_kg * kGravity_m_s2;
  const double split = weight * p.centre_y_m / (4 * p.wheelset.l0_m);
  for (const char* name : {"rear", "front"}) {
    const WheelLoads& q = loads.wheels[v.findBody(name)];
    EXPECT_NEAR(q.left_N, n / 2 + split, 1e-9 * weight) << name;
    EXPECT_NEAR(q.right_N, n / 2 - split, 1e-9 * weight) << name;
  }
}

// The body's weight W at y = e over two pairs at +-s: each pair takes W/2 and the moment W e/2,
// so its sides W/4 (1 +- e/s); a wheelset (its own weight m_w g at its centre, wheels at +-l0)
// then carries N = W/2 + m_w g with the moment W e/2: its wheels N/2 +- W e/(4 l0).
TEST(StaticLoadsTest, AnOffCentreBodyLoadsItsWheelsAsStaticsSays) {
  test::BodyOnTwoPairs p;
  p.centre_y_m = 0.1;
  const VehicleDescription v = test::makeBodyOnTwoPairs(p);
  const StaticLoads loads = calcStaticLoads(v);
  expectBalanced(v, loads, "off centre");
  expectWheelLoads(p, v, loads);
  const double weight = p.mass_kg * kGravity_m_s2;
  // The sides of each pair: on the body, the left side's force W/4 (1 + e/s) at y = s - e.
  int sides = 0;
  for (const WeightForce& f : loads.forces)
    if (f.body == v.findBody("body") && f.force_N > 0.0) {
      const bool left = f.offset_from_com_m[1] > 0.0;
      EXPECT_NEAR(f.offset_from_com_m[1], (left ? 1 : -1) * p.half_spacing_m - p.centre_y_m, 1e-12);
      EXPECT_NEAR(f.force_N, weight / 4 * (1 + (left ? 1 : -1) * p.centre_y_m / p.half_spacing_m),
                  1e-9 * weight);
      ++sides;
    }
  EXPECT_EQ(sides, 4);
}

// The same body on springs at the centre line (no spread) with an anti-roll bar in each element:
// the bars carry the moment W e, each wheelset's half of it as a couple, so its wheels carry the
// same N/2 +- W e/(4 l0).
TEST(StaticLoadsTest, AntiRollBarsShareTheRollMoment) {
  test::BodyOnTwoPairs p;
  p.centre_y_m = 0.05;
  p.half_spacing_m = 0.0;
  p.roll_stiffness_N_m_per_rad = 2e6;
  const VehicleDescription v = test::makeBodyOnTwoPairs(p);
  const StaticLoads loads = calcStaticLoads(v);
  expectWheelLoads(p, v, loads);
  // Without the bars nothing holds the body's roll: refused, naming the moment.
  p.roll_stiffness_N_m_per_rad = 0.0;
  try {
    calcStaticLoads(test::makeBodyOnTwoPairs(p));
    ADD_FAILURE() << "a roll moment nothing carries";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("<link name=\"body\">: no vertical element carries "
                                         "its weight's roll moment"),
              std::string::npos)
        << e.what();
  }
}

TEST(StaticLoadsTest, RefusesAVehicleStaticsCannotHold) {
  // The carbody on springs without vertical stiffness: nothing carries it.
  std::string text = test::readManchesterText();
  for (int i = 0; i < 2; ++i) {
    const std::string from = "stiffness=\"860000\" damping=\"40000\" ";
    const size_t at = text.find(from);
    ASSERT_NE(at, std::string::npos);
    text.replace(at, from.size(), "");  // lateral-only elements
  }
  try {
    calcStaticLoads(loadVehicleFromString(text, "floating.urdf"));
    ADD_FAILURE() << "a carbody without vertical support";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("floating.urdf:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("<link name=\"carbody\">: no vertical element carries "
                                         "its weight"),
              std::string::npos)
        << e.what();
  }
  // The centre of mass beyond what the wheels can take: a wheel would pull on its rail, which
  // matters where the contact's coefficients come from the loads (Kalker's table); given ones
  // do without them.
  test::BodyOnTwoPairs p;
  p.centre_y_m = 0.9;
  EXPECT_NO_THROW(calcStaticLoads(test::makeBodyOnTwoPairs(p)));
  p.kalker = true;
  try {
    calcStaticLoads(test::makeBodyOnTwoPairs(p));
    ADD_FAILURE() << "a vehicle that tips";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("<link name=\"rear\">: at rest its wheels would carry"),
              std::string::npos)
        << e.what();
  }
}

// A Nishimura air spring carries its load through the main spring and, in series, its upper and
// lower springs (configuration 2's: 67.4 kN/m beside 2.74 and 1.1508 MN/m in series).
TEST(StaticLoadsTest, AnAirSpringCarriesThroughItsSeriesSprings) {
  SuspensionElement air;
  air.kind = ElementKind::kNishimuraAirSpring;
  air.stiffness_N_per_m = 67400.0;
  air.upper_stiffness_N_per_m = 2740000.0;
  air.lower_stiffness_N_per_m = 1150800.0;
  EXPECT_NEAR(calcStaticVerticalStiffness(air), 67400.0 + 2740000.0 * 1150800.0 / 3890800.0, 1e-6);
  EXPECT_EQ(parseWeightTerms("all"), WeightTerms::kAll);
  EXPECT_STREQ(getWeightTermsName(WeightTerms::kNone), "none");
  EXPECT_THROW(parseWeightTerms("pitch"), std::invalid_argument);
}

}  // namespace
}  // namespace railsim
