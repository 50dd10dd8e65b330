// The flexible carbody's bending modes as a Simbody force element with its own state: N modal
// coordinates G_i and rates G_i' in z, with
//   m_i G_i'' + c_i G_i' + k_i G_i = sum over attached element ends of Phi_i(x_end) F_end
// (thesis eq. 3.1.6-3.1.9 and the modal rows of eq. 3.3.5). Element ends on the beam move by
// sum_i Phi_i G_i on top of the rigid motion (AttachmentPoint).
#pragma once

#include <vector>

#include "model/vehicle_description.h"
#include "simbody/simbody_include.h"

namespace railsim {

class SuspensionForceImpl;

class ModalBeamImpl : public SimTK::Force::Custom::Implementation {
 public:
  ModalBeamImpl(const SimTK::GeneralForceSubsystem& forces, const FlexibleBody& beam);

  int getNumModes() const { return static_cast<int>(mass_.size()); }
  double getModalPosition(const SimTK::State& state, int mode) const;
  double getModalVelocity(const SimTK::State& state, int mode) const;
  // G_i''; needs Stage::Acceleration.
  double getModalAcceleration(const SimTK::State& state, int mode) const;
  // z layout: [G_1..G_N, G_1'..G_N'] from this index on.
  SimTK::ZIndex getFirstZIndex() const { return first_z_; }

  // While building: an end of `element` lies on this beam with mode shapes `shape`; its force on
  // that end is read when the modal accelerations are computed.
  void addAttachment(const SuspensionForceImpl* element, bool upper_end,
                     const std::vector<double>& shape);

  // Modal kinetic energy and damping power, for energy balances.
  double calcKineticEnergy(const SimTK::State& state) const;
  double calcDissipatedPower(const SimTK::State& state) const;

  void calcForce(const SimTK::State&, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {}
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;
  void realizeTopology(SimTK::State& state) const override;
  void realizeAcceleration(const SimTK::State& state) const override;

 private:
  struct Attachment {
    const SuspensionForceImpl* element;
    double sign;  // +1 upper end (gets F_upper), -1 lower end
    std::vector<double> shape;
  };
  const SimTK::GeneralForceSubsystem& forces_;
  std::vector<double> mass_, damping_, stiffness_;
  std::vector<Attachment> attachments_;
  mutable SimTK::ZIndex first_z_;
};

}  // namespace railsim
