#include "simbody/suspension_force.h"

#include "model/semi_active_damper.h"

namespace railsim {

SuspensionForceImpl::SuspensionForceImpl(const SimTK::GeneralForceSubsystem& forces,
                                         AttachmentPoint upper, AttachmentPoint lower,
                                         double reference_elongation_m)
    : forces_(forces),
      upper_(std::move(upper)),
      lower_(std::move(lower)),
      reference_elongation_m_(reference_elongation_m) {}

void SuspensionForceImpl::realizeTopology(SimTK::State& state) const {
  output_index_ =
      forces_.allocateCacheEntry(state, SimTK::Stage::Dynamics, new SimTK::Value<ElementOutput>());
}

double SuspensionForceImpl::calcElongation(const SimTK::State& state) const {
  return upper_.calcPosition(state) - lower_.calcPosition(state) - reference_elongation_m_;
}

const ElementOutput& SuspensionForceImpl::getOutput(const SimTK::State& state) const {
  return SimTK::Value<ElementOutput>::downcast(forces_.getCacheEntry(state, output_index_));
}

void SuspensionForceImpl::calcForce(const SimTK::State& state,
                                    SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                    SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const double rate = upper_.calcVelocity(state) - lower_.calcVelocity(state);
  const ElementOutput output = calcOutput(state, calcElongation(state), rate);
  // Written during Stage::Dynamics, read from it on (getOutput, the modal beam).
  SimTK::Value<ElementOutput>::updDowncast(forces_.updCacheEntry(state, output_index_)) = output;
  upper_.applyForce(state, output.upper_force_N, body_forces);
  lower_.applyForce(state, -output.upper_force_N, body_forces);
}

SpringDamperImpl::SpringDamperImpl(const SimTK::GeneralForceSubsystem& forces,
                                   AttachmentPoint upper, AttachmentPoint lower,
                                   double reference_elongation_m, double stiffness_N_per_m,
                                   double damping_N_s_per_m)
    : SuspensionForceImpl(forces, std::move(upper), std::move(lower), reference_elongation_m),
      k_(stiffness_N_per_m),
      c_(damping_N_s_per_m) {}

ElementOutput SpringDamperImpl::calcOutput(const SimTK::State&, double elongation_m,
                                           double elongation_rate_m_s) const {
  return {elongation_m, elongation_rate_m_s, -k_ * elongation_m - c_ * elongation_rate_m_s,
          c_ * elongation_rate_m_s * elongation_rate_m_s};
}

SimTK::Real SpringDamperImpl::calcPotentialEnergy(const SimTK::State& state) const {
  const double dl = calcElongation(state);
  return 0.5 * k_ * dl * dl;
}

ElementLawImpl::ElementLawImpl(const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper,
                               AttachmentPoint lower, double reference_elongation_m,
                               std::shared_ptr<const ElementLaw> law)
    : SuspensionForceImpl(forces, std::move(upper), std::move(lower), reference_elongation_m),
      law_(std::move(law)) {}

ElementOutput ElementLawImpl::calcOutput(const SimTK::State&, double elongation_m,
                                         double elongation_rate_m_s) const {
  return {elongation_m, elongation_rate_m_s, law_->calcForce(elongation_m, elongation_rate_m_s),
          law_->calcDissipatedPower(elongation_m, elongation_rate_m_s)};
}

SimTK::Real ElementLawImpl::calcPotentialEnergy(const SimTK::State& state) const {
  return law_->calcPotentialEnergy(calcElongation(state));
}

NishimuraAirSpringImpl::NishimuraAirSpringImpl(
    const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper, AttachmentPoint lower,
    double reference_elongation_m, double stiffness_N_per_m, double upper_stiffness_N_per_m,
    double lower_stiffness_N_per_m, double damping_N_s_per_m)
    : SuspensionForceImpl(forces, std::move(upper), std::move(lower), reference_elongation_m),
      k_(stiffness_N_per_m),
      k_upper_(upper_stiffness_N_per_m),
      k_lower_(lower_stiffness_N_per_m),
      c_(damping_N_s_per_m) {}

void NishimuraAirSpringImpl::realizeTopology(SimTK::State& state) const {
  SuspensionForceImpl::realizeTopology(state);
  z_index_ = getForces().allocateZ(state, SimTK::Vector(1, 0.0));
}

double NishimuraAirSpringImpl::calcYRate(double elongation_m, double y_m) const {
  return (k_upper_ * (elongation_m - y_m) - k_lower_ * y_m) / c_;
}

ElementOutput NishimuraAirSpringImpl::calcOutput(const SimTK::State& state, double elongation_m,
                                                 double elongation_rate_m_s) const {
  const double y = getForces().getZ(state)[z_index_];
  const double y_rate = calcYRate(elongation_m, y);
  return {elongation_m, elongation_rate_m_s, -k_ * elongation_m - k_upper_ * (elongation_m - y),
          c_ * y_rate * y_rate};
}

void NishimuraAirSpringImpl::realizeAcceleration(const SimTK::State& state) const {
  const double y = getForces().getZ(state)[z_index_];
  getForces().updZDot(state)[z_index_] = calcYRate(getOutput(state).elongation_m, y);
}

SimTK::Real NishimuraAirSpringImpl::calcPotentialEnergy(const SimTK::State& state) const {
  const double dl = calcElongation(state);
  const double y = getForces().getZ(state)[z_index_];
  return 0.5 * (k_ * dl * dl + k_upper_ * (dl - y) * (dl - y) + k_lower_ * y * y);
}

SemiActiveDamperImpl::SemiActiveDamperImpl(const SimTK::GeneralForceSubsystem& forces,
                                           AttachmentPoint upper, AttachmentPoint lower,
                                           double reference_elongation_m, DamperCurve curve,
                                           double kpc, double time_constant_s)
    : SuspensionForceImpl(forces, std::move(upper), std::move(lower), reference_elongation_m),
      curve_(std::move(curve)),
      kpc_(kpc),
      time_constant_s_(time_constant_s) {}

void SemiActiveDamperImpl::realizeTopology(SimTK::State& state) const {
  SuspensionForceImpl::realizeTopology(state);
  z_index_ = getForces().allocateZ(state, SimTK::Vector(1, 0.0));
  required_current_index_ = getForces().allocateDiscreteVariable(state, SimTK::Stage::Dynamics,
                                                                 new SimTK::Value<double>(0.0));
  required_force_index_ = getForces().allocateDiscreteVariable(state, SimTK::Stage::Dynamics,
                                                               new SimTK::Value<double>(0.0));
}

double SemiActiveDamperImpl::getCurrent(const SimTK::State& state) const {
  return getForces().getZ(state)[z_index_];
}

double SemiActiveDamperImpl::getRequiredCurrent(const SimTK::State& state) const {
  return SimTK::Value<double>::downcast(
      getForces().getDiscreteVariable(state, required_current_index_));
}

double SemiActiveDamperImpl::getRequiredForce(const SimTK::State& state) const {
  return SimTK::Value<double>::downcast(
      getForces().getDiscreteVariable(state, required_force_index_));
}

void SemiActiveDamperImpl::setSample(SimTK::State& state, double required_force_N,
                                     double required_current) const {
  SimTK::Value<double>::updDowncast(
      getForces().updDiscreteVariable(state, required_current_index_)) = required_current;
  SimTK::Value<double>::updDowncast(getForces().updDiscreteVariable(state, required_force_index_)) =
      required_force_N;
}

ElementOutput SemiActiveDamperImpl::calcOutput(const SimTK::State& state, double elongation_m,
                                               double elongation_rate_m_s) const {
  const double force = calcDamperForce(curve_, kpc_, getCurrent(state), elongation_rate_m_s);
  return {elongation_m, elongation_rate_m_s, force, -force * elongation_rate_m_s};
}

void SemiActiveDamperImpl::realizeAcceleration(const SimTK::State& state) const {
  getForces().updZDot(state)[z_index_] =
      (getRequiredCurrent(state) - getCurrent(state)) / time_constant_s_;
}

}  // namespace railsim
