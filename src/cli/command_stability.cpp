// railsim stability MODEL [--plane lateral|3d] [--engine E] [--speeds V1:V2:N]
// [--csv FILE] [--mat FILE] [--weight-terms none|roll|all]: the lateral plane's (or the coupled 3d
// vehicle's) eigenvalues against speed and the linear critical speed (issues 13, 20).
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "analysis/stability.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/run_options.h"
#include "cli/table_output.h"
#include "model/model_loader.h"
#include "model/number_text.h"
#include "run/engine.h"
#include "statespace/linear_model.h"

namespace railsim {
namespace {

constexpr double kKmh = 3.6;
constexpr double kTolerance_km_h = 0.1;

struct SpeedRange {
  double from_km_h = 10, to_km_h = 400;
  int count = 40;
};

// "V1:V2:N" km/h, 0.1 <= V1 < V2 <= 2000, 2 <= N <= 10000, the steps at least 0.1 km/h.
SpeedRange parseSpeeds(const std::string& text) {
  SpeedRange range;
  const size_t first = text.find(':'), second = text.find(':', first + 1);
  const auto fail = [&]() -> SpeedRange {
    throw UsageError(
        "--speeds: expected V1:V2:N (km/h, 0.1 <= V1 < V2 <= 2000, 2 <= N <= 10000, steps of "
        "0.1 km/h or more), got \"" +
        text + "\"");
  };
  if (first == std::string::npos || second == std::string::npos ||
      text.find(':', second + 1) != std::string::npos)
    return fail();
  const std::string parts[] = {text.substr(0, first), text.substr(first + 1, second - first - 1),
                               text.substr(second + 1)};
  for (const std::string& p : parts)
    if (!isPlainDecimal(p)) return fail();
  range.from_km_h = std::stod(parts[0]), range.to_km_h = std::stod(parts[1]);
  const double count = std::stod(parts[2]);
  if (!(range.from_km_h >= 0.1 && range.to_km_h > range.from_km_h && range.to_km_h <= 2000) ||
      count != std::floor(count) || count < 2 || count > 10000 ||
      (range.to_km_h - range.from_km_h) / (count - 1) < 0.1 - 1e-9)
    return fail();
  range.count = static_cast<int>(count);
  return range;
}

std::string formatCsv(const std::vector<LocusPoint>& locus) {
  std::ostringstream csv;
  csv << "speed_km_h,mode,frequency_Hz,damping_ratio,real_per_s,imag_rad_per_s\n";
  for (const LocusPoint& point : locus)
    for (size_t m = 0; m < point.modes.size(); ++m) {
      const LocusMode& mode = point.modes[m];
      csv << formatNumber(point.speed_m_s * kKmh, "%.10g") << "," << m + 1 << ","
          << formatNumber(mode.frequency_Hz, "%.10g") << ","
          << formatNumber(mode.damping_ratio + 0.0, "%.10g") << ","
          << formatNumber(mode.eigenvalue.real(), "%.10g") << ","
          << formatNumber(mode.eigenvalue.imag(), "%.10g") << "\n";
    }
  return csv.str();
}

void writeContacts(std::ostream& out, const LinearModel& model) {
  const VehicleLayout& layout = model.getLayout();
  out << "contact per wheel     load L/R [kN]    a x b [mm]   f11 [MN]   f22 [MN] f23 [kN m]"
         " f33 [kN m^2]  k_grav [kN/m]\n(per wheelset; f the mean of its two wheels, a x b the "
         "left one's)\n";
  for (size_t i = 0; i < layout.getWheelsets().size(); ++i) {
    const int w = layout.getWheelsets()[i];
    const ContactCoefficients& c = model.getContacts()[i];
    const std::string ellipse = c.ellipse.a_m > 0
                                    ? formatNumber(c.ellipse.a_m * 1e3, "%.2f") + " x " +
                                          formatNumber(c.ellipse.b_m * 1e3, "%.2f")
                                    : "given";
    std::string name = layout.getVehicle().bodies[w].name;
    name.resize(std::max<size_t>(name.size() + 1, 20), ' ');
    const WheelLoads q = layout.getWheelLoads(w);
    const double given = layout.getVehicle().bodies[w].contact.wheel_load_N;
    const std::string loads = given > 0.0 ? formatNumber(given / 1e3, "%7.2f") + " given"
                                          : formatNumber(q.left_N / 1e3, "%7.2f") + "/" +
                                                formatNumber(q.right_N / 1e3, "%-7.2f");
    out << name << std::left << std::setw(15) << loads << std::right << "  " << ellipse << "  "
        << formatNumber(c.f11_N / 1e6, "%9.3f") << "  " << formatNumber(c.f22_N / 1e6, "%9.3f")
        << "  " << formatNumber(c.f23_N_m / 1e3, "%9.3f") << "  "
        << formatNumber(c.f33_N_m2 / 1e3, "%11.4f") << "  "
        << formatNumber(c.gravitational_stiffness_N_m / 1e3, "%13.2f") << "\n";
  }
}

}  // namespace

int runStabilityCommand(const std::vector<std::string>& words, std::ostream& out) {
  const Arguments args(words,
                       {"--engine", "--speeds", "--csv", "--mat", "--plane", "--weight-terms"});
  const TableOutput output(args);
  if (args.positional().size() != 1) throw UsageError("stability expects one MODEL file");
  const EngineKind kind = getEngine(args);
  const std::string plane_name = args.get("--plane", "lateral");
  if (plane_name != "lateral" && plane_name != "3d")
    throw UsageError("--plane: expected lateral or 3d (stability is the lateral motion's), got \"" +
                     plane_name + "\"");
  const Plane plane = parsePlane(plane_name);
  const SpeedRange range = args.has("--speeds") ? parseSpeeds(args.get("--speeds")) : SpeedRange();
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path);
  const WeightTerms weight = getWeightTerms(args);
  const VehicleLayout layout(vehicle, false, plane, weight);
  const LinearModel model(layout);  // its contact coefficients and size, for the header
  const std::unique_ptr<Engine> engine = makeEngine(kind, layout);
  const StateMatrixAtSpeed calc_a = [&](double v) { return engine->calcStateMatrix(v); };

  std::vector<LocusPoint> locus;
  for (int i = 0; i < range.count; ++i) {
    const double v = range.from_km_h + (range.to_km_h - range.from_km_h) * i / (range.count - 1);
    locus.push_back(calcLocusPoint(calc_a, v / kKmh));
  }
  const CriticalSpeed critical = findCriticalSpeed(calc_a, locus, kTolerance_km_h / kKmh);

  out << "railsim stability " << path << ": "
      << (plane == Plane::k3d ? "3d (vertical and lateral planes coupled)" : "lateral plane")
      << ", "
      << (kind == EngineKind::kSimbody ? "Simbody multibody model, linearized numerically"
                                       : "state-space model (hand-assembled)")
      << ", " << model.getNumFree() << " coordinates, weight terms: " << getWeightTermsName(weight)
      << "\n\n";
  writeContacts(out, model);
  out << "\nleast stable oscillatory mode (largest real part) at each speed\n"
         "  speed [km/h]      f [Hz]   damping ratio   modes\n";
  for (const LocusPoint& point : locus) {
    const LocusMode* m = point.getLeastStable();
    out << formatNumber(point.speed_m_s * kKmh, "%14.1f")
        << (m ? formatNumber(m->frequency_Hz, "%12.3f") : "           -")
        << (m ? formatNumber(m->damping_ratio + 0.0, "%16.4f") : "               -")
        << formatNumber(static_cast<double>(point.modes.size()), "%8.0f") << "\n";
  }
  out << "\n";
  if (critical.unstable_from_start)
    out << "unstable from the lowest speed, " << formatNumber(range.from_km_h, "%.1f")
        << " km/h (least stable mode at " << formatNumber(critical.frequency_Hz, "%.3f")
        << " Hz)\n";
  else if (critical.found)
    out << "critical speed: " << formatNumber(critical.speed_m_s * kKmh, "%.1f")
        << " km/h, hunting at " << formatNumber(critical.frequency_Hz, "%.3f")
        << " Hz (the least stable mode's damping crosses zero; bisection to 0.1 km/h)\n";
  else
    out << "stable up to " << formatNumber(range.to_km_h, "%.1f") << " km/h\n";
  if (output.isWanted()) output.write(formatCsv(locus), out);
  return 0;
}

}  // namespace railsim
