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

}  // namespace

SimbodyVehicle::SimbodyVehicle(const VehicleDescription& vehicle,
                               const WheelsetExcitation& excitation)
    : matter_(system_), forces_(system_) {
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

  // Suspension elements.
  for (const SuspensionElement& e : vehicle.elements) {
    AttachmentPoint upper = makeEnd(vehicle, e.upper);
    AttachmentPoint lower = makeEnd(vehicle, e.lower);
    const Body& bu = vehicle.bodies[e.upper.body];
    const Body& bl = vehicle.bodies[e.lower.body];
    const double reference = (bu.com_position_m[2] + e.upper.offset_from_com_m[2]) -
                             (bl.com_position_m[2] + e.lower.offset_from_com_m[2]);
    SuspensionForceImpl* impl = nullptr;
    if (e.kind == ElementKind::kSpringDamper)
      impl = new SpringDamperImpl(forces_, upper, lower, reference, e.stiffness_N_per_m,
                                  e.damping_N_s_per_m);
    else
      impl = new NishimuraAirSpringImpl(forces_, upper, lower, reference, e.stiffness_N_per_m,
                                        e.upper_stiffness_N_per_m, e.lower_stiffness_N_per_m,
                                        e.damping_N_s_per_m);
    SimTK::Force::Custom(forces_, impl);  // takes ownership
    elements_.push_back(impl);
    const ElementEnd* ends[] = {&e.upper, &e.lower};
    const AttachmentPoint* points[] = {&impl->getUpper(), &impl->getLower()};
    for (int k = 0; k < 2; ++k)
      if (flexible_of_body_[ends[k]->body] >= 0)
        beams_[flexible_of_body_[ends[k]->body]]->addAttachment(impl, k == 0,
                                                                points[k]->getShape());
  }

  // Power bookkeeping: the element ends that sit on wheelsets, every damper.
  std::vector<EnergyMonitorImpl::WheelsetEnd> wheelset_ends;
  for (size_t e = 0; e < vehicle.elements.size(); ++e) {
    if (vehicle.bodies[vehicle.elements[e].upper.body].role == BodyRole::kWheelset)
      wheelset_ends.push_back({elements_[e], true});
    if (vehicle.bodies[vehicle.elements[e].lower.body].role == BodyRole::kWheelset)
      wheelset_ends.push_back({elements_[e], false});
  }
  auto* energy =
      new EnergyMonitorImpl(forces_, elements_, wheelset_ends,
                            std::vector<const ModalBeamImpl*>(beams_.begin(), beams_.end()));
  SimTK::Force::Custom(forces_, energy);  // takes ownership
  energy_ = energy;

  system_.setUseUniformBackground(true);
  default_state_ = system_.realizeTopology();
  system_.realizeModel(default_state_);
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

AttachmentPoint SimbodyVehicle::makeEnd(const VehicleDescription& vehicle,
                                        const ElementEnd& end) const {
  const SimTK::Vec3 station = toSimTK(end.offset_from_com_m);
  const int f = flexible_of_body_[end.body];
  if (f < 0) return AttachmentPoint(bodies_[end.body], station);
  const FlexibleBody& flexible = vehicle.flexible_bodies[f];
  std::vector<double> shape;
  const double x_over_L = 0.5 + end.offset_from_com_m[0] / flexible.length_m;
  for (const BendingMode& mode : flexible.modes)
    shape.push_back(calcFreeFreeModeShape(mode.gamma_L, x_over_L));
  return AttachmentPoint(bodies_[end.body], station, beams_[f], shape);
}

}  // namespace railsim
