#include "simbody/simbody_vehicle.h"

#include <limits>
#include <stdexcept>

#include "model/free_free_beam.h"

namespace railsim {
namespace {

using SimTK::Rotation;
using SimTK::Transform;

// Slider frames whose X axis is the Ground vertical; Pin frames whose Z axis is -y, so that a
// positive pin angle lifts the nose (the thesis's pitch).
const Rotation kVerticalX(-SimTK::Pi / 2, SimTK::YAxis);
const Rotation kPitchZ(SimTK::Pi / 2, SimTK::XAxis);

SimTK::Vec3 toSimTK(const Vec3& v) {
  return SimTK::Vec3(v[0], v[1], v[2]);
}

// The wheelset's vertical position follows the excitation: q = z(t), with exact derivatives.
class WheelsetMotionImpl : public SimTK::Motion::Custom::Implementation {
 public:
  WheelsetMotionImpl(const WheelsetExcitation& excitation, int wheelset)
      : excitation_(excitation), wheelset_(wheelset) {}
  Implementation* clone() const override { return new WheelsetMotionImpl(*this); }
  SimTK::Motion::Level getLevel(const SimTK::State&) const override {
    return SimTK::Motion::Position;
  }
  void calcPrescribedPosition(const SimTK::State& s, int, SimTK::Real* q) const override {
    *q = calcMotion(s.getTime()).z_m;
  }
  void calcPrescribedPositionDot(const SimTK::State& s, int, SimTK::Real* qdot) const override {
    *qdot = calcMotion(s.getTime()).zdot_m_s;
  }
  void calcPrescribedPositionDotDot(const SimTK::State& s, int,
                                    SimTK::Real* qdotdot) const override {
    *qdotdot = calcMotion(s.getTime()).zddot_m_s2;
  }

 private:
  // Simbody asks for q, q' and q'' separately at one time; the track gives all three at once.
  const WheelsetMotion& calcMotion(double t) const {
    if (t != cached_time_) cached_motion_ = excitation_.calcMotion(wheelset_, t), cached_time_ = t;
    return cached_motion_;
  }

  const WheelsetExcitation& excitation_;
  int wheelset_;
  mutable double cached_time_ = std::numeric_limits<double>::quiet_NaN();
  mutable WheelsetMotion cached_motion_;
};

// Wheelset inertia does not enter (its motion is imposed), but Simbody needs mass on a terminal
// body; 1 kg stands in when the file gives none.
constexpr double kStandInWheelsetMass_kg = 1.0;

// Samples the control at every sample time after t = 0 (simulateSimbody samples t = 0 itself, so
// that the first held values are in the initial state).
class ControlSampler : public SimTK::PeriodicEventHandler {
 public:
  ControlSampler(const SimbodyVehicle& vehicle, double sample_time_s)
      : SimTK::PeriodicEventHandler(sample_time_s), vehicle_(vehicle) {}
  void handleEvent(SimTK::State& state, SimTK::Real, bool&) const override {
    // The time stepper also offers t = 0, which simulateSimbody has sampled already.
    if (state.getTime() > vehicle_.getControl()->getLastSampleTime()) vehicle_.sampleControl(state);
  }

 private:
  const SimbodyVehicle& vehicle_;
};

}  // namespace

SimbodyVehicle::SimbodyVehicle(const VehicleLayout& layout, const WheelsetExcitation& excitation,
                               SampledControl* control)
    : layout_(layout), control_(control), matter_(system_), forces_(system_) {
  const VehicleDescription& vehicle = layout_.getVehicle();
  if (layout_.isSemiActive() && control_ == nullptr)
    throw std::invalid_argument("a semi-active vehicle needs its control");
  // Bodies: free ones bounce and pitch about their centre of mass; wheelsets slide as imposed.
  const int n_bodies = static_cast<int>(vehicle.bodies.size());
  bodies_.resize(n_bodies);
  bounce_.resize(n_bodies);
  int wheelset_index = 0;
  for (int b = 0; b < n_bodies; ++b) {
    const Body& body = vehicle.bodies[b];
    const Transform at_com(kVerticalX, toSimTK(body.com_position_m));
    if (body.role == BodyRole::kWheelset) {
      const double mass = body.mass_kg > 0.0 ? body.mass_kg : kStandInWheelsetMass_kg;
      SimTK::MobilizedBody::Slider slider(
          matter_.Ground(), at_com,
          SimTK::Body::Rigid(SimTK::MassProperties(mass, SimTK::Vec3(0), SimTK::UnitInertia(1.0))),
          Transform(kVerticalX));
      SimTK::Motion::Custom(slider, new WheelsetMotionImpl(excitation, wheelset_index++));
      bodies_[b] = slider;
      wheelsets_.push_back(slider);
      continue;
    }
    SimTK::MobilizedBody::Slider bounce(matter_.Ground(), at_com, SimTK::Body::Massless(),
                                        Transform(kVerticalX));
    // The pitch inertia is the one that matters; the other two are carried along.
    const SimTK::Inertia inertia(body.pitch_inertia_kg_m2, body.pitch_inertia_kg_m2,
                                 body.pitch_inertia_kg_m2);
    SimTK::MobilizedBody::Pin pitch(
        bounce, Transform(kPitchZ),
        SimTK::Body::Rigid(SimTK::MassProperties(body.mass_kg, SimTK::Vec3(0), inertia)),
        Transform(kPitchZ));
    bounce_[b] = bounce;
    bodies_[b] = pitch;
  }

  // Flexible bodies: one modal force element each.
  flexible_of_body_.assign(n_bodies, -1);
  for (size_t f = 0; f < vehicle.flexible_bodies.size(); ++f) {
    auto* beam = new ModalBeamImpl(forces_, vehicle.flexible_bodies[f]);
    SimTK::Force::Custom(forces_, beam);  // takes ownership
    beams_.push_back(beam);
    flexible_of_body_[vehicle.flexible_bodies[f].body] = static_cast<int>(f);
  }

  // Suspension elements; a semi-active damper replaces its element's damper. Every element end
  // on a flexible body also loads the beam.
  const auto attachToBeams = [this](SuspensionForceImpl* impl, int element) {
    for (bool upper : {true, false}) {
      const BodyPoint& end = layout_.getEnd(element, upper);
      if (end.flexible >= 0) beams_[end.flexible]->addAttachment(impl, upper, end.mode_shapes);
    }
  };
  for (size_t i = 0; i < vehicle.elements.size(); ++i) {
    const int e = static_cast<int>(i);
    const SuspensionElement& element = vehicle.elements[e];
    AttachmentPoint upper = makeEnd(layout_.getEnd(e, true));
    AttachmentPoint lower = makeEnd(layout_.getEnd(e, false));
    const double reference = calcReferenceElongation(e);
    SuspensionForceImpl* impl = nullptr;
    switch (element.kind) {
      case ElementKind::kSpringDamper: {
        const double damping = layout_.getDamperOfElement(e) >= 0 ? 0.0 : element.damping_N_s_per_m;
        impl = new SpringDamperImpl(forces_, upper, lower, reference, element.stiffness_N_per_m,
                                    damping);
        break;
      }
      case ElementKind::kNishimuraAirSpring:
        impl =
            new NishimuraAirSpringImpl(forces_, upper, lower, reference, element.stiffness_N_per_m,
                                       element.upper_stiffness_N_per_m,
                                       element.lower_stiffness_N_per_m, element.damping_N_s_per_m);
        break;
      case ElementKind::kNonlinear:
        impl = new ElementLawImpl(forces_, upper, lower, reference, element.law);
        break;
    }
    SimTK::Force::Custom(forces_, impl);  // takes ownership
    elements_.push_back(impl);
    attachToBeams(impl, e);
  }
  for (int d = 0; d < static_cast<int>(layout_.getSemiActiveDampers().size()); ++d) {
    const int e = layout_.getControlledElements()[d];
    auto* impl = new SemiActiveDamperImpl(forces_, makeEnd(layout_.getEnd(e, true)),
                                          makeEnd(layout_.getEnd(e, false)),
                                          calcReferenceElongation(e), control_->getCurve(d),
                                          control_->getKpc(), control_->getTimeConstant(d));
    SimTK::Force::Custom(forces_, impl);  // takes ownership
    dampers_.push_back(impl);
    attachToBeams(impl, e);
  }

  // Power bookkeeping: the element ends that sit on wheelsets, every damper.
  std::vector<const SuspensionForceImpl*> all = elements_;
  std::vector<int> element_of(elements_.size());
  for (size_t e = 0; e < elements_.size(); ++e) element_of[e] = static_cast<int>(e);
  for (int d = 0; d < getNumDampers(); ++d) {
    all.push_back(dampers_[d]);
    element_of.push_back(layout_.getControlledElements()[d]);
  }
  std::vector<EnergyMonitorImpl::WheelsetEnd> wheelset_ends;
  for (size_t i = 0; i < all.size(); ++i) {
    const SuspensionElement& element = vehicle.elements[element_of[i]];
    if (vehicle.bodies[element.upper.body].role == BodyRole::kWheelset)
      wheelset_ends.push_back({all[i], true});
    if (vehicle.bodies[element.lower.body].role == BodyRole::kWheelset)
      wheelset_ends.push_back({all[i], false});
  }
  auto* energy = new EnergyMonitorImpl(
      forces_, all, wheelset_ends, std::vector<const ModalBeamImpl*>(beams_.begin(), beams_.end()));
  SimTK::Force::Custom(forces_, energy);  // takes ownership
  energy_ = energy;

  if (control_ != nullptr)
    system_.addEventHandler(new ControlSampler(*this, control_->getSampleTime()));  // owned
  system_.setUseUniformBackground(true);
  default_state_ = system_.realizeTopology();
  system_.realizeModel(default_state_);
}

double SimbodyVehicle::calcReferenceElongation(int element) const {
  const VehicleDescription& vehicle = layout_.getVehicle();
  const SuspensionElement& e = vehicle.elements[element];
  const Body& bu = vehicle.bodies[e.upper.body];
  const Body& bl = vehicle.bodies[e.lower.body];
  return (bu.com_position_m[2] + e.upper.offset_from_com_m[2]) -
         (bl.com_position_m[2] + e.lower.offset_from_com_m[2]);
}

double SimbodyVehicle::calcStoredEnergy(const SimTK::State& state) const {
  // Wheelsets slide along the vertical only: their kinetic energy is m v^2 / 2, taken out.
  double energy = system_.calcKineticEnergy(state) + system_.calcPotentialEnergy(state);
  for (const SimTK::MobilizedBody& w : wheelsets_) {
    const double v = w.getOneU(state, 0);
    energy -= 0.5 * w.getBodyMass(state) * v * v;
  }
  for (const ModalBeamImpl* beam : beams_) energy += beam->calcKineticEnergy(state);
  return energy;
}

AttachmentPoint SimbodyVehicle::makeEnd(const BodyPoint& end) const {
  const SimTK::Vec3 station = toSimTK(end.offset_from_com_m);
  if (end.flexible < 0) return AttachmentPoint(bodies_[end.body], station);
  return AttachmentPoint(bodies_[end.body], station, beams_[end.flexible], end.mode_shapes);
}

CoordinateSlots SimbodyVehicle::getSlots(const SimTK::State& state, const Coordinate& c) const {
  if (c.kind == Coordinate::Kind::kBending) {
    const ModalBeamImpl& b = getBeamOfBody(c.body);
    return {true, b.getFirstZIndex() + c.mode, b.getFirstZIndex() + b.getNumModes() + c.mode};
  }
  const SimTK::MobilizedBody& m =
      c.kind == Coordinate::Kind::kBounce ? getBounceMobilizer(c.body) : getPitchMobilizer(c.body);
  return {false, m.getFirstQIndex(state), m.getFirstUIndex(state)};
}

double SimbodyVehicle::getCoordinateValue(const SimTK::State& state, const Coordinate& c) const {
  const CoordinateSlots slots = getSlots(state, c);
  return slots.in_z ? forces_.getZ(state)[slots.position] : state.getQ()[slots.position];
}

double SimbodyVehicle::getCoordinateRate(const SimTK::State& state, const Coordinate& c) const {
  const CoordinateSlots slots = getSlots(state, c);
  return slots.in_z ? forces_.getZ(state)[slots.rate] : state.getU()[slots.rate];
}

double SimbodyVehicle::getCoordinateAcceleration(const SimTK::State& state,
                                                 const Coordinate& c) const {
  const CoordinateSlots slots = getSlots(state, c);
  return slots.in_z ? forces_.getZDot(state)[slots.rate] : state.getUDot()[slots.rate];
}

void SimbodyVehicle::sampleControl(SimTK::State& state) const {
  system_.realize(state, SimTK::Stage::Velocity);
  const std::vector<Coordinate>& free = layout_.getFreeCoordinates();
  std::vector<BodyKinematics> bodies;
  for (size_t k = 0; k < free.size(); ++k)
    if (free[k].kind == Coordinate::Kind::kBounce)  // then its pitch (VehicleLayout's order)
      bodies.push_back({getCoordinateValue(state, free[k]), getCoordinateRate(state, free[k]),
                        getCoordinateValue(state, free[k + 1]),
                        getCoordinateRate(state, free[k + 1])});
  std::vector<DamperKinematics> dampers;
  for (const SemiActiveDamperImpl* d : dampers_) {
    const double upper_rate = d->getUpper().calcVerticalVelocity(state);
    const double lower_rate = d->getLower().calcVerticalVelocity(state);
    const double elongation = d->calcElongation(state);
    dampers.push_back({elongation, upper_rate - lower_rate, upper_rate, lower_rate});
  }
  control_->sample(state.getTime(), bodies, dampers);
  for (int d = 0; d < getNumDampers(); ++d)
    dampers_[d]->setSample(state, control_->getRequiredForces()[d],
                           control_->getRequiredCurrents()[d]);
}

}  // namespace railsim
