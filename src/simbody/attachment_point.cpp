#include "simbody/attachment_point.h"

#include "simbody/modal_beam.h"

namespace railsim {

double AttachmentPoint::calcHeight(const SimTK::State& state) const {
  double height = body_.findStationLocationInGround(state, station_B_)[SimTK::ZAxis];
  for (size_t i = 0; i < shape_.size(); ++i)
    height += shape_[i] * beam_->getModalPosition(state, static_cast<int>(i));
  return height;
}

double AttachmentPoint::calcVerticalVelocity(const SimTK::State& state) const {
  double velocity = body_.findStationVelocityInGround(state, station_B_)[SimTK::ZAxis];
  for (size_t i = 0; i < shape_.size(); ++i)
    velocity += shape_[i] * beam_->getModalVelocity(state, static_cast<int>(i));
  return velocity;
}

double AttachmentPoint::calcVerticalAcceleration(const SimTK::State& state) const {
  double acceleration = body_.findStationAccelerationInGround(state, station_B_)[SimTK::ZAxis];
  for (size_t i = 0; i < shape_.size(); ++i)
    acceleration += shape_[i] * beam_->getModalAcceleration(state, static_cast<int>(i));
  return acceleration;
}

void AttachmentPoint::applyVerticalForce(const SimTK::State& state, double force_up_N,
                                         SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  body_.applyForceToBodyPoint(state, station_B_, SimTK::Vec3(0, 0, force_up_N), body_forces);
}

}  // namespace railsim
