// How a run is made, as named on a command line: the engine (--engine statespace|simbody) and the
// control:
//   --controller passive|NAME|PATH.so  --kpc K  --sample-time S  --param NAME=VALUE[,NAME=VALUE]
//   --tau S  --accel-filter HZ
// `passive` (the default) keeps the model's passive dampers; any other value loads a controller
// plugin (plugins/librailsim_NAME.so next to the executable, or the file at PATH) and makes the
// run semi-active.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "cli/arguments.h"
#include "model/vehicle_description.h"
#include "run/control_request.h"
#include "run/engine.h"
#include "run/simulation_options.h"
#include "run/static_loads.h"

namespace railsim {

// --jobs N (default: every core), for the commands that run several simulations at once.
int getJobs(const Arguments& args);

// --engine statespace|simbody (default statespace); throws UsageError otherwise.
EngineKind getEngine(const Arguments& args);

// --weight-terms none|roll|all (default roll; run/static_loads.h); throws UsageError otherwise.
WeightTerms getWeightTerms(const Arguments& args);

inline constexpr const char* kControlOptions[] = {"--controller", "--kpc", "--sample-time",
                                                  "--param",      "--tau", "--accel-filter"};

// Nothing for a passive run. Throws UsageError for a malformed option and ControllerSetupError
// for a plugin that cannot be loaded or a parameter it does not have.
std::optional<ControlOptions> getControlOptions(const Arguments& args);

}  // namespace railsim
