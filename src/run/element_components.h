// What each element kind is in the linear models, in one place (issue 20): its directed
// components (direction, stiffness, damping, the lever of a pair across the track) and whether
// it holds an internal state. Every dispatch on ElementKind here is an exhaustive switch, so a
// new kind that is not described is a compile error (-Werror=switch), never a silent air spring.
#pragma once

#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "run/vehicle_layout.h"

namespace railsim {

// Element `element`'s linear components in `layout`'s planes (rows over its x), without the
// semi-active dampers of the run (VehicleLayout sets those). A component that holds an internal
// state has internal_state = 0 here (VehicleLayout numbers them). Per direction, for an element
// whose ends are at (dx, dy, dz) from the bodies' centres of mass:
//   vertical      k, c on the z rows' difference (a Nishimura air spring: k the main spring, its
//                 upper spring, lower spring and damper in the internal state)
//   lateral       k_y, c_y on the y rows' difference
//   longitudinal  k_x, c_x on the x rows' difference (yaw alone, see BodyPoint)
//   roll          an anti-roll bar's k_phi on the relative roll
// A pair (half_spacing s > 0) is evaluated at y = +-s and split into its mean and half its
// difference, each with the pair's totals (see LinearComponent).
// `keep_vertical`, `keep_lateral`: keep that part even without stiffness and damping (a
// semi-active damper of the run acts there).
std::vector<LinearComponent> calcLinearComponents(const VehicleLayout& layout, int element,
                                                  bool keep_vertical, bool keep_lateral = false);

// Whether the element's force has a viscous part of its own in parallel with its spring (a
// spring-damper's c), as opposed to a damper in series inside an internal state (an air spring).
bool hasPassiveViscousPart(ElementKind kind);

// Whether the linear models take the kind (a registered law, element_law.h, is nonlinear).
bool isLinear(ElementKind kind);
// Throws ModelError "FILE:LINE: element "NAME": a bump stop is nonlinear, and `model` is
// linear (only railsim simulate and study on the Simbody engine take it)" for the first element
// of a kind that is not linear.
void requireLinearElements(const VehicleDescription& vehicle, const std::string& model);

// The element's vertical stiffness at rest (N/m, the pair's total): a spring-damper's k, a
// Nishimura air spring's main spring with its upper and lower springs in series beside it,
// k + k_U k_L / (k_U + k_L) (its damper carries nothing at rest).
double calcStaticVerticalStiffness(const SuspensionElement& e);

}  // namespace railsim
