// An element end on a Simbody body: its vertical position and velocity in Ground, including the
// bending deflection sum_i Phi_i G_i when the body is flexible (thesis section 3.1.3).
#pragma once

#include <vector>

#include "simbody/simbody_include.h"

namespace railsim {

class ModalBeamImpl;

class AttachmentPoint {
 public:
  // `station_B` is the point in the body frame; `beam` and `shape` (Phi_i at the point) are set
  // when the body is flexible.
  AttachmentPoint(const SimTK::MobilizedBody& body, const SimTK::Vec3& station_B,
                  const ModalBeamImpl* beam = nullptr, std::vector<double> shape = {})
      : body_(body), station_B_(station_B), beam_(beam), shape_(std::move(shape)) {}

  // Height above the Ground origin [m]; needs Stage::Position (and the beam's z).
  double calcHeight(const SimTK::State& state) const;
  // Vertical velocity [m/s]; needs Stage::Velocity.
  double calcVerticalVelocity(const SimTK::State& state) const;
  // Vertical acceleration [m/s^2]; needs Stage::Acceleration.
  double calcVerticalAcceleration(const SimTK::State& state) const;
  // Adds a vertical force [N, up] at the point to the rigid body. The beam collects the modal part
  // itself from the element (ModalBeamImpl::addAttachment).
  void applyVerticalForce(const SimTK::State& state, double force_up_N,
                          SimTK::Vector_<SimTK::SpatialVec>& body_forces) const;

  const ModalBeamImpl* getBeam() const { return beam_; }
  const std::vector<double>& getShape() const { return shape_; }

 private:
  SimTK::MobilizedBody body_;
  SimTK::Vec3 station_B_;
  const ModalBeamImpl* beam_;
  std::vector<double> shape_;
};

}  // namespace railsim
