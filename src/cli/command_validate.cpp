// railsim validate: the Simbody engine against the state-space model, three ways (eigenvalues,
// harmonic steady state, time histories), with pass/fail limits; exit status 0 only if all hold.
// With --controller, the two controlled engines against each other on a random track. With
// --plane lateral|3d, the Simbody vehicle against the one linear model (eigenvalues at three
// speeds, histories in the small-amplitude limit), passive or controlled.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <memory>
#include <optional>
#include <ostream>
#include <sstream>

#include "analysis/engine_comparison.h"
#include "analysis/frequency_response.h"
#include "analysis/modal_analysis.h"
#include "analysis/spectrum.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/run_options.h"
#include "model/model_loader.h"
#include "run/engine.h"
#include "run/plane.h"
#include "run/sampled_control.h"
#include "statespace/state_space_model.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

namespace railsim {
namespace {

constexpr double kSpeed_m_s = 100.0 / 3.6;

std::string scientific(double value) {
  std::ostringstream text;
  text << std::scientific << std::setprecision(2) << value;
  return text.str();
}

const char* verdict(bool pass) {
  return pass ? "PASS" : "FAIL";
}

// Eigenvalues of both engines, side by side.
bool checkEigenvalues(const StateSpaceModel& model, const VehicleDescription& vehicle,
                      const Eigen::MatrixXd& a_simbody, std::ostream& out) {
  const std::vector<Mode> modes = calcModes(model, vehicle);
  const std::vector<EigenvalueMatch> matches =
      matchEigenvalues(model.getA().eigenvalues(), a_simbody.eigenvalues());
  out << "Eigenvalues [1/s]: state-space model | Simbody, linearized numerically\n";
  double worst = 0.0;
  for (const Mode& mode : modes) {
    const auto it = std::min_element(matches.begin(), matches.end(), [&](auto& l, auto& r) {
      return std::abs(l.reference - mode.eigenvalue) < std::abs(r.reference - mode.eigenvalue);
    });
    worst = std::max(worst, it->relative_difference);
    out << "  " << std::left << std::setw(36) << mode.name << std::right << std::fixed
        << std::setprecision(6) << std::setw(12) << it->reference.real() << std::showpos
        << std::setw(13) << it->reference.imag() << "j" << std::noshowpos << " |" << std::setw(12)
        << it->nearest.real() << std::showpos << std::setw(13) << it->nearest.imag() << "j"
        << std::noshowpos << "   rel. diff " << scientific(it->relative_difference) << "\n";
  }
  out << "  largest relative difference " << scientific(worst) << " (limit "
      << scientific(ValidateLimits::kEigenvalue)
      << "): " << verdict(worst <= ValidateLimits::kEigenvalue) << "\n\n";
  return worst <= ValidateLimits::kEigenvalue;
}

// Excitation frequencies: 0.5 Hz, every oscillatory mode between 0.5 and 30 Hz, and 30 Hz.
constexpr double kMaxSettle_s = 600.0;

std::vector<double> pickFrequencies(const std::vector<Mode>& modes) {
  std::vector<double> f = {0.5, 30.0};
  for (const Mode& m : modes) {
    const double hz = m.damped_angular_frequency_rad_s / (2 * M_PI);
    if (m.oscillatory && hz > 0.5 && hz < 30.0) f.push_back(hz);
  }
  std::sort(f.begin(), f.end());
  f.erase(std::unique(f.begin(), f.end(), [](double a, double b) { return b - a < 1e-3 * b; }),
          f.end());
  return f;
}

// Simbody's steady-state amplitudes (after the slowest mode has decayed by 1e-4) against the
// state-space frequency response. A coordinate's difference is relative to its own amplitude, or
// to 1e-3 of the largest of its kind (metres, radians, modal) when it is smaller than that.
bool checkHarmonics(const StateSpaceModel& model, const VehicleDescription& vehicle,
                    std::ostream& out) {
  const std::vector<Mode> modes = calcModes(model, vehicle);
  double slowest_decay = INFINITY;
  for (const Mode& m : modes) slowest_decay = std::min(slowest_decay, -m.eigenvalue.real());
  const double settle_s = std::log(1e4) / slowest_decay;
  // A mode that does not decay (a body without suspension, an undamped one) has no steady state.
  if (!(settle_s > 0.0 && settle_s <= kMaxSettle_s))
    throw std::invalid_argument("validate: the slowest mode decays at " +
                                formatNumber(std::max(0.0, slowest_decay)) +
                                " 1/s, too slowly for a steady-state comparison (at least " +
                                formatNumber(std::log(1e4) / kMaxSettle_s) +
                                " 1/s is needed); every body needs suspension with damping");
  const std::vector<Coordinate>& free = model.getFreeCoordinates();
  out << "Harmonic steady state at 100 km/h, 1 mm track amplitude (settled " << std::fixed
      << std::setprecision(1) << settle_s << " s): amplitudes, Simbody vs state-space FRF\n";
  out << "  " << std::setw(8) << "f [Hz]" << std::setw(16) << "wavelength [m]"
      << "   " << std::left << std::setw(22) << "worst coordinate" << std::right << std::setw(14)
      << "|x| [FRF]" << std::setw(12) << "rel. diff"
      << "\n";
  double worst_all = 0.0;
  for (double f : pickFrequencies(modes)) {
    const double omega = 2 * M_PI * f, wavelength = kSpeed_m_s / f;
    const auto profile = std::make_shared<HarmonicProfile>(wavelength, 1e-3);
    const ProfileExcitation track(profile, kSpeed_m_s, calcWheelsetOffsets(vehicle));
    const Eigen::VectorXcd v0 = calcHarmonicResponse(
        model, omega, calcHarmonicWheelsetPhasors(track.getStartPositions(), wavelength, 1e-3));

    SimulationOptions options;
    const double period = 1.0 / f;
    options.output_interval_s = period / 40.0;
    options.duration_s = (std::ceil(settle_s / period) + std::max(4.0, std::ceil(f))) * period;
    options.accuracy = ValidateLimits::kHarmonicAccuracy;
    const TimeHistory history =
        makeEngine(EngineKind::kSimbody, VehicleLayout(vehicle))->simulate(track, options);
    std::vector<double> t;
    const size_t first = static_cast<size_t>(std::ceil(settle_s / options.output_interval_s));
    t.assign(history.columns[0].begin() + first, history.columns[0].end());

    std::vector<double> amplitude_ss(free.size()), amplitude_sb(free.size());
    std::map<Coordinate::Kind, double> largest;
    for (size_t k = 0; k < free.size(); ++k) {
      amplitude_ss[k] = std::abs(v0(model.displacementOffset() + k));
      const std::vector<double>& column = history.columns[history.findChannel(free[k].name)];
      amplitude_sb[k] = std::abs(fitPhasor(t, {column.begin() + first, column.end()}, omega));
      largest[free[k].kind] = std::max(largest[free[k].kind], amplitude_ss[k]);
    }
    double worst = 0.0;
    size_t worst_k = 0;
    for (size_t k = 0; k < free.size(); ++k) {
      const double scale = std::max(amplitude_ss[k], 1e-3 * largest[free[k].kind]);
      const double diff = scale > 0 ? std::abs(amplitude_sb[k] - amplitude_ss[k]) / scale : 0.0;
      if (diff >= worst) worst = diff, worst_k = k;
    }
    worst_all = std::max(worst_all, worst);
    out << "  " << std::setw(8) << std::setprecision(3) << f << std::setw(16) << wavelength << "   "
        << std::left << std::setw(22) << free[worst_k].name << std::right << std::setw(14)
        << scientific(amplitude_ss[worst_k]) << std::setw(12) << scientific(worst) << "\n";
  }
  out << "  largest relative difference " << scientific(worst_all) << " (limit "
      << scientific(ValidateLimits::kHarmonic)
      << "): " << verdict(worst_all <= ValidateLimits::kHarmonic) << "\n\n";
  return worst_all <= ValidateLimits::kHarmonic;
}

// Both engines' time histories for the same inputs, every channel against its peak.
bool checkHistories(const StateSpaceModel& model, const VehicleDescription& vehicle,
                    std::ostream& out) {
  struct Input {
    const char* name;
    std::shared_ptr<const TrackProfile> profile;
    double duration_s;
  };
  const Input inputs[] = {
      {"step 1 mm over 1 m", std::make_shared<StepProfile>(1e-3, 1.0, 0.1 * kSpeed_m_s), 4.0},
      {"24 sines 0.5-60 Hz",
       std::make_shared<SumOfSinesProfile>(
           SumOfSinesProfile::makeBroadband(kSpeed_m_s / 0.5, kSpeed_m_s / 60.0, 24, 2e-3)),
       2.0}};
  out << "Time histories at 100 km/h, sampled every 1 ms: max |Simbody - state-space| / peak\n";
  double worst_all = 0.0;
  for (const Input& input : inputs) {
    const ProfileExcitation track(input.profile, kSpeed_m_s, calcWheelsetOffsets(vehicle));
    SimulationOptions options;
    options.duration_s = input.duration_s;
    options.accuracy = ValidateLimits::kHistoryAccuracy;
    const TimeHistory reference =
        makeEngine(EngineKind::kStateSpace, model.getLayout())->simulate(track, options);
    const TimeHistory other =
        makeEngine(EngineKind::kSimbody, model.getLayout())->simulate(track, options);
    const std::vector<ChannelDifference> diffs = compareHistories(reference, other);
    const auto worst = std::max_element(diffs.begin(), diffs.end(), [](auto& l, auto& r) {
      return l.relative_difference < r.relative_difference;
    });
    worst_all = std::max(worst_all, worst->relative_difference);
    out << "  " << std::left << std::setw(22) << input.name << " worst channel " << std::setw(24)
        << worst->channel << std::right << " peak " << scientific(worst->peak) << "  rel. diff "
        << scientific(worst->relative_difference) << "\n";
  }
  out << "  largest relative difference " << scientific(worst_all) << " (limit "
      << scientific(ValidateLimits::kHistory)
      << "): " << verdict(worst_all <= ValidateLimits::kHistory) << "\n\n";
  return worst_all <= ValidateLimits::kHistory;
}

// The largest relative difference of `reference` and `other` over every channel, printed.
double printWorstChannel(const TimeHistory& reference, const TimeHistory& other, double limit,
                         const char* what, std::ostream& out) {
  const std::vector<ChannelDifference> diffs = compareHistories(reference, other);
  const auto worst = std::max_element(diffs.begin(), diffs.end(), [](auto& l, auto& r) {
    return l.relative_difference < r.relative_difference;
  });
  out << "  " << what << ": worst channel " << worst->channel << ", peak "
      << scientific(worst->peak) << ", max |Simbody - state-space| / peak "
      << scientific(worst->relative_difference) << " (limit " << scientific(limit)
      << "): " << verdict(worst->relative_difference <= limit) << "\n";
  return worst->relative_difference;
}

// The controlled limit on the coordinates' RMS, printed; true when it holds.
bool printCoordinateRms(const VehicleLayout& layout, const TimeHistory& reference,
                        const TimeHistory& other, std::ostream& out) {
  std::vector<std::string> coordinates;
  for (const Coordinate& c : layout.getFreeCoordinates()) coordinates.push_back(c.name);
  const RmsDifference rms = findWorstRmsDifference(reference, other, coordinates);
  out << "  coordinate RMS: worst " << rms.channel << ", relative difference "
      << scientific(rms.relative_difference) << " (limit "
      << scientific(ValidateLimits::kControlledRms)
      << "): " << verdict(rms.relative_difference <= ValidateLimits::kControlledRms) << "\n";
  return rms.relative_difference <= ValidateLimits::kControlledRms;
}

// Both controlled engines on the same random track: every channel's history against its peak and
// every coordinate's RMS (the controller sees each engine's own measurements, so a difference
// that flipped a switching decision would show here).
constexpr double kControlledSpeed_m_s = 130.0 / 3.6;

bool checkControlledHistories(const VehicleDescription& vehicle, const ControlOptions& control,
                              std::ostream& out) {
  const VehicleLayout layout(vehicle, true);
  const auto profile = makeRandomTrack(findTrackSpectrum("ore-b176-low"), ProfileSynthesis{});
  const ProfileExcitation track(profile, kControlledSpeed_m_s, calcWheelsetOffsets(vehicle));
  SimulationOptions options;
  options.duration_s = 10.0;
  options.accuracy = ValidateLimits::kControlledAccuracy;
  const TimeHistory reference =
      makeEngine(EngineKind::kStateSpace, layout)->simulate(track, options, &control);
  const TimeHistory other =
      makeEngine(EngineKind::kSimbody, layout)->simulate(track, options, &control);
  out << "Controlled engines, \"" << control.plugin->getName() << "\" at K_PC " << control.kpc
      << ", sampled every " << control.sample_time_s * 1e3
      << " ms: ORE B176 low (seed 1), 130 km/h, 10 s, recorded every 1 ms\n";
  const bool history_ok =
      printWorstChannel(reference, other, ValidateLimits::kControlledHistory, "time histories",
                        out) <= ValidateLimits::kControlledHistory;
  const bool rms_ok = printCoordinateRms(layout, reference, other, out);
  out << "\n";
  return history_ok && rms_ok;
}

// --plane lateral|3d: the Simbody vehicle against the one linear model in the small-amplitude
// limit, where its exact kinematics meet the linear model's (their second-order difference grows
// with the amplitude: docs/validation.md). Eigenvalues at three speeds; time histories on a
// track with every irregularity of the plane at 1 um (alignment 2 um, cross-level 1 urad) at
// 100 km/h; with a controller, both controlled engines on it.
constexpr double kPlaneAmplitude_m = 1e-6;

struct PlaneTrack {
  PlaneTrack(const VehicleDescription& vehicle, Plane plane, double speed_m_s)
      : vertical(std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(
                     speed_m_s / 0.5, speed_m_s / 60.0, 24, kPlaneAmplitude_m)),
                 speed_m_s, calcWheelsetOffsets(vehicle)),
        alignment(std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(
                      speed_m_s / 0.4, speed_m_s / 20.0, 17, 2 * kPlaneAmplitude_m)),
                  speed_m_s, calcWheelsetOffsets(vehicle)),
        cross_level(std::make_shared<SumOfSinesProfile>(SumOfSinesProfile::makeBroadband(
                        speed_m_s / 0.45, speed_m_s / 25.0, 19, kPlaneAmplitude_m)),
                    speed_m_s, calcWheelsetOffsets(vehicle)) {
    track.vertical = hasVerticalMotion(plane) ? &vertical : nullptr;
    track.alignment = &alignment;
    track.cross_level = &cross_level;
    track.speed_m_s = speed_m_s;
  }
  ProfileExcitation vertical, alignment, cross_level;
  TrackExcitation track;
};

bool validatePlane(const VehicleDescription& vehicle, Plane plane,
                   const std::optional<ControlOptions>& control, std::ostream& out) {
  const char* plane_name = getPlaneName(plane);
  const VehicleLayout passive(vehicle, false, plane);
  bool pass = true;
  if (!control) {
    const std::unique_ptr<Engine> linear = makeEngine(EngineKind::kStateSpace, passive);
    const std::unique_ptr<Engine> simbody = makeEngine(EngineKind::kSimbody, passive);
    out << "Eigenvalues [1/s]: the linear model against Simbody linearized numerically\n";
    for (double speed_kmh : {50.0, 100.0, 200.0}) {
      const std::vector<EigenvalueMatch> matches =
          matchEigenvalues(linear->calcStateMatrix(speed_kmh / 3.6).eigenvalues(),
                           simbody->calcStateMatrix(speed_kmh / 3.6).eigenvalues());
      const auto worst = std::max_element(matches.begin(), matches.end(), [](auto& l, auto& r) {
        return l.relative_difference < r.relative_difference;
      });
      pass = pass && worst->relative_difference <= ValidateLimits::kEigenvalue;
      out << "  " << std::setw(5) << formatNumber(speed_kmh) << " km/h: " << matches.size()
          << " eigenvalues (Im >= 0), worst " << std::fixed << std::setprecision(4)
          << worst->reference.real() << std::showpos << worst->reference.imag() << "j"
          << std::noshowpos << std::defaultfloat << ", relative difference "
          << scientific(worst->relative_difference) << " (limit "
          << scientific(ValidateLimits::kEigenvalue)
          << "): " << verdict(worst->relative_difference <= ValidateLimits::kEigenvalue) << "\n";
    }
    out << "\n";
  }
  const PlaneTrack input(vehicle, plane, kSpeed_m_s);
  SimulationOptions options;
  options.duration_s = control ? 4.0 : 2.0;
  options.amplitude_scale_m = kPlaneAmplitude_m;
  options.accuracy =
      control ? ValidateLimits::kControlledAccuracy : ValidateLimits::kHistoryAccuracy;
  const VehicleLayout layout(vehicle, control.has_value(), plane);
  const ControlOptions* c = control ? &*control : nullptr;
  const TimeHistory reference =
      makeEngine(EngineKind::kStateSpace, layout)->simulate(input.track, options, c);
  const TimeHistory other =
      makeEngine(EngineKind::kSimbody, layout)->simulate(input.track, options, c);
  out << "Time histories, " << plane_name << ", 100 km/h, every irregularity of the plane at 1 um "
      << "(alignment 2 um, cross-level 1 urad), " << formatNumber(options.duration_s)
      << " s, every 1 ms"
      << (control ? ", controller \"" + control->plugin->getName() + "\"" : std::string()) << "\n";
  const double limit = control ? ValidateLimits::kControlledHistory : ValidateLimits::kHistory;
  pass = printWorstChannel(reference, other, limit, "every channel", out) <= limit && pass;
  if (control) pass = printCoordinateRms(layout, reference, other, out) && pass;
  out << "\n";
  return pass;
}

}  // namespace

int runValidateCommand(const std::vector<std::string>& words, std::ostream& out) {
  std::set<std::string> known = {"--modes", "--plane"};
  known.insert(std::begin(kControlOptions), std::end(kControlOptions));
  const Arguments args(words, known);
  if (args.positional().size() != 1) throw UsageError("validate expects one MODEL file");
  LoadOptions options;
  options.bending_modes = args.getInt("--modes", 0, 1, 10);
  Plane plane = Plane::kVertical;
  try {
    plane = parsePlane(args.get("--plane", "vertical"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--plane: ") + e.what());
  }
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, options);
  if (plane != Plane::kVertical) {
    const std::optional<ControlOptions> control = getControlOptions(args);
    // A model the plane cannot take, or a controller it cannot run: nothing printed.
    const VehicleLayout layout(vehicle, control.has_value(), plane);
    if (control) SampledControl(layout, *control, 1e-3);
    out << "railsim validate " << path << ": " << getPlaneName(plane)
        << (control ? ", the controlled engines against each other"
                    : ", Simbody engine against the linear model")
        << " in the small-amplitude limit\n\n";
    const bool pass = validatePlane(vehicle, plane, control, out);
    out << "validate: " << verdict(pass) << "\n";
    return pass ? 0 : 1;
  }
  if (const std::optional<ControlOptions> control = getControlOptions(args)) {
    SampledControl(VehicleLayout(vehicle, true), *control, 1e-3);  // refused before any output
    out << "railsim validate " << path << ": the controlled engines against each other\n\n";
    const bool pass = checkControlledHistories(vehicle, *control, out);
    out << "validate: " << verdict(pass) << "\n";
    return pass ? 0 : 1;
  }
  const StateSpaceModel model(vehicle);
  out << "railsim validate " << path << ": Simbody engine against the state-space model, "
      << model.getNumFree() << " free coordinates, " << model.getNumAirSpringStates()
      << " air-spring states\n\n";
  const bool eigen_ok = checkEigenvalues(
      model, vehicle, makeEngine(EngineKind::kSimbody, model.getLayout())->calcStateMatrix(), out);
  const bool harmonic_ok = checkHarmonics(model, vehicle, out);
  const bool history_ok = checkHistories(model, vehicle, out);
  const bool pass = eigen_ok && harmonic_ok && history_ok;
  out << "validate: " << verdict(pass) << "\n";
  return pass ? 0 : 1;
}

}  // namespace railsim
