// The multibody vehicle on Simbody, built from a VehicleLayout of any planes, the same
// description the linear models take.
//
// Mobilizers: each body's coordinates in the layout, as a chain from Ground through massless
// frames to the body that carries the mass, in this order: lateral slider (Ground y), bounce
// slider (Ground z), yaw pin (z), roll pin (x), pitch pin (about -y, positive nose-up as in the
// thesis), the ones the planes have. A wheelset's bounce and roll are prescribed by the track
// (vertical profile, cross-level); a body welded by a fixed joint is welded to its host; a ground
// link is Ground. The frames sit at the centres of mass, aligned with the vehicle frame at q = 0.
//
// Suspension elements are Force::Custom elements along fixed Ground axes between element ends
// (suspension_force.h): the kind's vertical part (a spring-damper, a Nishimura air spring with its
// z-variable, a registered law, a semi-active damper) and, with the lateral plane, its lateral
// part (k_y, c_y) and its longitudinal part (k_x, c_x, whose ends sit on the body without its
// pitch: the layout leaves a longitudinal spring's pitch lever out, see BodyPoint), an anti-roll
// bar's torque and each wheelset's contact (vehicle_forces.h). With the lateral plane a pair
// across the track (half_spacing s) is its two sides at +-s, each with half the values, so that
// roll sees them; in the vertical plane alone it acts at its centre. Each flexible body adds a
// modal force element with its bending coordinates in z.
//
// Gravity is left out: coordinates are measured from the static equilibrium, where the preload of
// every spring balances the weight exactly as in the thesis's linear model. The weight's terms
// (run/static_loads.h) are the layout's weight forces as constant vertical forces with their
// potential energy (WeightForceImpl): on the body
// without its pitch for WeightTerms::kRoll, on the body itself for kAll, so that both engines
// take the same terms.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "run/sampled_control.h"
#include "run/vehicle_layout.h"
#include "simbody/energy_monitor.h"
#include "simbody/modal_beam.h"
#include "simbody/simbody_include.h"
#include "simbody/suspension_force.h"
#include "simbody/vehicle_forces.h"
#include "track/wheelset_excitation.h"

namespace railsim {

// Where a coordinate of the layout lives in the Simbody state: a mobilizer's q and u (global
// indices), or a modal beam's pair of z-variables (indices into the force subsystem's z).
struct CoordinateSlots {
  bool in_z = false;
  int position = -1, rate = -1;
};

class SimbodyVehicle {
 public:
  // The track's excitations (and `control`, when given) must outlive this object; the track's
  // speed must be positive and finite when the layout has the lateral plane (std::invalid_argument
  // otherwise). With a semi-active layout, `control` is required: its dampers replace their
  // elements' dampers, and a periodic event handler samples it (std::invalid_argument without it).
  SimbodyVehicle(const VehicleLayout& layout, const TrackExcitation& track,
                 SampledControl* control = nullptr);
  // The vertical profile alone.
  SimbodyVehicle(const VehicleLayout& layout, const WheelsetExcitation& vertical,
                 SampledControl* control = nullptr)
      : SimbodyVehicle(layout, TrackExcitation{&vertical}, control) {}
  // A passive vehicle with the description's own layout.
  SimbodyVehicle(const VehicleDescription& vehicle, const WheelsetExcitation& excitation)
      : SimbodyVehicle(VehicleLayout(vehicle), excitation) {}
  SimbodyVehicle(const SimbodyVehicle&) = delete;
  SimbodyVehicle& operator=(const SimbodyVehicle&) = delete;

  const VehicleLayout& getLayout() const { return layout_; }
  SampledControl* getControl() const { return control_; }
  const SimTK::MultibodySystem& getSystem() const { return system_; }
  SimTK::MultibodySystem& updSystem() { return system_; }
  const SimTK::SimbodyMatterSubsystem& getMatter() const { return matter_; }
  const SimTK::GeneralForceSubsystem& getForces() const { return forces_; }

  // The default state at equilibrium, realized to Stage::Model (topology realized once here).
  const SimTK::State& getDefaultState() const { return default_state_; }

  const TrackExcitation& getTrack() const { return track_; }
  // Per description body: the mobilized body that carries its mass (the last of its chain; Ground
  // for a ground link).
  const SimTK::MobilizedBody& getBody(int body) const { return mobilizers_[body].mass; }
  // The mobilizer whose one q is the coordinate (a layout coordinate other than bending).
  const SimTK::MobilizedBody& getMobilizer(const Coordinate& coordinate) const;
  // For free bodies the bounce slider (whose q is z) and the pitch pin (whose q is theta).
  const SimTK::MobilizedBody& getBounceMobilizer(int body) const {
    return mobilizers_[body].bounce;
  }
  const SimTK::MobilizedBody& getPitchMobilizer(int body) const { return mobilizers_[body].pitch; }
  // Per description element, the forces of its vertical part: one at its centre, or its two
  // sides at +s and -s (a pair with the lateral plane); empty for an element without one.
  const std::vector<const SuspensionForceImpl*>& getVerticalParts(int element) const {
    return vertical_parts_[element];
  }
  // The element's one vertical part (every element has exactly one in the vertical plane alone);
  // throws std::logic_error for an element with none or with two sides.
  const SuspensionForceImpl& getElement(int element) const;
  // The element's upper or lower end at its centre, vertical, with the beam's deflection on a
  // flexible body (the support points' channels).
  const AttachmentPoint& getEnd(int element, bool upper) const {
    return ends_[2 * element + !upper];
  }
  // Per description flexible body, in order.
  const ModalBeamImpl& getBeam(int flexible) const { return *beams_[flexible]; }
  // The beam of a flexible description body.
  const ModalBeamImpl& getBeamOfBody(int body) const { return *beams_[flexible_of_body_[body]]; }
  int getNumElements() const { return static_cast<int>(vertical_parts_.size()); }
  // Per semi-active damper of the layout, in order.
  const SemiActiveDamperImpl& getDamper(int damper) const { return *dampers_[damper]; }
  int getNumDampers() const { return static_cast<int>(dampers_.size()); }
  // The one map from the layout's coordinates to the state (realized to Stage::Instance).
  CoordinateSlots getSlots(const SimTK::State& state, const Coordinate& coordinate) const;
  // A free coordinate's value, rate and acceleration (Stage::Position, Velocity, Acceleration).
  double getCoordinateValue(const SimTK::State& state, const Coordinate& coordinate) const;
  double getCoordinateRate(const SimTK::State& state, const Coordinate& coordinate) const;
  double getCoordinateAcceleration(const SimTK::State& state, const Coordinate& coordinate) const;
  // Samples the control at the state's time (needs Stage::Velocity) and stores u_R and I_R in it.
  void sampleControl(SimTK::State& state) const;
  const EnergyMonitorImpl& getEnergyMonitor() const { return *energy_; }
  // Stored energy: kinetic energy of the free bodies and the modes, potential energy of the
  // springs and modes [J]; needs Stage::Velocity (the modes' part reads z). In the vertical plane
  // alone the wheelsets' kinetic energy is left out (the monitor books the work they do on the
  // elements); with the lateral plane every body's is in (the monitor books the prescribed
  // motions' work and the contact's).
  double calcStoredEnergy(const SimTK::State& state) const;

 private:
  // A body's chain; empty handles for the motions it does not have.
  struct Mobilizers {
    SimTK::MobilizedBody lateral, bounce, yaw, roll, pitch;
    SimTK::MobilizedBody mass;   // carries the body's mass (its frame at the centre of mass)
    SimTK::MobilizedBody level;  // the chain without pitch: the mass body's pitch pin's parent
  };
  void buildBodies();
  void buildElements();
  void buildLateralForces();
  void buildEnergyMonitor();
  // An element end moved dy across the track, along `axis`, on the body with or without pitch.
  AttachmentPoint makeEnd(const BodyPoint& end, double dy, int axis, bool level) const;
  // The track's profiles, or a level track where it has none.
  const WheelsetExcitation& getVertical() const;
  const WheelsetExcitation& getCrossLevel() const;
  double calcReferenceElongation(int element, int axis) const;

  VehicleLayout layout_;
  TrackExcitation track_;
  SampledControl* control_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<Mobilizers> mobilizers_;                                   // per description body
  std::vector<int> flexible_of_body_;                                    // index into beams_ or -1
  std::vector<std::vector<const SuspensionForceImpl*>> vertical_parts_;  // per element
  std::vector<const SuspensionForceImpl*> all_parts_;  // every directed part, element order
  std::vector<AttachmentPoint> ends_;  // 2e: upper end of element e, 2e + 1: lower end
  std::vector<const SemiActiveDamperImpl*> dampers_;  // owned by their Force::Custom handles
  std::vector<ModalBeamImpl*> beams_;                 // owned by their Force::Custom handles
  const EnergyMonitorImpl* energy_ = nullptr;         // owned by its Force::Custom handle
  std::vector<SimTK::MobilizedBody> wheelset_sliders_;  // the bounce sliders (energy bookkeeping)
  std::vector<const WheelRailContactImpl*> contacts_;   // owned by their Force::Custom handles
  SimTK::State default_state_;
};

}  // namespace railsim
