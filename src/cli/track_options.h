// The track input named on a command line: --track harmonic|step|sines|<spectrum name>|FILE.csv
// with its parameters, and the speeds (km/h, as the thesis states speeds).
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "cli/arguments.h"
#include "model/vehicle_description.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

namespace railsim {

// One profile for every speed of a run, and where along it the front wheelset starts.
struct TrackInput {
  std::shared_ptr<const TrackProfile> profile;
  double front_start_m = 0.0;
};

// Options read: --track, --wavelength, --amplitude, --height, --ramp, --seed, --band, --lead-in.
// A random profile is synthesized once and repeats after its period. With --lead-in M
// the profile is faded in over the M metres ahead of the front wheelset's start. Throws
// UsageError.
TrackInput makeTrackInput(const Arguments& args, const VehicleDescription& vehicle);

// The profile of --track when it names one (harmonic, step, sines or a spectrum), with the options
// above; not for a .csv file. Throws UsageError.
std::shared_ptr<const TrackProfile> makeNamedProfile(const Arguments& args);

// --band SHORTEST,LONGEST wavelengths in m (default 1,150). Throws UsageError.
std::pair<double, double> getBand(const Arguments& args);

// The synthesis of a random profile from --band and --seed (an integer, default 1), periodic over
// a whole number of 10 km and at least 20 longest wavelengths: the same for every run.
ProfileSynthesis getProfileSynthesis(const Arguments& args);

// --speed as a comma-separated list of km/h (default 100), returned in m/s.
std::vector<double> getSpeeds(const Arguments& args);

// The option names read above, for Arguments' list of known options: those of a named track
// (makeNamedProfile), and those of a run on it (makeTrackInput, getSpeeds).
inline const char* const kNamedTrackOptions[] = {
    "--track", "--wavelength", "--amplitude", "--height", "--ramp", "--seed", "--band"};
inline const char* const kRunTrackOptions[] = {"--speed", "--lead-in"};

}  // namespace railsim
