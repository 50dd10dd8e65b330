// The controlled state-space engine (thesis eq. 4.2.4, 4.2.5): the linear vehicle with its
// semi-active dampers' currents I as extra states and their forces u_F as inputs,
//   v' = A v + B_C u_C + B_I I_R + B_F u_F,   v = {x_F'; x_F; y; I}
//   A = [A_passive 0; 0 D],  D = -diag(1/tau),  B_I = [0; diag(1/tau)],  B_F = [B_F,passive; 0]
// (20 states for configuration 1, 22 for configuration 2). The printed block matrices have slips;
// these are derived from the state vector, with the passive blocks of StateSpaceModel. The same
// simulator runs the lateral plane and 3d on the one linear model (linear_model.h), whose inputs
// u = {x_C'; x_C; y_a} take the place of u_C: a ControlledPlant holds what it needs of either.
//
// The loop is closed by u_F = -sgn(dL') K_PC [F_min + I (F_max - F_min)] at the instantaneous dL'
// (model/semi_active_damper.h), which makes it nonlinear. Each step h is integrated as
//   s_{k+1} = e^{Ah} s_k + [cubic Hermite u_C, as the passive engine] + G0_I I_R
//             + [cubic Hermite u_F through u_F,k, u_F,k', u_F,k+1, u_F,k+1']
// with s = {v; I}, I_R held (it changes only at samples, which fall on step ends, so within a step
// everything is smooth) and u_F' = du_F/dL' dL'' + du_F/dI I' from the state. The end values at
// k+1 depend on s_{k+1}: the 2d equations are solved by Newton's method (the slope's own
// derivative left out of the Jacobian, which slows convergence but not the answer). The linear
// part and the current lag are exact; the Hermite hold is O(h^4) over a run, as the track input's.
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "run/sampled_control.h"
#include "run/simulation_options.h"
#include "run/time_history.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"
#include "track/wheelset_excitation.h"

namespace railsim {

// A linear vehicle with its semi-active dampers' forces u_F as inputs, for one step h:
//   v' = A v + B u + B_F u_F,  v = {x_F'; x_F; y},  u = {x_C'; x_C; ...} (the constrained
//   coordinates' rates and values first, as calcTrackInput orders them)
// and, per damper, its elongation and its ends' vertical displacements as rows over x = {x_C; x_F};
// `outputs` the layout's channels (all but time) over q = [v; u; h u'; u_F], the u_R, I_R and I
// rows zero (the simulator fills them).
struct ControlledPlant {
  const VehicleLayout* layout = nullptr;  // the model's; it must outlive the plant
  Eigen::MatrixXd a, b, b_f, outputs;
  Eigen::MatrixXd elongation, upper, lower;  // one row per damper
};

// The thesis's vertical model (StateSpaceModel, a semi-active layout) and the linear model of any
// planes at speed V; h the simulator's step (the outputs' accelerations divide h u' by it).
ControlledPlant makeControlledPlant(const StateSpaceModel& model, double step_s);
ControlledPlant makeControlledPlant(const LinearModel& model, double speed_m_s, double step_s);

struct ControlledStateMatrices {
  Eigen::MatrixXd a, b_c, b_i, b_f;
};

// Eq. 4.2.4 / 4.2.5 for the plant's dampers, one time constant per damper.
ControlledStateMatrices calcControlledStateMatrices(const ControlledPlant& plant,
                                                    const std::vector<double>& time_constants_s);

class ControlledStateSpaceSimulator {
 public:
  // `plant` (made for the step output_interval_s / substeps) and its layout must outlive the
  // simulator. It records every `output_interval_s` and steps `substeps` times per record; the
  // output interval must divide the control's sample time (std::invalid_argument otherwise) and
  // every damper's time constant must be at least one step (ControllerSetupError otherwise).
  ControlledStateSpaceSimulator(const ControlledPlant& plant, const SampledControl& control,
                                double output_interval_s, int substeps);

  // From equilibrium over options.duration_s, one record per output interval, with the controller
  // sampled every sample time from t = 0; the layout's channels. Throws ControllerRunError from the
  // controller and SimulationError if a step's damper equations do not converge.
  void simulate(const TrackExcitation& track, const SimulationOptions& options,
                SampledControl& control, TimeHistory& history) const;

 private:
  const ControlledPlant& plant_;
  double output_interval_s_, step_s_;
  int substeps_;
  long steps_per_sample_;
  int n_v_, n_d_, n_c_, n_u_;
  // On p = [s; u_k; h u_k'; u_k+1; h u_k+1'; I_R; u_F,k; h u_F,k'], s = {v; I}.
  Eigen::MatrixXd step_map_;
  Eigen::MatrixXd g_next_;  // on [u_F,k+1; h u_F,k+1']
  // The dampers' kinematics k = [dL'; dL''] at a step end: k = K_s s + K_u [u; h u'] + K_f u_F;
  // at the end of a step, with s = base + G_next x for x = [u_F,k+1; h u_F,k+1'], the part that
  // moves with x is K_x x, K_x = K_s G_next + [K_f 0].
  Eigen::MatrixXd kin_state_, kin_input_, kin_force_, kin_next_;
  Eigen::MatrixXd measure_;  // per damper dL, dL', upper and lower end rates, on [s; u]
  mutable long newton_iterations_ = 0;

 public:
  // Newton iterations over every run so far (for benchmarks and tests).
  long getNewtonIterations() const { return newton_iterations_; }
};

}  // namespace railsim
