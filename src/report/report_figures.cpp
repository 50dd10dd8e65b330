#include "report/report_figures.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "analysis/frequency_sweeps.h"
#include "analysis/spectrum.h"
#include "analysis/stability.h"
#include "model/free_free_beam.h"
#include "model/number_text.h"
#include "model/semi_active_damper.h"
#include "run/vehicle_layout.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"
#include "study/run_naming.h"
#include "study/study_tables.h"

namespace railsim {
namespace {

constexpr double kMsToKmh = 3.6;
// A figure with a row per speed grows with the study; past this its rows get thinner (cairo
// draws at most 32767 px).
constexpr int kMaxFigureHeight_px = 16000;

std::string getSpeedText(double speed_m_s) {
  return formatNumber(speed_m_s * kMsToKmh) + " km/h";
}

std::string getVehicleName(const VehicleDescription& vehicle) {
  return vehicle.name.empty() ? vehicle.source_file : vehicle.name;
}

// A sweep channel's unit per metre of track: angles in rad, the rest in m.
std::string getResponseUnit(const std::string& channel) {
  const bool angle = channel.size() > 6 && channel.compare(channel.size() - 6, 6, ".pitch") == 0;
  return angle ? "rad/m" : "m/m";
}

Figure makeFigure(std::string name, std::string title, std::string caption, int columns,
                  int width_px, int height_px) {
  Figure figure;
  figure.name = std::move(name), figure.title = std::move(title);
  figure.caption = std::move(caption);
  figure.columns = columns, figure.width_px = width_px;
  figure.height_px = std::min(height_px, kMaxFigureHeight_px);
  return figure;
}

// A line (or, with points, markers) in palette colour `colour` (-1: its position).
Series makeSeries(std::string label, std::vector<double> x, std::vector<double> y, int colour = -1,
                  bool dashed = false, bool points = false) {
  Series s;
  s.label = std::move(label), s.x = std::move(x), s.y = std::move(y);
  s.colour = colour, s.dashed = dashed, s.points = points;
  return s;
}

const std::vector<double>& getColumn(const TimeHistory& history, const std::string& name) {
  static const std::vector<double> kNone;
  const int c = history.findChannel(name);
  return c < 0 ? kNone : history.columns[c];
}

// A channel of every run's window at speed `speed` (run_trace.h), against time.
Panel makeWindowPanel(const StudyDescription& study,
                      const std::vector<std::vector<RunTrace>>& traces, size_t speed,
                      const std::string& channel, std::string y_label) {
  Panel panel;
  panel.title = channel, panel.x_label = "t [s]", panel.y_label = std::move(y_label);
  for (size_t r = 0; r < study.runs.size(); ++r)
    panel.series.push_back(makeSeries(study.runs[r].label,
                                      getColumn(traces[r][speed].window, "time_s"),
                                      getColumn(traces[r][speed].window, channel)));
  return panel;
}

// An acceleration PSD panel, log-log from the first bin above 0 Hz of `grid` to 100 Hz.
Panel makePsdPanel(std::string title, const Spectrum& grid) {
  Panel panel;
  panel.title = std::move(title);
  panel.x_label = "f [Hz]", panel.y_label = "PSD [(m/s^2)^2/Hz]";
  panel.log_x = panel.log_y = true;
  panel.x_min = grid.frequency_Hz.size() > 1 ? grid.frequency_Hz[1] : 0.1;
  panel.x_max = 100.0;
  return panel;
}

// The same with one series per run: spectrum(r) is run r's.
Panel makeRunsPsdPanel(std::string title, const StudyDescription& study,
                       const std::function<const Spectrum&(size_t run)>& spectrum) {
  Panel panel = makePsdPanel(std::move(title), spectrum(0));
  for (size_t r = 0; r < study.runs.size(); ++r)
    panel.series.push_back(
        makeSeries(study.runs[r].label, spectrum(r).frequency_Hz, spectrum(r).psd));
  return panel;
}

// Fig. 3.3: the flexible body's free-free mode shapes along it, with its support points.
void addModeShapes(std::vector<Figure>& figures, const VehicleDescription& vehicle) {
  if (vehicle.flexible_bodies.empty()) return;
  const FlexibleBody& beam = vehicle.flexible_bodies[0];
  const std::string& body = vehicle.bodies[beam.body].name;
  Figure figure = makeFigure(
      "mode_shapes",
      "Free-free mode shapes of " + body + " (L = " + formatNumber(beam.length_m) + " m), " +
          getVehicleName(vehicle),
      "Thesis Fig. 3.3: the bending modes' shapes Phi_i(x) of the carbody as a free-free "
      "beam, with the secondary suspension's support points.",
      1, 1100, 600);
  Panel panel;
  panel.x_label = "x from the rear end [m]";
  panel.legend_corner = Panel::Corner::kBottomLeft;
  panel.y_label = "Phi_i [-]";
  for (size_t i = 0; i < beam.modes.size(); ++i) {
    Series s;
    s.label = "bending " + std::to_string(i + 1) + " (" +
              formatNumber(beam.modes[i].angular_frequency_rad_s / (2 * M_PI), "%.2f") + " Hz)";
    for (int k = 0; k <= 200; ++k) {
      s.x.push_back(beam.length_m * k / 200.0);
      s.y.push_back(calcFreeFreeModeShape(beam.modes[i].gamma_L, k / 200.0));
    }
    panel.series.push_back(std::move(s));
  }
  const VehicleLayout layout(vehicle, false);
  for (const SupportPoint& p : layout.getSupportPoints()) {
    const SuspensionElement& e = vehicle.elements[p.element];
    const ElementEnd& end = p.upper ? e.upper : e.lower;
    if (end.body == beam.body)
      panel.markers.push_back({0.5 * beam.length_m + end.offset_from_com_m[0], e.name});
  }
  figure.panels.push_back(std::move(panel));
  figures.push_back(std::move(figure));
}

// Fig. 3.8, 3.20: v = f lambda for each oscillatory mode, with lambda = 2a and 4a marked.
void addCriticalVelocity(std::vector<Figure>& figures, const StudyResults& results,
                         const VehicleDescription& vehicle, const std::vector<Mode>& modes) {
  Figure figure =
      makeFigure("critical_velocity", "Critical-velocity map, " + getVehicleName(vehicle),
                 "Thesis Fig. 3.8, 3.20: the speed v = f lambda at which a track wavelength "
                 "lambda excites each mode; vertical lines at lambda = 2a (bogies in phase) and 4a "
                 "(counter phase).",
                 1, 1100, 700);
  Panel panel;
  panel.x_label = "wavelength lambda [m]";
  panel.y_label = "speed v [km/h]";
  panel.log_x = panel.log_y = true;  // v = f lambda: parallel lines
  panel.legend_corner = Panel::Corner::kBottomRight;
  const double top =
      *std::max_element(results.study.speeds_m_s.begin(), results.study.speeds_m_s.end()) *
      kMsToKmh;
  panel.x_min = 1.0, panel.x_max = 150.0, panel.y_min = 10.0, panel.y_max = 2.0 * top;
  for (const Mode& m : modes) {
    if (!m.oscillatory) continue;
    Series s;
    const double f = m.damped_angular_frequency_rad_s / (2 * M_PI);
    s.label = m.name + " (" + formatNumber(f, "%.2f") + " Hz)";
    for (int k = 0; k <= 300; ++k) {
      const double lambda = 1.0 + 149.0 * k / 300.0;
      s.x.push_back(lambda), s.y.push_back(f * lambda * kMsToKmh);
    }
    panel.series.push_back(std::move(s));
  }
  const double spacing = calcBogieSpacing(vehicle);
  if (spacing > 0.0) panel.markers = {{spacing, "2a"}, {2 * spacing, "4a"}};
  figure.panels.push_back(std::move(panel));
  figures.push_back(std::move(figure));
}

// One panel per channel of a frequency sweep: |H| on a log axis.
Figure makeSweepFigure(const FrequencySweep& sweep, Figure figure) {
  figure.columns = 4;
  for (size_t c = 0; c < sweep.channels.size(); ++c) {
    Panel panel;
    panel.title = sweep.channels[c];
    panel.x_label = "f [Hz]";
    panel.y_label = "|H| [" + getResponseUnit(sweep.channels[c]) + "]";
    panel.log_y = true;
    Series s;
    for (size_t k = 0; k < sweep.points.size(); ++k)
      s.x.push_back(sweep.frequency_Hz[k]), s.y.push_back(std::abs(sweep.response[k][c]));
    panel.series.push_back(std::move(s));
    figure.panels.push_back(std::move(panel));
  }
  figure.height_px =
      std::min(320 * static_cast<int>((figure.panels.size() + 3) / 4), kMaxFigureHeight_px);
  return figure;
}

// Fig. 3.9 at each of the study's speeds, Fig. 3.10, 3.21 at the thesis's fixed wavelength.
void addFrequencyResponses(std::vector<Figure>& figures, const StudyResults& results,
                           const VehicleDescription& vehicle) {
  const StateSpaceModel model(vehicle);
  for (double v : results.study.speeds_m_s) {
    const FrequencySweep sweep =
        calcFrequencySweep(model, vehicle, makeWavelengthSweep(v, 0.1, 30, 600));
    figures.push_back(makeSweepFigure(
        sweep,
        makeFigure("frf_" + getSpeedTag(v),
                   "Frequency response at " + getSpeedText(v) + " (wavelength v / f), " +
                       getVehicleName(vehicle),
                   "Thesis Fig. 3.9: each coordinate's and support point's response per metre of "
                   "harmonic track amplitude, at " +
                       getSpeedText(v) + ".",
                   4, 1400, 0)));
  }
  const double spacing = calcBogieSpacing(vehicle);
  if (spacing <= 0.0) return;
  const double lambda = spacing / kFixedWavelengthBogieRatio;
  const FrequencySweep sweep =
      calcFrequencySweep(model, vehicle, makeSpeedSweep(lambda, 0.1, 30, 600));
  figures.push_back(makeSweepFigure(
      sweep,
      makeFigure("frf_wavelength",
                 "Frequency response at lambda = 2a / 1.75 = " + formatNumber(lambda, "%.2f") +
                     " m (speed f lambda), " + getVehicleName(vehicle),
                 "Thesis Fig. 3.10, 3.21: the same at a fixed wavelength, 2a / 1.75, halfway "
                 "between counter-phase and in-phase bogie excitation; the peaks are the modes.",
                 4, 1400, 0)));
}

// Fig. 3.16, 3.17: the first Nishimura air spring's H = F / dL and k_eq, c_eq.
void addAirSpring(std::vector<Figure>& figures, const VehicleDescription& vehicle) {
  const auto air = std::find_if(vehicle.elements.begin(), vehicle.elements.end(),
                                [](auto& e) { return e.kind == ElementKind::kNishimuraAirSpring; });
  if (air == vehicle.elements.end()) return;
  Figure figure =
      makeFigure("airspring", "Nishimura air spring " + air->name + ", " + getVehicleName(vehicle),
                 "Thesis Fig. 3.16, 3.17: the air spring's dynamic stiffness H = F / dL and its "
                 "equivalent stiffness k_eq = Re H and damping c_eq = Im H / W, with its damping "
                 "times 0.5, 1 and 2.",
                 2, 1200, 800);
  const char* titles[] = {"|H|", "arg H", "k_eq = Re H", "c_eq = Im H / W"};
  const char* units[] = {"|H| [N/m]", "arg H [deg]", "k_eq [N/m]", "c_eq [N s/m]"};
  for (int p = 0; p < 4; ++p) {
    Panel panel;
    panel.title = titles[p], panel.x_label = "f [Hz]", panel.y_label = units[p];
    for (double factor : {0.5, 1.0, 2.0}) {
      SuspensionElement varied = *air;
      varied.damping_N_s_per_m *= factor;
      Series s;
      s.label = "c x " + formatNumber(factor);
      for (int k = 0; k <= 400; ++k) {
        const double f = 40.0 * k / 400.0, w = 2 * M_PI * f;
        const std::complex<double> h = calcAirSpringStiffness(varied, w);
        const double values[] = {std::abs(h), std::arg(h) * 180.0 / M_PI, h.real(),
                                 calcAirSpringEquivalentDamping(varied, w)};
        s.x.push_back(f), s.y.push_back(values[p]);
      }
      panel.series.push_back(std::move(s));
    }
    figure.panels.push_back(std::move(panel));
  }
  figures.push_back(std::move(figure));
}

// Fig. 4.5 and 4.3 for each controlled run: the first damper's performance curve (times K_PC)
// with the run's working points, and its required and applied force and currents over a window.
void addDamperFigures(std::vector<Figure>& figures, const StudyResults& results,
                      const VehicleDescription& vehicle,
                      const std::vector<std::vector<RunTrace>>& traces) {
  if (vehicle.semi_active_dampers.empty()) return;
  const DamperCurve& curve = vehicle.damper_curves[vehicle.semi_active_dampers[0].curve];
  const StudyDescription& study = results.study;
  for (size_t r = 1; r < study.runs.size(); ++r) {
    const StudyRun& run = study.runs[r];
    if (!run.control) continue;
    const double kpc = run.control->kpc;
    const std::string damper = traces[r][0].damper;
    Figure points =
        makeFigure("damper_curve_" + getRunSlug(run),
                   "Performance curve of " + damper + " (K_PC " + formatNumber(kpc) +
                       ") and working points, " + run.label + ", " + getVehicleName(vehicle),
                   "Thesis Fig. 4.5: the force the damper can give, between K_PC F_min and K_PC "
                   "F_max at each elongation rate, and where the run worked (-u_F against dL', " +
                       formatNumber(TraceWindows{}.working_points_s) + " s after settling).",
                   2, 1200, 900);
    Figure forces =
        makeFigure("damper_forces_" + getRunSlug(run),
                   "Required and applied force of " + damper + ", " + run.label + ", " +
                       getVehicleName(vehicle),
                   "Thesis Fig. 4.3: the required force u_R and intermediate current I_R (red), "
                   "the lagged current I and the applied force u_F (blue), over " +
                       formatNumber(TraceWindows{}.force_window_s) + " s after settling.",
                   2, 1300, 330 * static_cast<int>(study.speeds_m_s.size()));
    for (size_t s = 0; s < study.speeds_m_s.size(); ++s) {
      const RunTrace& trace = traces[r][s];
      Panel curve_panel;
      curve_panel.title = getSpeedText(study.speeds_m_s[s]);
      curve_panel.x_label = "elongation rate dL' [m/s]";
      curve_panel.y_label = "damper force -u_F [N]";
      // The working points' range (a locked damper's are near 0), else twice the knee.
      double v_max = 0.0;
      for (double v : trace.rate_m_s) v_max = std::max(v_max, 1.1 * std::abs(v));
      if (!(v_max > 0.0)) v_max = 2 * curve.knee_velocity_m_s;
      Series working = makeSeries("working points", trace.rate_m_s, {}, 2, false, true);
      for (double f : trace.force_N) working.y.push_back(-f);
      Series f_max = makeSeries("K_PC F_max", {}, {}, 1),
             f_min = makeSeries("K_PC F_min", {}, {}, 0, true);
      for (int k = -200; k <= 200; ++k) {
        const double v = v_max * k / 200.0, sign = v < 0 ? -1.0 : 1.0;
        f_max.x.push_back(v), f_max.y.push_back(sign * kpc * calcMaxDamperForce(curve, v));
        f_min.x.push_back(v), f_min.y.push_back(sign * kpc * calcMinDamperForce(curve, v));
      }
      curve_panel.series = {std::move(working), std::move(f_max), std::move(f_min)};
      points.panels.push_back(std::move(curve_panel));

      // The first force_window_s of the window: the switching is dense.
      const std::vector<double>& time = getColumn(trace.window, "time_s");
      const size_t n = findFirstSampleAt(time, study.settle_s + TraceWindows{}.force_window_s);
      const auto head = [&](const std::string& name) {
        const std::vector<double>& column = getColumn(trace.window, name);
        return std::vector<double>(column.begin(), column.begin() + std::min(n, column.size()));
      };
      const std::vector<double> t = head("time_s");
      Panel force_panel, current_panel;
      force_panel.title = current_panel.title = getSpeedText(study.speeds_m_s[s]);
      force_panel.x_label = current_panel.x_label = "t [s]";
      force_panel.y_label = "force on the upper end [N]";
      current_panel.y_label = "current [-]";
      force_panel.series = {makeSeries("u_R", t, head(damper + ".u_R"), 1),
                            makeSeries("u_F", t, head(damper + ".u_F"), 0)};
      current_panel.series = {makeSeries("I_R", t, head(damper + ".I_R"), 1),
                              makeSeries("I", t, head(damper + ".I"), 0)};
      forces.panels.push_back(std::move(force_panel));
      forces.panels.push_back(std::move(current_panel));
    }
    figures.push_back(std::move(points));
    figures.push_back(std::move(forces));
  }
}

// Fig. 5.2, 5.3, 5.4 at each speed: bending accelerations over a window, support-point PSDs and
// the RMS of every quantity, each run against the others.
void addSpeedFigures(std::vector<Figure>& figures, const StudyResults& results,
                     const VehicleDescription& vehicle,
                     const std::vector<std::vector<RunTrace>>& traces) {
  const StudyDescription& study = results.study;
  const std::vector<std::string> bending = findBendingAccelerationChannels(results.quantities);
  for (size_t s = 0; s < study.speeds_m_s.size(); ++s) {
    const std::string speed = getSpeedText(study.speeds_m_s[s]);
    const std::string tag = getSpeedTag(study.speeds_m_s[s]);
    if (!bending.empty()) {
      Figure figure = makeFigure(
          "bending_acc_" + tag,
          "Bending-mode accelerations at " + speed + ", " + getVehicleName(vehicle),
          "Thesis Fig. 5.2: the bending modes' accelerations, every run, over " +
              formatNumber(TraceWindows{}.window_s) + " s after settling, at " + speed + ".",
          1, 1300, 330 * static_cast<int>(bending.size()));
      for (const std::string& channel : bending)
        figure.panels.push_back(
            makeWindowPanel(study, traces, s, channel, "acceleration [m/s^2]"));
      figures.push_back(std::move(figure));
    }

    Figure psd =
        makeFigure("psd_support_" + tag,
                   "Support-point acceleration PSD at " + speed + ", " + getVehicleName(vehicle),
                   "Thesis Fig. 5.3: Welch PSD of the carbody support points' accelerations, every "
                   "run, at " +
                       speed + ".",
                   2, 1300, 560);
    size_t support = 0;
    for (const StudyQuantity& q : results.quantities) {
      if (!q.support) continue;
      psd.panels.push_back(makeRunsPsdPanel(
          q.label + " (" + q.acceleration_channel + ")", study,
          [&](size_t r) -> const Spectrum& { return results.runs[r][s].support_psd[support]; }));
      ++support;
    }
    if (!psd.panels.empty()) figures.push_back(std::move(psd));

    Figure rms = makeFigure(
        "rms_" + tag, "RMS at " + speed + ", " + getVehicleName(vehicle),
        "Thesis Fig. 5.4: the RMS after settling of each quantity's displacement (top) and "
        "acceleration (bottom), every run, at " +
            speed + ".",
        static_cast<int>(results.quantities.size()) + 1, 1500, 700);
    // Each row: a panel per quantity, then the runs' key (the first row's) or nothing.
    for (bool acceleration : {false, true})
      for (size_t i = 0; i < results.quantities.size(); ++i) {
        const StudyQuantity& q = results.quantities[i];
        Panel panel;
        panel.title = q.label;
        panel.y_label = acceleration ? "[" + q.acceleration_unit + "]" : "[" + q.unit + "]";
        panel.categories = {acceleration ? "acc." : "disp."};
        panel.legend = false;
        for (size_t r = 0; r < study.runs.size(); ++r) {
          const RunSummary& summary = results.runs[r][s];
          panel.series.push_back(makeSeries(
              study.runs[r].label, {},
              {acceleration ? summary.acceleration_rms[i] : summary.displacement_rms[i]}));
        }
        rms.panels.push_back(std::move(panel));
        if (i + 1 < results.quantities.size()) continue;
        Panel key;
        key.legend_only = true;
        key.categories = rms.panels.back().categories;  // a colour box per run, as the bars
        if (!acceleration) key.series = rms.panels.back().series;
        rms.panels.push_back(std::move(key));
      }
    figures.push_back(std::move(rms));
  }
}

// With the lateral plane: the passive vehicle's root locus and least damping against speed in the
// study's plane (the linear model, every oscillatory mode from 10 km/h to twice the fastest run or
// past the critical speed), then per speed the carbody's lateral, roll and yaw accelerations (the
// 3-D time histories) and the comfort points' lateral-acceleration PSDs.
void addLateralFigures(std::vector<Figure>& figures, const StudyResults& results,
                       const VehicleDescription& vehicle,
                       const std::vector<std::vector<RunTrace>>& traces) {
  const StudyDescription& study = results.study;
  if (study.plane == Plane::kVertical) return;
  const VehicleLayout layout(vehicle, false, study.plane, study.weight);
  const LinearModel model(layout);
  const StateMatrixAtSpeed calc_a = [&](double v) { return model.calcA(v); };
  const double top = *std::max_element(study.speeds_m_s.begin(), study.speeds_m_s.end()) * kMsToKmh;
  std::vector<LocusPoint> locus;
  const double last = std::max(2.0 * top, 300.0);
  for (int k = 0; k <= 120; ++k)
    locus.push_back(calcLocusPoint(calc_a, (10.0 + (last - 10.0) * k / 120) / kMsToKmh));
  const CriticalSpeed critical = findCriticalSpeed(calc_a, locus, 0.1 / kMsToKmh);
  Figure figure = makeFigure(
      "lateral_stability", "Lateral stability, " + getVehicleName(vehicle),
      "The passive vehicle's linear model in the study's plane (" +
          std::string(getPlaneName(study.plane)) +
          "): every oscillatory mode's eigenvalue from 10 to " + formatNumber(last, "%.0f") +
          " km/h (left, Im against Re, Re from -100 1/s), and the least damping ratio against "
          "speed (right)" +
          (critical.found ? "; the critical speed " +
                                formatNumber(critical.speed_m_s * kMsToKmh, "%.1f") + " km/h marked"
                          : "") +
          ".",
      2, 1300, 600);
  Panel root;
  root.title = "root locus", root.x_label = "Re lambda [1/s]",
  root.y_label = "Im lambda / 2 pi [Hz]";
  root.legend = false;
  Series points;
  points.points = true;
  for (const LocusPoint& p : locus)
    for (const LocusMode& m : p.modes)
      points.x.push_back(m.eigenvalue.real()), points.y.push_back(m.frequency_Hz);
  // The overdamped wheelset modes reach far to the left: the axis shows the lightly damped ones.
  double right = 1.0;
  for (double re : points.x) right = std::max(right, 1.1 * re);
  root.x_min = -100.0, root.x_max = right;
  root.series.push_back(points);
  Panel least;
  least.title = "least stable mode", least.x_label = "speed [km/h]";
  least.y_label = "damping ratio [-]";
  least.legend = false;
  Series line;
  for (const LocusPoint& p : locus)
    if (const LocusMode* m = p.getLeastStable())
      line.x.push_back(p.speed_m_s * kMsToKmh), line.y.push_back(m->damping_ratio);
  least.series.push_back(line);
  if (critical.found)
    least.markers = {{critical.speed_m_s * kMsToKmh,
                      "V_crit " + formatNumber(critical.speed_m_s * kMsToKmh, "%.0f")}};
  figure.panels = {root, least};
  figures.push_back(std::move(figure));

  const std::vector<std::string> lateral = findLateralAccelerationChannels(results.quantities);
  for (size_t s = 0; s < study.speeds_m_s.size(); ++s) {
    const std::string speed = getSpeedText(study.speeds_m_s[s]);
    const std::string tag = getSpeedTag(study.speeds_m_s[s]);
    Figure history = makeFigure(
        "lateral_acc_" + tag,
        "Carbody lateral, roll and yaw accelerations at " + speed + ", " + getVehicleName(vehicle),
        "The carbody's lateral (m/s^2), roll and yaw (rad/s^2) accelerations, every run, over " +
            formatNumber(TraceWindows{}.window_s) + " s after settling, at " + speed + ".",
        1, 1300, 330 * static_cast<int>(lateral.size()));
    for (const std::string& channel : lateral)
      history.panels.push_back(makeWindowPanel(study, traces, s, channel,
                                               channel.find(".y.") != std::string::npos
                                                   ? "acceleration [m/s^2]"
                                                   : "acceleration [rad/s^2]"));
    if (!history.panels.empty()) figures.push_back(std::move(history));
    Figure psd = makeFigure(
        "psd_lateral_" + tag,
        "Lateral acceleration PSD at the comfort points at " + speed + ", " +
            getVehicleName(vehicle),
        "Welch PSD of the lateral acceleration at each comfort point (at the supports' height), "
        "every run, at " +
            speed + ".",
        static_cast<int>(std::min<size_t>(3, results.comfort_points.size())), 1300, 560);
    for (size_t p = 0; p < results.comfort_points.size(); ++p)
      psd.panels.push_back(makeRunsPsdPanel(
          results.comfort_points[p].label, study,
          [&](size_t r) -> const Spectrum& { return results.runs[r][s].lateral_psd.at(p); }));
    if (!psd.panels.empty()) figures.push_back(std::move(psd));
  }
}

// For each K_PC sweep: force ratio and mean variation % against K_PC (section 5.1.1), and the
// support points' PSD for every K_PC (Fig. 5.7).
void addSweepFigures(std::vector<Figure>& figures, const StudyResults& results,
                     const VehicleDescription& vehicle) {
  const StudyDescription& study = results.study;
  for (const auto& [entry, runs] : findSweeps(results)) {
    const std::string name = study.runs[runs[0]].control->controller;
    const std::string slug = std::to_string(entry + 1);  // the [[run]] entry's number
    Figure trend =
        makeFigure("kpc_sweep_" + slug, "K_PC sweep of " + name + ", " + getVehicleName(vehicle),
                   "Thesis section 5.1.1: the damper force ratio to passive and the mean over the "
                   "speeds of each quantity's acceleration variation % against K_PC.",
                   2, 1300, 560);
    Panel ratio, variation;
    ratio.title = "force ratio", ratio.x_label = variation.x_label = "K_PC";
    ratio.y_label = "mean damper force RMS / passive [-]";
    variation.title = "acceleration variation", variation.y_label = "variation [%]";
    Series ratio_series = makeSeries("force ratio", {}, {});
    for (size_t r : runs)
      ratio_series.x.push_back(study.runs[r].control->kpc),
          ratio_series.y.push_back(calcForceRatio(results, r));
    ratio.series.push_back(std::move(ratio_series));
    for (size_t i = 0; i < results.quantities.size(); ++i) {
      Series s = makeSeries(results.quantities[i].label, {}, {});
      for (size_t r : runs)
        s.x.push_back(study.runs[r].control->kpc),
            s.y.push_back(meanAccelerationVariation(results, r, i));
      variation.series.push_back(std::move(s));
    }
    trend.panels = {std::move(ratio), std::move(variation)};
    figures.push_back(std::move(trend));

    Figure psd =
        makeFigure("kpc_sweep_psd_" + slug,
                   "Support-point acceleration PSD over the K_PC sweep of " + name + ", " +
                       getVehicleName(vehicle),
                   "Thesis Fig. 5.7: the support points' acceleration PSD for every K_PC of the "
                   "sweep (the passive run dashed), at every speed.",
                   2, 1300, 420 * static_cast<int>(study.speeds_m_s.size()));
    for (size_t s = 0; s < study.speeds_m_s.size(); ++s) {
      size_t support = 0;
      for (const StudyQuantity& q : results.quantities) {
        if (!q.support) continue;
        const Spectrum& passive = results.runs[0][s].support_psd[support];
        Panel panel = makePsdPanel(q.label + " at " + getSpeedText(study.speeds_m_s[s]), passive);
        panel.legend = s == 0 && support == 0;
        panel.series.push_back(makeSeries("passive", passive.frequency_Hz, passive.psd, 7, true));
        for (size_t k = 0; k < runs.size(); ++k) {
          const Spectrum& c = results.runs[runs[k]][s].support_psd[support];
          panel.series.push_back(
              makeSeries("K_PC " + formatNumber(study.runs[runs[k]].control->kpc), c.frequency_Hz,
                         c.psd, static_cast<int>(k < 7 ? k : k + 1)));
        }
        psd.panels.push_back(std::move(panel));
        ++support;
      }
    }
    if (!psd.panels.empty()) figures.push_back(std::move(psd));
  }
}

}  // namespace

std::vector<Figure> makeReportFigures(const StudyResults& results,
                                      const VehicleDescription& vehicle,
                                      const std::vector<Mode>& modes,
                                      const std::vector<std::vector<RunTrace>>& traces) {
  std::vector<Figure> figures;
  addModeShapes(figures, vehicle);
  addCriticalVelocity(figures, results, vehicle, modes);
  addFrequencyResponses(figures, results, vehicle);
  addAirSpring(figures, vehicle);
  addDamperFigures(figures, results, vehicle, traces);
  addSpeedFigures(figures, results, vehicle, traces);
  addLateralFigures(figures, results, vehicle, traces);
  addSweepFigures(figures, results, vehicle);
  return figures;
}

}  // namespace railsim
