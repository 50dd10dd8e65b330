// The track a run is made on, as plain data (what a command line or a study file names), and the
// profile built from it: one place that turns a name into a track for every command.
#pragma once

#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "model/vehicle_description.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

namespace railsim {

struct TrackRequest {
  // harmonic, step, sines, a spectrum's name (getTrackSpectra) or a measured profile (*.csv).
  std::string track = "harmonic";
  std::optional<double> wavelength_m;  // harmonic: 10.86 m
  std::optional<double> amplitude_m;   // harmonic: 1 mm; sines: 2 mm
  std::optional<double> height_m;      // step: 10 mm
  std::optional<double> ramp_m;        // step: 1 m
  // A random track: its seed, wavelength band and a factor on its amplitude (the spectrum's level
  // times scale^2).
  unsigned seed = 1;
  double shortest_wavelength_m = 1.0;
  double longest_wavelength_m = 150.0;
  double scale = 1.0;
  // Fade the profile in over this many metres ahead of the front wheelset.
  std::optional<double> lead_in_m;
};

// One profile for every speed of a run, and where along it the front wheelset starts.
struct TrackInput {
  std::shared_ptr<const TrackProfile> profile;
  double front_start_m = 0.0;
  // Where a measured profile ends (beyond it the end value would be held); others never end.
  double end_m = std::numeric_limits<double>::infinity();
  std::string source;  // the measured file, for messages
};

// Throws std::invalid_argument when the front wheelset would run past the end of a measured
// profile at `speed_m_s` within `duration_s` (the run would go on over a flat, made-up track).
void checkTrackCovers(const TrackInput& track, double speed_m_s, double duration_s);

bool isMeasuredTrack(const std::string& track);  // names a .csv file
bool isRandomTrack(const std::string& track);    // names a spectrum

// The synthesis of a random track: periodic over a whole number of 10 km and at least 20 longest
// wavelengths, so that a seed gives the same track to every speed and run, however long; its grid
// is min(5 cm, shortest / 20). Throws std::invalid_argument for an empty band or one that needs
// more than kMaxProfilePoints (a 1 m shortest wavelength allows a longest of 5 km).
inline constexpr double kMaxProfilePoints = 2e6 * 10;
ProfileSynthesis makeProfileSynthesis(const TrackRequest& request);

// The profile of a named (not measured) track. Throws std::invalid_argument for an unknown name,
// a non-positive dimension or an empty band.
std::shared_ptr<const TrackProfile> makeNamedProfile(const TrackRequest& request);

// The profile and the front wheelset's start for `vehicle`: a measured profile starts where the
// vehicle fits on it, a random one with the rear wheelset at its beginning. Throws
// std::invalid_argument as above and ModelError for a bad measured file.
TrackInput makeTrackInput(const TrackRequest& request, const VehicleDescription& vehicle);

// The lateral track of a run: ERRI B176's alignment and cross-level (getLateralTrackSpectra), or
// "none" (straight and level: both null). Synthesized once as a vertical random track is (the
// synthesis's seed and band) and repeating with its period, the whole vehicle on it from the
// start. beside_vertical: a 3-D run, whose lateral track takes the seed's third and fourth
// streams so that it is independent of a random vertical profile drawn from the same seed.
struct LateralTrackInput {
  std::string name;
  std::shared_ptr<const TrackProfile> alignment, cross_level;  // null for "none"
};
// Throws std::invalid_argument naming the known levels for an unknown name.
LateralTrackInput makeLateralTrackInput(const std::string& name, ProfileSynthesis synthesis,
                                        bool beside_vertical);

}  // namespace railsim
