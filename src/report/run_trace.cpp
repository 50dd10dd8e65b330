#include "report/run_trace.h"

#include <algorithm>

#include "analysis/spectrum.h"

namespace railsim {

std::vector<std::string> findBendingAccelerationChannels(
    const std::vector<StudyQuantity>& quantities) {
  std::vector<std::string> channels;
  for (const StudyQuantity& q : quantities)
    if (q.label.rfind("G_", 0) == 0) channels.push_back(q.acceleration_channel);
  return channels;
}

RunTrace extractRunTrace(const TimeHistory& history, const std::vector<StudyQuantity>& quantities,
                         const std::vector<DamperChannels>& dampers, double settle,
                         const TraceWindows& windows) {
  RunTrace trace;
  const std::vector<double>& time = history.columns[0];
  const size_t first = findFirstSampleAt(time, settle);
  const size_t end = findFirstSampleAt(time, settle + windows.window_s);
  std::vector<std::string> channels = findBendingAccelerationChannels(quantities);
  for (const std::string& channel : findLateralAccelerationChannels(quantities))
    channels.push_back(channel);
  if (!dampers.empty()) {
    trace.damper = dampers[0].name;
    for (const char* suffix : {".u_R", ".I_R", ".I", ".u_F"})
      channels.push_back(trace.damper + suffix);
  }
  trace.window.names.push_back("time_s");
  trace.window.columns.emplace_back(time.begin() + first, time.begin() + end);
  for (const std::string& name : channels) {
    const int c = history.findChannel(name);
    if (c <= 0) continue;
    trace.window.names.push_back(name);
    const std::vector<double>& column = history.columns[c];
    trace.window.columns.emplace_back(column.begin() + first, column.begin() + end);
  }

  const int rate = history.findChannel(trace.damper + ".rate");
  const int force = history.findChannel(trace.damper + ".u_F");
  if (trace.damper.empty() || rate <= 0 || force <= 0) return trace;
  const size_t last = findFirstSampleAt(time, settle + windows.working_points_s);
  const size_t most = std::max<size_t>(1, windows.max_working_points);
  const size_t stride = std::max<size_t>(1, (last - first + most - 1) / most);
  for (size_t k = first; k < last; k += stride) {
    trace.rate_m_s.push_back(history.columns[rate][k]);
    trace.force_N.push_back(history.columns[force][k]);
  }
  return trace;
}

std::vector<std::string> findLateralAccelerationChannels(
    const std::vector<StudyQuantity>& quantities) {
  std::vector<std::string> channels;
  for (const StudyQuantity& q : quantities)
    if (q.label == "y_A" || q.label == "phi_A" || q.label == "psi_A")
      channels.push_back(q.acceleration_channel);
  return channels;
}

}  // namespace railsim
