#include "model/vehicle_description.h"

namespace railsim {

int VehicleDescription::findBody(const std::string& body_name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == body_name) return static_cast<int>(i);
  return -1;
}

std::set<int> VehicleDescription::findBogies() const {
  std::set<int> bogies;
  for (const SuspensionElement& e : elements) {
    const Body& upper = bodies[e.upper.body];
    const Body& lower = bodies[e.lower.body];
    if (lower.role == BodyRole::kWheelset && upper.role == BodyRole::kFree)
      bogies.insert(e.upper.body);
    if (upper.role == BodyRole::kWheelset && lower.role == BodyRole::kFree)
      bogies.insert(e.lower.body);
  }
  return bogies;
}

}  // namespace railsim
