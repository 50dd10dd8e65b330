// Integrates the power balance of the Simbody vehicle alongside its motion: two z-variables
// W_in' = power the wheelsets put into the suspension elements, D' = power the dampers dissipate
// (element dampers, air-spring dampers, modal damping). With E the stored energy (kinetic energy of
// the free bodies and the modes, potential energy of springs and modes), W_in = dE + D holds
// exactly; the simulator excludes these two from error control.
#pragma once

#include <vector>

#include "simbody/modal_beam.h"
#include "simbody/simbody_include.h"
#include "simbody/suspension_force.h"

namespace railsim {

class EnergyMonitorImpl : public SimTK::Force::Custom::Implementation {
 public:
  struct WheelsetEnd {
    const SuspensionForceImpl* element;
    bool upper;  // which end of the element is on the wheelset
  };
  EnergyMonitorImpl(const SimTK::GeneralForceSubsystem& forces,
                    std::vector<const SuspensionForceImpl*> elements,
                    std::vector<WheelsetEnd> wheelset_ends,
                    std::vector<const ModalBeamImpl*> beams);

  double getInputWork(const SimTK::State& state) const { return forces_.getZ(state)[first_z_]; }
  double getDissipatedEnergy(const SimTK::State& state) const {
    return forces_.getZ(state)[first_z_ + 1];
  }
  SimTK::ZIndex getFirstZIndex() const { return first_z_; }

  void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  void realizeTopology(SimTK::State& state) const override;
  void realizeAcceleration(const SimTK::State& state) const override;

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  std::vector<const SuspensionForceImpl*> elements_;
  std::vector<WheelsetEnd> wheelset_ends_;
  std::vector<const ModalBeamImpl*> beams_;
  mutable SimTK::ZIndex first_z_;
};

}  // namespace railsim
