// What the report's figures need of a run's time history, kept while a study runs (the runner
// drops each history once it is summarized): a short window of the bending-mode accelerations
// and of the first semi-active damper's forces and currents (thesis Fig. 5.2, 4.3), and that
// damper's working points, elongation rate against force, over a longer one (Fig. 4.5).
#pragma once

#include <string>
#include <vector>

#include "run/time_history.h"
#include "study/study_results.h"

namespace railsim {

struct TraceWindows {
  double window_s = 2.0;             // the time-history window, from the settling time on
  double force_window_s = 1.0;       // its part the damper's forces and currents are shown over
  double working_points_s = 10.0;    // the working points' window, from the settling time on
  size_t max_working_points = 5000;  // evenly thinned to at most this many
};

struct RunTrace {
  // time_s and, over [settle, settle + window_s), each bending mode's acceleration, the
  // carbody's lateral, roll and yaw accelerations (with the lateral plane) and the first damper's
  // u_R, I_R, I, u_F (those the run has).
  TimeHistory window;
  std::string damper;                     // the first semi-active damper; empty: none
  std::vector<double> rate_m_s, force_N;  // its (dL', u_F) after the settling time
};

// From a study's run: its table quantities and dampers (study_results.h), windows from settle_s.
// Channels of `history` that are missing are left out (a passive run has no u_R).
RunTrace extractRunTrace(const TimeHistory& history, const std::vector<StudyQuantity>& quantities,
                         const std::vector<DamperChannels>& dampers, double settle_s,
                         const TraceWindows& windows = {});

// The acceleration channels of the carbody's lateral quantities (y_A, phi_A, psi_A: a study with
// the lateral plane), in that order.
std::vector<std::string> findLateralAccelerationChannels(
    const std::vector<StudyQuantity>& quantities);

// The acceleration channels of the bending modes among the quantities (labelled G_<i>).
std::vector<std::string> findBendingAccelerationChannels(
    const std::vector<StudyQuantity>& quantities);

}  // namespace railsim
