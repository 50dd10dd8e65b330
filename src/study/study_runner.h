// Runs a study: every (run, speed) pair on the same track, spread over worker threads. Each pair
// is an independent simulation with its own engine, so the results do not depend on how many
// workers there are or in which order they finish.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "study/run_naming.h"
#include "study/study_results.h"

namespace railsim {

struct StudyRunOptions {
  int jobs = 1;
  // Each run's time history goes to <history_dir>/<getHistoryFileName> as CSV, and with
  // history_mat also as a MAT file (io/mat_file.h) of the same name ending in .mat; empty: none
  // written.
  std::string history_dir;
  bool history_csv = true, history_mat = false;
  // Called with each pair's whole time history (run, speed index) once it is summarized and
  // before it is dropped, from the worker threads, several at a time: it must be thread-safe.
  std::function<void(size_t, size_t, const TimeHistory&)> on_history;
  // Called after each finished pair with (done, total), from one worker at a time.
  std::function<void(int, int)> progress;
  // When it holds a non-zero value (a signal number), no new pair starts and runStudy throws
  // StudyInterrupted once the pairs in progress are done.
  const std::atomic<int>* cancel = nullptr;
};

class StudyInterrupted : public std::runtime_error {
 public:
  explicit StudyInterrupted(int signal)
      : std::runtime_error("interrupted by signal " + std::to_string(signal)), signal_(signal) {}
  int getSignal() const { return signal_; }

 private:
  int signal_;
};

// What a study of `vehicle` measures (its quantities, dampers and comfort points), without runs:
// the shape of its results, and of its tables (result_columns.h).
StudyResults describeStudyResults(const StudyDescription& study, const VehicleDescription& vehicle);

// controls[r] is the resolved control of study.runs[r] (nullopt for the passive run). After a
// failure no new pair starts; once every worker has stopped, the error of the first failed pair
// in (run, speed) order is thrown, SimulationError and ControllerRunError with the run and speed
// in front of their message, anything else as it was.
StudyResults runStudy(const StudyDescription& study, const VehicleDescription& vehicle,
                      const std::vector<std::optional<ControlOptions>>& controls,
                      const StudyRunOptions& options);

}  // namespace railsim
