// The vehicle's forces on Simbody beside the suspension elements' directed parts
// (suspension_force.h): an anti-roll bar's torque on the relative roll, the linear wheel-rail
// contact of one wheelset (statespace/linear_model.h states the law), and a weight force.
#pragma once

#include <utility>

#include "model/wheel_rail_contact.h"
#include "simbody/simbody_include.h"
#include "track/wheelset_excitation.h"

namespace railsim {

// An anti-roll bar: a torque -k (phi_upper - phi_lower) about Ground x on the upper body and its
// reaction on the lower, the relative roll taken from the bodies' rotations (small angles).
class RollSpringImpl : public SimTK::Force::Custom::Implementation {
 public:
  RollSpringImpl(SimTK::MobilizedBody upper, SimTK::MobilizedBody lower, double stiffness_N_m)
      : upper_(upper), lower_(lower), k_(stiffness_N_m) {}
  // phi_upper - phi_lower [rad]; needs Stage::Position.
  double calcRelativeRoll(const SimTK::State& s) const;
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override;

 private:
  SimTK::MobilizedBody upper_, lower_;
  double k_;
};

// The linear contact of one wheelset at speed V, from its lateral displacement relative to the
// rail's alignment y_w - y_a, its yaw and their rates, applied at the wheelset's centre:
//   F_y = -2 f22 (y_w'/V - psi_w) - 2 f23 psi_w'/V - k_g (y_w - y_a)
//   M_z = -2 f11 l0 (l0 psi_w'/V + lambda (y_w - y_a) / r0) + 2 f23 (y_w'/V - psi_w)
//         - 2 f33 psi_w'/V
class WheelRailContactImpl : public SimTK::Force::Custom::Implementation {
 public:
  // `alignment` (may be null: a straight track) must outlive the force; `index` is the
  // wheelset's in it.
  WheelRailContactImpl(SimTK::MobilizedBody wheelset, SimTK::Vec3 reference_G,
                       const WheelRailContact& contact, const ContactCoefficients& c,
                       double speed_m_s, const WheelsetExcitation* alignment, int index)
      : wheelset_(wheelset),
        reference_G_(reference_G),
        contact_(contact),
        c_(c),
        speed_m_s_(speed_m_s),
        alignment_(alignment),
        index_(index) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }
  // The power the rails put into the wheelset through the contact, F_y y_w' + M_z psi_w' [W];
  // needs Stage::Velocity (the energy monitor books it as input work).
  double calcPower(const SimTK::State& s) const;

 private:
  // F_y [N] and M_z [N m] at the state.
  std::pair<double, double> calcContactForces(const SimTK::State& s) const;

  SimTK::MobilizedBody wheelset_;
  SimTK::Vec3 reference_G_;
  WheelRailContact contact_;
  ContactCoefficients c_;
  double speed_m_s_;
  const WheelsetExcitation* alignment_;
  int index_;
};

// A constant vertical force f [N, up] at a station of a body (a weight force of
// run/static_loads.h), with its potential energy -f (z - z_0), so that the energy balance holds.
class WeightForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  WeightForceImpl(SimTK::MobilizedBody body, SimTK::Vec3 station_B, double force_N,
                  double reference_height_m)
      : body_(body), station_B_(station_B), f_(force_N), z0_(reference_height_m) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector&) const override {
    body_.applyForceToBodyPoint(s, station_B_, SimTK::Vec3(0, 0, f_), body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    return -f_ * (body_.findStationLocationInGround(s, station_B_)[2] - z0_);
  }

 private:
  SimTK::MobilizedBody body_;
  SimTK::Vec3 station_B_;
  double f_, z0_;
};

// A constant torque [N m] on one mobility (a roll pin: an anti-roll bar's static couple of
// run/static_loads.h), with its potential energy -torque q.
class MobilityTorqueImpl : public SimTK::Force::Custom::Implementation {
 public:
  MobilityTorqueImpl(SimTK::MobilizedBody mobilizer, double torque_N_m)
      : mobilizer_(mobilizer), torque_(torque_N_m) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>&,
                 SimTK::Vector_<SimTK::Vec3>&, SimTK::Vector& mobility_forces) const override {
    mobilizer_.applyOneMobilityForce(s, 0, torque_, mobility_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State& s) const override {
    return -torque_ * mobilizer_.getOneQ(s, 0);
  }

 private:
  SimTK::MobilizedBody mobilizer_;
  double torque_;
};

}  // namespace railsim
