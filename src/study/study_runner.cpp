#include "study/study_runner.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "io/mat_file.h"
#include "io/time_history_csv.h"
#include "model/model_error.h"
#include "run/engine.h"

namespace railsim {
namespace {

using Clock = std::chrono::steady_clock;

double getSeconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

// The columns a history file holds: all, or those the tables use plus the dampers' force,
// required force and current.
std::vector<size_t> selectHistoryColumns(const TimeHistory& history, const StudyResults& results,
                                         bool controlled) {
  std::vector<size_t> columns;
  if (results.study.histories == HistoryOutput::kAll) return columns;  // empty: every column
  const auto add = [&](const std::string& name) {
    const int c = history.findChannel(name);
    if (c > 0) columns.push_back(static_cast<size_t>(c));
  };
  for (const StudyQuantity& q : results.quantities) add(q.channel);
  for (const StudyQuantity& q : results.quantities) add(q.acceleration_channel);
  for (const DamperChannels& d : results.dampers) {
    add(controlled ? d.controlled : d.passive);
    if (controlled) add(d.name + ".u_R");
    if (controlled) add(d.name + ".I");
  }
  return columns;
}

// The results' shape from the study's passive layout.
StudyResults describeStudyResults(const StudyDescription& study, const VehicleLayout& passive) {
  StudyResults results;
  results.study = study;
  results.quantities = findStudyQuantities(passive);
  results.dampers = findDamperChannels(passive.getVehicle(), study.plane);
  results.comfort_points = findComfortPoints(passive);
  return results;
}

}  // namespace

StudyResults describeStudyResults(const StudyDescription& study,
                                  const VehicleDescription& vehicle) {
  return describeStudyResults(study, VehicleLayout(vehicle, false, study.plane, study.weight));
}

StudyResults runStudy(const StudyDescription& study, const VehicleDescription& vehicle,
                      const std::vector<std::optional<ControlOptions>>& controls,
                      const StudyRunOptions& options) {
  const Clock::time_point start = Clock::now();
  const VehicleLayout passive(vehicle, false, study.plane, study.weight);
  const bool any_control = controls.size() > 1;
  const VehicleLayout semi_active(vehicle, any_control, study.plane, study.weight);
  StudyResults results = describeStudyResults(study, passive);
  const size_t n_runs = study.runs.size(), n_speeds = study.speeds_m_s.size();
  results.runs.assign(n_runs, std::vector<RunSummary>(n_speeds));

  // One track for every pair, built once (a random one is synthesized here).
  const TrackInput track = makeTrackInput(study.track, vehicle);
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  for (double speed : study.speeds_m_s) checkTrackCovers(track, speed, study.simulation.duration_s);
  // A 3-D study's lateral track, beside the vertical profile (its own streams of the seed).
  LateralTrackInput lateral{"none", nullptr, nullptr};
  if (study.plane != Plane::kVertical)
    lateral = makeLateralTrackInput(study.lateral_track, makeProfileSynthesis(study.track), true);
  const double front_start =
      offsets.empty() ? 0.0 : *std::max_element(offsets.begin(), offsets.end());

  const int total = static_cast<int>(n_runs * n_speeds);
  std::vector<std::exception_ptr> errors(total);
  std::atomic<int> next{0};
  int done = 0;  // under progress_mutex
  std::atomic<bool> failed{false};
  std::mutex progress_mutex;
  const auto work = [&]() {
    // Controlled runs first (they take longer than the passive ones, which are first in the
    // list), so that the workers finish together; each pair's result has its own slot.
    const auto stop = [&] { return failed || (options.cancel && *options.cancel != 0); };
    for (int taken; !stop() && (taken = next++) < total;) {
      const int job = total - 1 - taken;
      const size_t r = job / n_speeds, s = job % n_speeds;
      try {
        const StudyRun& run = study.runs[r];
        const ControlOptions* control = controls[r] ? &*controls[r] : nullptr;
        const Clock::time_point begin = Clock::now();
        const std::unique_ptr<Engine> engine =
            makeEngine(study.engine, control ? semi_active : passive);
        const double speed = study.speeds_m_s[s];
        const ProfileExcitation vertical(track.profile, speed, offsets, track.front_start_m);
        std::optional<ProfileExcitation> alignment, cross_level;
        TrackExcitation excitation;
        excitation.speed_m_s = speed;
        excitation.vertical = &vertical;
        if (lateral.alignment) {
          excitation.alignment = &alignment.emplace(lateral.alignment, speed, offsets, front_start);
          excitation.cross_level =
              &cross_level.emplace(lateral.cross_level, speed, offsets, front_start);
        }
        TimeHistory history = engine->simulate(excitation, study.simulation, control);
        history.notes = {"railsim study " + study.path, "run=" + run.label,
                         std::string("engine=") + getEngineName(study.engine),
                         "speed_km_h=" + formatNumber(speed * 3.6),
                         std::string("plane=") + getPlaneName(study.plane)};
        if (study.plane != Plane::kVertical)
          history.notes.push_back("lateral_track=" + study.lateral_track);
        if (control)
          for (const std::string& line : describeControl(*control, vehicle))
            history.notes.push_back(line);
        RunSummary summary = summarizeRun(history, results.quantities, results.dampers,
                                          results.comfort_points, control != nullptr, study);
        summary.wall_s = getSeconds(begin);
        if (!options.history_dir.empty()) {
          const Clock::time_point write = Clock::now();
          const std::string path =
              options.history_dir + "/" + getHistoryFileName(run, study.speeds_m_s[s]);
          const std::vector<size_t> columns =
              selectHistoryColumns(history, results, control != nullptr);
          if (options.history_csv) writeTimeHistoryCsv(path, history, columns);
          if (options.history_mat)
            writeMatFile(path.substr(0, path.size() - 4) + ".mat", history, columns);
          summary.output_wall_s = getSeconds(write);
        }
        if (options.on_history) options.on_history(r, s, history);
        results.runs[r][s] = std::move(summary);
      } catch (...) {
        errors[job] = std::current_exception();
        failed = true;
      }
      if (options.progress) {
        const std::lock_guard<std::mutex> lock(progress_mutex);
        options.progress(++done, total);
      }
    }
  };
  const int workers = std::max(1, std::min(options.jobs, total));
  std::vector<std::thread> threads;
  for (int w = 1; w < workers; ++w) threads.emplace_back(work);
  work();
  for (std::thread& t : threads) t.join();
  if (options.cancel && *options.cancel != 0) throw StudyInterrupted(*options.cancel);
  for (int job = 0; job < total; ++job)
    if (errors[job]) {
      const StudyRun& run = study.runs[job / n_speeds];
      const std::string where =
          "run \"" + run.label + "\" at " + getSpeedTag(study.speeds_m_s[job % n_speeds]) + ": ";
      // Bad input found only when the run starts names the study file's line, as the reader does.
      const std::string line =
          study.path + ":" + std::to_string(std::max(1, run.line)) + ": " + where;
      try {
        std::rethrow_exception(errors[job]);
      } catch (const SimulationError& e) {
        throw SimulationError(where + e.what());
      } catch (const ControllerRunError& e) {
        throw ControllerRunError(where + e.what());
      } catch (const ControllerSetupError& e) {
        throw ControllerSetupError(line + e.what());
      } catch (const std::invalid_argument& e) {
        throw ModelError(line + e.what());
      } catch (const ModelError&) {
        throw;  // names its own file and line
      } catch (const std::exception& e) {
        throw std::runtime_error(where + e.what());
      }
    }
  results.wall_s = getSeconds(start);
  return results;
}

}  // namespace railsim
