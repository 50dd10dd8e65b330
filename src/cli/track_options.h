// The track input named on a command line: --input harmonic|step with its parameters, and the
// speed (km/h, as the thesis states speeds).
#pragma once

#include <memory>

#include "cli/arguments.h"
#include "model/vehicle_description.h"
#include "track/track_profile.h"

namespace railsim {

// Options read: --input, --speed, --wavelength, --amplitude, --height, --ramp. Throws UsageError.
std::unique_ptr<ProfileExcitation> makeExcitation(const Arguments& args,
                                                  const VehicleDescription& vehicle);

// The option names makeExcitation reads, for Arguments' list of known options.
inline const char* const kTrackOptions[] = {"--input",     "--speed",  "--wavelength",
                                            "--amplitude", "--height", "--ramp"};

// A positive number option, or `fallback` when absent. Throws UsageError.
double getPositive(const Arguments& args, const std::string& option, double fallback);

}  // namespace railsim
