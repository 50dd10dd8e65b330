#include <cmath>
#include <iomanip>
#include <ostream>

#include "analysis/time_history.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/track_options.h"
#include "io/atomic_file.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "simbody/simbody_simulator.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"
#include "statespace/state_space_simulator.h"

namespace railsim {
namespace {

TimeHistory runSimulation(const std::string& engine, const VehicleDescription& vehicle,
                          const StateSpaceModel& model, const WheelsetExcitation& excitation,
                          const SimulationOptions& options) {
  if (engine == "simbody") {
    const SimbodyVehicle simbody(vehicle, excitation);
    return simulateSimbody(simbody, vehicle, model, options);
  }
  return StateSpaceSimulator(model, vehicle, options.output_interval_s)
      .simulate(excitation, options);
}

}  // namespace

int runSimulateCommand(const std::vector<std::string>& words, std::ostream& out) {
  std::set<std::string> known = {"--engine",   "--duration", "--dt",
                                 "--accuracy", "--modes",    "--csv"};
  known.insert(std::begin(kTrackOptions), std::end(kTrackOptions));
  const Arguments args(words, known);
  if (args.positional().size() != 1) throw UsageError("simulate expects one MODEL file");
  const std::string engine = args.get("--engine", "statespace");
  if (engine != "statespace" && engine != "simbody")
    throw UsageError("--engine expects statespace or simbody, got \"" + engine + "\"");
  SimulationOptions options;
  options.duration_s = getPositive(args, "--duration", 5.0);
  options.output_interval_s = getPositive(args, "--dt", 1e-3);
  options.accuracy = getPositive(args, "--accuracy", options.accuracy);
  LoadOptions load;
  load.bending_modes = args.getInt("--modes", 0, 1, 10);
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, load);
  const StateSpaceModel model(vehicle);
  const auto excitation = makeExcitation(args, vehicle);

  const TimeHistory history = runSimulation(engine, vehicle, model, *excitation, options);
  out << "railsim simulate " << path << ": " << engine << " engine, " << history.getNumSamples()
      << " samples over " << options.duration_s << " s\n\n";
  out << std::left << std::setw(32) << "channel" << std::right << std::setw(16) << "peak |x|"
      << std::setw(16) << "rms"
      << "\n";
  for (size_t c = 1; c < history.names.size(); ++c) {
    double peak = 0.0, sum = 0.0;
    for (double x : history.columns[c]) peak = std::max(peak, std::abs(x)), sum += x * x;
    out << std::left << std::setw(32) << history.names[c] << std::right << std::setw(16)
        << std::setprecision(6) << peak << std::setw(16) << std::sqrt(sum / history.getNumSamples())
        << "\n";
  }
  if (args.has("--csv")) {
    writeFileAtomically(args.get("--csv"), formatTimeHistoryCsv(history));
    out << "\nwrote " << args.get("--csv") << "\n";
  }
  return 0;
}

}  // namespace railsim
