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

double VehicleDescription::calcStaticWheelLoad(int wheelset) const {
  const WheelRailContact& contact = bodies[wheelset].contact;
  if (contact.wheel_load_N > 0.0) return contact.wheel_load_N;
  double mass = 0.0;
  int wheelsets = 0;
  for (const Body& body : bodies) {
    if (body.role != BodyRole::kGround) mass += body.mass_kg;
    wheelsets += body.role == BodyRole::kWheelset;
  }
  return mass * kGravity_m_s2 / (2.0 * wheelsets);
}

}  // namespace railsim
