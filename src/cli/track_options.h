// The track input named on a command line: --track harmonic|step|sines|<spectrum name>|FILE.csv
// with its parameters, and the speeds (km/h, as the thesis states speeds). The profile itself is
// built by track/track_input.h, which the study files share.
#pragma once

#include <memory>
#include <utility>
#include <vector>

#include "cli/arguments.h"
#include "model/vehicle_description.h"
#include "track/track_input.h"

namespace railsim {

// --track, --wavelength, --amplitude, --height, --ramp, --seed, --band, --track-scale,
// --lead-in as a request. Throws UsageError for a malformed option.
TrackRequest getTrackRequest(const Arguments& args);

// makeTrackInput of the request above, with its errors as UsageError.
TrackInput makeTrackInput(const Arguments& args, const VehicleDescription& vehicle);

// The profile of --track when it names one (harmonic, step, sines or a spectrum), with the options
// above; not for a .csv file. Throws UsageError.
std::shared_ptr<const TrackProfile> makeNamedProfile(const Arguments& args);

// --band SHORTEST,LONGEST wavelengths in m (default 1,150). Throws UsageError.
std::pair<double, double> getBand(const Arguments& args);

// The synthesis of a random profile from --band and --seed (an integer, default 1).
ProfileSynthesis getProfileSynthesis(const Arguments& args);

// The ranges of the options of tracks, runs and frequency sweeps.
inline constexpr double kMaxSpeed_km_h = 1000.0;
inline constexpr double kMinWavelength_m = 0.01, kMaxWavelength_m = 1e5;
inline constexpr double kMaxTrackAmplitude_m = 1.0;  // --amplitude, --height
inline constexpr double kMinRamp_m = 1e-3, kMaxRamp_m = 1e4;
inline constexpr double kMaxLeadIn_m = 1e4;
inline constexpr double kMaxFrequency_Hz = 1e4;  // --fmin, --fmax

// --speed as a comma-separated list of km/h in (0, 1000] (default 100), returned in m/s.
std::vector<double> getSpeeds(const Arguments& args);

// The option names read above, for Arguments' list of known options: those of a named track
// (makeNamedProfile), and those of a run on it (makeTrackInput, getSpeeds).
inline const char* const kNamedTrackOptions[] = {"--track",  "--wavelength", "--amplitude",
                                                 "--height", "--ramp",       "--seed",
                                                 "--band",   "--track-scale"};
inline const char* const kRunTrackOptions[] = {"--speed", "--lead-in"};

}  // namespace railsim
