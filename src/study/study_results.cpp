#include "study/study_results.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "analysis/spectrum.h"
#include "model/free_free_beam.h"
#include "run/simulation_options.h"

namespace railsim {
namespace {

const std::vector<double>& getColumn(const TimeHistory& history, const std::string& name) {
  const int c = history.findChannel(name);
  if (c < 0) throw std::logic_error("the run has no channel " + name);
  return history.columns[c];
}

// RMS over the samples from `first`; a non-finite sample fails the run.
double calcFiniteRms(const TimeHistory& history, const std::string& name, size_t first) {
  const std::vector<double>& x = getColumn(history, name);
  for (size_t k = first; k < x.size(); ++k)
    if (!std::isfinite(x[k]))
      throw SimulationError("channel " + name + " is not finite at t = " +
                            std::to_string(history.columns[0][k]) + " s");
  return calcRms(x, first);
}

double meanOverSpeeds(const StudyResults& results, size_t run) {
  double sum = 0.0;
  for (const RunSummary& s : results.runs[run]) sum += calcMeanDamperForce(s);
  return sum / results.runs[run].size();
}

// The sum over the support points of their PSDs, each bin averaged with its neighbours (5 bins).
std::vector<double> calcSmoothedSupportPsd(const RunSummary& run) {
  const size_t n = run.support_psd[0].psd.size();
  std::vector<double> sum(n, 0.0), smooth(n, 0.0);
  for (const Spectrum& s : run.support_psd)
    for (size_t k = 0; k < n; ++k) sum[k] += s.psd[k];
  for (size_t k = 0; k < n; ++k) {
    const size_t first = k < 2 ? 0 : k - 2, last = std::min(n - 1, k + 2);
    for (size_t j = first; j <= last; ++j) smooth[k] += sum[j] / (last - first + 1);
  }
  return smooth;
}

}  // namespace

int findCarbody(const VehicleDescription& vehicle) {
  if (!vehicle.flexible_bodies.empty()) return vehicle.flexible_bodies[0].body;
  int best = -1;
  for (size_t b = 0; b < vehicle.bodies.size(); ++b)
    if (vehicle.bodies[b].role == BodyRole::kFree &&
        (best < 0 || vehicle.bodies[b].mass_kg > vehicle.bodies[best].mass_kg))
      best = static_cast<int>(b);
  return best;
}

std::vector<StudyQuantity> findStudyQuantities(const VehicleLayout& layout) {
  const VehicleDescription& vehicle = layout.getVehicle();
  const int carbody = findCarbody(vehicle);
  std::vector<StudyQuantity> quantities;
  if (carbody < 0) return quantities;
  for (const Coordinate& c : layout.getFreeCoordinates()) {
    if (c.body != carbody) continue;
    StudyQuantity q;
    q.channel = c.name;
    q.acceleration_channel = c.name + ".acc";
    q.factor = 1000.0;
    const bool angle = c.kind == Coordinate::Kind::kPitch || c.kind == Coordinate::Kind::kRoll ||
                       c.kind == Coordinate::Kind::kYaw;
    q.unit = angle ? "mrad" : "mm";
    q.acceleration_unit = angle ? "rad/s^2" : "m/s^2";
    switch (c.kind) {
      case Coordinate::Kind::kBounce:
        q.label = "z_A";
        break;
      case Coordinate::Kind::kPitch:
        q.label = "theta_A";
        break;
      case Coordinate::Kind::kBending:
        q.label = "G_" + std::to_string(c.mode + 1);
        break;
      case Coordinate::Kind::kLateral:
        q.label = "y_A";
        break;
      case Coordinate::Kind::kRoll:
        q.label = "phi_A";
        break;
      case Coordinate::Kind::kYaw:
        q.label = "psi_A";
        break;
      case Coordinate::Kind::kWheelsetBounce:
      case Coordinate::Kind::kWheelsetRoll:
        throw std::logic_error("a carbody coordinate of a wheelset's kind");
    }
    quantities.push_back(q);
  }
  // Support points on the carbody, rear (smallest x) first.
  std::vector<std::pair<double, std::string>> supports;
  for (const SupportPoint& p : layout.getSupportPoints()) {
    const BodyPoint& end = layout.getEnd(p.element, p.upper);
    if (end.body != carbody) continue;
    const double x = vehicle.bodies[end.body].com_position_m[0] + end.offset_from_com_m[0];
    supports.emplace_back(x, vehicle.elements[p.element].name + (p.upper ? ".upper" : ".lower"));
  }
  std::stable_sort(supports.begin(), supports.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  const bool thesis_labels = supports.size() == 2 && supports[0].first < supports[1].first;
  for (size_t s = 0; s < supports.size(); ++s) {
    StudyQuantity q;
    q.label = thesis_labels ? (s == 0 ? "R" : "F") : supports[s].second;
    q.channel = supports[s].second + ".z";
    q.acceleration_channel = supports[s].second + ".acc";
    q.unit = "mm";
    q.acceleration_unit = "m/s^2";
    q.factor = 1000.0;
    q.support = true;
    quantities.push_back(q);
  }
  return quantities;
}

std::vector<ComfortPoint> findComfortPoints(const VehicleLayout& layout) {
  const VehicleDescription& vehicle = layout.getVehicle();
  const int carbody = findCarbody(vehicle);
  std::vector<ComfortPoint> points;
  if (carbody < 0) return points;
  // The point dx ahead of a body's centre of mass: its bounce, pitch and each of its bending
  // modes' shape there; with the lateral plane, its lateral row at `offset` (dx, dy, dz).
  const std::vector<Coordinate>& free = layout.getFreeCoordinates();
  const auto makePoint = [&](const std::string& label, int body, const Vec3& offset) {
    const double dx = offset[0];
    ComfortPoint point{label, dx, {}, {}};
    for (const Coordinate& c : free) {
      if (c.body != body) continue;
      if (c.kind != Coordinate::Kind::kBounce && c.kind != Coordinate::Kind::kPitch &&
          c.kind != Coordinate::Kind::kBending)
        continue;
      double factor = 1.0;
      if (c.kind == Coordinate::Kind::kPitch) factor = dx;
      if (c.kind == Coordinate::Kind::kBending)
        for (const FlexibleBody& beam : vehicle.flexible_bodies)
          if (beam.body == body)
            factor = calcFreeFreeModeShape(beam.modes[c.mode].gamma_L, 0.5 + dx / beam.length_m);
      point.terms.emplace_back(c.name + ".acc", factor);
    }
    if (layout.getPlane() != Plane::kVertical) {
      const BodyPoint at = layout.makePoint(body, offset);
      const std::vector<double>& row = at.jacobian[1];
      for (size_t k = 0; k < free.size(); ++k) {
        const double factor = row[layout.getNumConstrained() + k];
        if (factor != 0.0) point.lateral_terms.emplace_back(free[k].name + ".acc", factor);
      }
    }
    return point;
  };
  // The supports' height (R, F and the centre are judged there; 0 without supports).
  double support_height = 0.0;
  int heights = 0;
  for (const SupportPoint& p : layout.getSupportPoints()) {
    const BodyPoint& end = layout.getEnd(p.element, p.upper);
    if (end.body == carbody) support_height += end.offset_from_com_m[2], ++heights;
  }
  if (heights > 0) support_height /= heights;
  // The supports as the table labels them (R, F), with the centre between them.
  std::vector<ComfortPoint> supports;
  for (const StudyQuantity& q : findStudyQuantities(layout)) {
    if (!q.support) continue;
    for (const SupportPoint& p : layout.getSupportPoints()) {
      const std::string name = vehicle.elements[p.element].name + (p.upper ? ".upper" : ".lower");
      if (name + ".acc" == q.acceleration_channel)
        supports.push_back(makePoint(
            q.label, carbody,
            {layout.getEnd(p.element, p.upper).offset_from_com_m[0], 0.0, support_height}));
    }
  }
  if (!supports.empty()) points.push_back(supports.front());
  points.push_back(makePoint("centre", carbody, {0.0, 0.0, support_height}));
  for (size_t s = 1; s < supports.size(); ++s) points.push_back(supports[s]);
  // Then the model file's own, in its order.
  for (const ComfortPointSpec& spec : vehicle.comfort_points)
    points.push_back(makePoint(spec.name, spec.point.body, spec.point.offset_from_com_m));
  return points;
}

std::vector<DamperChannels> findDamperChannels(const VehicleDescription& vehicle, Plane plane) {
  std::vector<DamperChannels> dampers;
  for (const SemiActiveDamper& d : vehicle.semi_active_dampers) {
    switch (d.direction) {
      case DamperDirection::kVertical:
        dampers.push_back(
            {d.name, d.name + ".u_F", vehicle.elements[d.element].name + ".damper_force"});
        break;
      case DamperDirection::kLateral:
        if (plane != Plane::kVertical) dampers.push_back({d.name, d.name + ".u_F", ""});
        break;
    }
  }
  return dampers;
}

RunSummary summarizeRun(const TimeHistory& history, const std::vector<StudyQuantity>& quantities,
                        const std::vector<DamperChannels>& dampers,
                        const std::vector<ComfortPoint>& comfort_points, bool controlled,
                        const StudyDescription& study) {
  const std::vector<double>& time = history.columns[0];
  const size_t first = findFirstSampleAt(time, study.settle_s);
  RunSummary summary;
  summary.notes = history.notes;
  for (const StudyQuantity& q : quantities) {
    summary.displacement_rms.push_back(q.factor * calcFiniteRms(history, q.channel, first));
    summary.acceleration_rms.push_back(calcFiniteRms(history, q.acceleration_channel, first));
  }
  // A passive element without damping has no damper_force channel: its damper force is 0.
  for (const DamperChannels& d : dampers) {
    const std::string& channel = controlled ? d.controlled : d.passive;
    summary.damper_force_rms.push_back((controlled || history.findChannel(channel) > 0) &&
                                               !channel.empty()
                                           ? calcFiniteRms(history, channel, first)
                                           : 0.0);
    summary.damper_in_mean.push_back(!d.passive.empty());
  }
  const double rate = 1.0 / study.simulation.output_interval_s;
  WelchOptions welch;
  welch.segment_length = std::min(study.psd_segment, time.size() - first);
  for (const StudyQuantity& q : quantities) {
    if (!q.support) continue;
    const std::vector<double>& a = getColumn(history, q.acceleration_channel);
    summary.support_psd.push_back(
        calcWelchPsd(std::vector<double>(a.begin() + first, a.end()), rate, welch));
  }
  const auto sum = [&](const std::vector<std::pair<std::string, double>>& terms) {
    std::vector<double> a(time.size(), 0.0);
    for (const auto& [channel, factor] : terms) {
      const std::vector<double>& x = getColumn(history, channel);
      for (size_t k = 0; k < a.size(); ++k) a[k] += factor * x[k];
    }
    return a;
  };
  for (const ComfortPoint& point : comfort_points) {
    const std::vector<double> a = sum(point.terms);
    ComfortSummary comfort;
    const std::vector<double> wb = applyWeighting(a, rate, ComfortWeighting::kWb);
    comfort.wb_rms_m_s2 = calcRms(wb, first);
    comfort.wk_rms_m_s2 = calcRms(applyWeighting(a, rate, ComfortWeighting::kWk), first);
    // EN 12299's index needs one whole block after the settling time.
    if (countWholeBlocks(time, study.settle_s) > 0)
      comfort.mean_comfort = calcMeanComfortVertical(time, wb, study.settle_s);
    if (canCalcSperling(time.size() - first, rate))
      comfort.sperling_wz =
          calcSperlingIndex(std::vector<double>(a.begin() + first, a.end()), rate, study.sperling);
    if (study.plane != Plane::kVertical) {
      const std::vector<double> lateral = sum(point.lateral_terms);
      summary.lateral_psd.push_back(
          calcWelchPsd(std::vector<double>(lateral.begin() + first, lateral.end()), rate, welch));
      const std::vector<double> wd = applyWeighting(lateral, rate, ComfortWeighting::kWd);
      comfort.wd_rms_m_s2 = calcRms(wd, first);
      if (countWholeBlocks(time, study.settle_s) > 0)
        comfort.mean_comfort_full = calcMeanComfort(time, wd, wb, study.settle_s);
      if (canCalcSperling(time.size() - first, rate))
        comfort.sperling_wz_lateral =
            calcSperlingIndex(std::vector<double>(lateral.begin() + first, lateral.end()), rate,
                              study.sperling, SperlingDirection::kLateral);
    }
    summary.comfort.push_back(comfort);
  }
  return summary;
}

double meanAccelerationVariation(const StudyResults& results, size_t run, size_t quantity) {
  double sum = 0.0;
  for (size_t s = 0; s < results.runs[run].size(); ++s)
    sum += calcVariationPercent(results.runs[0][s].acceleration_rms[quantity],
                                results.runs[run][s].acceleration_rms[quantity]);
  return sum / results.runs[run].size();
}

EffectiveBand findEffectiveBand(const RunSummary& passive, const RunSummary& controlled) {
  EffectiveBand band;
  if (passive.support_psd.empty() || controlled.support_psd.empty()) return band;
  const std::vector<double> p = calcSmoothedSupportPsd(passive),
                            c = calcSmoothedSupportPsd(controlled);
  const std::vector<double>& f = passive.support_psd[0].frequency_Hz;
  const auto ratio = [&](size_t k) { return p[k] > 0.0 ? c[k] / p[k] : 1.0; };
  size_t best = 1;
  for (size_t k = 1; k < f.size() && f[k] < 40.0; ++k)
    if (ratio(k) < ratio(best)) best = k;
  size_t low = best, high = best;
  while (low > 0 && ratio(low - 1) < 1.0) --low;
  while (high + 1 < f.size() && ratio(high + 1) < 1.0) ++high;
  band.peak_Hz = f[best];
  band.reduction_percent = 100.0 * (1.0 - ratio(best));
  band.low_Hz = f[low];
  band.high_Hz = f[high];
  return band;
}

double calcForceRatio(const StudyResults& results, size_t run) {
  const double passive = meanOverSpeeds(results, 0);
  return passive > 0.0 ? meanOverSpeeds(results, run) / passive : 0.0;
}

double calcMeanDamperForce(const RunSummary& summary) {
  double sum = 0.0;
  int n = 0;
  for (size_t d = 0; d < summary.damper_force_rms.size(); ++d)
    if (d >= summary.damper_in_mean.size() || summary.damper_in_mean[d])
      sum += summary.damper_force_rms[d], ++n;
  return n > 0 ? sum / n : 0.0;
}

}  // namespace railsim
