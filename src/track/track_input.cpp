#include "track/track_input.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/number_text.h"
#include "track/measured_profile.h"

namespace railsim {
namespace {

double positiveOr(const std::optional<double>& value, double fallback, const char* what) {
  const double x = value.value_or(fallback);
  if (!(x > 0.0) || !std::isfinite(x))
    throw std::invalid_argument(std::string(what) + " must be a positive number");
  return x;
}

}  // namespace

bool isMeasuredTrack(const std::string& track) {
  return track.size() > 4 && track.compare(track.size() - 4, 4, ".csv") == 0;
}

bool isRandomTrack(const std::string& track) {
  const std::vector<TrackSpectrum>& spectra = getTrackSpectra();
  return std::any_of(spectra.begin(), spectra.end(),
                     [&](const TrackSpectrum& s) { return s.name == track; });
}

ProfileSynthesis makeProfileSynthesis(const TrackRequest& request) {
  const double shortest = request.shortest_wavelength_m, longest = request.longest_wavelength_m;
  if (!(shortest > 0.0 && shortest < longest && std::isfinite(longest)))
    throw std::invalid_argument(
        "the wavelength band must be SHORTEST,LONGEST in m with 0 < SHORTEST < LONGEST");
  ProfileSynthesis synthesis;
  synthesis.shortest_wavelength_m = shortest;
  synthesis.longest_wavelength_m = longest;
  synthesis.spacing_m = std::min(0.05, shortest / 20.0);
  // At least 20 periods of the longest wavelength keep the discrete wave numbers' variance within
  // a few % of the spectrum's integral (the FRA spectra carry most of it near the long cut-off).
  synthesis.length_m = 10000.0 * std::ceil(20.0 * longest / 10000.0);
  synthesis.seed = request.seed;
  // The synthesis holds a few arrays of this many points: refuse before allocating them.
  const double points = synthesis.length_m / synthesis.spacing_m;
  if (!(points <= kMaxProfilePoints))
    throw std::invalid_argument(
        "the wavelength band " + formatNumber(shortest) + "-" + formatNumber(longest) +
        " m needs a profile of " + formatNumber(points) + " points (a period of " +
        formatNumber(synthesis.length_m) + " m at " + formatNumber(synthesis.spacing_m) +
        " m), more than " + formatNumber(kMaxProfilePoints) +
        ": raise the shortest wavelength or lower the longest");
  return synthesis;
}

std::shared_ptr<const TrackProfile> makeNamedProfile(const TrackRequest& request) {
  const std::string& name = request.track;
  if (isMeasuredTrack(name))
    throw std::invalid_argument(
        "names a track here (harmonic, step, sines or a spectrum), not a file");
  if (name == "harmonic")
    return std::make_shared<HarmonicProfile>(
        positiveOr(request.wavelength_m, 10.86, "the wavelength"),
        positiveOr(request.amplitude_m, 1e-3, "the amplitude"));
  if (name == "step")  // the ramp starts 3 m ahead of the front wheelset
    return std::make_shared<StepProfile>(positiveOr(request.height_m, 0.01, "the height"),
                                         positiveOr(request.ramp_m, 1.0, "the ramp"), 3.0);
  if (name == "sines")  // 24 sines, 55.6 m to 0.463 m (0.5-60 Hz at 100 km/h)
    return std::make_shared<SumOfSinesProfile>(
        SumOfSinesProfile::makeBroadband(100.0 / 3.6 / 0.5, 100.0 / 3.6 / 60.0, 24,
                                         positiveOr(request.amplitude_m, 2e-3, "the amplitude")));
  if (!isRandomTrack(name))
    throw std::invalid_argument("expected harmonic, step, sines, " + listTrackSpectra() +
                                " or a .csv file, got \"" + name + "\"");
  TrackSpectrum spectrum = findTrackSpectrum(name);
  const double scale = positiveOr(request.scale, 1.0, "the track's scale");
  spectrum.amplitude_m_rad *= scale * scale;
  return makeRandomTrack(spectrum, makeProfileSynthesis(request));
}

TrackInput makeTrackInput(const TrackRequest& request, const VehicleDescription& vehicle) {
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  const double vehicle_length =
      offsets.empty() ? 0.0 : *std::max_element(offsets.begin(), offsets.end());
  if (request.scale != 1.0 && !isRandomTrack(request.track))
    throw std::invalid_argument("a scale is for the random tracks (a spectrum), not \"" +
                                request.track + "\"");
  TrackInput input;
  if (isMeasuredTrack(request.track)) {
    auto profile = std::make_shared<TabulatedProfile>(loadMeasuredProfile(request.track));
    input = {profile, profile->getStart() + vehicle_length, profile->getEnd(), request.track};
  } else {
    input.profile = makeNamedProfile(request);
    input.front_start_m = isRandomTrack(request.track) ? vehicle_length : 0.0;
  }
  // The fade starts under the front wheelset, so every wheelset starts on level track. The step
  // starts level already; a fade would only stretch its ramp.
  if (request.lead_in_m && request.track == "step")
    throw std::invalid_argument(
        "a lead-in is for tracks that start away from level; the step starts level");
  if (request.lead_in_m)
    input.profile = std::make_shared<FadeInProfile>(
        input.profile, input.front_start_m, positiveOr(request.lead_in_m, 1.0, "the lead-in"));
  return input;
}

void checkTrackCovers(const TrackInput& track, double speed_m_s, double duration_s) {
  const double needed = track.front_start_m + speed_m_s * duration_s;
  if (needed > track.end_m * (1.0 + 1e-12))
    throw std::invalid_argument("the measured profile " + track.source + " ends at " +
                                formatNumber(track.end_m) + " m, but the front wheelset reaches " +
                                formatNumber(needed) + " m at " + formatNumber(speed_m_s * 3.6) +
                                " km/h in " + formatNumber(duration_s) +
                                " s: shorten the run, lower the speed or give a longer profile");
}

LateralTrackInput makeLateralTrackInput(const std::string& name, ProfileSynthesis synthesis,
                                        bool beside_vertical) {
  LateralTrackInput input{name, nullptr, nullptr};
  if (name == "none") return input;
  const LateralTrackSpectrum& spectrum = findLateralTrackSpectrum(name);
  if (beside_vertical) synthesis.seed += 2000006u;
  const LateralTrack track = synthesizeLateralTrack(spectrum, synthesis);
  const auto wrap = [](const TabulatedProfile& table) {
    auto source = std::make_shared<TabulatedProfile>(table);
    const double start = source->getStart(), period = source->getEnd() - start;
    return std::make_shared<PeriodicProfile>(std::move(source), start, period);
  };
  input.alignment = wrap(track.alignment);
  input.cross_level = wrap(track.cross_level);
  return input;
}

}  // namespace railsim
