// A study as plain data (thesis chapter 5): one vehicle on one track at several speeds, the
// passive run and any number of controlled runs, and what to write. Read from a study file
// (study_file.h); each (run, speed) pair is one simulation (study_runner.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/sperling.h"
#include "run/control_request.h"
#include "run/engine.h"
#include "run/plane.h"
#include "run/simulation_options.h"
#include "run/static_loads.h"
#include "track/track_input.h"

namespace railsim {

// One run to compare: the passive vehicle (no control) or a controller with its settings.
struct StudyRun {
  std::string label;                      // as in the tables, e.g. "SkyHook K_PC 0.45"
  std::optional<ControlRequest> control;  // none: the passive run
  // The [[run]] entry it came from: a list of K_PC values gives one run per value, and the runs of
  // one entry form a K_PC sweep. -1 for the passive run.
  int entry = -1;
  int line = 0;  // of that entry in the study file, for messages
};

// Which channels the time-history CSVs hold.
enum class HistoryOutput { kNone, kTable, kAll };

struct StudyDescription {
  std::string path;   // the study file
  std::string title;  // printed above the tables
  std::string vehicle_path;
  int bending_modes = 0;  // 0: the model file's own number
  TrackRequest track;
  // The planes of every run: vertical (the thesis's), or 3d (the coupled vehicle, with the lateral
  // track beside [track]'s vertical profile). lateral_track: ERRI B176's alignment and
  // cross-level ("ore-b176-low", "ore-b176-high") or "none", from [track]'s seed and band.
  Plane plane = Plane::kVertical;
  std::string lateral_track = "ore-b176-low";
  WeightTerms weight = WeightTerms::kRoll;  // the 3-D runs' weight terms (static_loads.h)
  std::vector<double> speeds_m_s;
  EngineKind engine = EngineKind::kStateSpace;
  SimulationOptions simulation;  // duration, output interval, accuracy, substeps
  double settle_s = 5.0;         // RMS and PSD over [settle_s, duration]
  // runs[0] is always the passive run, the reference of every variation %.
  std::vector<StudyRun> runs;
  HistoryOutput histories = HistoryOutput::kTable;
  size_t psd_segment = 4096;  // Welch segment, samples (Hann window, half overlap)
  SperlingMethod sperling = SperlingMethod::kWeighted;  // how Wz sums a record's lines
  std::string out_dir;  // default for --out; empty: "<study file's stem>_results"
};

}  // namespace railsim
