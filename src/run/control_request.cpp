#include "run/control_request.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railsim {

const ControlOptionSpec& getControlOptionSpec(ControlOption option) {
  for (const ControlOptionSpec& spec : kControlOptionSpecs)
    if (spec.option == option) return spec;
  throw std::logic_error("a control option without its spec");
}

bool isInRange(const ControlOptionSpec& spec, double value) {
  return (spec.min_closed ? value >= spec.min : value > spec.min) && value <= spec.max;
}

std::string describeRange(const ControlOptionSpec& spec) {
  return (spec.min_closed ? "[" : "(") + formatNumber(spec.min) + ", " + formatNumber(spec.max) +
         "]" + (*spec.unit ? std::string(" ") + spec.unit : "");
}

void setControlOption(ControlRequest& request, ControlOption option, double value) {
  switch (option) {
    case ControlOption::kKpc:
      request.kpc = value;
      return;
    case ControlOption::kSampleTime:
      request.sample_time_s = value;
      return;
    case ControlOption::kAccelerationFilter:
      request.acceleration_filter_Hz = value;
      return;
    case ControlOption::kTimeConstant:
      request.time_constant_s = value;
      return;
  }
  throw std::logic_error("an unknown control option");
}

void checkControlRequest(const ControlRequest& request, double output_interval_s,
                         const std::function<std::string(ControlOption)>& name) {
  const double samples = request.sample_time_s / output_interval_s;
  if (std::abs(samples - std::round(samples)) > 1e-9 * samples || std::round(samples) < 1)
    throw std::invalid_argument(
        name(ControlOption::kSampleTime) + ": expected a whole multiple of the output interval (" +
        formatNumber(output_interval_s) + " s), got " + formatNumber(request.sample_time_s));
  const double nyquist = 0.5 / request.sample_time_s;
  if (request.acceleration_filter_Hz && !(*request.acceleration_filter_Hz < nyquist))
    throw std::invalid_argument(name(ControlOption::kAccelerationFilter) +
                                ": expected a cut-off below half the sample rate (" +
                                formatNumber(nyquist) + " Hz), got " +
                                formatNumber(*request.acceleration_filter_Hz));
}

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
