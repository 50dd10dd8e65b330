#include "simbody/attachment_point.h"

#include "simbody/modal_beam.h"

namespace railsim {

double AttachmentPoint::calcPosition(const SimTK::State& state) const {
  double position = body_.findStationLocationInGround(state, station_B_)[axis_];
  for (size_t i = 0; i < shape_.size(); ++i)
    position += shape_[i] * beam_->getModalPosition(state, static_cast<int>(i));
  return position;
}

double AttachmentPoint::calcVelocity(const SimTK::State& state) const {
  double velocity = body_.findStationVelocityInGround(state, station_B_)[axis_];
  for (size_t i = 0; i < shape_.size(); ++i)
    velocity += shape_[i] * beam_->getModalVelocity(state, static_cast<int>(i));
  return velocity;
}

double AttachmentPoint::calcAcceleration(const SimTK::State& state) const {
  double acceleration = body_.findStationAccelerationInGround(state, station_B_)[axis_];
  for (size_t i = 0; i < shape_.size(); ++i)
    acceleration += shape_[i] * beam_->getModalAcceleration(state, static_cast<int>(i));
  return acceleration;
}

void AttachmentPoint::applyForce(const SimTK::State& state, double force_N,
                                 SimTK::Vector_<SimTK::SpatialVec>& body_forces) const {
  SimTK::Vec3 force(0);
  force[axis_] = force_N;
  body_.applyForceToBodyPoint(state, station_B_, force, body_forces);
}

}  // namespace railsim
