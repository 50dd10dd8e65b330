// An element end on a Simbody body: its position, velocity and acceleration along one Ground
// axis (x, y or z), including the bending deflection sum_i Phi_i G_i along z when the body is
// flexible (thesis section 3.1.3), and a force along that axis applied at it.
#pragma once

#include <vector>

#include "simbody/simbody_include.h"

namespace railsim {

class ModalBeamImpl;

class AttachmentPoint {
 public:
  // `station_B` is the point in the body frame; `beam` and `shape` (Phi_i at the point) are set
  // when the body is flexible and `axis` is z (2).
  AttachmentPoint(const SimTK::MobilizedBody& body, const SimTK::Vec3& station_B,
                  const ModalBeamImpl* beam = nullptr, std::vector<double> shape = {},
                  int axis = SimTK::ZAxis)
      : body_(body), station_B_(station_B), beam_(beam), shape_(std::move(shape)), axis_(axis) {}

  // Along the axis from the Ground origin [m]; needs Stage::Position (and the beam's z).
  double calcPosition(const SimTK::State& state) const;
  // [m/s]; needs Stage::Velocity.
  double calcVelocity(const SimTK::State& state) const;
  // [m/s^2]; needs Stage::Acceleration.
  double calcAcceleration(const SimTK::State& state) const;
  // Adds a force [N, along the axis] at the point to the rigid body. The beam collects the modal
  // part itself from the element (ModalBeamImpl::addAttachment).
  void applyForce(const SimTK::State& state, double force_N,
                  SimTK::Vector_<SimTK::SpatialVec>& body_forces) const;

  int getAxis() const { return axis_; }
  const ModalBeamImpl* getBeam() const { return beam_; }
  const std::vector<double>& getShape() const { return shape_; }

 private:
  SimTK::MobilizedBody body_;
  SimTK::Vec3 station_B_;
  const ModalBeamImpl* beam_;
  std::vector<double> shape_;
  int axis_;
};

}  // namespace railsim
