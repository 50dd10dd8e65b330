#include "simbody/energy_monitor.h"

namespace railsim {

EnergyMonitorImpl::EnergyMonitorImpl(const SimTK::GeneralForceSubsystem& forces,
                                     std::vector<const SuspensionForceImpl*> elements,
                                     std::vector<WheelsetEnd> wheelset_ends,
                                     std::vector<const ModalBeamImpl*> beams,
                                     const SimTK::SimbodyMatterSubsystem* matter,
                                     std::vector<const WheelRailContactImpl*> contacts)
    : forces_(forces),
      elements_(std::move(elements)),
      wheelset_ends_(std::move(wheelset_ends)),
      beams_(std::move(beams)),
      matter_(matter),
      contacts_(std::move(contacts)) {}

void EnergyMonitorImpl::realizeTopology(SimTK::State& state) const {
  first_z_ = forces_.allocateZ(state, SimTK::Vector(2, 0.0));
}

void EnergyMonitorImpl::realizeAcceleration(const SimTK::State& state) const {
  // The wheelset pushes on the element's end with the reaction of the element's force there.
  double input = 0.0;
  for (const WheelsetEnd& end : wheelset_ends_) {
    const double f_upper = end.element->getOutput(state).upper_force_N;
    input += end.upper ? -f_upper * end.element->getUpper().calcVelocity(state)
                       : f_upper * end.element->getLower().calcVelocity(state);
  }
  if (matter_ != nullptr) input += matter_->calcMotionPower(state);
  for (const WheelRailContactImpl* contact : contacts_) input += contact->calcPower(state);
  double dissipated = 0.0;
  for (const SuspensionForceImpl* e : elements_)
    dissipated += e->getOutput(state).dissipated_power_W;
  for (const ModalBeamImpl* beam : beams_) dissipated += beam->calcDissipatedPower(state);
  SimTK::Vector& zdot = forces_.updZDot(state);
  zdot[first_z_] = input;
  zdot[first_z_ + 1] = dissipated;
}

}  // namespace railsim
