// The sampled control loop both engines run (thesis sections 4.1-4.4), in one place so that they
// see the same controller with the same inputs at the same instants: at each sample time the
// engine measures the bodies and dampers, this class estimates the accelerations, asks the
// controller for u_R per damper, scales it by K_PC and turns it into the intermediate current I_R
// through the damper's performance curve. The engines hold u_R and I_R until the next sample and
// integrate the current lag tau I' + I = I_R and the damper force themselves.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "run/controller.h"
#include "run/simulation_options.h"
#include "run/vehicle_layout.h"

namespace railsim {

// What an engine measures of a semi-active damper at a sample time, along its direction (the
// layout's semi-active dampers in order). SI units, elongation positive in tension.
struct DamperKinematics {
  double elongation_m = 0.0, rate_m_s = 0.0, upper_rate_m_s = 0.0, lower_rate_m_s = 0.0;
};

// A second-order Butterworth low-pass (bilinear, prewarped to the cut-off) followed by a backward
// difference: an acceleration estimate from sampled velocities, as MATLAB's butter(2, 2 f_c T).
class AccelerationEstimator {
 public:
  AccelerationEstimator(double cutoff_Hz, double sample_time_s);
  // The estimate after the velocity sample `v` (the filter starts at rest).
  double update(double v);

 private:
  double b0_, b1_, b2_, a1_, a2_, sample_time_s_;
  double x1_ = 0.0, x2_ = 0.0, y1_ = 0.0, y2_ = 0.0;
};

class SampledControl {
 public:
  // For a run recorded every `output_interval_s`, which must divide the sample time (the sample
  // time is then snapped onto that grid, so that both engines sample at the same instants).
  // Throws ControllerSetupError for an option out of range (sample time, K_PC in (0, 1000],
  // tau >= 0.1 ms, filter cut-off below the Nyquist frequency) or a controller the plugin refuses.
  SampledControl(const VehicleLayout& layout, const ControlOptions& options,
                 double output_interval_s);

  // The limits above, for messages and documentation.
  static constexpr double kMaxKpc = 1000.0;
  static constexpr double kMinTimeConstant_s = 1e-4;

  const ControlOptions& getOptions() const { return options_; }
  int getNumDampers() const { return static_cast<int>(curves_.size()); }
  double getSampleTime() const { return options_.sample_time_s; }
  double getKpc() const { return options_.kpc; }
  const DamperCurve& getCurve(int damper) const { return curves_[damper]; }
  double getTimeConstant(int damper) const { return time_constants_[damper]; }

  // One sample at `time_s` (the filters advance by one sample): the layout's coordinates
  // x = {x_C; x_F} and their rates, in its order, and one entry per damper. The bodies', modes'
  // and points' motions the controller sees are the small-angle ones over x (the layout's rows),
  // so that both engines give it the same numbers for the same motion. Throws
  // ControllerRunError, also for a required force that K_PC makes non-finite.
  void sample(double time_s, const std::vector<double>& coordinates,
              const std::vector<double>& rates, const std::vector<DamperKinematics>& dampers);
  // Held until the next sample: u_R (K_PC included) and I_R per damper; zero before the first.
  const std::vector<double>& getRequiredForces() const { return required_force_N_; }
  const std::vector<double>& getRequiredCurrents() const { return required_current_; }
  // The time of the latest sample, -infinity before the first.
  double getLastSampleTime() const { return last_sample_time_s_; }

 private:
  ControlOptions options_;
  std::unique_ptr<Controller> controller_;
  std::vector<DamperCurve> curves_;
  std::vector<double> time_constants_;
  // A measured quantity: a sparse row over x (value = row x, rate = row x'), and the estimator
  // of its acceleration. Per body z, pitch, y, roll, yaw; per mode q; per point z, y.
  struct Measure {
    std::vector<std::pair<int, double>> row;
    AccelerationEstimator estimator;
  };
  struct Measured {
    double value, rate, acceleration;
  };
  Measured measure(Measure& m, const std::vector<double>& x, const std::vector<double>& rates);
  void addMeasure(const std::vector<double>& row);

  int num_coordinates_ = 0;
  std::vector<std::string> body_names_, damper_names_, mode_names_, point_names_;
  std::vector<const char*> body_name_ptrs_, damper_name_ptrs_, mode_name_ptrs_, point_name_ptrs_;
  std::vector<RailsimBodySample> body_samples_;
  std::vector<RailsimDamperSample> damper_samples_;
  std::vector<RailsimModeSample> mode_samples_;
  std::vector<RailsimPointSample> point_samples_;
  int plane_ = RAILSIM_PLANE_VERTICAL;
  std::vector<Measure> measures_;  // bodies (5 each), then modes, then points (2 each)
  // Per damper: elongation rate and upper-end velocity.
  std::vector<AccelerationEstimator> estimators_;
  std::vector<double> plugin_force_N_, required_force_N_, required_current_;
  double last_sample_time_s_ = -HUGE_VAL;
};

}  // namespace railsim
