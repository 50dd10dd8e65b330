#include "simbody/modal_beam.h"

#include "simbody/suspension_force.h"

namespace railsim {

ModalBeamImpl::ModalBeamImpl(const SimTK::GeneralForceSubsystem& forces, const FlexibleBody& beam)
    : forces_(forces) {
  for (const BendingMode& mode : beam.modes) {
    const double w = mode.angular_frequency_rad_s;
    mass_.push_back(mode.modal_mass_kg);
    stiffness_.push_back(mode.modal_mass_kg * w * w);
    damping_.push_back(2.0 * mode.damping_ratio * mode.modal_mass_kg * w);
  }
}

double ModalBeamImpl::getModalPosition(const SimTK::State& state, int mode) const {
  return forces_.getZ(state)[first_z_ + mode];
}

double ModalBeamImpl::getModalVelocity(const SimTK::State& state, int mode) const {
  return forces_.getZ(state)[first_z_ + getNumModes() + mode];
}

double ModalBeamImpl::getModalAcceleration(const SimTK::State& state, int mode) const {
  return forces_.getZDot(state)[first_z_ + getNumModes() + mode];
}

void ModalBeamImpl::addAttachment(const SuspensionForceImpl* element, bool upper_end,
                                  const std::vector<double>& shape) {
  attachments_.push_back({element, upper_end ? 1.0 : -1.0, shape});
}

void ModalBeamImpl::realizeTopology(SimTK::State& state) const {
  first_z_ = forces_.allocateZ(state, SimTK::Vector(2 * getNumModes(), 0.0));
}

void ModalBeamImpl::realizeAcceleration(const SimTK::State& state) const {
  const int n = getNumModes();
  SimTK::Vector& zdot = forces_.updZDot(state);
  for (int i = 0; i < n; ++i) {
    double modal_force = 0.0;
    for (const Attachment& a : attachments_)
      modal_force += a.sign * a.shape[i] * a.element->getOutput(state).upper_force_N;
    const double g = getModalPosition(state, i), g_rate = getModalVelocity(state, i);
    zdot[first_z_ + i] = g_rate;
    zdot[first_z_ + n + i] = (modal_force - damping_[i] * g_rate - stiffness_[i] * g) / mass_[i];
  }
}

SimTK::Real ModalBeamImpl::calcPotentialEnergy(const SimTK::State& state) const {
  double energy = 0.0;
  for (int i = 0; i < getNumModes(); ++i) {
    const double g = getModalPosition(state, i);
    energy += 0.5 * stiffness_[i] * g * g;
  }
  return energy;
}

double ModalBeamImpl::calcKineticEnergy(const SimTK::State& state) const {
  double energy = 0.0;
  for (int i = 0; i < getNumModes(); ++i) {
    const double v = getModalVelocity(state, i);
    energy += 0.5 * mass_[i] * v * v;
  }
  return energy;
}

double ModalBeamImpl::calcDissipatedPower(const SimTK::State& state) const {
  double power = 0.0;
  for (int i = 0; i < getNumModes(); ++i) {
    const double v = getModalVelocity(state, i);
    power += damping_[i] * v * v;
  }
  return power;
}

}  // namespace railsim
