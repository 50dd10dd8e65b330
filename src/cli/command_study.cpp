// railsim study STUDY_FILE [--engine E] [--jobs N] [--out DIR]: the thesis's chapter-5 study
// from one file (study/study_file.h), its tables on stdout and its CSVs in DIR. railsim report
// runs the same study and adds its figures and index.html (report/report.h).
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <thread>

#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/run_options.h"
#include "cli/study_session.h"
#include "io/atomic_file.h"
#include "io/mat_file.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "report/report.h"
#include "report/run_trace.h"
#include "study/study_file.h"
#include "study/study_runner.h"
#include "study/study_tables.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

// The names a study or a report writes into --out (tables.txt, rms.csv, ..., psd_*.csv,
// history_*.csv; the figures and index.html).
bool isStudyOutputName(const std::string& name) {
  const auto ends = [&](const char* tail) {
    return name.size() >= std::strlen(tail) &&
           name.compare(name.size() - std::strlen(tail), std::string::npos, tail) == 0;
  };
  return name == "tables.txt" || name == "rms.csv" || name == "forces.csv" || name == "bands.csv" ||
         name == "comfort.csv" || name == "comfort.mat" || name == "sweep.csv" ||
         name == "index.html" || ends(".png") || ends(".svg") ||
         ((name.rfind("psd_", 0) == 0 || name.rfind("history_", 0) == 0) &&
          (ends(".csv") || ends(".mat"))) ||
         name == "rms.mat" || name == "forces.mat" || name == "bands.mat" || name == "sweep.mat";
}

int runStudy(const std::vector<std::string>& words, std::ostream& out, bool report) {
  const char* command = report ? "report" : "study";
  const Arguments args(words, {"--engine", "--jobs", "--out", "--formats"});
  if (args.positional().size() != 1)
    throw UsageError(std::string(command) + " expects one STUDY_FILE");
  const ResultFormats formats = getResultFormats(args);
  StudyDescription study = loadStudy(args.positional()[0]);
  if (args.has("--engine")) study.engine = getEngine(args);
  StudyRunOptions options;
  options.jobs = getJobs(args);

  LoadOptions load;
  load.bending_modes = study.bending_modes;
  const VehicleDescription vehicle = loadVehicle(study.vehicle_path, load);
  const std::vector<std::optional<ControlOptions>> controls = resolveControls(study);

  const fs::path out_dir =
      args.get("--out", fs::path(study.path).stem().string() + (report ? "_report" : "_results"));
  if (out_dir.empty()) throw UsageError("--out expects a directory");
  // Refused before the runs, not after: PLplot takes a '%' for its file-family pattern.
  if (report && out_dir.string().find('%') != std::string::npos)
    throw UsageError("--out " + out_dir.string() +
                     ": the figures cannot be written into a path "
                     "with a '%'; choose another directory");
  std::vector<fs::path> inputs = {study.path, study.vehicle_path};
  if (isMeasuredTrack(study.track.track)) inputs.emplace_back(study.track.track);
  const InterruptGuard interrupts;
  options.cancel = &InterruptGuard::getSignal();
  StagingDirectory staging(out_dir, inputs, isStudyOutputName);
  if (study.histories != HistoryOutput::kNone) options.history_dir = staging.getPath().string();
  options.history_csv = formats.csv, options.history_mat = formats.mat;
  const bool terminal = ::isatty(STDERR_FILENO);
  if (terminal) {
    const auto start = std::chrono::steady_clock::now();
    options.progress = [start](int done, int total) {
      showProgress(done, total,
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    };
  }

  // A report keeps what its figures show of each run's history (report/run_trace.h).
  std::vector<std::vector<RunTrace>> traces;
  if (report) {
    traces.assign(study.runs.size(), std::vector<RunTrace>(study.speeds_m_s.size()));
    const StudyResults shape = describeStudyResults(study, vehicle);
    const std::vector<StudyQuantity> quantities = shape.quantities;
    const std::vector<DamperChannels> dampers = shape.dampers;
    options.on_history = [&traces, quantities, dampers, settle = study.settle_s](
                             size_t run, size_t speed, const TimeHistory& history) {
      traces[run][speed] = extractRunTrace(history, quantities, dampers, settle);  // its own slot
    };
  }

  StudyResults results;
  try {
    results = runStudy(study, vehicle, controls, options);
  } catch (...) {
    if (terminal) std::fprintf(stderr, "\n");  // off the progress bar's line
    throw;
  }
  const auto write_start = std::chrono::steady_clock::now();
  const std::string tables = formatStudyTables(results);
  writeFileAtomically((staging.getPath() / "tables.txt").string(), tables);
  for (const auto& [name, contents] : formatStudyCsvFiles(results)) {
    const fs::path path = staging.getPath() / name;
    if (formats.csv) writeFileAtomically(path.string(), contents);
    if (formats.mat)
      writeMatFileFromCsv(fs::path(path).replace_extension(".mat").string(), contents);
  }
  if (report) writeReport(results, vehicle, traces, staging.getPath().string());
  // A signal after the last run still means nothing is kept.
  if (const int signal = InterruptGuard::getSignal()) throw StudyInterrupted(signal);
  const std::vector<fs::path> files = staging.commit();
  const double tables_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - write_start).count();

  double simulation_s = 0.0, histories_s = 0.0;
  for (const auto& run : results.runs)
    for (const RunSummary& s : run) simulation_s += s.wall_s, histories_s += s.output_wall_s;
  // The summary first, so that the output ends with the tables.
  out << "railsim " << command << " " << study.path << ": " << study.runs.size() << " runs x "
      << study.speeds_m_s.size() << " speeds, " << study.simulation.duration_s << " s each, "
      << getEngineName(study.engine) << " engine, vehicle " << study.vehicle_path << "\n";
  out << std::setprecision(3) << "wrote " << files.size() << " files to " << out_dir.string()
      << "\ntime: " << results.wall_s + tables_s << " s wall on "
      << std::min(options.jobs, static_cast<int>(study.runs.size() * study.speeds_m_s.size()))
      << " workers; summed over the runs: simulation " << simulation_s << " s, writing histories "
      << histories_s << " s, tables and spectra" << (report ? ", figures " : " ") << tables_s
      << " s\n";
  if (report) out << "report: " << (out_dir / "index.html").string() << "\n";
  out << "\n" << tables;
  return 0;
}

// A study interrupted by a signal ends the process as the signal would have, once everything is
// cleaned up.
int runStudyOrReport(const std::vector<std::string>& words, std::ostream& out, bool report) {
  try {
    return runStudy(words, out, report);
  } catch (const StudyInterrupted& e) {
    return endAsSignalled(e.getSignal());
  }
}

}  // namespace

int runStudyCommand(const std::vector<std::string>& words, std::ostream& out) {
  return runStudyOrReport(words, out, false);
}

int runReportCommand(const std::vector<std::string>& words, std::ostream& out) {
  return runStudyOrReport(words, out, true);
}

}  // namespace railsim
