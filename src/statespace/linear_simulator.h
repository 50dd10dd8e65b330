// Passive runs of the linear model of any planes (linear_model.h) with the exact discretisation
// of state_space_simulator.h: over each step the inputs u = {x_C'; x_C; y_a} are the cubic
// Hermite interpolants of the track's values and rates (the wheelsets' bounce from the vertical
// profile, their roll from the cross-level, the alignment), and v_{k+1} = e^{A h} v_k + Gamma w.
// The channels are one linear map of [v; u; h u'] (calcLinearOutputMap).
#pragma once

#include <Eigen/Dense>

#include "run/simulation_options.h"
#include "run/time_history.h"
#include "statespace/linear_model.h"
#include "track/wheelset_excitation.h"

namespace railsim {

// The layout's channels after time_s as rows over q = [v; u; h u'; u_F] at speed V (h the step):
// inputs, coordinates, accelerations (A v + B u + B_F u_F), support points (the ends' vertical
// rows), each element's vertical force on its upper end (with its semi-active damper's u_F) and its
// passive damper's part, the semi-active dampers' u_F and dL', the alignments. A passive layout
// has no u_F columns; the u_R, I_R and I rows are zero (the controlled engine fills them).
Eigen::MatrixXd calcLinearOutputMap(const LinearModel& model, double speed_m_s, double step_s);

// u = {x_C'; x_C; y_a} and h u' at time t from the track, as the layout orders its constrained
// coordinates (a wheelset's bounce from the vertical profile, its roll from the cross-level;
// a null profile is level), then the alignment under each wheelset if u has room for it.
void calcTrackInput(const VehicleLayout& layout, const TrackExcitation& track, double t, double h,
                    Eigen::Ref<Eigen::VectorXd> u, Eigen::Ref<Eigen::VectorXd> h_udot);

// The discretisation at one speed and step, built once (a matrix exponential of the augmented
// system: most of a short run's time) and kept for runs on any track at that speed and step.
class LinearSimulator {
 public:
  // `model` must outlive the simulator. Throws std::invalid_argument for a semi-active layout
  // (ControlledStateSpaceSimulator runs those) or a speed the contact cannot take.
  LinearSimulator(const LinearModel& model, double speed_m_s, double step_s);
  double getSpeed() const { return speed_m_s_; }
  double getStep() const { return step_s_; }
  // From rest (v = 0) over options.duration_s, one sample per output interval (which must be
  // the step: std::invalid_argument otherwise, and for bad options); the track's speed must be
  // this one. Throws SimulationError for a run that goes non-finite (above the critical speed the
  // motion grows without bound).
  TimeHistory simulate(const TrackExcitation& track, const SimulationOptions& options) const;

 private:
  const LinearModel& model_;
  double speed_m_s_, step_s_;
  Eigen::MatrixXd phi_, gamma_, outputs_;
};

}  // namespace railsim
