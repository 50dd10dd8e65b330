// The frequency-domain commands: railsim frf, railsim critical, railsim airspring.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <optional>
#include <ostream>
#include <sstream>

#include "analysis/frequency_sweeps.h"
#include "analysis/modal_analysis.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/run_options.h"
#include "cli/table_output.h"
#include "cli/track_options.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/plane.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"

namespace railsim {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

VehicleDescription loadForCommand(const Arguments& args, const char* command) {
  if (args.positional().size() != 1)
    throw UsageError(std::string(command) + " expects one MODEL file");
  LoadOptions load;
  load.bending_modes = args.getInt("--modes", 0, 1, 10);
  return loadVehicle(args.positional()[0], load);
}

}  // namespace

int runFrfCommand(const std::vector<std::string>& words, std::ostream& out) {
  const Arguments args(words, {"--speed", "--wavelength", "--fmin", "--fmax", "--points", "--modes",
                               "--csv", "--mat", "--plane", "--input", "--weight-terms"});
  const TableOutput output(args);
  if (args.has("--speed") == args.has("--wavelength"))
    throw UsageError(
        "frf expects either --speed KMH (wavelength varied) or --wavelength M "
        "(speed varied)");
  Plane plane = Plane::kVertical;
  try {
    plane = parsePlane(args.get("--plane", "vertical"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--plane: ") + e.what());
  }
  if (plane == Plane::kLateral)
    throw UsageError(
        "--plane: frf takes vertical or 3d (the lateral plane's response: --plane 3d "
        "--input alignment or cross-level)");
  if (plane == Plane::kVertical)
    for (const char* option : {"--input", "--weight-terms"})
      if (args.has(option)) throw UsageError(std::string(option) + ": an option of --plane 3d");
  HarmonicInput input = HarmonicInput::kVertical;
  try {
    input = parseHarmonicInput(args.get("--input", "vertical"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--input: ") + e.what());
  }
  const VehicleDescription vehicle = loadForCommand(args, "frf");
  const double f_min = args.getPositive("--fmin", 0.1, kMaxFrequency_Hz),
               f_max = args.getPositive("--fmax", 30.0, kMaxFrequency_Hz);
  const int n = args.getInt("--points", 600, 2, 1000000);
  if (f_min >= f_max) throw UsageError("--fmin must be below --fmax");
  const std::vector<SweepPoint> points =
      args.has("--speed")
          ? makeWavelengthSweep(args.getPositive("--speed", 0, kMaxSpeed_km_h) / 3.6, f_min, f_max,
                                n)
          : makeSpeedSweep(args.getNumber("--wavelength", 0, kMinWavelength_m, kMaxWavelength_m),
                           f_min, f_max, n);
  std::optional<VehicleLayout> layout;
  if (plane == Plane::k3d) layout.emplace(vehicle, false, plane, getWeightTerms(args));
  const FrequencySweep sweep = layout
                                   ? calcFrequencySweep(LinearModel(*layout), points, input)
                                   : calcFrequencySweep(StateSpaceModel(vehicle), vehicle, points);

  out << "railsim frf " << args.positional()[0] << ": "
      << (layout ? "3d, " + args.get("--input", "vertical") + " input, " : std::string())
      << "response per " << (input == HarmonicInput::kCrossLevel ? "radian" : "metre")
      << " of track amplitude, "
      << (args.has("--speed") ? "speed " + args.get("--speed") + " km/h, wavelength varied"
                              : "wavelength " + args.get("--wavelength") + " m, speed varied")
      << ", " << f_min << "-" << f_max << " Hz\n\n";
  out << std::left << std::setw(28) << "channel" << std::right << std::setw(14) << "peak |H|"
      << std::setw(12) << "at f [Hz]"
      << "\n";
  for (size_t c = 0; c < sweep.channels.size(); ++c) {
    size_t best = 0;
    for (size_t k = 1; k < sweep.points.size(); ++k)
      if (std::abs(sweep.response[k][c]) > std::abs(sweep.response[best][c])) best = k;
    out << std::left << std::setw(28) << sweep.channels[c] << std::right << std::setw(14)
        << std::setprecision(5) << std::abs(sweep.response[best][c]) << std::setw(12) << std::fixed
        << std::setprecision(3) << sweep.frequency_Hz[best] << std::defaultfloat << "\n";
  }
  std::ostringstream csv;
  csv << std::setprecision(10) << "frequency_Hz,speed_km_h,wavelength_m";
  for (const std::string& c : sweep.channels) csv << ",amplitude_" << c;
  for (const std::string& c : sweep.channels) csv << ",phase_deg_" << c;
  csv << "\n";
  for (size_t k = 0; k < sweep.points.size(); ++k) {
    csv << sweep.frequency_Hz[k] << "," << sweep.points[k].speed_m_s * 3.6 << ","
        << sweep.points[k].wavelength_m;
    for (const auto& h : sweep.response[k]) csv << "," << std::abs(h);
    for (const auto& h : sweep.response[k]) csv << "," << std::arg(h) * kDegPerRad;
    csv << "\n";
  }
  output.write(csv.str(), out);
  return 0;
}

int runCriticalCommand(const std::vector<std::string>& words, std::ostream& out) {
  const Arguments args(words, {"--band", "--points", "--modes", "--csv", "--mat"});
  const TableOutput output(args);
  const VehicleDescription vehicle = loadForCommand(args, "critical");
  const StateSpaceModel model(vehicle);
  std::vector<Mode> modes;
  for (const Mode& m : calcModes(model, vehicle))
    if (m.oscillatory) modes.push_back(m);
  const double spacing = calcBogieSpacing(vehicle);
  const int n = args.getInt("--points", 150, 2, 100000);
  const auto [shortest, longest] = getBand(args);

  out << "railsim critical " << args.positional()[0]
      << ": speeds v = f lambda that excite each mode [km/h]; bogie spacing 2a = " << spacing
      << " m (in phase at lambda = 2a / n, counter phase at lambda = 4a / (2n + 1))\n\n";
  out << std::setw(16) << "wavelength [m]";
  for (const Mode& m : modes) out << std::setw(16) << m.name.substr(0, 15);
  out << "\n";
  std::ostringstream csv;
  csv << std::setprecision(10) << "wavelength_m";
  for (const Mode& m : modes)
    csv << ",\"" << m.name << " (" << m.damped_angular_frequency_rad_s / (2 * M_PI) << " Hz)\"";
  csv << "\n";
  // Speed in km/h at which mode m is excited by wavelength lambda.
  const auto speed = [](const Mode& m, double lambda) {
    return m.damped_angular_frequency_rad_s / (2 * M_PI) * lambda * 3.6;
  };
  const auto print = [&](double lambda, const char* mark) {
    out << std::setw(16) << std::setprecision(5) << lambda;
    for (const Mode& m : modes) out << std::setw(16) << std::setprecision(5) << speed(m, lambda);
    out << mark << "\n";
  };
  print(spacing, "   <- 2a");
  print(2 * spacing, "   <- 4a");
  for (int k = 0; k < n; ++k) {
    const double lambda = shortest + (longest - shortest) * k / (n - 1);
    if (k % std::max(1, n / 10) == 0 || k == n - 1) print(lambda, "");
    csv << lambda;
    for (const Mode& m : modes) csv << "," << speed(m, lambda);
    csv << "\n";
  }
  output.write(csv.str(), out);
  return 0;
}

int runAirSpringCommand(const std::vector<std::string>& words, std::ostream& out) {
  const Arguments args(words,
                       {"--fmax", "--points", "--damping-factors", "--modes", "--csv", "--mat"});
  const TableOutput output(args);
  const VehicleDescription vehicle = loadForCommand(args, "airspring");
  const auto air = std::find_if(vehicle.elements.begin(), vehicle.elements.end(),
                                [](auto& e) { return e.kind == ElementKind::kNishimuraAirSpring; });
  if (air == vehicle.elements.end())
    throw ModelError(args.positional()[0] + ":0: no <rail:nishimura_air_spring> in the model");
  const double f_max = args.getPositive("--fmax", 40.0, kMaxFrequency_Hz);
  const int n = args.getInt("--points", 401, 2, 1000000);
  const std::vector<double> factors = args.getPositiveList("--damping-factors", "0.5,1,2", 1e3);

  out << "railsim airspring " << args.positional()[0] << ": element \"" << air->name
      << "\", H = F / dL = k_eq + j W c_eq (eq. 3.4.3-3.4.5)\n\n";
  out << std::setw(10) << "f [Hz]";
  for (double c : factors)
    out << std::setw(18) << "k_eq, c x" + std::to_string(c).substr(0, 4) << std::setw(16)
        << "c_eq [N s/m]";
  out << "\n";
  std::ostringstream csv;
  csv << std::setprecision(10) << "frequency_Hz";
  for (double c : factors)
    csv << ",abs_H_c" << c << ",phase_deg_c" << c << ",k_eq_N_per_m_c" << c << ",c_eq_N_s_per_m_c"
        << c;
  csv << "\n";
  for (int k = 0; k < n; ++k) {
    const double f = f_max * k / (n - 1), w = 2 * M_PI * f;
    csv << f;
    const bool print = k % std::max(1, (n - 1) / 8) == 0;
    if (print) out << std::setw(10) << std::setprecision(4) << f;
    for (double factor : factors) {
      SuspensionElement varied = *air;
      varied.damping_N_s_per_m *= factor;
      const std::complex<double> h = calcAirSpringStiffness(varied, w);
      const double c_eq = calcAirSpringEquivalentDamping(varied, w);
      csv << "," << std::abs(h) << "," << std::arg(h) * kDegPerRad << "," << h.real() << ","
          << c_eq;
      if (print) out << std::setw(18) << std::setprecision(6) << h.real() << std::setw(16) << c_eq;
    }
    csv << "\n";
    if (print) out << "\n";
  }
  output.write(csv.str(), out);
  return 0;
}

}  // namespace railsim
