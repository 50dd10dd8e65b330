// Suspension elements as Simbody custom forces. Each acts along one Ground axis (the ends' axis:
// the vertical for the thesis's elements, section 3.2; x or y for an element's longitudinal and
// lateral parts in the lateral plane and 3d) between two attachment points: elongation
// dL = p_upper - p_lower along the axis minus its value in the reference configuration, positive
// in tension (for the vertical).
#pragma once

#include <memory>

#include "model/element_law.h"
#include "model/vehicle_description.h"
#include "simbody/attachment_point.h"
#include "simbody/simbody_include.h"

namespace railsim {

// What an element reports for output and energy checks, valid once the state is realized to
// Stage::Dynamics.
struct ElementOutput {
  double elongation_m = 0.0;
  double elongation_rate_m_s = 0.0;
  double upper_force_N = 0.0;       // on the upper end along the axis (up for the vertical); the
                                    // lower end gets the opposite
  double dissipated_power_W = 0.0;  // >= 0
};

// The shared part: end kinematics, applying the force to both ends, caching the output.
// calcForce adds into the force arrays, as Simbody's contract asks.
class SuspensionForceImpl : public SimTK::Force::Custom::Implementation {
 public:
  SuspensionForceImpl(const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper,
                      AttachmentPoint lower, double reference_elongation_m);

  const ElementOutput& getOutput(const SimTK::State& state) const;
  // dL = p_upper - p_lower minus its reference value; needs Stage::Position.
  double calcElongation(const SimTK::State& state) const;
  const AttachmentPoint& getUpper() const { return upper_; }
  const AttachmentPoint& getLower() const { return lower_; }

  void calcForce(const SimTK::State& state, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<SimTK::Vec3>& particle_forces,
                 SimTK::Vector& mobility_forces) const final;
  void realizeTopology(SimTK::State& state) const override;

 protected:
  // The element law: force, dissipation from the elongation and its rate.
  virtual ElementOutput calcOutput(const SimTK::State& state, double elongation_m,
                                   double elongation_rate_m_s) const = 0;
  const SimTK::GeneralForceSubsystem& getForces() const { return forces_; }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  AttachmentPoint upper_, lower_;
  double reference_elongation_m_;
  mutable SimTK::CacheEntryIndex output_index_;
};

// Linear spring and damper in parallel: F_upper = -k dL - c dL'.
class SpringDamperImpl : public SuspensionForceImpl {
 public:
  SpringDamperImpl(const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper,
                   AttachmentPoint lower, double reference_elongation_m, double stiffness_N_per_m,
                   double damping_N_s_per_m);
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 protected:
  ElementOutput calcOutput(const SimTK::State& state, double elongation_m,
                           double elongation_rate_m_s) const override;

 private:
  double k_, c_;
};

// A registered element law (model/element_law.h: a bump stop): F_upper = law(dL, dL'), its
// stored energy and dissipation the law's. One class for every nonlinear kind.
class ElementLawImpl : public SuspensionForceImpl {
 public:
  ElementLawImpl(const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper,
                 AttachmentPoint lower, double reference_elongation_m,
                 std::shared_ptr<const ElementLaw> law);
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 protected:
  ElementOutput calcOutput(const SimTK::State& state, double elongation_m,
                           double elongation_rate_m_s) const override;

 private:
  std::shared_ptr<const ElementLaw> law_;
};

// The Nishimura air spring (thesis eq. 3.4.1-3.4.4): main spring k parallel to the upper spring
// k_U in series with (lower spring k_L parallel to damper c). Its internal displacement y is a
// Simbody z-variable with c y' = k_U (dL - y) - k_L y; F_upper = -k dL - k_U (dL - y).
class NishimuraAirSpringImpl : public SuspensionForceImpl {
 public:
  NishimuraAirSpringImpl(const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper,
                         AttachmentPoint lower, double reference_elongation_m,
                         double stiffness_N_per_m, double upper_stiffness_N_per_m,
                         double lower_stiffness_N_per_m, double damping_N_s_per_m);

  // The state's y, in the force subsystem's z.
  SimTK::ZIndex getZIndex() const { return z_index_; }

  void realizeTopology(SimTK::State& state) const override;
  void realizeAcceleration(const SimTK::State& state) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State& state) const override;

 protected:
  ElementOutput calcOutput(const SimTK::State& state, double elongation_m,
                           double elongation_rate_m_s) const override;

 private:
  double calcYRate(double elongation_m, double y_m) const;

  double k_, k_upper_, k_lower_, c_;
  mutable SimTK::ZIndex z_index_;
};

// The semi-active damper (thesis sections 4.2-4.2.2), acting between the same ends as the spring
// it works beside. Its current I is a z-variable with tau I' = I_R - I; I_R and u_R are discrete
// variables that the control sampler sets at every sample time and that hold in between;
// F_upper = u_F = -sgn(dL') K_PC [F_min + I (F_max - F_min)] at the instantaneous dL', so the
// dissipated power -u_F dL' is never negative.
class SemiActiveDamperImpl : public SuspensionForceImpl {
 public:
  SemiActiveDamperImpl(const SimTK::GeneralForceSubsystem& forces, AttachmentPoint upper,
                       AttachmentPoint lower, double reference_elongation_m, DamperCurve curve,
                       double kpc, double time_constant_s);

  double getCurrent(const SimTK::State& state) const;
  double getRequiredCurrent(const SimTK::State& state) const;
  double getRequiredForce(const SimTK::State& state) const;
  // Held values from a sample on; invalidates Stage::Dynamics.
  void setSample(SimTK::State& state, double required_force_N, double required_current) const;
  SimTK::ZIndex getZIndex() const { return z_index_; }

  void realizeTopology(SimTK::State& state) const override;
  void realizeAcceleration(const SimTK::State& state) const override;
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 protected:
  ElementOutput calcOutput(const SimTK::State& state, double elongation_m,
                           double elongation_rate_m_s) const override;

 private:
  DamperCurve curve_;
  double kpc_, time_constant_s_;
  mutable SimTK::ZIndex z_index_;
  mutable SimTK::DiscreteVariableIndex required_current_index_, required_force_index_;
};

}  // namespace railsim
