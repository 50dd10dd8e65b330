#include "cli/track_options.h"

#include <stdexcept>

#include "model/number_text.h"
#include "track/track_spectrum.h"

namespace railsim {
std::vector<double> getSpeeds(const Arguments& args) {
  std::vector<double> speeds = args.getPositiveList("--speed", "100");
  for (double& v : speeds) {
    if (v > kMaxSpeed_km_h)
      throw UsageError("--speed expects km/h in (0, " + formatNumber(kMaxSpeed_km_h) + "], got " +
                       formatNumber(v));
    v /= 3.6;
  }
  return speeds;
}

std::pair<double, double> getBand(const Arguments& args) {
  const std::vector<double> band = args.getPositiveList("--band", "1,150");
  if (band.size() != 2 || band[0] >= band[1])
    throw UsageError(
        "--band expects SHORTEST,LONGEST wavelengths in m with SHORTEST < LONGEST, "
        "e.g. 1,150, got \"" +
        args.get("--band") + "\"");
  return {band[0], band[1]};
}

TrackRequest getTrackRequest(const Arguments& args) {
  TrackRequest request;
  request.track = args.get("--track", "harmonic");
  const auto optional = [&](const char* option) -> std::optional<double> {
    if (!args.has(option)) return std::nullopt;
    return args.getPositive(option, 1.0);
  };
  request.wavelength_m = optional("--wavelength");
  request.amplitude_m = optional("--amplitude");
  request.height_m = optional("--height");
  request.ramp_m = optional("--ramp");
  request.lead_in_m = optional("--lead-in");
  request.scale = args.getPositive("--track-scale", 1.0);
  std::tie(request.shortest_wavelength_m, request.longest_wavelength_m) = getBand(args);
  request.seed = static_cast<unsigned>(args.getInt("--seed", 1, 0, 2147483647));
  return request;
}

ProfileSynthesis getProfileSynthesis(const Arguments& args) {
  return makeProfileSynthesis(getTrackRequest(args));
}

std::shared_ptr<const TrackProfile> makeNamedProfile(const Arguments& args) {
  try {
    return makeNamedProfile(getTrackRequest(args));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--track: ") + e.what());
  }
}

TrackInput makeTrackInput(const Arguments& args, const VehicleDescription& vehicle) {
  try {
    return makeTrackInput(getTrackRequest(args), vehicle);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--track: ") + e.what());
  }
}

}  // namespace railsim
