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
    throw ControllerSetupError(who + "K_PC (--kpc, a study's kpc) must lie in (0, " +
                               describe(kMaxKpc) + "], got " + describe(options.kpc));
  const double nyquist = 0.5 / options_.sample_time_s;
  if (!(options.acceleration_filter_Hz > 0.0) || !(options.acceleration_filter_Hz < nyquist))
    throw ControllerSetupError(who +
                               "the acceleration filter's cut-off (--accel-filter, a study's "
                               "acceleration_filter_Hz) must lie "
                               "in (0, " +
                               describe(nyquist) + ") Hz (half the sample rate), got " +
                               describe(options.acceleration_filter_Hz));
  if (!(options.time_constant_s == 0.0 || options.time_constant_s >= kMinTimeConstant_s))
    throw ControllerSetupError(
        who + "the current's time constant (--tau, a study's time_constant_s) must be at least " +
        describe(kMinTimeConstant_s) + " s, got " + describe(options.time_constant_s));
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
    const bool lateral = damper.direction == DamperDirection::kLateral;
    s.direction = lateral ? RAILSIM_DIRECTION_LATERAL : RAILSIM_DIRECTION_VERTICAL;
    s.lever_arm_m = element.upper.offset_from_com_m[0];
    s.lateral_offset_m = element.upper.offset_from_com_m[1];
    s.spring_stiffness_N_per_m =
        lateral ? element.lateral_stiffness_N_per_m : element.stiffness_N_per_m;
    damper_samples_.push_back(s);
  }
  for (RailsimDamperSample& s : damper_samples_)
    for (const RailsimDamperSample& other : damper_samples_)
      s.num_sharing += other.body == s.body && other.direction == s.direction;

  // What the controller measures, each a row over x: the bodies' motions, the bending modes, the
  // points' vertical and lateral displacements.
  num_coordinates_ = layout.getNumCoordinates();
  plane_ = layout.getPlane() == Plane::kVertical  ? RAILSIM_PLANE_VERTICAL
           : layout.getPlane() == Plane::kLateral ? RAILSIM_PLANE_LATERAL
                                                  : RAILSIM_PLANE_3D;
  for (size_t b = 0; b < vehicle.bodies.size(); ++b)
    if (sample_body[b] >= 0) {
      const BodyMotion& m = layout.getMotion(static_cast<int>(b));
      for (const std::vector<double>* row : {&m.z, &m.pitch, &m.y, &m.roll, &m.yaw})
        addMeasure(*row);
    }
  body_samples_.resize(body_names_.size());
  if (hasVerticalMotion(layout.getPlane()))
    for (size_t f = 0; f < vehicle.flexible_bodies.size(); ++f) {
      const FlexibleBody& flexible = vehicle.flexible_bodies[f];
      for (size_t i = 0; i < flexible.modes.size(); ++i) {
        std::vector<double> row(num_coordinates_, 0.0);
        row[layout.getBendingIndex(static_cast<int>(f), static_cast<int>(i))] = 1.0;
        addMeasure(row);
        mode_names_.push_back(vehicle.bodies[flexible.body].name + ".G" + std::to_string(i + 1));
        mode_samples_.push_back({sample_body[flexible.body], static_cast<int>(i) + 1, 0, 0, 0});
      }
    }
  const auto addPoint = [&](const BodyPoint& point, std::string name) {
    addMeasure(point.jacobian[2]);
    addMeasure(point.jacobian[1]);
    point_names_.push_back(std::move(name));
    RailsimPointSample s{};
    s.body = sample_body[point.body];
    s.dx_m = point.offset_from_com_m[0], s.dy_m = point.offset_from_com_m[1];
    s.dz_m = point.offset_from_com_m[2];
    point_samples_.push_back(s);
  };
  for (const SupportPoint& support : layout.getSupportPoints())
    addPoint(layout.getEnd(support.element, support.upper),
             vehicle.elements[support.element].name + (support.upper ? ".upper" : ".lower"));
  for (const ComfortPointSpec& comfort : vehicle.comfort_points)
    addPoint(layout.makePoint(comfort.point.body, comfort.point.offset_from_com_m), comfort.name);

  for (const std::string& name : body_names_) body_name_ptrs_.push_back(name.c_str());
  for (const std::string& name : damper_names_) damper_name_ptrs_.push_back(name.c_str());
  for (const std::string& name : mode_names_) mode_name_ptrs_.push_back(name.c_str());
  for (const std::string& name : point_names_) point_name_ptrs_.push_back(name.c_str());
  estimators_.assign(2 * damper_names_.size(),
                     AccelerationEstimator(options.acceleration_filter_Hz, options_.sample_time_s));
  const int n_d = getNumDampers();
  plugin_force_N_.assign(n_d, 0.0);
  required_force_N_.assign(n_d, 0.0);
  required_current_.assign(n_d, 0.0);
  controller_ =
      options.plugin->create(options.parameters, static_cast<int>(body_names_.size()), n_d);
}

void SampledControl::addMeasure(const std::vector<double>& row) {
  Measure m{{}, AccelerationEstimator(options_.acceleration_filter_Hz, options_.sample_time_s)};
  for (size_t k = 0; k < row.size(); ++k)
    if (row[k] != 0.0) m.row.emplace_back(static_cast<int>(k), row[k]);
  measures_.push_back(std::move(m));
}

SampledControl::Measured SampledControl::measure(Measure& m, const std::vector<double>& x,
                                                 const std::vector<double>& rates) {
  double value = 0.0, rate = 0.0;
  for (const auto& [k, c] : m.row) value += c * x[k], rate += c * rates[k];
  return {value, rate, m.estimator.update(rate)};
}

void SampledControl::sample(double time_s, const std::vector<double>& coordinates,
                            const std::vector<double>& rates,
                            const std::vector<DamperKinematics>& dampers) {
  if (coordinates.size() != static_cast<size_t>(num_coordinates_) ||
      rates.size() != coordinates.size() || dampers.size() != damper_samples_.size())
    throw std::logic_error("SampledControl::sample: one entry per coordinate and damper expected");
  last_sample_time_s_ = time_s;
  size_t e = 0;
  const auto next = [&]() { return measure(measures_[e++], coordinates, rates); };
  for (RailsimBodySample& s : body_samples_) {
    const Measured z = next(), pitch = next(), y = next(), roll = next(), yaw = next();
    s.z_m = z.value, s.z_rate_m_s = z.rate, s.z_acc_m_s2 = z.acceleration;
    s.pitch_rad = pitch.value, s.pitch_rate_rad_s = pitch.rate;
    s.pitch_acc_rad_s2 = pitch.acceleration;
    s.y_m = y.value, s.y_rate_m_s = y.rate, s.y_acc_m_s2 = y.acceleration;
    s.roll_rad = roll.value, s.roll_rate_rad_s = roll.rate, s.roll_acc_rad_s2 = roll.acceleration;
    s.yaw_rad = yaw.value, s.yaw_rate_rad_s = yaw.rate, s.yaw_acc_rad_s2 = yaw.acceleration;
  }
  for (RailsimModeSample& s : mode_samples_) {
    const Measured q = next();
    s.q_m = q.value, s.q_rate_m_s = q.rate, s.q_acc_m_s2 = q.acceleration;
  }
  for (RailsimPointSample& s : point_samples_) {
    const Measured z = next(), y = next();
    s.z_m = z.value, s.z_rate_m_s = z.rate, s.z_acc_m_s2 = z.acceleration;
    s.y_m = y.value, s.y_rate_m_s = y.rate, s.y_acc_m_s2 = y.acceleration;
  }
  e = 0;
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
  sample.plane = plane_;
  sample.num_modes = static_cast<int>(mode_samples_.size());
  sample.modes = mode_samples_.data();
  sample.mode_names = mode_name_ptrs_.data();
  sample.num_points = static_cast<int>(point_samples_.size());
  sample.points = point_samples_.data();
  sample.point_names = point_name_ptrs_.data();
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
