#include <ostream>

#include "analysis/modal_analysis.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "io/atomic_file.h"
#include "io/mode_report.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "simbody/simbody_linearization.h"
#include "simbody/simbody_vehicle.h"
#include "statespace/state_space_model.h"
#include "track/wheelset_excitation.h"

namespace railsim {

int runModesCommand(const std::vector<std::string>& words, std::ostream& out) {
  const Arguments args(words, {"--modes", "--csv", "--engine"});
  if (args.positional().size() != 1) throw UsageError("modes expects one MODEL file");
  const std::string engine = args.get("--engine", "statespace");
  if (engine != "statespace" && engine != "simbody")
    throw UsageError("--engine expects statespace or simbody, got \"" + engine + "\"");
  LoadOptions options;
  options.bending_modes = args.getInt("--modes", 0, 1, 10);
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, options);
  if (options.bending_modes > 0 && vehicle.flexible_bodies.empty())
    throw ModelError(path + ":0: --modes given but the model has no <rail:flexible_body>");

  // The state-space model also gives the layout and the masses that name the modes.
  const StateSpaceModel model(vehicle);
  std::vector<Mode> modes;
  if (engine == "simbody") {
    const NoExcitation track;
    const SimbodyVehicle simbody(vehicle, track);
    modes = calcModes(model, vehicle, calcSimbodyStateMatrix(simbody, model));
  } else {
    modes = calcModes(model, vehicle);
  }
  out << "railsim modes " << path << ": "
      << (engine == "simbody" ? "Simbody multibody model, linearized numerically"
                              : "state-space model (thesis ch. 3)")
      << ", " << model.getNumFree() << " free coordinates, " << model.getNumAirSpringStates()
      << " air-spring states\n\n";
  writeModeTable(out, modes, model.getFreeCoordinates());
  if (args.has("--csv")) {
    writeFileAtomically(args.get("--csv"), formatModeCsv(modes, model.getFreeCoordinates()));
    out << "\nwrote " << args.get("--csv") << "\n";
  }
  return 0;
}

}  // namespace railsim
