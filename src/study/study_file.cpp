#include "study/study_file.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "model/model_error.h"
#include "study/run_naming.h"
#include "study/toml_reader.h"
#include "track/track_spectrum.h"

namespace railsim {

std::string resolveStudyPath(const std::string& study_path, const std::string& relative) {
  const std::filesystem::path p(relative);
  if (p.is_absolute()) return relative;
  return (std::filesystem::path(study_path).parent_path() / p).lexically_normal().string();
}

namespace {

TrackRequest readTrack(const TableReader& reader, const std::string& study_path) {
  reader.checkKeys({"spectrum", "file", "seed", "band_m", "scale", "lead_in_m"});
  TrackRequest track;
  if (reader.has("spectrum") == reader.has("file"))
    reader.fail(nullptr, "spectrum",
                "give either spectrum (" + listTrackSpectra() + ") or file (a measured .csv)");
  if (reader.has("spectrum")) {
    track.track = reader.getString("spectrum", "");
    if (!isRandomTrack(track.track))
      reader.fail(reader.find("spectrum"), "spectrum",
                  "expected one of " + listTrackSpectra() + ", got \"" + track.track + "\"");
  } else {
    track.track = resolveStudyPath(study_path, reader.getString("file", ""));
    if (!isMeasuredTrack(track.track))
      reader.fail(reader.find("file"), "file", "expected a .csv file");
    for (const char* key : {"seed", "band_m", "scale"})
      if (reader.has(key))
        reader.fail(reader.find(key), key, "is for a spectrum, not a measured file");
  }
  track.seed = static_cast<unsigned>(reader.getInteger("seed", 1, 0, 2147483647));
  const std::vector<double> band = reader.getPositiveList("band_m", 1e5, false);
  if (!band.empty()) {
    if (band.size() != 2 || !(band[0] < band[1]) || band[0] < 0.01)
      reader.fail(reader.find("band_m"), "band_m",
                  "expected [SHORTEST, LONGEST] wavelengths in m, 0.01 <= SHORTEST < LONGEST");
    track.shortest_wavelength_m = band[0];
    track.longest_wavelength_m = band[1];
  }
  track.scale = reader.getNumber("scale", 1.0, 0.0, 1e3);
  if (reader.has("lead_in_m")) track.lead_in_m = reader.getNumber("lead_in_m", 1.0, 0.0, 1e4);
  return track;
}

// One [[run]] entry: one run, or one per K_PC value of a sweep.
// SampledControl checks these too, in command-line terms; here they name the study's keys.
void readRun(const TableReader& reader, int entry, double output_interval_s,
             std::vector<StudyRun>& runs) {
  reader.checkKeys({"label", "controller", "kpc", "sample_time_s", "acceleration_filter_Hz",
                    "time_constant_s", "parameters"});
  ControlRequest request;
  request.controller = reader.getString("controller", "", true);
  if (request.controller == "passive")
    reader.fail(reader.find("controller"), "controller",
                "the passive run is always made (it is the reference); list controllers only");
  request.sample_time_s = output_interval_s;  // the study file's default
  for (const ControlOptionSpec& spec : kControlOptionSpecs) {
    if (!reader.has(spec.key)) continue;
    if (spec.option == ControlOption::kKpc) continue;  // one value or a list: below
    setControlOption(request, spec.option,
                     reader.getNumber(spec.key, 0.0, spec.min, spec.max, spec.min_closed));
  }
  try {
    checkControlRequest(request, output_interval_s,
                        [](ControlOption option) { return getControlOptionSpec(option).key; });
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::string key = what.substr(0, what.find(':'));
    reader.fail(reader.find(key), key, what.substr(what.find(':') + 2));
  }
  if (const toml::table* parameters = reader.getTable("parameters"))
    for (const auto& [key, node] : *parameters) {
      const TableReader p(reader.getPath(), *parameters, "run.parameters.");
      const double value = p.toNumber(&node, std::string(key.str()));
      if (std::abs(value) > kMaxControllerParameter)
        p.fail(&node, std::string(key.str()),
               "expected a magnitude up to " + formatNumber(kMaxControllerParameter));
      request.parameters[std::string(key.str())] = value;
    }
  const ControlOptionSpec& kpc_spec = getControlOptionSpec(ControlOption::kKpc);
  std::vector<double> kpcs = reader.getPositiveList(kpc_spec.key, kpc_spec.max, false);
  if (kpcs.empty()) kpcs.push_back(request.kpc);
  const std::string label = reader.getString("label", request.controller);
  for (double kpc : kpcs) {
    StudyRun run;
    run.control = request;
    run.control->kpc = kpc;
    run.label = label + (kpcs.size() > 1 ? " K_PC " + formatNumber(kpc) : "");
    run.entry = entry;
    run.line = reader.getLine();
    runs.push_back(std::move(run));
  }
}

}  // namespace

StudyDescription loadStudy(const std::string& path) {
  const toml::table root = parseTomlFile(path, "study file");
  const TableReader reader(path, root, "");
  reader.checkKeys({"title", "vehicle", "bending_modes", "engine", "speeds_km_h", "duration_s",
                    "settle_s", "output_interval_s", "accuracy", "substeps", "histories",
                    "psd_segment", "sperling", "track", "run", "plane", "lateral_track",
                    "weight_terms"});
  StudyDescription study;
  study.path = path;
  study.title = reader.getString("title", std::filesystem::path(path).stem().string());
  study.vehicle_path = resolveStudyPath(path, reader.getString("vehicle", "", true));
  study.bending_modes = static_cast<int>(reader.getInteger("bending_modes", 0, 1, 10));
  if (reader.has("engine")) {
    try {
      study.engine = parseEngineKind(reader.getString("engine", ""));
    } catch (const std::invalid_argument& e) {
      reader.fail(reader.find("engine"), "engine", e.what());
    }
  }
  for (double v : reader.getPositiveList("speeds_km_h", 1000.0, true))
    study.speeds_m_s.push_back(v / 3.6);
  SimulationOptions& sim = study.simulation;
  sim.duration_s = reader.getNumber("duration_s", 60.0, 0.0, 3600.0);
  sim.output_interval_s = reader.getNumber("output_interval_s", 1e-3, 0.0, 0.1);
  // Faults of the two together are named at the interval when it is given, else at the duration.
  const std::string sampling = reader.has("output_interval_s") ? "output_interval_s" : "duration_s";
  if (sim.output_interval_s * 16 > sim.duration_s)
    reader.fail(reader.find(sampling), sampling,
                "expected at least 16 samples of output_interval_s (" +
                    formatNumber(sim.output_interval_s) + " s) over duration_s (" +
                    formatNumber(sim.duration_s) + " s)");
  sim.accuracy = reader.getNumber("accuracy", sim.accuracy, 0.0, 0.1);
  try {
    checkSimulationOptions(sim, 1);  // what the engines will ask, before any run
  } catch (const std::invalid_argument& e) {
    reader.fail(reader.find(sampling), sampling, e.what());
  }
  sim.substeps = static_cast<int>(reader.getInteger("substeps", sim.substeps, 1, 1000));
  study.settle_s =
      reader.getNumber("settle_s", std::min(5.0, sim.duration_s / 2), 0.0, sim.duration_s, true);
  if (study.settle_s > sim.duration_s - 16 * sim.output_interval_s)
    reader.fail(reader.find("settle_s"), "settle_s",
                "leaves fewer than 16 samples before duration_s");
  const std::string histories = reader.getString("histories", "table");
  if (histories == "none")
    study.histories = HistoryOutput::kNone;
  else if (histories == "table")
    study.histories = HistoryOutput::kTable;
  else if (histories == "all")
    study.histories = HistoryOutput::kAll;
  else
    reader.fail(reader.find("histories"), "histories", "expected none, table or all");
  study.psd_segment = static_cast<size_t>(reader.getInteger("psd_segment", 4096, 16, 1 << 24));
  if (reader.has("sperling")) {
    try {
      study.sperling = parseSperlingMethod(reader.getString("sperling", ""));
    } catch (const std::invalid_argument& e) {
      reader.fail(reader.find("sperling"), "sperling", e.what());
    }
  }

  const toml::table* track = reader.getTable("track");
  if (!track) reader.fail(nullptr, "track", "missing (a [track] table)");
  study.track = readTrack(TableReader(path, *track, "track."), path);
  if (reader.has("plane")) {
    const std::string plane = reader.getString("plane", "");
    if (plane != "vertical" && plane != "3d")
      reader.fail(reader.find("plane"), "plane",
                  "expected vertical or 3d (a study of the lateral plane alone is not there "
                  "yet: railsim simulate --plane lateral), got \"" +
                      plane + "\"");
    study.plane = parsePlane(plane);
  }
  for (const char* key : {"lateral_track", "weight_terms"})
    if (study.plane == Plane::kVertical && reader.has(key))
      reader.fail(reader.find(key), key, "is for plane = \"3d\"");
  study.lateral_track = reader.getString("lateral_track", study.lateral_track);
  try {
    if (study.lateral_track != "none") findLateralTrackSpectrum(study.lateral_track);
  } catch (const std::invalid_argument& e) {
    reader.fail(reader.find("lateral_track"), "lateral_track",
                std::string(e.what()) + " (or none)");
  }
  if (reader.has("weight_terms")) {
    try {
      study.weight = parseWeightTerms(reader.getString("weight_terms", ""));
    } catch (const std::invalid_argument& e) {
      reader.fail(reader.find("weight_terms"), "weight_terms", e.what());
    }
  }

  study.runs.push_back({"Passive", std::nullopt, -1, 0});
  int entry = 0;
  for (const toml::table* run : reader.getTableArray("run", false))
    readRun(TableReader(path, *run, "run."), entry++, sim.output_interval_s, study.runs);
  // Each run and speed names its own files.
  std::set<std::string> slugs, tags;
  for (const StudyRun& run : study.runs) {
    if (run.label.find_first_of(",\"") != std::string::npos)
      throw ModelError(path + ":" + std::to_string(run.line) +
                       ": run.label: commas and quotes are not allowed, got \"" + run.label + "\"");
    if (!slugs.insert(getRunSlug(run)).second)
      throw ModelError(path + ":" + std::to_string(run.line) + ": run.label: \"" + run.label +
                       "\" names the same files as another run; give each run its own label");
  }
  for (double v : study.speeds_m_s)
    if (!tags.insert(getSpeedTag(v)).second)
      reader.fail(reader.find("speeds_km_h"), "speeds_km_h",
                  "two speeds are the same to 0.1 km/h (" + getSpeedTag(v) + ")");
  const double samples = (sim.duration_s - study.settle_s) / sim.output_interval_s;
  if (reader.has("psd_segment") && static_cast<double>(study.psd_segment) > samples + 1)
    reader.fail(reader.find("psd_segment"), "psd_segment",
                "is longer than the samples after settle_s");
  return study;
}

}  // namespace railsim
