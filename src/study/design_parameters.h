// The passive design parameters a sweep varies (issue 12). Each is an absolute value in SI units
// set on every part of the vehicle it names:
//   primary_stiffness [N/m], primary_damping [N s/m]: every spring-damper joining a free body
//     (a bogie frame) to a wheelset; primary_damping is the passive damper c_I, which a
//     controlled run replaces by its semi-active dampers;
//   secondary_stiffness [N/m], secondary_damping [N s/m]: every element joining two free bodies
//     (a spring-damper's k and c; a Nishimura air spring's main stiffness and its damper, which
//     must stay > 0);
//   bogie_mass [kg], bogie_pitch_inertia [kg m^2]: every bogie frame (a free body over wheelsets
//     other than the carbody);
//   carbody_mass [kg]: the carbody (a flexible one's linear density and modal masses follow its
//     mass; its pitch inertia and bending frequencies are kept: set the frequencies with
//     bending_frequency_<i>);
//   bending_frequency_<i> [Hz], bending_damping_<i> [1]: the carbody's i-th bending mode (from 1);
//   bogie_spacing [m]: the distance 2a between the two bogie frames' centres of mass. Each frame
//     moves by half the change, away from (or towards) their midpoint, with its wheelsets and
//     the carbody's ends of the elements joining it to the frame (its secondary supports); the
//     carbody, a flexible carbody's beam and the model file's comfort points stay where they are.
// And the lateral model's (a vehicle with lateral data, models/README.md):
//   primary_lateral_stiffness, primary_longitudinal_stiffness [N/m]: the primary stage's lateral
//     and longitudinal stiffness (the pair's totals; the longitudinal one over half_spacing is the
//     wheelset's yaw stiffness);
//   secondary_lateral_stiffness [N/m], secondary_lateral_damping [N s/m]: the secondary stage's;
//   yaw_damping [N s/m]: the yaw dampers' (elements with a longitudinal damping and no vertical
//     stiffness between two free bodies);
//   conicity [-], in (0, 1]: every wheelset's equivalent conicity.
#pragma once

#include <string>
#include <vector>

#include "model/vehicle_description.h"

namespace railsim {

// "primary_stiffness, primary_damping, ..., bending_damping_<i>": for messages.
std::string listDesignParameters();

// Whether `name` is one of the above (bending_*_<i> with any i >= 1).
bool isDesignParameter(const std::string& name);

// Sets the parameter on `vehicle`. Throws std::invalid_argument "<name>: ..." for an unknown
// name, a value outside its range (stiffness and masses in (0, 1e12], damping [0, 1e12],
// frequencies (0, 1000] Hz, damping ratios [0, 1), a bogie spacing in (0, 1000] m longer than
// the bogies' wheelbases and keeping the supports on a flexible carbody's beam) or a vehicle
// without what it names (no primary element, no bogie, not two bogies, no bending mode i).
void applyDesignParameter(VehicleDescription& vehicle, const std::string& name, double value);

}  // namespace railsim
