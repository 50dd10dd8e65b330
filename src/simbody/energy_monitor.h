// Integrates the power balance of the Simbody vehicle alongside its motion: two z-variables
// W_in' = power put in from outside, D' = power the dampers dissipate (element dampers,
// air-spring dampers, modal damping). In the vertical plane alone the wheelsets are prescribed
// whole and W_in' is the power they put into the suspension elements (E then leaves their kinetic
// energy out); with the lateral plane W_in' is the prescribed motions' power (Simbody's motion
// power) plus the contact's (the rails' work on the wheelsets), and E is every body's. With E the
// stored energy (kinetic energy of the bodies and the modes, potential energy of springs, weight
// forces and modes), W_in = dE + D holds exactly; the simulator excludes these two from error
// control.
#pragma once

#include <vector>

#include "simbody/modal_beam.h"
#include "simbody/simbody_include.h"
#include "simbody/suspension_force.h"
#include "simbody/vehicle_forces.h"

namespace railsim {

class EnergyMonitorImpl : public SimTK::Force::Custom::Implementation {
 public:
  struct WheelsetEnd {
    const SuspensionForceImpl* element;
    bool upper;  // which end of the element is on the wheelset
  };
  // `matter` (with the lateral plane) adds its motion power, `contacts` their power.
  EnergyMonitorImpl(const SimTK::GeneralForceSubsystem& forces,
                    std::vector<const SuspensionForceImpl*> elements,
                    std::vector<WheelsetEnd> wheelset_ends, std::vector<const ModalBeamImpl*> beams,
                    const SimTK::SimbodyMatterSubsystem* matter = nullptr,
                    std::vector<const WheelRailContactImpl*> contacts = {});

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
  const SimTK::SimbodyMatterSubsystem* matter_;
  std::vector<const WheelRailContactImpl*> contacts_;
  mutable SimTK::ZIndex first_z_;
};

}  // namespace railsim
