#include "run/control_request.h"

#include <algorithm>
#include <sstream>

namespace railsim {

ControlOptions makeControlOptions(const ControlRequest& request) {
  ControlOptions control;
  control.kpc = request.kpc;
  control.sample_time_s = request.sample_time_s;
  control.acceleration_filter_Hz = request.acceleration_filter_Hz.value_or(
      std::min(control.acceleration_filter_Hz, 0.4 / control.sample_time_s));
  control.time_constant_s = request.time_constant_s.value_or(0.0);
  control.plugin = ControllerPlugin::load(request.controller, findDefaultPluginDirectory());
  control.parameters = control.plugin->resolveParameters(request.parameters);
  return control;
}

std::vector<std::string> describeControl(const ControlOptions& control,
                                         const VehicleDescription& vehicle) {
  std::vector<std::string> lines = {
      "controller=" + control.plugin->getName(),
      "controller_file=" + control.plugin->getPath(),
      "kpc=" + formatNumber(control.kpc),
      "sample_time_s=" + formatNumber(control.sample_time_s),
      "acceleration_filter_Hz=" + formatNumber(control.acceleration_filter_Hz),
  };
  for (const SemiActiveDamper& d : vehicle.semi_active_dampers) {
    const DamperCurve& c = vehicle.damper_curves[d.curve];
    lines.push_back(
        "damper." + d.name + "=element " + vehicle.elements[d.element].name + ", curve " + c.name +
        ", time_constant_s " +
        formatNumber(control.time_constant_s > 0.0 ? control.time_constant_s : c.time_constant_s));
  }
  for (const ControllerParameter& p : control.parameters)
    lines.push_back("param." + p.name + "=" + formatNumber(p.value));
  return lines;
}

}  // namespace railsim
