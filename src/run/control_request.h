// A semi-active run's control as plain data (what a command line or a study file names), and the
// ControlOptions resolved from it: the plugin loaded, every parameter given its value, the
// sampling defaults applied. One place for those defaults, whoever asks.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "model/number_text.h"
#include "model/vehicle_description.h"
#include "run/simulation_options.h"

namespace railsim {

// The largest magnitude of a controller parameter (a gain or a threshold, SI units), from the
// command line or a study file.
inline constexpr double kMaxControllerParameter = 1e12;

struct ControlRequest {
  std::string controller;                    // a plugin's name or a path to its .so
  std::map<std::string, double> parameters;  // overrides of the plugin's defaults
  double kpc = 1.0;
  double sample_time_s = 1e-3;
  // Default: the thesis's 100 Hz, or 0.4 times the sample rate for samples slower than 4 ms.
  std::optional<double> acceleration_filter_Hz;
  // Default: each damper curve's own time constant.
  std::optional<double> time_constant_s;
};

// Loads the plugin (by name from findDefaultPluginDirectory(), or the path) and resolves its
// parameters. Throws ControllerSetupError. The ranges of kpc, the sample time and the filter are
// checked where the run starts (SampledControl).
ControlOptions makeControlOptions(const ControlRequest& request);

// "key=value" lines that record a controlled run's settings with its results.
std::vector<std::string> describeControl(const ControlOptions& control,
                                         const VehicleDescription& vehicle);

}  // namespace railsim
