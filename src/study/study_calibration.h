// What the thesis does not state, fitted honestly (issue 9, docs/validation.md):
//  - the track: a spectrum shape and wavelength band chosen, and its level fitted, on the
//    thesis's PASSIVE rows only (both vehicles, every speed);
//  - K_PC per vehicle: the value that makes a controlled run's mean damper force RMS (over the
//    speeds) the thesis's multiple of the passive damper's.
// Everything else a study prints is then a prediction.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "study/study_description.h"
#include "study/study_results.h"

namespace railsim {

// The thesis's passive row of one table: one vehicle (study) at one speed.
struct PassiveReference {
  size_t study = 0;  // index into TrackFitRequest::studies
  double speed_m_s = 0.0;
  // Per quantity label (z_A, theta_A, ...): the printed RMS in the table's units, or <= 0 for a
  // cell left out of the fit (a misprint).
  std::vector<std::string> labels;
  std::vector<double> displacement, acceleration;
  int line = 0;
};

struct TrackFitRequest {
  std::string path;                           // the reference file
  std::vector<StudyDescription> studies;      // vehicles, speeds, durations; their tracks replaced
  std::vector<std::string> spectra;           // shapes to try (each level is fitted anyway)
  std::vector<double> shortest_m, longest_m;  // bands to try
  std::vector<PassiveReference> references;
};

// One candidate: a shape and band, the fitted scale on its amplitude, and how well it fits: the
// median over the cells used of |ln(thesis / ours)| after scaling (and their RMS, for the record).
struct TrackFitCandidate {
  TrackRequest track;  // with the fitted scale
  double residual = 0.0, rms_residual = 0.0;
  // Per reference, per quantity: ours after scaling (the comparison is printed from these).
  std::vector<std::vector<double>> displacement, acceleration;
};

// Reads a track-fit file (TOML; studies/README.md). Throws ModelError "FILE:LINE: KEY: ...".
TrackFitRequest loadTrackFit(const std::string& path);

// Every candidate, best (smallest median residual) first. The passive model is linear, so a
// run's RMS scales exactly with the track's amplitude, and the scale is closed-form: the median
// over the cells of thesis / ours. A median, not a mean, so that a column where the thesis's
// model and ours differ (docs/validation.md) does not drag the level of the whole track.
std::vector<TrackFitCandidate> fitTrack(const TrackFitRequest& request, int jobs,
                                        const std::function<void(int, int)>& progress);

struct KpcFit {
  double kpc = 0.0;
  double force_ratio = 0.0;                           // reached at kpc
  std::vector<std::pair<double, double>> iterations;  // (K_PC, force ratio) tried, in order
};

// Solves calcForceRatio(K_PC) = target for the runs of `study` whose label is `run_label` (its
// first K_PC value is the starting guess), to 1e-3 relative in the ratio, by bracketing and
// secant steps on ln K_PC. Throws std::runtime_error when no K_PC in (0, 1000] reaches it.
KpcFit fitKpc(const StudyDescription& study, const VehicleDescription& vehicle,
              const std::string& run_label, double target_ratio, int jobs);

}  // namespace railsim
