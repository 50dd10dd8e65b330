#include "study/study_calibration.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "study/study_file.h"
#include "study/study_runner.h"
#include "study/study_tables.h"
#include "study/toml_reader.h"

namespace railsim {
namespace {

double calcMedian(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

size_t findSpeed(const StudyDescription& study, double speed_m_s) {
  for (size_t s = 0; s < study.speeds_m_s.size(); ++s)
    if (getSpeedTag(study.speeds_m_s[s]) == getSpeedTag(speed_m_s)) return s;
  throw std::logic_error("the study has no run at " + getSpeedTag(speed_m_s));
}

size_t findQuantity(const std::vector<StudyQuantity>& quantities, const std::string& label,
                    const std::string& path, int line) {
  std::string known;
  for (size_t q = 0; q < quantities.size(); ++q) {
    if (quantities[q].label == label) return q;
    known += (known.empty() ? "" : ", ") + quantities[q].label;
  }
  throw ModelError(path + ":" + std::to_string(line) + ": columns: \"" + label +
                   "\" is not a quantity of this vehicle (" + known + ")");
}

// A copy of `study` that makes the passive run and the runs labelled `label` only, and writes
// nothing.
StudyDescription selectRuns(const StudyDescription& study, const std::string& label) {
  StudyDescription copy = study;
  copy.runs.clear();
  for (const StudyRun& run : study.runs)
    if (!run.control || run.label == label) copy.runs.push_back(run);
  copy.histories = HistoryOutput::kNone;
  return copy;
}

}  // namespace

TrackFitRequest loadTrackFit(const std::string& path) {
  const toml::table root = parseTomlFile(path, "track-fit file");
  const TableReader reader(path, root, "");
  reader.checkKeys({"spectra", "shortest_m", "longest_m", "columns", "vehicle"});
  TrackFitRequest request;
  request.path = path;
  request.spectra = reader.getStringArray("spectra");
  for (const std::string& s : request.spectra)
    if (!isRandomTrack(s))
      reader.fail(reader.find("spectra"), "spectra",
                  "expected one of " + listTrackSpectra() + ", got \"" + s + "\"");
  request.shortest_m = reader.getNumberArray("shortest_m");
  request.longest_m = reader.getNumberArray("longest_m");
  for (double x : request.shortest_m)
    if (!(x >= 0.01)) reader.fail(reader.find("shortest_m"), "shortest_m", "expected >= 0.01 m");
  const std::vector<std::string> columns = reader.getStringArray("columns");
  for (const toml::table* table : reader.getTableArray("vehicle", true)) {
    const TableReader vehicle(path, *table, "vehicle.");
    vehicle.checkKeys({"study", "speed"});
    const std::string study_path =
        (std::filesystem::path(path).parent_path() / vehicle.getString("study", "", true))
            .lexically_normal()
            .string();
    request.studies.push_back(loadStudy(study_path));
    const StudyDescription& owner = request.studies.back();
    for (const toml::table* row_table : vehicle.getTableArray("speed", true)) {
      const TableReader row(path, *row_table, "vehicle.speed.");
      row.checkKeys({"speed_km_h", "displacement", "acceleration"});
      PassiveReference reference;
      reference.study = request.studies.size() - 1;
      reference.labels = columns;
      reference.line = row.getLine();
      reference.speed_m_s = row.getNumber("speed_km_h", 0.0, 0.0, 1000.0, false, true) / 3.6;
      bool found = false;
      for (double v : owner.speeds_m_s) found |= getSpeedTag(v) == getSpeedTag(reference.speed_m_s);
      if (!found)
        row.fail(row.find("speed_km_h"), "speed_km_h",
                 "the study " + owner.path + " has no run at this speed");
      reference.displacement = row.getNumberArray("displacement");
      reference.acceleration = row.getNumberArray("acceleration");
      if (reference.displacement.size() != columns.size() ||
          reference.acceleration.size() != columns.size())
        row.fail(nullptr, "displacement",
                 "expected " + std::to_string(columns.size()) + " values, one per column");
      request.references.push_back(std::move(reference));
    }
  }
  return request;
}

std::vector<TrackFitCandidate> fitTrack(const TrackFitRequest& request, int jobs,
                                        const std::function<void(int, int)>& progress) {
  std::vector<VehicleDescription> vehicles;
  for (const StudyDescription& study : request.studies) {
    LoadOptions load;
    load.bending_modes = study.bending_modes;
    vehicles.push_back(loadVehicle(study.vehicle_path, load));
  }
  std::vector<TrackRequest> tracks;
  for (const std::string& spectrum : request.spectra)
    for (double shortest : request.shortest_m)
      for (double longest : request.longest_m)
        if (shortest < longest) {
          TrackRequest track = request.studies[0].track;
          track.track = spectrum;
          track.shortest_wavelength_m = shortest;
          track.longest_wavelength_m = longest;
          track.scale = 1.0;
          tracks.push_back(track);
        }
  if (tracks.empty())
    throw ModelError(request.path + ":1: shortest_m: no value is below any of longest_m");
  std::vector<TrackFitCandidate> candidates;
  int done = 0;
  for (const TrackRequest& track : tracks) {
    TrackFitCandidate candidate;
    candidate.track = track;
    std::vector<StudyResults> results;
    for (size_t s = 0; s < request.studies.size(); ++s) {
      StudyDescription study = selectRuns(request.studies[s], "");
      study.track = track;
      StudyRunOptions options;
      options.jobs = jobs;
      results.push_back(runStudy(study, vehicles[s], {std::nullopt}, options));
    }
    // Ours at scale 1, per reference and column; ln(thesis / ours) of every cell used.
    std::vector<double> logs;
    for (const PassiveReference& ref : request.references) {
      const StudyResults& r = results[ref.study];
      const RunSummary& ours = r.runs[0][findSpeed(r.study, ref.speed_m_s)];
      std::vector<double> d, a;
      for (size_t i = 0; i < ref.labels.size(); ++i) {
        const size_t q = findQuantity(r.quantities, ref.labels[i], request.path, ref.line);
        d.push_back(ours.displacement_rms[q]);
        a.push_back(ours.acceleration_rms[q]);
        if (ref.displacement[i] > 0.0) logs.push_back(std::log(ref.displacement[i] / d.back()));
        if (ref.acceleration[i] > 0.0) logs.push_back(std::log(ref.acceleration[i] / a.back()));
      }
      candidate.displacement.push_back(d);
      candidate.acceleration.push_back(a);
    }
    if (logs.empty()) throw ModelError(request.path + ":1: every cell of the rows is left out");
    const double log_scale = calcMedian(logs), scale = std::exp(log_scale);
    std::vector<double> deviations;
    double square_sum = 0.0;
    for (double l : logs) {
      deviations.push_back(std::abs(l - log_scale));
      square_sum += (l - log_scale) * (l - log_scale);
    }
    candidate.residual = calcMedian(deviations);
    candidate.rms_residual = std::sqrt(square_sum / logs.size());
    candidate.track.scale = scale;
    for (auto* rows : {&candidate.displacement, &candidate.acceleration})
      for (std::vector<double>& row : *rows)
        for (double& x : row) x *= scale;
    candidates.push_back(std::move(candidate));
    if (progress) progress(++done, static_cast<int>(tracks.size()));
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const auto& a, const auto& b) { return a.residual < b.residual; });
  return candidates;
}

KpcFit fitKpc(const StudyDescription& study, const VehicleDescription& vehicle,
              const std::string& run_label, double target_ratio, int jobs) {
  StudyDescription selected = selectRuns(study, run_label);
  if (selected.runs.size() != 2)
    throw std::invalid_argument("the study has " +
                                std::string(selected.runs.size() < 2 ? "no run" : "several runs") +
                                " labelled \"" + run_label + "\"");
  if (!(target_ratio > 0.0)) throw std::invalid_argument("the force ratio must be positive");
  std::vector<std::optional<ControlOptions>> controls = {
      std::nullopt, makeControlOptions(*selected.runs[1].control)};
  KpcFit fit;
  const double max_log = std::log(1000.0);
  // g(x) = ln(ratio(e^x) / target): increasing in x (more K_PC, more force).
  const auto g = [&](double x) {
    controls[1]->kpc = std::exp(x);
    StudyRunOptions options;
    options.jobs = jobs;
    const double ratio = calcForceRatio(runStudy(selected, vehicle, controls, options), 1);
    fit.iterations.emplace_back(std::exp(x), ratio);
    return std::log(ratio / target_ratio);
  };
  constexpr double kTolerance = 1e-3;  // in ln(ratio)
  const auto done = [&](double x) {
    fit.kpc = std::exp(x);
    fit.force_ratio = fit.iterations.back().second;
    return fit;
  };
  double x0 = std::log(selected.runs[1].control->kpc), g0 = g(x0);
  if (std::abs(g0) < kTolerance) return done(x0);
  // Bracket the root: the force grows about in proportion to K_PC, so step by -g (at least 0.05).
  double step = -g0;
  if (std::abs(step) < 0.05) step = std::copysign(0.05, step);
  double x1 = std::min(max_log, x0 + step), g1 = g(x1);
  for (int k = 0; g0 * g1 > 0.0 && k < 12 && !(x1 >= max_log && g1 < 0.0); ++k) {
    step *= 2.0;
    x0 = x1, g0 = g1;
    x1 = std::min(max_log, x1 + step);
    g1 = g(x1);
  }
  if (g0 * g1 > 0.0) {
    double reached = 0.0;
    for (const auto& tried : fit.iterations) reached = std::max(reached, tried.second);
    throw std::runtime_error("no K_PC in (0, 1000] gives a force ratio of " +
                             formatNumber(target_ratio) +
                             " (the largest reached: " + formatNumber(reached) + ")");
  }
  // Illinois false position inside the bracket.
  for (int k = 0; k < 40; ++k) {
    // The secant point, or the middle when the two values are equal.
    const double x = g1 != g0 ? x1 - g1 * (x1 - x0) / (g1 - g0) : 0.5 * (x0 + x1), gx = g(x);
    if (std::abs(gx) < kTolerance) return done(x);
    if (gx * g1 < 0.0)
      x0 = x1, g0 = g1;
    else
      g0 /= 2.0;
    x1 = x, g1 = gx;
  }
  throw std::runtime_error("the K_PC fit did not converge in 40 steps");
}

}  // namespace railsim
