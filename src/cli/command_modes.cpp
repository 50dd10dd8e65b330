#include <ostream>

#include "analysis/modal_analysis.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/run_options.h"
#include "cli/table_output.h"
#include "io/mode_report.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "model/number_text.h"
#include "run/plane.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"

namespace railsim {

namespace {

// --plane lateral|3d: the modes of that plane's linear model at --speed (the creep forces' damping
// scales with 1/V, so the lateral modes depend on the speed).
int printPlaneModes(const Arguments& args, Plane plane, EngineKind engine, std::ostream& out,
                    const TableOutput& output) {
  LoadOptions options;
  options.bending_modes = plane == Plane::k3d ? args.getInt("--modes", 0, 1, 10) : 0;
  if (plane == Plane::kLateral && args.has("--modes"))
    throw UsageError("--modes: the lateral plane has no carbody bending");
  const double speed_km_h = args.getPositive("--speed", 100.0, 1000.0);
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, options);
  if (options.bending_modes > 0 && vehicle.flexible_bodies.empty())
    throw ModelError(path + ":0: --modes given but the model has no <rail:flexible_body>");
  const WeightTerms weight = getWeightTerms(args);
  const VehicleLayout layout(vehicle, false, plane, weight);
  const LinearModel model(layout);
  const std::vector<Mode> modes =
      calcModes(model, makeEngine(engine, layout)->calcStateMatrix(speed_km_h / 3.6));
  out << "railsim modes " << path << ": "
      << (plane == Plane::k3d ? "3d (vertical and lateral planes coupled)" : "lateral plane")
      << ", "
      << (engine == EngineKind::kSimbody ? "Simbody multibody model, linearized numerically"
                                         : "state-space model")
      << ", at " << formatNumber(speed_km_h) << " km/h, weight terms " << getWeightTermsName(weight)
      << ", " << model.getNumFree() << " free coordinates, " << model.getNumInternalStates()
      << " internal states\n\n";
  writeModeTable(out, modes, layout.getFreeCoordinates());
  if (output.isWanted()) output.write(formatModeCsv(modes, layout.getFreeCoordinates()), out);
  return 0;
}

}  // namespace

int runModesCommand(const std::vector<std::string>& words, std::ostream& out) {
  const Arguments args(
      words, {"--modes", "--csv", "--mat", "--engine", "--plane", "--speed", "--weight-terms"});
  const TableOutput output(args);
  if (args.positional().size() != 1) throw UsageError("modes expects one MODEL file");
  const EngineKind engine = getEngine(args);
  Plane plane = Plane::kVertical;
  try {
    plane = parsePlane(args.get("--plane", "vertical"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--plane: ") + e.what());
  }
  if (plane != Plane::kVertical) return printPlaneModes(args, plane, engine, out, output);
  for (const char* option : {"--speed", "--weight-terms"})
    if (args.has(option))
      throw UsageError(std::string(option) +
                       ": an option of --plane lateral and 3d (the vertical modes do not depend "
                       "on the speed)");
  LoadOptions options;
  options.bending_modes = args.getInt("--modes", 0, 1, 10);
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, options);
  if (options.bending_modes > 0 && vehicle.flexible_bodies.empty())
    throw ModelError(path + ":0: --modes given but the model has no <rail:flexible_body>");

  // The state-space model also gives the layout and the masses that name the modes.
  const StateSpaceModel model(vehicle);
  const std::vector<Mode> modes =
      calcModes(model, vehicle, makeEngine(engine, VehicleLayout(vehicle))->calcStateMatrix());
  out << "railsim modes " << path << ": "
      << (engine == EngineKind::kSimbody ? "Simbody multibody model, linearized numerically"
                                         : "state-space model (thesis ch. 3)")
      << ", " << model.getNumFree() << " free coordinates, " << model.getNumAirSpringStates()
      << " air-spring states\n\n";
  writeModeTable(out, modes, model.getFreeCoordinates());
  if (output.isWanted()) output.write(formatModeCsv(modes, model.getFreeCoordinates()), out);
  return 0;
}

}  // namespace railsim
