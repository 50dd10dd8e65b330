// A semi-active run's control as plain data (what a command line or a study file names), and the
// ControlOptions resolved from it: the plugin loaded, every parameter given its value, the
// sampling defaults applied. One place for those defaults, whoever asks.
#pragma once

#include <functional>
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

// The control options a command line and a study file's [[run]] both take, each once: its flag,
// its key, its unit, its range and its default. Both readers check a value against this range and
// name what the user wrote (the flag, or the study file's line and key); checkControlRequest does
// the checks that join two options.
enum class ControlOption { kKpc, kSampleTime, kAccelerationFilter, kTimeConstant };

struct ControlOptionSpec {
  ControlOption option;
  const char* flag;  // command line: "--kpc"
  const char* key;   // study file: "kpc"
  const char* unit;  // "" for a ratio
  double min;        // a value lies in (min, max], or [min, max] when min_closed
  bool min_closed;
  double max;
  const char* default_text;  // what an absent option means (README, studies/README.md)
};

inline constexpr ControlOptionSpec kControlOptionSpecs[] = {
    {ControlOption::kKpc, "--kpc", "kpc", "", 0.0, false, 1000.0, "1"},
    {ControlOption::kSampleTime, "--sample-time", "sample_time_s", "s", 0.0, false, 1.0,
     "0.001 (command line), output_interval_s (study file)"},
    {ControlOption::kAccelerationFilter, "--accel-filter", "acceleration_filter_Hz", "Hz", 0.0,
     false, 1e4, "100, or 0.4 times the sample rate for samples slower than 4 ms"},
    {ControlOption::kTimeConstant, "--tau", "time_constant_s", "s", 1e-4, true, 100.0,
     "each damper curve's own"},
};

const ControlOptionSpec& getControlOptionSpec(ControlOption option);

// Whether `value` lies in the option's range; the range as text ("(0, 1000]").
bool isInRange(const ControlOptionSpec& spec, double value);
std::string describeRange(const ControlOptionSpec& spec);

// Sets the option's field of `request`.
void setControlOption(ControlRequest& request, ControlOption option, double value);

// The checks that join options: the acceleration filter below half the sample rate, the sample
// time a whole multiple of the output interval. Throws std::invalid_argument "<name>: expected
// ..., got ...", with name(option) naming the option as the user wrote it.
void checkControlRequest(const ControlRequest& request, double output_interval_s,
                         const std::function<std::string(ControlOption)>& name);

// Loads the plugin (by name from findDefaultPluginDirectory(), or the path) and resolves its
// parameters. Throws ControllerSetupError. The ranges of kpc, the sample time and the filter are
// checked where the run starts (SampledControl).
ControlOptions makeControlOptions(const ControlRequest& request);

// "key=value" lines that record a controlled run's settings with its results.
std::vector<std::string> describeControl(const ControlOptions& control,
                                         const VehicleDescription& vehicle);

}  // namespace railsim
