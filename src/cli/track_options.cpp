#include "cli/track_options.h"

#include <algorithm>
#include <cmath>

#include "track/measured_profile.h"
#include "track/track_spectrum.h"

namespace railsim {
std::vector<double> getSpeeds(const Arguments& args) {
  std::vector<double> speeds = args.getPositiveList("--speed", "100");
  for (double& v : speeds) v /= 3.6;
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

ProfileSynthesis getProfileSynthesis(const Arguments& args) {
  const auto [shortest, longest] = getBand(args);
  ProfileSynthesis synthesis;
  synthesis.shortest_wavelength_m = shortest;
  synthesis.longest_wavelength_m = longest;
  synthesis.spacing_m = std::min(0.05, shortest / 20.0);
  // The period depends on the band alone (10 km, or a multiple for bands longer than 500 m), so
  // that a seed gives the same track to every speed and every run, however long. At least 20
  // periods of the longest wavelength keep the discrete wave numbers' variance within a few % of
  // the spectrum's integral (the FRA spectra carry most of it near the long cut-off).
  synthesis.length_m = 10000.0 * std::ceil(20.0 * longest / 10000.0);
  synthesis.seed = static_cast<unsigned>(args.getInt("--seed", 1, 0, 2147483647));
  return synthesis;
}

namespace {

bool isCsvFile(const std::string& name) {
  return name.size() > 4 && name.compare(name.size() - 4, 4, ".csv") == 0;
}

}  // namespace

std::shared_ptr<const TrackProfile> makeNamedProfile(const Arguments& args) {
  const std::string input = args.get("--track", "harmonic");
  if (isCsvFile(input))
    throw UsageError(
        "--track names a track here (harmonic, step, sines or a spectrum), not a file");
  if (input == "harmonic")
    return std::make_shared<HarmonicProfile>(args.getPositive("--wavelength", 10.86),
                                             args.getPositive("--amplitude", 1e-3));
  if (input == "step")  // the ramp starts 3 m ahead of the front wheelset
    return std::make_shared<StepProfile>(args.getPositive("--height", 0.01),
                                         args.getPositive("--ramp", 1.0), 3.0);
  if (input == "sines")  // 24 sines, 55.6 m to 0.463 m (0.5-60 Hz at 100 km/h)
    return std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(
        100.0 / 3.6 / 0.5, 100.0 / 3.6 / 60.0, 24, args.getPositive("--amplitude", 2e-3)));
  const TrackSpectrum* spectrum = nullptr;
  try {
    spectrum = &findTrackSpectrum(input);
  } catch (const std::invalid_argument&) {
    throw UsageError("--track expects harmonic, step, sines, " + listTrackSpectra() +
                     " or a .csv file, got \"" + input + "\"");
  }
  return makeRandomTrack(*spectrum, getProfileSynthesis(args));
}

namespace {

TrackInput makeProfileInput(const Arguments& args, const VehicleDescription& vehicle) {
  const std::string input = args.get("--track", "harmonic");
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  const double vehicle_length = *std::max_element(offsets.begin(), offsets.end());
  if (isCsvFile(input)) {
    // A measured profile: the front wheelset starts where the vehicle fits on it.
    auto profile = std::make_shared<TabulatedProfile>(loadMeasuredProfile(input));
    return {profile, profile->getStart() + vehicle_length};
  }
  // A random track: the rear wheelset starts at its beginning, as on a file written by railsim
  // profile, and longer runs go round its period again.
  const std::vector<TrackSpectrum>& spectra = getTrackSpectra();
  const bool random = std::any_of(spectra.begin(), spectra.end(),
                                  [&](const TrackSpectrum& s) { return s.name == input; });
  return {makeNamedProfile(args), random ? vehicle_length : 0.0};
}

}  // namespace

TrackInput makeTrackInput(const Arguments& args, const VehicleDescription& vehicle) {
  TrackInput track = makeProfileInput(args, vehicle);
  // The fade starts under the front wheelset, so every wheelset starts on level track. The step
  // starts level already; a fade would only stretch its ramp.
  if (args.has("--lead-in") && args.get("--track") == "step")
    throw UsageError("--lead-in is for tracks that start away from level; the step starts level");
  if (args.has("--lead-in"))
    track.profile = std::make_shared<FadeInProfile>(track.profile, track.front_start_m,
                                                    args.getPositive("--lead-in", 1.0));
  return track;
}

}  // namespace railsim
