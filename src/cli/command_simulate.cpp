#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <memory>
#include <optional>
#include <ostream>
#include <set>
#include <sstream>

#include "analysis/spectrum.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/run_options.h"
#include "cli/table_output.h"
#include "cli/track_options.h"
#include "io/mat_file.h"
#include "io/time_history_csv.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/engine.h"
#include "run/plane.h"
#include "run/time_history.h"
#include "study/run_naming.h"
#include "track/track_profile.h"
#include "track/track_spectrum.h"

namespace railsim {
namespace {

// FILE for one speed; FILE with "_<speed>kmh" (to 0.1 km/h) before its extension for several.
std::string pathForSpeed(const std::string& path, double speed_m_s, bool several) {
  if (!several) return path;
  const size_t dot = path.find_last_of('.');
  const size_t slash = path.find_last_of('/');
  const bool has_extension =
      dot != std::string::npos && (slash == std::string::npos || dot > slash);
  const std::string suffix = "_" + getSpeedTag(speed_m_s);
  return has_extension ? path.substr(0, dot) + suffix + path.substr(dot) : path + suffix;
}

// The file of every speed for `base` (the --csv or --mat FILE; none when empty), checked before
// anything runs: distinct, and allowed to be written.
std::vector<std::string> planFiles(const std::string& base, const std::vector<double>& speeds) {
  std::vector<std::string> paths;
  if (base.empty()) return paths;
  std::set<std::string> seen;
  for (double speed : speeds) {
    paths.push_back(pathForSpeed(base, speed, speeds.size() > 1));
    if (!seen.insert(paths.back()).second)
      throw UsageError("--speed: two speeds are the same to 0.1 km/h and would share " +
                       paths.back());
    checkOutputPath(paths.back());
  }
  return paths;
}

void printSummary(const TimeHistory& history, std::ostream& out) {
  out << std::left << std::setw(32) << "channel" << std::right << std::setw(16) << "peak |x|"
      << std::setw(16) << "rms"
      << "\n";
  for (size_t c = 1; c < history.names.size(); ++c) {
    double peak = 0.0;
    for (double x : history.columns[c]) peak = std::max(peak, std::abs(x));
    out << std::left << std::setw(32) << history.names[c] << std::right << std::setw(16)
        << std::setprecision(6) << peak << std::setw(16) << calcRms(history.columns[c]) << "\n";
  }
}

// Every history into its files, all written before any is renamed into place: all speeds appear,
// or none.
void writeHistories(const std::vector<TimeHistory>& histories,
                    const std::vector<std::string>& csv_paths,
                    const std::vector<std::string>& mat_paths, std::ostream& out) {
  std::vector<std::unique_ptr<AtomicFile>> files;
  for (size_t i = 0; i < histories.size(); ++i) {
    if (!csv_paths.empty()) {
      files.push_back(std::make_unique<AtomicFile>(csv_paths[i]));
      writeTimeHistoryCsv(*files.back(), histories[i]);
    }
    if (!mat_paths.empty()) {
      files.push_back(std::make_unique<AtomicFile>(mat_paths[i]));
      writeMatFile(*files.back(), histories[i]);
    }
  }
  for (const auto& file : files) {
    file->commit();
    out << "wrote " << file->getPath() << "\n";
  }
}

// The lateral track of --plane lateral (--track) or 3d (--lateral-track; "none": straight and
// level): ERRI B176's alignment and cross-level, synthesized once from the seed and repeating with
// its period, the whole vehicle on it from the start. In 3d its streams are the seed's third and
// fourth, so that it is independent of a random vertical profile drawn from the seed's first.
LateralTrackInput makeLateralTrack(const Arguments& args, Plane plane) {
  const char* option = plane == Plane::kLateral ? "--track" : "--lateral-track";
  const std::string name = args.get(option, "ore-b176-low");
  if (plane == Plane::kLateral && name == "none")
    throw UsageError("--track: the lateral plane needs a track (ore-b176-low or ore-b176-high)");
  try {
    return makeLateralTrackInput(name, getProfileSynthesis(args), plane == Plane::k3d);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string(option) + ": " + e.what() +
                     (plane == Plane::k3d ? " (or none)" : ""));
  }
}

// --plane lateral|3d: runs of the lateral plane (on ERRI B176's alignment and cross-level) or of
// the coupled 3-D vehicle (the vertical plane's track and the lateral one), passive or controlled.
int simulatePlanes(const Arguments& args, Plane plane, EngineKind engine,
                   const SimulationOptions& options, const std::vector<double>& speeds,
                   const std::vector<std::string>& csv_paths,
                   const std::vector<std::string>& mat_paths, std::ostream& out) {
  const std::string plane_name = getPlaneName(plane);
  const std::optional<ControlOptions> control = getControlOptions(args);
  if (args.has("--substeps") && !control)
    throw UsageError("--substeps: an option of controlled runs (with --controller)");
  if (plane == Plane::kLateral) {
    for (const char* option : {"--modes", "--lead-in", "--track-scale", "--wavelength",
                               "--amplitude", "--height", "--ramp", "--lateral-track"})
      if (args.has(option))
        throw UsageError(std::string(option) +
                         ": not an option of the lateral plane (its track is ERRI B176's "
                         "alignment and cross-level, --track ore-b176-low|ore-b176-high, --seed, "
                         "--band)");
  }
  LoadOptions load;
  load.bending_modes = plane == Plane::k3d ? args.getInt("--modes", 0, 1, 10) : 0;
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, load);
  const WeightTerms weight = getWeightTerms(args);
  const VehicleLayout layout(vehicle, control.has_value(), plane, weight);
  const std::unique_ptr<Engine> runner = makeEngine(engine, layout);
  try {
    checkSimulationOptions(options, layout.getChannels().size());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--duration, --dt, --accuracy: ") + e.what());
  }
  const LateralTrackInput lateral = makeLateralTrack(args, plane);
  std::optional<TrackInput> vertical;
  if (plane == Plane::k3d) {
    vertical = makeTrackInput(args, vehicle);
    for (double speed : speeds) try {
        checkTrackCovers(*vertical, speed, options.duration_s);
      } catch (const std::invalid_argument& e) {
        throw UsageError(std::string("--track: ") + e.what());
      }
  }
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  const double front_start =
      offsets.empty() ? 0.0 : *std::max_element(offsets.begin(), offsets.end());
  const NoExcitation level;
  std::vector<TimeHistory> histories;
  for (double speed : speeds) {
    std::optional<ProfileExcitation> z, a, c;
    TrackExcitation track;
    track.speed_m_s = speed;
    if (vertical) {
      track.vertical = &z.emplace(vertical->profile, speed, offsets, vertical->front_start_m);
    }
    if (lateral.alignment) {
      track.alignment = &a.emplace(lateral.alignment, speed, offsets, front_start);
      track.cross_level = &c.emplace(lateral.cross_level, speed, offsets, front_start);
    }
    histories.push_back(runner->simulate(track, options, control ? &*control : nullptr));
    std::vector<std::string>& notes = histories.back().notes;
    notes = {"railsim simulate " + path, "plane=" + plane_name,
             std::string("weight_terms=") + getWeightTermsName(weight),
             std::string("engine=") + getEngineName(engine),
             "speed_km_h=" + formatNumber(speed * 3.6)};
    if (vertical) notes.push_back("track=" + args.get("--track", "harmonic") + " (vertical)");
    notes.push_back(lateral.alignment
                        ? "lateral_track=" + lateral.name + " alignment and cross-level"
                        : "lateral_track=none (straight and level)");
    notes.push_back("seed=" + args.get("--seed", "1"));
    if (engine == EngineKind::kSimbody)
      notes.push_back("accuracy=" + formatNumber(options.accuracy));
    if (control)
      for (const std::string& line : describeControl(*control, vehicle)) notes.push_back(line);
  }
  for (size_t i = 0; i < speeds.size(); ++i) {
    out << "railsim simulate " << path << ": "
        << (plane == Plane::k3d ? "3d (vertical and lateral planes coupled)" : "lateral plane")
        << ", " << getEngineName(engine) << " engine, " << formatNumber(speeds[i] * 3.6)
        << " km/h, " << histories[i].getNumSamples() << " samples over " << options.duration_s
        << " s\n";
    for (const std::string& note : histories[i].notes)
      if (note.rfind("railsim", 0) != 0) out << "  " << note << "\n";
    out << "\n";
    printSummary(histories[i], out);
    out << "\n";
  }
  writeHistories(histories, csv_paths, mat_paths, out);
  return 0;
}

}  // namespace

int runSimulateCommand(const std::vector<std::string>& words, std::ostream& out) {
  std::set<std::string> known = {"--engine", "--duration", "--dt",           "--accuracy",
                                 "--modes",  "--csv",      "--substeps",     "--max-wall",
                                 "--mat",    "--plane",    "--weight-terms", "--lateral-track"};
  known.insert(std::begin(kNamedTrackOptions), std::end(kNamedTrackOptions));
  known.insert(std::begin(kRunTrackOptions), std::end(kRunTrackOptions));
  known.insert(std::begin(kControlOptions), std::end(kControlOptions));
  const Arguments args(words, known);
  if (args.positional().size() != 1) throw UsageError("simulate expects one MODEL file");
  const EngineKind engine = getEngine(args);
  SimulationOptions options;
  options.duration_s = args.getPositive("--duration", 5.0, 1e7);
  options.output_interval_s = args.getPositive("--dt", 1e-3, 1.0);
  options.accuracy = args.getPositive("--accuracy", options.accuracy, 0.1);
  options.substeps = args.getInt("--substeps", options.substeps, 1, 1000);
  options.wall_budget_s = args.getPositive("--max-wall", 0.0, 1e7);
  const std::vector<double> speeds = getSpeeds(args);
  const TableOutput output(args);
  const std::vector<std::string> csv_paths = planFiles(output.getCsvPath(), speeds);
  const std::vector<std::string> mat_paths = planFiles(output.getMatPath(), speeds);
  const std::string plane_name = args.get("--plane", "vertical");
  Plane plane = Plane::kVertical;
  try {
    plane = parsePlane(plane_name);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--plane: ") + e.what());
  }
  if (plane != Plane::kVertical)
    return simulatePlanes(args, plane, engine, options, speeds, csv_paths, mat_paths, out);
  if (args.has("--weight-terms"))
    throw UsageError(
        "--weight-terms: the vertical plane's engines are the thesis's model, "
        "without them (an option of --plane lateral and 3d)");
  if (args.has("--lateral-track"))
    throw UsageError("--lateral-track: an option of --plane 3d (the vertical plane has none)");
  LoadOptions load;
  load.bending_modes = args.getInt("--modes", 0, 1, 10);
  const std::string& path = args.positional()[0];
  const VehicleDescription vehicle = loadVehicle(path, load);
  const std::optional<ControlOptions> control = getControlOptions(args);

  const std::unique_ptr<Engine> runner =
      makeEngine(engine, VehicleLayout(vehicle, control.has_value()));
  try {
    checkSimulationOptions(options, runner->getLayout().getChannels().size());
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--duration, --dt, --accuracy: ") + e.what());
  }
  // One profile for every speed: a random one is synthesized once, from the seed.
  const TrackInput track = makeTrackInput(args, vehicle);
  for (double speed : speeds) try {
      checkTrackCovers(track, speed, options.duration_s);
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("--track: ") + e.what());
    }

  // Run every speed before writing anything, so that a failure leaves no partial output.
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  std::vector<TimeHistory> histories;
  // On a terminal, the simulated time reached, on one line of stderr.
  const bool terminal = ::isatty(STDERR_FILENO);
  for (double speed : speeds) {
    const ProfileExcitation excitation(track.profile, speed, offsets, track.front_start_m);
    if (terminal)
      options.on_progress = [&](double t) {
        std::fprintf(stderr, "\r  %s km/h: %.1f of %g s (%.0f %%)   ",
                     formatNumber(speed * 3.6).c_str(), t, options.duration_s,
                     100 * t / options.duration_s);
      };
    try {
      histories.push_back(runner->simulate(excitation, options, control ? &*control : nullptr));
    } catch (...) {
      if (terminal) std::fprintf(stderr, "\r\033[K");  // the message starts its own line
      throw;
    }
    if (terminal) std::fprintf(stderr, "\r\033[K");  // the progress line cleared
    if (control) {
      histories.back().notes = {"railsim simulate " + path,
                                std::string("engine=") + getEngineName(engine),
                                "speed_km_h=" + std::to_string(std::lround(speed * 3.6))};
      if (engine == EngineKind::kSimbody)
        histories.back().notes.push_back("accuracy=" + formatNumber(options.accuracy));
      else
        histories.back().notes.push_back("substeps=" + std::to_string(options.substeps));
      for (const std::string& line : describeControl(*control, vehicle))
        histories.back().notes.push_back(line);
    }
  }
  for (size_t i = 0; i < speeds.size(); ++i) {
    out << "railsim simulate " << path << ": " << getEngineName(engine) << " engine, "
        << std::lround(speeds[i] * 3.6) << " km/h, " << histories[i].getNumSamples()
        << " samples over " << options.duration_s << " s\n";
    for (const std::string& note : histories[i].notes)
      if (note.rfind("railsim", 0) != 0) out << "  " << note << "\n";
    out << "\n";
    printSummary(histories[i], out);
    out << "\n";
  }
  writeHistories(histories, csv_paths, mat_paths, out);
  return 0;
}

}  // namespace railsim
