#include "analysis/output_channels.h"

namespace railsim {

std::vector<SupportPoint> findSupportPoints(const VehicleDescription& vehicle) {
  std::vector<bool> flexible(vehicle.bodies.size(), false);
  for (const FlexibleBody& f : vehicle.flexible_bodies) flexible[f.body] = true;
  std::vector<SupportPoint> points;
  for (size_t e = 0; e < vehicle.elements.size(); ++e) {
    if (flexible[vehicle.elements[e].upper.body]) points.push_back({static_cast<int>(e), true});
    if (flexible[vehicle.elements[e].lower.body]) points.push_back({static_cast<int>(e), false});
  }
  return points;
}

std::vector<std::string> makeChannelNames(const VehicleDescription& vehicle,
                                          const StateSpaceModel& layout) {
  std::vector<std::string> names = {"time_s"};
  for (const Coordinate& c : layout.getConstrainedCoordinates()) names.push_back(c.name);
  for (const Coordinate& c : layout.getFreeCoordinates()) names.push_back(c.name);
  for (const Coordinate& c : layout.getFreeCoordinates()) names.push_back(c.name + ".acc");
  for (const SupportPoint& p : findSupportPoints(vehicle)) {
    const std::string base = vehicle.elements[p.element].name + (p.upper ? ".upper" : ".lower");
    names.push_back(base + ".z");
    names.push_back(base + ".acc");
  }
  for (const SuspensionElement& e : vehicle.elements) names.push_back(e.name + ".force");
  return names;
}

}  // namespace railsim
