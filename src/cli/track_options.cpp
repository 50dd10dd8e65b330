#include "cli/track_options.h"

#include <algorithm>
#include <stdexcept>

#include "model/number_text.h"
#include "track/track_spectrum.h"

namespace railsim {
std::vector<double> getSpeeds(const Arguments& args) {
  std::vector<double> speeds = args.getPositiveList("--speed", "100", kMaxSpeed_km_h);
  for (double& v : speeds) v /= 3.6;
  return speeds;
}

std::pair<double, double> getBand(const Arguments& args) {
  const std::vector<double> band = args.getPositiveList("--band", "1,150", kMaxWavelength_m);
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
  const auto optional = [&](const char* option, double min, double max) -> std::optional<double> {
    if (!args.has(option)) return std::nullopt;
    return min > 0.0 ? args.getNumber(option, 1.0, min, max) : args.getPositive(option, 1.0, max);
  };
  request.wavelength_m = optional("--wavelength", kMinWavelength_m, kMaxWavelength_m);
  request.amplitude_m = optional("--amplitude", 0.0, kMaxTrackAmplitude_m);
  request.height_m = optional("--height", 0.0, kMaxTrackAmplitude_m);
  request.ramp_m = optional("--ramp", kMinRamp_m, kMaxRamp_m);
  request.lead_in_m = optional("--lead-in", 0.0, kMaxLeadIn_m);
  request.scale = args.getPositive("--track-scale", 1.0, 1e3);
  std::tie(request.shortest_wavelength_m, request.longest_wavelength_m) = getBand(args);
  request.seed = static_cast<unsigned>(args.getInt("--seed", 1, 0, 2147483647));
  return request;
}

ProfileSynthesis getProfileSynthesis(const Arguments& args) {
  return makeProfileSynthesis(getTrackRequest(args));
}

namespace {

// An option the named track does not use is a mistake (a harmonic track has no seed), not
// something to ignore.
void checkTrackOptions(const Arguments& args, const std::string& track) {
  std::vector<std::string> used = {"--lead-in"};
  if (track == "harmonic")
    used = {"--wavelength", "--amplitude", "--lead-in"};
  else if (track == "step")
    used = {"--height", "--ramp"};
  else if (track == "sines")
    used = {"--amplitude", "--lead-in"};
  else if (isRandomTrack(track))
    used = {"--seed", "--band", "--track-scale", "--lead-in"};
  for (const char* option : kNamedTrackOptions) {
    const std::string name = option;
    if (name == "--track" || !args.has(name) ||
        std::find(used.begin(), used.end(), name) != used.end())
      continue;
    std::string list;
    for (const std::string& u : used) list += (list.empty() ? "" : ", ") + u;
    throw UsageError(name + " is not used by the track \"" + track + "\" (it takes " + list + ")");
  }
}

}  // namespace

std::shared_ptr<const TrackProfile> makeNamedProfile(const Arguments& args) {
  checkTrackOptions(args, args.get("--track", "harmonic"));
  try {
    return makeNamedProfile(getTrackRequest(args));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--track: ") + e.what());
  }
}

TrackInput makeTrackInput(const Arguments& args, const VehicleDescription& vehicle) {
  checkTrackOptions(args, args.get("--track", "harmonic"));
  try {
    return makeTrackInput(getTrackRequest(args), vehicle);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--track: ") + e.what());
  }
}

}  // namespace railsim
