// The vehicle at rest under its weight (issue 20, item 4): how its vertical suspension and the
// rails carry every body, what each element and each wheel carries, and the weight's forces whose
// levers give the small-angle models their "weight terms" (the pendulum terms of a body whose
// centre of mass sits above or below its supports).
//
// Statics: every rigid assembly (a free body and the bodies welded to it) gets bounce, pitch and
// roll; a wheelset on its own mobilizer and a ground link are held (the rails, the ground); the
// vertical components of the elements carry the weight (a Nishimura air spring with its static
// stiffness k + k_U k_L / (k_U + k_L)), anti-roll bars share the roll moment; a wheelset welded
// to an assembly stands on two stiff wheel springs at +-l0 (1e4 times the stiffest element: a
// frame on more wheels than it needs shares its load as equal rails would). Bending, lateral and
// longitudinal springs carry nothing: the statics is rigid, and the vehicle is taken at its
// reference configuration, so a centre of mass off the centre plane loads its sides unequally
// without rolling the body first.
//
// Weight forces: the reference configuration is the loaded equilibrium, so each force below is
// constant, vertical and, with the anti-roll bars' static couples (which have no lever and are not
// listed), in balance on every rigid assembly. A force f (up) at height Z on a body that rolls by
// phi and pitches by theta does work whose second order is -f Z (phi^2 + theta^2) / 2 about its
// centre of mass once the forces on the assembly balance (their sum and moments vanish, so the
// datum of the heights does not matter; the files' z is used): the weight terms K += f Z
// (roll^T roll [+ pitch^T pitch]). The forces stay vertical: a preloaded spring's own tilt (its
// load over its length as a lateral stiffness) is left out, its lateral stiffness stands for it.
// A body whose weight the rails carry through a welded wheelset (a rigid bogie's frame) is held
// in roll by the rails in truth, which the lateral model leaves out; it gets no weight forces.
#pragma once

#include <string>
#include <vector>

#include "model/vehicle_description.h"

namespace railsim {

// Which weight terms the linear models and the Simbody engine include: none (issue 13's lateral
// model, and codes that leave them out), roll (the default: the thesis's vertical model stays
// exactly as it is), or roll and pitch ("all").
enum class WeightTerms { kNone, kRoll, kAll };

// "none", "roll" or "all"; throws std::invalid_argument naming the three otherwise.
WeightTerms parseWeightTerms(const std::string& name);
const char* getWeightTermsName(WeightTerms terms);

// A constant vertical force on body `body` at `offset_from_com_m` from its centre of mass, up.
struct WeightForce {
  int body = -1;
  Vec3 offset_from_com_m{};
  double force_N = 0.0;
};

// A static roll couple on a body: an anti-roll bar's share of the weight's roll moment, torque_N_m
// about x (right-handed), which the weight forces of the body then balance. It has no lever, so
// no weight term; the Simbody engine applies it so that the vehicle is at rest at q = 0.
struct WeightCouple {
  int body = -1;
  double torque_N_m = 0.0;
};

struct WheelLoads {
  double left_N = 0.0, right_N = 0.0;  // left at y = +l0
};

struct StaticLoads {
  // Per body: a wheelset's wheel loads (zero for any other body).
  std::vector<WheelLoads> wheels;
  // Every weight force: each body's weight at its centre of mass, each element side's static
  // force on its two ends (a pair across the track, half_spacing s, per side at y +- s), in
  // element order; none on a body that stands on the rails (see above), a wheelset or the ground.
  std::vector<WeightForce> forces;
  // Every anti-roll bar's static couple on its two bodies (on the same bodies as the forces).
  std::vector<WeightCouple> couples;
};

// Throws ModelError "FILE:LINE: <link name=...>: ..." naming a body whose weight (or its moment)
// no vertical element carries (statics has no solution), and a wheelset whose contact needs its
// loads (wheel_rail_contact.h) and one of whose wheels would carry a load that is not positive
// (the vehicle would tip).
StaticLoads calcStaticLoads(const VehicleDescription& vehicle);

}  // namespace railsim
