#include "simbody/vehicle_forces.h"

#include <cmath>

namespace railsim {

double RollSpringImpl::calcRelativeRoll(const SimTK::State& s) const {
  const SimTK::Rotation relative = ~lower_.getBodyRotation(s) * upper_.getBodyRotation(s);
  return 0.5 * (relative[2][1] - relative[1][2]);
}

void RollSpringImpl::calcForce(const SimTK::State& s,
                               SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                               SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const double torque = -k_ * calcRelativeRoll(s);
  upper_.applyBodyTorque(s, SimTK::Vec3(torque, 0, 0), body_forces);
  lower_.applyBodyTorque(s, SimTK::Vec3(-torque, 0, 0), body_forces);
}

SimTK::Real RollSpringImpl::calcPotentialEnergy(const SimTK::State& s) const {
  const double roll = calcRelativeRoll(s);
  return 0.5 * k_ * roll * roll;
}

std::pair<double, double> WheelRailContactImpl::calcContactForces(const SimTK::State& s) const {
  const double alignment = alignment_ ? alignment_->calcMotion(index_, s.getTime()).z_m : 0.0;
  const double y = wheelset_.getBodyOriginLocation(s)[1] - reference_G_[1] - alignment;
  const double y_rate = wheelset_.getBodyOriginVelocity(s)[1];
  const SimTK::Rotation& r = wheelset_.getBodyRotation(s);
  const double yaw = std::atan2(r[1][0], r[0][0]);
  const double yaw_rate = wheelset_.getBodyAngularVelocity(s)[2];
  const double v = speed_m_s_, l0 = contact_.contact_half_distance_m;
  const double lateral_creep = y_rate / v - yaw;
  const double force = -2 * c_.f22_N * lateral_creep - 2 * c_.f23_N_m * yaw_rate / v -
                       c_.gravitational_stiffness_N_m * y;
  const double moment =
      -2 * c_.f11_N * l0 * (l0 * yaw_rate / v + contact_.conicity * y / contact_.rolling_radius_m) +
      2 * c_.f23_N_m * lateral_creep - 2 * c_.f33_N_m2 * yaw_rate / v;
  return {force, moment};
}

void WheelRailContactImpl::calcForce(const SimTK::State& s,
                                     SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                                     SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const {
  const auto [force, moment] = calcContactForces(s);
  wheelset_.applyForceToBodyPoint(s, SimTK::Vec3(0), SimTK::Vec3(0, force, 0), body_forces);
  wheelset_.applyBodyTorque(s, SimTK::Vec3(0, 0, moment), body_forces);
}

double WheelRailContactImpl::calcPower(const SimTK::State& s) const {
  const auto [force, moment] = calcContactForces(s);
  return force * wheelset_.getBodyOriginVelocity(s)[1] +
         moment * wheelset_.getBodyAngularVelocity(s)[2];
}

}  // namespace railsim
