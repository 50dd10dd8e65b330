#include "model/vehicle_description.h"

namespace railsim {

int VehicleDescription::findBody(const std::string& body_name) const {
  for (size_t i = 0; i < bodies.size(); ++i)
    if (bodies[i].name == body_name) return static_cast<int>(i);
  return -1;
}

}  // namespace railsim
