#include "run/plane.h"

#include <stdexcept>

namespace railsim {

Plane parsePlane(const std::string& name) {
  for (Plane plane : {Plane::kVertical, Plane::kLateral, Plane::k3d})
    if (name == getPlaneName(plane)) return plane;
  throw std::invalid_argument("unknown plane \"" + name + "\": expected vertical, lateral or 3d");
}

const char* getPlaneName(Plane plane) {
  switch (plane) {
    case Plane::kVertical:
      return "vertical";
    case Plane::kLateral:
      return "lateral";
    case Plane::k3d:
      return "3d";
  }
  return "?";
}

}  // namespace railsim
