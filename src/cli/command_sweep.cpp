// railsim sweep SWEEP_FILE [--engine E] [--jobs N] [--out DIR]: the base study of a sweep file
// (study/sweep_file.h) for every design, with its natural frequencies, into sweep.csv; and the
// controllers' benefit against the bogie-bounce frequency and its ratio to the first bending
// frequency as a figure (the thesis's question: how the passive design bounds a
// primary-suspension controller). Under mpirun (cli/process_group.h) rank r runs the designs
// d = r (mod ranks) and the root gathers their summaries and writes the same files as one process.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <ostream>
#include <sstream>

#include "analysis/modal_analysis.h"
#include "analysis/stability.h"
#include "cli/arguments.h"
#include "cli/commands.h"
#include "cli/process_group.h"
#include "cli/run_options.h"
#include "cli/study_session.h"
#include "io/atomic_file.h"
#include "io/mat_file.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "model/number_text.h"
#include "report/figure_renderer.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"
#include "study/design_parameters.h"
#include "study/study_runner.h"
#include "study/study_tables.h"
#include "study/sweep_file.h"
#include "study/sweep_outcome.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

double findModeFrequency(const std::vector<Mode>& modes, const std::string& name) {
  for (const Mode& m : modes)
    if (m.name == name && m.oscillatory) return m.damped_angular_frequency_rad_s / (2 * M_PI);
  return 0.0;
}

// The linear critical speed of `vehicle` (passive, in the study's lateral plane or 3d), scanned
// from 10 to 600 km/h in 10 km/h steps and bisected to 0.1 km/h; none without lateral data or
// without a crossing in the scan.
void calcDesignCriticalSpeed(const VehicleDescription& vehicle, const StudyDescription& study,
                             DesignOutcome& design) {
  bool lateral = false;
  for (const Body& b : vehicle.bodies) lateral = lateral || b.contact.present;
  if (!lateral) return;
  const VehicleLayout layout(vehicle, false,
                             study.plane == Plane::kVertical ? Plane::kLateral : study.plane,
                             study.weight);
  const LinearModel model(layout);
  const StateMatrixAtSpeed calc_a = [&](double v) { return model.calcA(v); };
  std::vector<LocusPoint> locus;
  for (int v = 10; v <= 600; v += 10) locus.push_back(calcLocusPoint(calc_a, v / 3.6));
  const CriticalSpeed critical = findCriticalSpeed(calc_a, locus, 0.1 / 3.6);
  if (!critical.found) return;
  design.critical_speed_km_h = critical.speed_m_s * 3.6;
  design.hunting_Hz = critical.frequency_Hz;
}

DesignOutcome runDesign(const SweepDescription& sweep, const VehicleDescription& base, size_t d,
                        const std::vector<std::optional<ControlOptions>>& controls,
                        const StudyRunOptions& options) {
  DesignOutcome design;
  design.values = sweep.getDesignValues(d);
  VehicleDescription vehicle = base;
  for (size_t i = 0; i < sweep.parameters.size(); ++i)
    applyDesignParameter(vehicle, sweep.parameters[i].name, design.values[i]);
  const std::vector<Mode> modes = calcModes(StateSpaceModel(vehicle), vehicle);
  design.bogie_bounce_Hz = findModeFrequency(modes, "in-phase bogie bounce");
  design.bending_1_Hz = findModeFrequency(modes, "bending 1");
  calcDesignCriticalSpeed(vehicle, sweep.study, design);
  StudyResults results;
  try {
    results = runStudy(sweep.study, vehicle, controls, options);
  } catch (const SimulationError& e) {
    throw SimulationError("design " + std::to_string(d) + ": " + e.what());
  }
  design.runs = summarizeSweepRuns(results, makeResultTables(results));
  return design;
}

// The figures' two numbers of a run, by their summary cells (result_columns.h): the support
// points' acceleration variation and the centre's Wb variation; none where the vehicle has no
// such point.
struct BenefitCells {
  std::optional<size_t> support, centre;
};

BenefitCells findBenefitCells(const std::vector<ResultTable>& tables) {
  BenefitCells cells;
  const std::vector<SummaryCell> all = listSummaryCells(tables);
  for (size_t k = 0; k < all.size(); ++k) {
    if (all[k].key == "support_acc_variation_percent") cells.support = k;
    if (all[k].key == "wb_variation_percent_centre") cells.centre = k;
  }
  return cells;
}

std::optional<double> getBenefit(const SweepRunOutcome& run, std::optional<size_t> cell) {
  return cell && *cell < run.summary.size() ? run.summary[*cell] : std::nullopt;
}

// The benefit of each controlled run against the bogie-bounce frequency and against its ratio to
// the first bending frequency (designs in the order of the frequency).
Figure makeBenefitFigure(const SweepDescription& sweep, const BenefitCells& cells,
                         const std::vector<DesignOutcome>& designs) {
  Figure figure;
  figure.name = "sweep_benefit";
  figure.title = sweep.title + ": the controllers' benefit against the passive design";
  figure.caption =
      "Mean over the speeds of the support points' acceleration variation % and of "
      "the centre's Wb-weighted RMS variation %, every controlled run, against the "
      "in-phase bogie-bounce frequency and its ratio to the first bending frequency.";
  figure.columns = 2, figure.width_px = 1300, figure.height_px = 900;
  std::vector<size_t> order(designs.size());
  for (size_t d = 0; d < order.size(); ++d) order[d] = d;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    return designs[a].bogie_bounce_Hz < designs[b].bogie_bounce_Hz;
  });
  for (int comfort = 0; comfort < 2; ++comfort)
    for (int ratio = 0; ratio < 2; ++ratio) {
      Panel panel;
      panel.x_label = ratio ? "f_bogie_bounce / f_bending_1 [-]" : "f_bogie_bounce [Hz]";
      panel.y_label = comfort ? "centre Wb RMS variation [%]" : "support acc. variation [%]";
      panel.title = comfort ? "ride comfort at the centre" : "support-point accelerations";
      for (size_t run = 1; run < designs.front().runs.size(); ++run) {
        Series s;
        s.label = designs.front().runs[run].label;
        // With several parameters, designs of equal f_zB differ otherwise: points, not a line.
        s.points = sweep.parameters.size() > 1;
        for (size_t d : order) {
          const DesignOutcome& design = designs[d];
          if (!(design.bogie_bounce_Hz > 0) || (ratio && !(design.bending_1_Hz > 0))) continue;
          const std::optional<double> y =
              getBenefit(design.runs[run], comfort ? cells.centre : cells.support);
          if (!y) continue;
          s.x.push_back(ratio ? design.bogie_bounce_Hz / design.bending_1_Hz
                              : design.bogie_bounce_Hz);
          s.y.push_back(*y);
        }
        if (!s.x.empty()) panel.series.push_back(std::move(s));
      }
      if (!panel.series.empty()) figure.panels.push_back(std::move(panel));
    }
  return figure;
}

// For a sweep of two parameters: each controlled run's benefit over their grid, as heat maps
// (support-point accelerations, centre comfort). No panels when a parameter repeats a value.
Figure makeHeatMapFigure(const SweepDescription& sweep, const BenefitCells& cells,
                         const std::vector<DesignOutcome>& designs) {
  Figure figure;
  figure.name = "sweep_heat";
  figure.title = sweep.title + ": the controllers' benefit over the grid";
  figure.caption =
      "Mean over the speeds of the support points' acceleration variation % (left) "
      "and of the centre's Wb RMS variation % (right), per controlled run, over the "
      "two swept parameters.";
  figure.columns = 2, figure.width_px = 1300;
  if (sweep.parameters.size() != 2) return figure;
  // Each axis in ascending order of its values.
  std::vector<std::vector<size_t>> order(2);
  for (size_t a = 0; a < 2; ++a) {
    const std::vector<double>& v = sweep.parameters[a].values;
    for (size_t k = 0; k < v.size(); ++k) order[a].push_back(k);
    std::sort(order[a].begin(), order[a].end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
    for (size_t k = 1; k < v.size(); ++k)
      if (!(v[order[a][k]] > v[order[a][k - 1]])) return figure;
  }
  const size_t n1 = sweep.parameters[1].values.size();
  for (size_t run = 1; run < designs.front().runs.size(); ++run)
    for (int comfort = 0; comfort < 2; ++comfort) {
      if (!(comfort ? cells.centre : cells.support)) continue;
      Panel panel;
      panel.title = designs.front().runs[run].label +
                    (comfort ? ": centre Wb RMS variation" : ": support acc. variation");
      panel.x_label = sweep.parameters[0].name, panel.y_label = sweep.parameters[1].name;
      panel.heat_label = "[%]";
      for (size_t i : order[0]) panel.heat_x.push_back(sweep.parameters[0].values[i]);
      for (size_t j : order[1]) panel.heat_y.push_back(sweep.parameters[1].values[j]);
      bool complete = true;  // a design without the number: no panel rather than a hole
      for (size_t i : order[0]) {
        panel.heat_z.emplace_back();
        for (size_t j : order[1]) {
          const std::optional<double> z =
              getBenefit(designs[i * n1 + j].runs[run], comfort ? cells.centre : cells.support);
          complete = complete && z;
          panel.heat_z.back().push_back(z ? *z : 0.0);
        }
      }
      if (complete) figure.panels.push_back(std::move(panel));
    }
  figure.height_px = std::min(16000, 520 * static_cast<int>((figure.panels.size() + 1) / 2));
  return figure;
}

bool isSweepOutputName(const std::string& name) {
  for (const char* stem : {"sweep_benefit", "sweep_heat"})
    for (const char* extension : {".png", ".svg"})
      if (name == std::string(stem) + extension) return true;
  return name == "sweep.csv" || name == "sweep.mat";
}

void printSummary(std::ostream& out, const SweepDescription& sweep, const BenefitCells& cells,
                  const std::vector<DesignOutcome>& designs) {
  out << std::setw(8) << "design";
  for (const SweepParameter& p : sweep.parameters) out << std::setw(22) << p.name;
  bool lateral = false;
  for (const DesignOutcome& d : designs) lateral = lateral || d.critical_speed_km_h;
  out << std::setw(12) << "f_zB [Hz]" << std::setw(12) << "f_G1 [Hz]";
  if (lateral) out << std::setw(14) << "V_crit [km/h]";
  out << "  run: support acc. variation [%], mean over the speeds\n";
  for (size_t d = 0; d < designs.size(); ++d) {
    out << std::setw(8) << d;
    for (double v : designs[d].values) out << std::setw(22) << formatNumber(v, "%.6g");
    const auto frequency = [](double f) { return f > 0 ? formatNumber(f, "%.3f") : "-"; };
    out << std::setw(12) << frequency(designs[d].bogie_bounce_Hz) << std::setw(12)
        << frequency(designs[d].bending_1_Hz);
    if (lateral)
      out << std::setw(14)
          << (designs[d].critical_speed_km_h ? formatNumber(*designs[d].critical_speed_km_h, "%.1f")
                                             : "-");
    for (size_t run = 1; run < designs[d].runs.size(); ++run)
      out << "  " << designs[d].runs[run].label << ": "
          << formatResultCell({getBenefit(designs[d].runs[run], cells.support), std::nullopt},
                              "%.2f");
    out << "\n";
  }
}

int runSweep(const std::vector<std::string>& words, std::ostream& out, const ProcessGroup& group) {
  const Arguments args(words, {"--engine", "--jobs", "--out", "--formats"});
  if (args.positional().size() != 1) throw UsageError("sweep expects one SWEEP_FILE");
  const ResultFormats formats = getResultFormats(args);
  SweepDescription sweep = loadSweep(args.positional()[0]);
  StudyDescription& study = sweep.study;
  if (args.has("--engine")) study.engine = getEngine(args);
  study.histories = HistoryOutput::kNone;
  LoadOptions load;
  load.bending_modes = study.bending_modes;
  const VehicleDescription base = loadVehicle(study.vehicle_path, load);
  // Every value on the base vehicle before anything runs.
  for (const SweepParameter& p : sweep.parameters)
    for (double v : p.values) try {
        VehicleDescription trial = base;
        applyDesignParameter(trial, p.name, v);
      } catch (const std::invalid_argument& e) {
        throw ModelError(sweep.path + ":" + std::to_string(p.line) + ": parameter " + e.what());
      }
  const std::vector<std::optional<ControlOptions>> controls = resolveControls(study);

  const fs::path out_dir = args.get("--out", fs::path(sweep.path).stem().string() + "_sweep");
  if (out_dir.empty()) throw UsageError("--out expects a directory");
  if (out_dir.string().find('%') != std::string::npos)
    throw UsageError("--out " + out_dir.string() +
                     ": the figures cannot be written into a path "
                     "with a '%'; choose another directory");
  std::vector<fs::path> inputs = {sweep.path, study.path, study.vehicle_path};
  if (isMeasuredTrack(study.track.track)) inputs.emplace_back(study.track.track);
  const InterruptGuard interrupts;
  // Only the root writes; the other ranks stop with it when it cannot (their inputs were the
  // same, so everything above failed on every rank alike).
  std::optional<StagingDirectory> staging;
  std::exception_ptr refused;
  try {
    if (group.isRoot()) staging.emplace(out_dir, inputs, isSweepOutputName);
  } catch (...) {
    refused = std::current_exception();
  }
  if (!group.agree(!refused)) {
    if (refused) std::rethrow_exception(refused);
    return 0;  // the root exits with the error: a rank's own non-zero status would cut it short
  }
  StudyRunOptions options;
  options.jobs = getJobs(args);
  options.cancel = &InterruptGuard::getSignal();

  // This rank's designs, then every rank's on the root.
  const size_t n = sweep.getNumDesigns();
  const auto start = std::chrono::steady_clock::now();
  const bool progress = group.isRoot() && ::isatty(STDERR_FILENO);
  // A design that fails ends this rank's loop; the failure travels to the root with the results,
  // so that no rank waits for one that has stopped.
  std::string mine;
  std::exception_ptr failed;
  const size_t rank = group.getRank(), ranks = group.getSize();
  const size_t own = rank < n ? (n - rank + ranks - 1) / ranks : 0;  // this rank's designs
  try {
    size_t done = 0;
    for (size_t d = rank; d < n; d += ranks) {
      mine += serializeDesign(d, runDesign(sweep, base, d, controls, options));
      if (progress)
        showProgress(
            static_cast<int>(++done), static_cast<int>(own),
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            ranks > 1 ? "designs of rank 0" : "designs");
    }
  } catch (const std::exception& e) {
    failed = std::current_exception();
    mine = std::string("failed ") + e.what();
  }
  const std::vector<std::string> parts = group.gather(mine);
  if (failed && group.getSize() == 1) std::rethrow_exception(failed);
  // The root reports every rank's failure and exits with it; a rank that ended with a non-zero
  // status first would make mpirun kill the job before the root has said why.
  if (!group.isRoot()) return 0;
  for (size_t r = 0; r < parts.size(); ++r)
    if (parts[r].rfind("failed ", 0) == 0)
      throw SimulationError("MPI rank " + std::to_string(r) + ": " + parts[r].substr(7));
  std::vector<DesignOutcome> designs(n);
  for (const std::string& part : parts) deserializeDesigns(part, designs);

  // The tables' shape is the base vehicle's (a design parameter changes values, not elements).
  const std::vector<ResultTable> tables = makeResultTables(describeStudyResults(study, base));
  const BenefitCells cells = findBenefitCells(tables);
  const std::string csv = formatSweepCsv(sweep, tables, designs);
  if (formats.csv) writeFileAtomically((staging->getPath() / "sweep.csv").string(), csv);
  if (formats.mat) writeMatFileFromCsv((staging->getPath() / "sweep.mat").string(), csv);
  const Figure figure = makeBenefitFigure(sweep, cells, designs);
  if (n >= 2 && !figure.panels.empty()) renderFigure(figure, staging->getPath().string());
  const Figure heat = makeHeatMapFigure(sweep, cells, designs);
  if (!heat.panels.empty()) renderFigure(heat, staging->getPath().string());
  if (const int signal = InterruptGuard::getSignal()) throw StudyInterrupted(signal);
  const std::vector<fs::path> files = staging->commit();

  out << "railsim sweep " << sweep.path << ": " << n << " designs x " << study.runs.size()
      << " runs x " << study.speeds_m_s.size() << " speeds on " << group.describe()
      << ", base study " << study.path << "\n"
      << "wrote " << files.size() << " files to " << out_dir.string() << "\n\n";
  printSummary(out, sweep, cells, designs);
  return 0;
}

}  // namespace

int runSweepCommand(const std::vector<std::string>& words, std::ostream& out) {
  const ProcessGroup group;
  try {
    return runSweep(words, out, group);
  } catch (const StudyInterrupted& e) {
    return endAsSignalled(e.getSignal());
  }
}

}  // namespace railsim
