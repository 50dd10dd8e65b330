// The planes of motion a run takes (issue 20): the thesis's vertical plane (bounce, pitch,
// bending), the lateral plane (lateral displacement, roll, yaw; issue 13), or both at once.
#pragma once

#include <string>

namespace railsim {

enum class Plane { kVertical, kLateral, k3d };

inline bool hasVerticalMotion(Plane plane) { return plane != Plane::kLateral; }
inline bool hasLateralMotion(Plane plane) { return plane != Plane::kVertical; }

// "vertical", "lateral" or "3d"; throws std::invalid_argument naming the three otherwise.
Plane parsePlane(const std::string& name);
const char* getPlaneName(Plane plane);

}  // namespace railsim
