#include "run/sampled_control.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/semi_active_damper.h"

namespace railsim {

AccelerationEstimator::AccelerationEstimator(double cutoff_Hz, double sample_time_s)
    : sample_time_s_(sample_time_s) {
  const double k = std::tan(M_PI * cutoff_Hz * sample_time_s), root2 = std::sqrt(2.0);
  const double d = 1.0 + root2 * k + k * k;
  b0_ = k * k / d, b1_ = 2.0 * b0_, b2_ = b0_;
  a1_ = 2.0 * (k * k - 1.0) / d, a2_ = (1.0 - root2 * k + k * k) / d;
}

double AccelerationEstimator::update(double v) {
  const double y = b0_ * v + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_, x1_ = v, y2_ = y1_, y1_ = y;
  return (y - y2_) / sample_time_s_;
}

namespace {

std::string describe(double value) {
  std::ostringstream text;
  text << value;
  return text.str();
}

}  // namespace

SampledControl::SampledControl(const VehicleLayout& layout, const ControlOptions& options,
                               double output_interval_s)
    : options_(options) {
  const VehicleDescription& vehicle = layout.getVehicle();
  if (!options.plugin) throw ControllerSetupError("a semi-active run needs a controller");
  const std::string who = "controller \"" + options.plugin->getName() + "\": ";
  if (!(options.sample_time_s > 0.0) || !std::isfinite(options.sample_time_s))
    throw ControllerSetupError(who + "the sample time must be a positive number of seconds, got " +
                               describe(options.sample_time_s));
  const double ratio = options.sample_time_s / output_interval_s;
  if (!(std::lround(ratio) >= 1) || std::abs(ratio - std::lround(ratio)) > 1e-9 * ratio)
    throw ControllerSetupError(who + "the sample time " + describe(options.sample_time_s) +
                               " s must be a whole multiple of the output interval, " +
                               describe(output_interval_s) + " s");
  options_.sample_time_s = std::lround(ratio) * output_interval_s;
  if (!(options.kpc > 0.0) || !(options.kpc <= kMaxKpc))
    throw ControllerSetupError(who + "--kpc must lie in (0, " + describe(kMaxKpc) + "], got " +
                               describe(options.kpc));
  const double nyquist = 0.5 / options_.sample_time_s;
  if (!(options.acceleration_filter_Hz > 0.0) || !(options.acceleration_filter_Hz < nyquist))
    throw ControllerSetupError(who +
                               "--accel-filter, the acceleration filter's cut-off, must lie "
                               "in (0, " +
                               describe(nyquist) + ") Hz (half the sample rate), got " +
                               describe(options.acceleration_filter_Hz));
  if (!(options.time_constant_s == 0.0 || options.time_constant_s >= kMinTimeConstant_s))
    throw ControllerSetupError(who + "--tau must be at least " + describe(kMinTimeConstant_s) +
                               " s, got " + describe(options.time_constant_s));
  if (layout.getSemiActiveDampers().empty())
    throw ControllerSetupError(who + "the model " + vehicle.source_file +
                               " has no <rail:semi_active_damper> to control");

  // Bodies as the controller sees them: the free bodies, in file order.
  std::vector<int> sample_body(vehicle.bodies.size(), -1);
  for (size_t b = 0; b < vehicle.bodies.size(); ++b)
    if (vehicle.bodies[b].role == BodyRole::kFree) {
      sample_body[b] = static_cast<int>(body_names_.size());
      body_names_.push_back(vehicle.bodies[b].name);
    }
  for (int d : layout.getSemiActiveDampers()) {
    const SemiActiveDamper& damper = vehicle.semi_active_dampers[d];
    const SuspensionElement& element = vehicle.elements[damper.element];  // upper end free (loader)
    curves_.push_back(vehicle.damper_curves[damper.curve]);
    time_constants_.push_back(options.time_constant_s > 0.0 ? options.time_constant_s
                                                            : curves_.back().time_constant_s);
    if (time_constants_.back() < kMinTimeConstant_s)
      throw ControllerSetupError(who + "the time_constant of damper curve \"" +
                                 curves_.back().name + "\" must be at least " +
                                 describe(kMinTimeConstant_s) + " s for a run, got " +
                                 describe(time_constants_.back()));
    damper_names_.push_back(damper.name);
    RailsimDamperSample s{};
    s.body = sample_body[element.upper.body];
    s.lever_arm_m = element.upper.offset_from_com_m[0];
    s.spring_stiffness_N_per_m = element.stiffness_N_per_m;
    damper_samples_.push_back(s);
  }
  for (const std::string& name : body_names_) body_name_ptrs_.push_back(name.c_str());
  for (const std::string& name : damper_names_) damper_name_ptrs_.push_back(name.c_str());
  body_samples_.resize(body_names_.size());
  estimators_.assign(2 * (body_names_.size() + damper_names_.size()),
                     AccelerationEstimator(options.acceleration_filter_Hz, options_.sample_time_s));
  const int n_d = getNumDampers();
  plugin_force_N_.assign(n_d, 0.0);
  required_force_N_.assign(n_d, 0.0);
  required_current_.assign(n_d, 0.0);
  controller_ =
      options.plugin->create(options.parameters, static_cast<int>(body_names_.size()), n_d);
}

void SampledControl::sample(double time_s, const std::vector<BodyKinematics>& bodies,
                            const std::vector<DamperKinematics>& dampers) {
  if (bodies.size() != body_samples_.size() || dampers.size() != damper_samples_.size())
    throw std::logic_error("SampledControl::sample: one entry per free body and damper expected");
  last_sample_time_s_ = time_s;
  size_t e = 0;
  for (size_t b = 0; b < bodies.size(); ++b) {
    const BodyKinematics& k = bodies[b];
    RailsimBodySample& s = body_samples_[b];
    s.z_m = k.z_m, s.z_rate_m_s = k.z_rate_m_s, s.pitch_rad = k.pitch_rad;
    s.pitch_rate_rad_s = k.pitch_rate_rad_s;
    s.z_acc_m_s2 = estimators_[e++].update(k.z_rate_m_s);
    s.pitch_acc_rad_s2 = estimators_[e++].update(k.pitch_rate_rad_s);
  }
  for (size_t d = 0; d < dampers.size(); ++d) {
    const DamperKinematics& k = dampers[d];
    RailsimDamperSample& s = damper_samples_[d];
    s.elongation_m = k.elongation_m, s.elongation_rate_m_s = k.rate_m_s;
    s.upper_rate_m_s = k.upper_rate_m_s, s.lower_rate_m_s = k.lower_rate_m_s;
    s.elongation_acc_m_s2 = estimators_[e++].update(k.rate_m_s);
    s.upper_acc_m_s2 = estimators_[e++].update(k.upper_rate_m_s);
    s.min_force_N = calcMinDamperForce(curves_[d], k.rate_m_s);
    s.max_force_N = calcMaxDamperForce(curves_[d], k.rate_m_s);
  }
  RailsimSample sample{};
  sample.time_s = time_s;
  sample.sample_time_s = options_.sample_time_s;
  sample.kpc = options_.kpc;
  sample.num_bodies = static_cast<int>(body_samples_.size());
  sample.bodies = body_samples_.data();
  sample.body_names = body_name_ptrs_.data();
  sample.num_dampers = getNumDampers();
  sample.dampers = damper_samples_.data();
  sample.damper_names = damper_name_ptrs_.data();
  controller_->calcRequiredForces(sample, plugin_force_N_);
  // K_PC scales u_R, F_min and F_max alike, so I_R follows from the unscaled values.
  for (int d = 0; d < getNumDampers(); ++d) {
    required_force_N_[d] = options_.kpc * plugin_force_N_[d];
    if (!std::isfinite(required_force_N_[d]))
      throw ControllerRunError("controller \"" + options_.plugin->getName() + "\" (" +
                               options_.plugin->getPath() + ") failed at t = " + describe(time_s) +
                               " s: K_PC times its force for damper \"" + damper_names_[d] +
                               "\" is not finite");
    required_current_[d] =
        calcIntermediateCurrent(curves_[d], plugin_force_N_[d], dampers[d].rate_m_s);
  }
}

}  // namespace railsim
