#include "simbody/simbody_vehicle.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "model/free_free_beam.h"
#include "simbody/vehicle_forces.h"

namespace railsim {
namespace {

using SimTK::Rotation;
using SimTK::Transform;

// Slider frames whose X axis is the Ground vertical or Ground y; pin frames whose Z axis is -y,
// so that a positive pin angle lifts the nose (the thesis's pitch), or Ground x (roll). A yaw
// pin's Z axis is Ground z already.
const Rotation kVerticalX(-SimTK::Pi / 2, SimTK::YAxis);
const Rotation kLateralX(SimTK::Pi / 2, SimTK::ZAxis);
const Rotation kPitchZ(SimTK::Pi / 2, SimTK::XAxis);
const Rotation kRollZ(SimTK::Pi / 2, SimTK::YAxis);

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

SimbodyVehicle::SimbodyVehicle(const VehicleLayout& layout, const TrackExcitation& track,
                               SampledControl* control)
    : layout_(layout), track_(track), control_(control), matter_(system_), forces_(system_) {
  if (layout_.isSemiActive() && control_ == nullptr)
    throw std::invalid_argument("a semi-active vehicle needs its control");
  if (hasLateralMotion(layout_.getPlane())) requireLateralSpeed(track_.speed_m_s);
  buildBodies();
  // Flexible bodies: one modal force element each (their modes are vertical).
  const VehicleDescription& vehicle = layout_.getVehicle();
  flexible_of_body_.assign(vehicle.bodies.size(), -1);
  if (hasVerticalMotion(layout_.getPlane()))
    for (size_t f = 0; f < vehicle.flexible_bodies.size(); ++f) {
      auto* beam = new ModalBeamImpl(forces_, vehicle.flexible_bodies[f]);
      SimTK::Force::Custom(forces_, beam);  // takes ownership
      beams_.push_back(beam);
      flexible_of_body_[vehicle.flexible_bodies[f].body] = static_cast<int>(f);
    }
  buildElements();
  if (hasLateralMotion(layout_.getPlane())) buildLateralForces();
  // The weight's forces, constant and vertical: in balance at q = 0, their levers turn with the
  // bodies they sit on (roll alone, or pitch too).
  const bool with_pitch = layout_.getWeightTerms() == WeightTerms::kAll;
  for (const WeightForce& f : layout_.getWeightForces()) {
    const Mobilizers& m = mobilizers_[f.body];
    const double height = vehicle.bodies[f.body].com_position_m[2] + f.offset_from_com_m[2];
    SimTK::Force::Custom(forces_, new WeightForceImpl(with_pitch ? m.mass : m.level,
                                                      toSimTK(f.offset_from_com_m), f.force_N,
                                                      height));  // takes ownership
  }
  // The anti-roll bars' static couples, on the roll of the body's assembly (none without roll).
  for (const WeightCouple& c : layout_.getWeightCouples()) {
    int host = c.body;
    while (vehicle.bodies[host].welded_to >= 0) host = vehicle.bodies[host].welded_to;
    if (!mobilizers_[host].roll.isEmptyHandle())
      SimTK::Force::Custom(forces_, new MobilityTorqueImpl(mobilizers_[host].roll,
                                                           c.torque_N_m));  // takes ownership
  }
  buildEnergyMonitor();
  if (control_ != nullptr)
    system_.addEventHandler(new ControlSampler(*this, control_->getSampleTime()));  // owned
  system_.setUseUniformBackground(true);
  default_state_ = system_.realizeTopology();
  system_.realizeModel(default_state_);
}

void SimbodyVehicle::buildBodies() {
  const VehicleDescription& vehicle = layout_.getVehicle();
  const Plane plane = layout_.getPlane();
  const bool vertical = hasVerticalMotion(plane), lateral = hasLateralMotion(plane);
  const int n_bodies = static_cast<int>(vehicle.bodies.size());
  mobilizers_.assign(n_bodies, {});
  const std::vector<int>& wheelsets = layout_.getWheelsets();
  for (int b = 0; b < n_bodies; ++b) {
    const Body& body = vehicle.bodies[b];
    Mobilizers& m = mobilizers_[b];
    if (body.role == BodyRole::kGround) {
      m.mass = m.level = matter_.Ground();
      continue;
    }
    if (body.welded_to >= 0) continue;  // below, once its host is built
    const bool wheelset = body.role == BodyRole::kWheelset;
    // The track's index of a wheelset: its place among the layout's (welded ones included).
    const int track_index =
        static_cast<int>(std::find(wheelsets.begin(), wheelsets.end(), b) - wheelsets.begin());
    // The vertical plane alone keeps the thesis's bodies: pitch inertia only (the other two are
    // carried along), and a stand-in mass on a wheelset whose inertia never enters.
    SimTK::MassProperties mass;
    if (!lateral && wheelset)
      mass = SimTK::MassProperties(body.mass_kg > 0.0 ? body.mass_kg : kStandInWheelsetMass_kg,
                                   SimTK::Vec3(0), SimTK::UnitInertia(1.0));
    else if (!lateral)
      mass = SimTK::MassProperties(body.mass_kg, SimTK::Vec3(0),
                                   SimTK::Inertia(body.pitch_inertia_kg_m2));
    else
      mass = SimTK::MassProperties(body.mass_kg, SimTK::Vec3(0),
                                   SimTK::Inertia(body.roll_inertia_kg_m2, body.pitch_inertia_kg_m2,
                                                  body.yaw_inertia_kg_m2));
    // The chain's links, outermost first; the last carries the mass.
    enum class Link { kLateral, kBounce, kYaw, kRoll, kPitch };
    std::vector<Link> links;
    if (lateral) links.push_back(Link::kLateral);
    if (vertical) links.push_back(Link::kBounce);
    if (lateral) links.push_back(Link::kYaw);
    if (lateral) links.push_back(Link::kRoll);  // a wheelset's follows the cross-level
    if (vertical && !wheelset) links.push_back(Link::kPitch);
    SimTK::MobilizedBody parent = matter_.Ground();
    for (size_t i = 0; i < links.size(); ++i) {
      const SimTK::Body carried = i + 1 == links.size() ? SimTK::Body(SimTK::Body::Rigid(mass))
                                                        : SimTK::Body(SimTK::Body::Massless());
      // The first link's frame on its parent (Ground) is at the centre of mass.
      const SimTK::Vec3 at = i == 0 ? toSimTK(body.com_position_m) : SimTK::Vec3(0);
      SimTK::MobilizedBody link;
      switch (links[i]) {
        case Link::kLateral:
          link = SimTK::MobilizedBody::Slider(parent, Transform(kLateralX, at), carried,
                                              Transform(kLateralX));
          m.lateral = link;
          break;
        case Link::kBounce:
          link = SimTK::MobilizedBody::Slider(parent, Transform(kVerticalX, at), carried,
                                              Transform(kVerticalX));
          if (wheelset) {
            SimTK::Motion::Custom(link, new WheelsetMotionImpl(getVertical(), track_index));
            wheelset_sliders_.push_back(link);
          }
          m.bounce = link;
          break;
        case Link::kYaw:
          link = SimTK::MobilizedBody::Pin(parent, Transform(at), carried, Transform());
          m.yaw = link;
          break;
        case Link::kRoll:
          link =
              SimTK::MobilizedBody::Pin(parent, Transform(kRollZ, at), carried, Transform(kRollZ));
          if (wheelset)
            SimTK::Motion::Custom(link, new WheelsetMotionImpl(getCrossLevel(), track_index));
          m.roll = link;
          break;
        case Link::kPitch:
          link = SimTK::MobilizedBody::Pin(parent, Transform(kPitchZ, at), carried,
                                           Transform(kPitchZ));
          m.pitch = link;
          break;
      }
      m.level = links[i] == Link::kPitch ? parent : link;
      parent = link;
    }
    m.mass = parent;
  }
  // Welded bodies (their hosts are built above: welds chain to a body with its own motion).
  for (int b = 0; b < n_bodies; ++b) {
    const Body& body = vehicle.bodies[b];
    if (body.welded_to < 0) continue;
    const SimTK::Vec3 offset =
        toSimTK(body.com_position_m) - toSimTK(vehicle.bodies[body.welded_to].com_position_m);
    Mobilizers& m = mobilizers_[b];
    m.mass = m.level = SimTK::MobilizedBody::Weld(
        mobilizers_[body.welded_to].mass, Transform(offset),
        SimTK::Body::Rigid(
            SimTK::MassProperties(body.mass_kg > 0 ? body.mass_kg : 0.0, SimTK::Vec3(0),
                                  SimTK::Inertia(body.roll_inertia_kg_m2, body.pitch_inertia_kg_m2,
                                                 body.yaw_inertia_kg_m2))),
        Transform());
  }
}

void SimbodyVehicle::buildElements() {
  const VehicleDescription& vehicle = layout_.getVehicle();
  const Plane plane = layout_.getPlane();
  const bool vertical = hasVerticalMotion(plane), lateral = hasLateralMotion(plane);
  vertical_parts_.assign(vehicle.elements.size(), {});
  // A part's force element, and every end of it on a flexible body loads the beam.
  const auto add = [this](SuspensionForceImpl* impl, const BodyPoint* upper,
                          const BodyPoint* lower) {
    SimTK::Force::Custom(forces_, impl);  // takes ownership
    all_parts_.push_back(impl);
    if (upper && upper->flexible >= 0 && !beams_.empty())
      beams_[upper->flexible]->addAttachment(impl, true, upper->mode_shapes);
    if (lower && lower->flexible >= 0 && !beams_.empty())
      beams_[lower->flexible]->addAttachment(impl, false, lower->mode_shapes);
    return impl;
  };
  for (size_t i = 0; i < vehicle.elements.size(); ++i) {
    const int e = static_cast<int>(i);
    const SuspensionElement& element = vehicle.elements[e];
    const BodyPoint& up = layout_.getEnd(e, true);
    const BodyPoint& down = layout_.getEnd(e, false);
    ends_.push_back(makeEnd(up, 0.0, SimTK::ZAxis, false));
    ends_.push_back(makeEnd(down, 0.0, SimTK::ZAxis, false));
    // The sides: the centre, or +-s with half the values each.
    const double s = element.half_spacing_m;
    const std::vector<double> sides =
        lateral && s > 0.0 ? std::vector<double>{s, -s} : std::vector<double>{0.0};
    const double share = 1.0 / static_cast<double>(sides.size());
    // The vertical part, in the lateral plane alone only where roll can feel it.
    const bool off_centre =
        s > 0.0 || up.offset_from_com_m[1] != 0.0 || down.offset_from_com_m[1] != 0.0;
    if (vertical || off_centre) {
      const double reference = calcReferenceElongation(e, SimTK::ZAxis);
      for (double dy : sides) {
        AttachmentPoint upper = makeEnd(up, dy, SimTK::ZAxis, false);
        AttachmentPoint lower = makeEnd(down, dy, SimTK::ZAxis, false);
        SuspensionForceImpl* impl = nullptr;
        switch (element.kind) {
          case ElementKind::kSpringDamper: {
            const double c = layout_.getDamperOfElement(e) >= 0 ? 0.0 : element.damping_N_s_per_m;
            impl = new SpringDamperImpl(forces_, upper, lower, reference,
                                        share * element.stiffness_N_per_m, share * c);
            break;
          }
          case ElementKind::kNishimuraAirSpring:
            impl = new NishimuraAirSpringImpl(
                forces_, upper, lower, reference, share * element.stiffness_N_per_m,
                share * element.upper_stiffness_N_per_m, share * element.lower_stiffness_N_per_m,
                share * element.damping_N_s_per_m);
            break;
          case ElementKind::kNonlinear:  // the vertical plane alone (VehicleLayout)
            impl = new ElementLawImpl(forces_, upper, lower, reference, element.law);
            break;
        }
        vertical_parts_[e].push_back(add(impl, &up, &down));
      }
    }
    if (!lateral) continue;
    // The lateral part at the centre (the pair's sides move alike across the track); a lateral
    // semi-active damper replaces its damper.
    const double c_y =
        layout_.getLateralDamperOfElement(e) >= 0 ? 0.0 : element.lateral_damping_N_s_per_m;
    if (element.lateral_stiffness_N_per_m != 0.0 || c_y != 0.0)
      add(new SpringDamperImpl(forces_, makeEnd(up, 0.0, SimTK::YAxis, false),
                               makeEnd(down, 0.0, SimTK::YAxis, false),
                               calcReferenceElongation(e, SimTK::YAxis),
                               element.lateral_stiffness_N_per_m, c_y),
          nullptr, nullptr);
    // The longitudinal part, on the bodies without their pitch.
    if (element.longitudinal_stiffness_N_per_m != 0.0 ||
        element.longitudinal_damping_N_s_per_m != 0.0)
      for (double dy : sides)
        add(new SpringDamperImpl(forces_, makeEnd(up, dy, SimTK::XAxis, true),
                                 makeEnd(down, dy, SimTK::XAxis, true),
                                 calcReferenceElongation(e, SimTK::XAxis),
                                 share * element.longitudinal_stiffness_N_per_m,
                                 share * element.longitudinal_damping_N_s_per_m),
            nullptr, nullptr);
    if (element.roll_stiffness_N_m_per_rad > 0.0)
      SimTK::Force::Custom(
          forces_, new RollSpringImpl(getBody(element.upper.body), getBody(element.lower.body),
                                      element.roll_stiffness_N_m_per_rad));
  }
  // Semi-active dampers: beside their element's spring, at its centre (a vertical one on one
  // side, VehicleLayout), along their direction; a lateral one does not load the beam (its modes
  // are vertical).
  for (int d = 0; d < static_cast<int>(layout_.getSemiActiveDampers().size()); ++d) {
    const int e = layout_.getControlledElements()[d];
    const BodyPoint& up = layout_.getEnd(e, true);
    const BodyPoint& down = layout_.getEnd(e, false);
    const bool lateral_damper =
        vehicle.semi_active_dampers[layout_.getSemiActiveDampers()[d]].direction ==
        DamperDirection::kLateral;
    const int axis = lateral_damper ? SimTK::YAxis : SimTK::ZAxis;
    auto* impl = new SemiActiveDamperImpl(forces_, makeEnd(up, 0.0, axis, false),
                                          makeEnd(down, 0.0, axis, false),
                                          calcReferenceElongation(e, axis), control_->getCurve(d),
                                          control_->getKpc(), control_->getTimeConstant(d));
    if (lateral_damper)
      add(impl, nullptr, nullptr);
    else
      add(impl, &up, &down);
    dampers_.push_back(impl);
  }
}

void SimbodyVehicle::buildLateralForces() {
  const VehicleDescription& vehicle = layout_.getVehicle();
  const std::vector<int>& wheelsets = layout_.getWheelsets();
  for (size_t i = 0; i < wheelsets.size(); ++i) {
    const int w = wheelsets[i];
    auto* contact = new WheelRailContactImpl(
        getBody(w), toSimTK(vehicle.bodies[w].com_position_m), vehicle.bodies[w].contact,
        layout_.calcContact(w), track_.speed_m_s, track_.alignment, static_cast<int>(i));
    SimTK::Force::Custom(forces_, contact);  // takes ownership
    contacts_.push_back(contact);
  }
}

void SimbodyVehicle::buildEnergyMonitor() {
  // Power bookkeeping: the element ends that sit on wheelsets, every part and damper.
  const VehicleDescription& vehicle = layout_.getVehicle();
  std::vector<EnergyMonitorImpl::WheelsetEnd> wheelset_ends;
  const auto addEnds = [&](const SuspensionForceImpl* impl, int e) {
    const SuspensionElement& element = vehicle.elements[e];
    if (vehicle.bodies[element.upper.body].role == BodyRole::kWheelset)
      wheelset_ends.push_back({impl, true});
    if (vehicle.bodies[element.lower.body].role == BodyRole::kWheelset)
      wheelset_ends.push_back({impl, false});
  };
  for (size_t e = 0; e < vertical_parts_.size(); ++e)
    for (const SuspensionForceImpl* impl : vertical_parts_[e]) addEnds(impl, static_cast<int>(e));
  for (int d = 0; d < getNumDampers(); ++d)
    addEnds(dampers_[d], layout_.getControlledElements()[d]);
  // With the lateral plane a wheelset is free across the track: the work in is the prescribed
  // motions' and the contact's instead.
  const bool lateral = hasLateralMotion(layout_.getPlane());
  if (lateral) wheelset_ends.clear();
  auto* energy =
      new EnergyMonitorImpl(forces_, all_parts_, wheelset_ends,
                            std::vector<const ModalBeamImpl*>(beams_.begin(), beams_.end()),
                            lateral ? &matter_ : nullptr, contacts_);
  SimTK::Force::Custom(forces_, energy);  // takes ownership
  energy_ = energy;
}

const WheelsetExcitation& SimbodyVehicle::getVertical() const {
  static const NoExcitation still;
  return track_.vertical ? *track_.vertical : still;
}

const WheelsetExcitation& SimbodyVehicle::getCrossLevel() const {
  static const NoExcitation still;
  return track_.cross_level ? *track_.cross_level : still;
}

double SimbodyVehicle::calcReferenceElongation(int element, int axis) const {
  const VehicleDescription& vehicle = layout_.getVehicle();
  const SuspensionElement& e = vehicle.elements[element];
  const Body& bu = vehicle.bodies[e.upper.body];
  const Body& bl = vehicle.bodies[e.lower.body];
  return (bu.com_position_m[axis] + e.upper.offset_from_com_m[axis]) -
         (bl.com_position_m[axis] + e.lower.offset_from_com_m[axis]);
}

double SimbodyVehicle::calcStoredEnergy(const SimTK::State& state) const {
  double energy = system_.calcKineticEnergy(state) + system_.calcPotentialEnergy(state);
  for (const ModalBeamImpl* beam : beams_) energy += beam->calcKineticEnergy(state);
  if (hasLateralMotion(layout_.getPlane())) return energy;
  // Wheelsets slide along the vertical only: their kinetic energy is m v^2 / 2, taken out.
  for (const SimTK::MobilizedBody& w : wheelset_sliders_) {
    const double v = w.getOneU(state, 0);
    energy -= 0.5 * w.getBodyMass(state) * v * v;
  }
  return energy;
}

AttachmentPoint SimbodyVehicle::makeEnd(const BodyPoint& end, double dy, int axis,
                                        bool level) const {
  const Mobilizers& m = mobilizers_[end.body];
  const SimTK::MobilizedBody& body = level ? m.level : m.mass;
  SimTK::Vec3 station = toSimTK(end.offset_from_com_m) + SimTK::Vec3(0, dy, 0);
  // Ground's frame is at the origin, a body's at its centre of mass.
  if (layout_.getVehicle().bodies[end.body].role == BodyRole::kGround)
    station += toSimTK(layout_.getVehicle().bodies[end.body].com_position_m);
  if (end.flexible < 0 || beams_.empty() || axis != SimTK::ZAxis)
    return AttachmentPoint(body, station, nullptr, {}, axis);
  return AttachmentPoint(body, station, beams_[end.flexible], end.mode_shapes, axis);
}

const SimTK::MobilizedBody& SimbodyVehicle::getMobilizer(const Coordinate& c) const {
  const Mobilizers& m = mobilizers_[c.body];
  switch (c.kind) {
    case Coordinate::Kind::kWheelsetBounce:
    case Coordinate::Kind::kBounce:
      return m.bounce;
    case Coordinate::Kind::kWheelsetRoll:
    case Coordinate::Kind::kRoll:
      return m.roll;
    case Coordinate::Kind::kPitch:
      return m.pitch;
    case Coordinate::Kind::kLateral:
      return m.lateral;
    case Coordinate::Kind::kYaw:
      return m.yaw;
    case Coordinate::Kind::kBending:
      break;
  }
  throw std::logic_error("coordinate " + c.name + " has no mobilizer");
}

const SuspensionForceImpl& SimbodyVehicle::getElement(int element) const {
  if (vertical_parts_[element].size() != 1)
    throw std::logic_error("element " + layout_.getVehicle().elements[element].name +
                           " has no single vertical part");
  return *vertical_parts_[element].front();
}

CoordinateSlots SimbodyVehicle::getSlots(const SimTK::State& state, const Coordinate& c) const {
  if (c.kind == Coordinate::Kind::kBending) {
    const ModalBeamImpl& b = getBeamOfBody(c.body);
    return {true, b.getFirstZIndex() + c.mode, b.getFirstZIndex() + b.getNumModes() + c.mode};
  }
  const SimTK::MobilizedBody& m = getMobilizer(c);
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
  std::vector<double> x, rates;
  for (const std::vector<Coordinate>* list :
       {&layout_.getConstrainedCoordinates(), &layout_.getFreeCoordinates()})
    for (const Coordinate& c : *list) {
      x.push_back(getCoordinateValue(state, c));
      rates.push_back(getCoordinateRate(state, c));
    }
  std::vector<DamperKinematics> dampers;
  for (const SemiActiveDamperImpl* d : dampers_) {
    const double upper_rate = d->getUpper().calcVelocity(state);
    const double lower_rate = d->getLower().calcVelocity(state);
    const double elongation = d->calcElongation(state);
    dampers.push_back({elongation, upper_rate - lower_rate, upper_rate, lower_rate});
  }
  control_->sample(state.getTime(), x, rates, dampers);
  for (int d = 0; d < getNumDampers(); ++d)
    dampers_[d]->setSample(state, control_->getRequiredForces()[d],
                           control_->getRequiredCurrents()[d]);
}

}  // namespace railsim
