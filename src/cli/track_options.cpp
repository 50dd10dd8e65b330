#include "cli/track_options.h"

#include <cmath>
#include <cstdlib>

namespace railsim {

double getPositive(const Arguments& args, const std::string& option, double fallback) {
  if (!args.has(option)) return fallback;
  const std::string text = args.get(option);
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(value) || !(value > 0.0))
    throw UsageError("option " + option + " expects a positive number, got \"" + text + "\"");
  return value;
}

std::unique_ptr<ProfileExcitation> makeExcitation(const Arguments& args,
                                                  const VehicleDescription& vehicle) {
  const std::string input = args.get("--input", "harmonic");
  const double speed_m_s = getPositive(args, "--speed", 100.0) / 3.6;
  std::shared_ptr<const TrackProfile> profile;
  if (input == "harmonic") {
    profile = std::make_shared<HarmonicProfile>(getPositive(args, "--wavelength", 10.86),
                                                getPositive(args, "--amplitude", 1e-3));
  } else if (input == "step") {
    // The front wheelset reaches the start of the ramp after 0.1 s.
    profile = std::make_shared<StepProfile>(getPositive(args, "--height", 0.01),
                                            getPositive(args, "--ramp", 1.0), 0.1 * speed_m_s);
  } else if (input == "sines") {
    // 24 sines from 55.6 m to 0.463 m: 0.5-60 Hz at 100 km/h; amplitude of the longest.
    profile = std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(
        100.0 / 3.6 / 0.5, 100.0 / 3.6 / 60.0, 24, getPositive(args, "--amplitude", 2e-3)));
  } else {
    throw UsageError("--input expects harmonic, step or sines, got \"" + input + "\"");
  }
  return std::make_unique<ProfileExcitation>(profile, speed_m_s, calcWheelsetOffsets(vehicle));
}

}  // namespace railsim
