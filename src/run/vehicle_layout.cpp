#include "run/vehicle_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/element_law.h"
#include "model/free_free_beam.h"
#include "model/model_error.h"
#include "model/number_text.h"
#include "model/wheel_rail_contact.h"
#include "run/element_components.h"

namespace railsim {
namespace {

[[noreturn]] void fail(const VehicleDescription& v, int line, const std::string& what) {
  throw ModelError(v.source_file + ":" + std::to_string(line) + ": " + what);
}

std::string linkTag(const Body& body) { return "<link name=\"" + body.name + "\">: "; }

// Whether `b` is `a` mirrored about the centre plane: the same kind, bodies and values, ends at
// -y.
bool isMirrorImage(const SuspensionElement& a, const SuspensionElement& b) {
  const auto mirrored = [](const ElementEnd& p, const ElementEnd& q) {
    return p.body == q.body && p.offset_from_com_m[0] == q.offset_from_com_m[0] &&
           p.offset_from_com_m[1] == -q.offset_from_com_m[1] &&
           p.offset_from_com_m[2] == q.offset_from_com_m[2];
  };
  // Two laws pair only as one (their parameters are the law's own).
  return a.kind == b.kind && a.law == b.law && mirrored(a.upper, b.upper) &&
         mirrored(a.lower, b.lower) && a.stiffness_N_per_m == b.stiffness_N_per_m &&
         a.damping_N_s_per_m == b.damping_N_s_per_m &&
         a.upper_stiffness_N_per_m == b.upper_stiffness_N_per_m &&
         a.lower_stiffness_N_per_m == b.lower_stiffness_N_per_m &&
         a.lateral_stiffness_N_per_m == b.lateral_stiffness_N_per_m &&
         a.lateral_damping_N_s_per_m == b.lateral_damping_N_s_per_m &&
         a.longitudinal_stiffness_N_per_m == b.longitudinal_stiffness_N_per_m &&
         a.longitudinal_damping_N_s_per_m == b.longitudinal_damping_N_s_per_m &&
         a.half_spacing_m == b.half_spacing_m &&
         a.roll_stiffness_N_m_per_rad == b.roll_stiffness_N_m_per_rad;
}

// row += scale * other
void addScaled(std::vector<double>& row, const std::vector<double>& other, double scale) {
  for (size_t k = 0; k < row.size(); ++k) row[k] += scale * other[k];
}

}  // namespace

VehicleLayout::VehicleLayout(VehicleDescription vehicle, bool semi_active, Plane plane,
                             WeightTerms weight)
    : vehicle_(std::move(vehicle)), semi_active_(semi_active), plane_(plane), weight_(weight) {
  for (size_t b = 0; b < vehicle_.bodies.size(); ++b)
    if (vehicle_.bodies[b].role == BodyRole::kWheelset) wheelsets_.push_back(static_cast<int>(b));
  wheel_loads_.assign(vehicle_.bodies.size(), {});
  if (hasVerticalMotion(plane_)) checkVertical();
  buildCoordinates();
  if (hasLateralMotion(plane_)) checkLateral();
  // Statics where something needs it: the contact's loads, roll in the run, pitch terms asked.
  const bool roll_terms = weight_ != WeightTerms::kNone && hasLateralMotion(plane_);
  const bool pitch_terms = weight_ == WeightTerms::kAll && hasVerticalMotion(plane_);
  const bool loads_needed =
      hasLateralMotion(plane_) && std::any_of(wheelsets_.begin(), wheelsets_.end(), [this](int w) {
        return needsWheelLoad(vehicle_.bodies[w].contact);
      });
  if (roll_terms || pitch_terms || loads_needed) {
    StaticLoads loads = calcStaticLoads(vehicle_);
    wheel_loads_ = std::move(loads.wheels);
    if (roll_terms || pitch_terms) {
      weight_forces_ = std::move(loads.forces);
      weight_couples_ = std::move(loads.couples);
    }
  }
  // The contact's coefficients now, so that a Hertz ellipse off Kalker's table is a model error
  // with its place.
  if (hasLateralMotion(plane_))
    for (int w : wheelsets_) try {
        calcContact(w);
      } catch (const std::invalid_argument& e) {
        const Body& body = vehicle_.bodies[w];
        fail(vehicle_, body.source_line, linkTag(body) + "its contact: " + e.what());
      }
  buildMotions();
  buildEnds();
  damper_of_element_.assign(vehicle_.elements.size(), -1);
  lateral_damper_of_element_.assign(vehicle_.elements.size(), -1);
  // A lateral damper is in the runs with the lateral plane only; a vertical one in every run.
  if (semi_active_)
    for (size_t d = 0; d < vehicle_.semi_active_dampers.size(); ++d) {
      const SemiActiveDamper& damper = vehicle_.semi_active_dampers[d];
      const bool lateral = damper.direction == DamperDirection::kLateral;
      if (lateral && !hasLateralMotion(plane_)) continue;
      (lateral ? lateral_damper_of_element_ : damper_of_element_)[damper.element] =
          static_cast<int>(dampers_.size());
      dampers_.push_back(static_cast<int>(d));
    }
  buildComponents();
  buildChannels();
}

void VehicleLayout::checkVertical() const {
  // Ground links and welds are the lateral plane's (a test rig, a rigid bogie): a welded
  // wheelset could not follow the track's vertical profile.
  for (const Body& body : vehicle_.bodies)
    if (body.role == BodyRole::kGround || body.welded_to >= 0)
      fail(vehicle_, body.source_line,
           linkTag(body) +
               "the vertical model has no ground links or fixed joints (they are for the lateral "
               "model: railsim stability, --plane lateral)");
  int free_bodies = 0;
  for (const Body& body : vehicle_.bodies) free_bodies += body.role == BodyRole::kFree;
  if (free_bodies == 0)
    fail(vehicle_, 1, "the vertical model needs a free body (every link is a wheelset)");
}

void VehicleLayout::checkLateral() const {
  const VehicleDescription& v = vehicle_;
  // The lateral engines have no nonlinear elements yet (a bump stop acts in the vertical plane).
  for (const SuspensionElement& e : v.elements)
    if (!isLinear(e.kind))
      fail(v, e.source_line,
           "element \"" + e.name + "\": a " + e.law->getKindName() +
               " acts in the vertical plane, on the Simbody engine; the lateral and 3d models "
               "have no nonlinear elements yet");
  if (free_.empty()) fail(v, 1, "the lateral model has no coordinate (every link ground)");
  if (wheelsets_.empty())
    fail(v, 1, "the lateral model needs a wheelset on the rails (a <rail:wheelset> with contact)");
  // The lateral plane alone is exact only for a vehicle symmetric about its centre plane (then
  // the planes decouple); `3d` takes any vehicle.
  if (plane_ == Plane::kLateral)
    for (const Body& body : v.bodies)
      if (body.role != BodyRole::kGround && body.com_position_m[1] != 0.0)
        fail(v, body.source_line,
             linkTag(body) +
                 "the lateral model takes the vehicle symmetric about its centre plane; this "
                 "centre of mass is at y = " +
                 formatNumber(body.com_position_m[1]) + " m, expected 0 (railsim stability --plane 3d takes it)");
  // Each element off the centre plane is paired with its own mirror image, one to one.
  std::vector<bool> paired(v.elements.size(), false);
  if (plane_ == Plane::kLateral)
    for (size_t i = 0; i < v.elements.size(); ++i) {
      const SuspensionElement& e = v.elements[i];
      if (paired[i] ||
          (e.upper.offset_from_com_m[1] == 0.0 && e.lower.offset_from_com_m[1] == 0.0))
        continue;
      size_t j = 0;
      while (j < v.elements.size() && (paired[j] || j == i || !isMirrorImage(e, v.elements[j])))
        ++j;
      if (j < v.elements.size()) {
        paired[i] = paired[j] = true;
      } else {
        fail(v, e.source_line,
             "element \"" + e.name +
                 "\": the lateral model takes the vehicle symmetric about its centre plane, and "
                 "this element off it (an end at y = " +
                 formatNumber(e.upper.offset_from_com_m[1] != 0.0 ? e.upper.offset_from_com_m[1]
                                                                  : e.lower.offset_from_com_m[1]) +
                 " m) has no mirror image (the same element at -y; railsim stability --plane 3d "
                 "takes it)");
      }
    }
  for (int w : wheelsets_) {
    const Body& body = v.bodies[w];
    if (!body.contact.present)
      fail(v, body.source_line,
           linkTag(body) +
               "a wheelset of the lateral model needs its contact: rolling_radius, "
               "contact_half_distance and conicity on its <rail:wheelset>");
    if (body.welded_to < 0 && (!(body.mass_kg > 0.0) || !(body.yaw_inertia_kg_m2 > 0.0)))
      fail(
          v, body.source_line,
          linkTag(body) + "a wheelset of the lateral model needs <inertial> with its mass and izz");
  }
  for (const SemiActiveDamper& d : v.semi_active_dampers) {
    const SuspensionElement& e = v.elements[d.element];
    // In the lateral plane alone an element on the centre line has no vertical motion.
    if (semi_active_ && plane_ == Plane::kLateral && d.direction == DamperDirection::kVertical &&
        e.half_spacing_m == 0.0 && e.upper.offset_from_com_m[1] == 0.0 &&
        e.lower.offset_from_com_m[1] == 0.0)
      fail(v, d.source_line,
           "<rail:semi_active_damper name=\"" + d.name + "\">: its element \"" + e.name +
               "\" stands on the centre line, where the lateral plane has no vertical motion to "
               "damp (run it with --plane vertical or 3d, or place the element on one side)");
    if (semi_active_ && d.direction == DamperDirection::kVertical &&
        v.elements[d.element].half_spacing_m > 0.0)
      fail(v, d.source_line,
           "<rail:semi_active_damper name=\"" + d.name + "\">: its element \"" +
               v.elements[d.element].name +
               "\" is a pair across the track (half_spacing), and a semi-active damper acts on "
               "one side: place the element on one side (xyz with its y, no half_spacing)");
  }
}

void VehicleLayout::buildCoordinates() {
  const int n_bodies = static_cast<int>(vehicle_.bodies.size());
  const bool vertical = hasVerticalMotion(plane_), lateral = hasLateralMotion(plane_);
  if (vertical)
    for (int w : wheelsets_)
      constrained_.push_back(
          {Coordinate::Kind::kWheelsetBounce, w, -1, vehicle_.bodies[w].name + ".z"});
  if (lateral)
    for (int w : wheelsets_)
      if (vehicle_.bodies[w].welded_to < 0)
        constrained_.push_back(
            {Coordinate::Kind::kWheelsetRoll, w, -1, vehicle_.bodies[w].name + ".cross_level"});
  if (vertical) {
    for (int b = 0; b < n_bodies; ++b) {
      const Body& body = vehicle_.bodies[b];
      if (body.role != BodyRole::kFree) continue;
      free_.push_back({Coordinate::Kind::kBounce, b, -1, body.name + ".z"});
      free_.push_back({Coordinate::Kind::kPitch, b, -1, body.name + ".pitch"});
    }
    for (const FlexibleBody& flexible : vehicle_.flexible_bodies)
      for (size_t i = 0; i < flexible.modes.size(); ++i)
        free_.push_back({Coordinate::Kind::kBending, flexible.body, static_cast<int>(i),
                         vehicle_.bodies[flexible.body].name + ".G" + std::to_string(i + 1)});
  }
  if (lateral)
    for (int b = 0; b < n_bodies; ++b) {
      const Body& body = vehicle_.bodies[b];
      if (body.role == BodyRole::kGround || body.welded_to >= 0) continue;
      free_.push_back({Coordinate::Kind::kLateral, b, -1, body.name + ".y"});
      if (body.role == BodyRole::kFree)
        free_.push_back({Coordinate::Kind::kRoll, b, -1, body.name + ".roll"});
      free_.push_back({Coordinate::Kind::kYaw, b, -1, body.name + ".yaw"});
    }

  const int n_c = getNumConstrained();
  bounce_index_.assign(n_bodies, -1);
  pitch_index_.assign(n_bodies, -1);
  bending_index_.assign(vehicle_.flexible_bodies.size(), {});
  for (int k = 0; k < n_c; ++k)
    if (constrained_[k].kind == Coordinate::Kind::kWheelsetBounce)
      bounce_index_[constrained_[k].body] = k;
  for (int k = 0; k < getNumFree(); ++k) {
    const Coordinate& c = free_[k];
    if (c.kind == Coordinate::Kind::kBounce) bounce_index_[c.body] = n_c + k;
    if (c.kind == Coordinate::Kind::kPitch) pitch_index_[c.body] = n_c + k;
  }
  for (size_t f = 0; f < vehicle_.flexible_bodies.size(); ++f)
    for (int k = 0; k < getNumFree(); ++k)
      if (free_[k].kind == Coordinate::Kind::kBending &&
          free_[k].body == vehicle_.flexible_bodies[f].body)
        bending_index_[f].push_back(n_c + k);
}

void VehicleLayout::buildMotions() {
  const size_t n = static_cast<size_t>(getNumCoordinates());
  const std::vector<double> zero(n, 0.0);
  motions_.assign(vehicle_.bodies.size(), {zero, zero, zero, zero, zero});
  const auto rowOf = [this](const Coordinate& c) -> std::vector<double>& {
    BodyMotion& m = motions_[c.body];
    switch (c.kind) {
      case Coordinate::Kind::kWheelsetBounce:
      case Coordinate::Kind::kBounce:
        return m.z;
      case Coordinate::Kind::kWheelsetRoll:
      case Coordinate::Kind::kRoll:
        return m.roll;
      case Coordinate::Kind::kPitch:
        return m.pitch;
      case Coordinate::Kind::kLateral:
        return m.y;
      case Coordinate::Kind::kYaw:
        return m.yaw;
      case Coordinate::Kind::kBending:  // a point's, not the centre of mass's (makePoint)
        break;
    }
    throw std::logic_error("no body row for coordinate " + c.name);
  };
  const int n_c = getNumConstrained();
  for (int k = 0; k < getNumCoordinates(); ++k) {
    const Coordinate& c = k < n_c ? constrained_[k] : free_[k - n_c];
    if (c.kind != Coordinate::Kind::kBending) rowOf(c)[k] = 1.0;
  }
  // A welded body (the lateral plane only): its host's motion at the offset between the two
  // centres of mass.
  for (size_t b = 0; b < vehicle_.bodies.size(); ++b) {
    const Body& body = vehicle_.bodies[b];
    if (body.welded_to < 0) continue;
    const Vec3& host = vehicle_.bodies[body.welded_to].com_position_m;
    const Vec3 offset = {body.com_position_m[0] - host[0], body.com_position_m[1] - host[1],
                         body.com_position_m[2] - host[2]};
    const BodyPoint point = makePoint(body.welded_to, offset);
    const BodyMotion& h = motions_[body.welded_to];
    motions_[b] = {point.jacobian[1], point.jacobian[2], h.roll, h.pitch, h.yaw};
  }
}

BodyPoint VehicleLayout::makePoint(int body, const Vec3& offset) const {
  BodyPoint point{body, offset, -1, {}, {}};
  for (size_t f = 0; f < vehicle_.flexible_bodies.size(); ++f)
    if (vehicle_.flexible_bodies[f].body == body) point.flexible = static_cast<int>(f);
  if (point.flexible >= 0) {
    const FlexibleBody& flexible = vehicle_.flexible_bodies[point.flexible];
    // The beam runs from -L/2 to +L/2 about the centre of mass (Table 3.2: x_R = L/2 - a).
    const double x_over_L = 0.5 + offset[0] / flexible.length_m;
    for (const BendingMode& mode : flexible.modes)
      point.mode_shapes.push_back(calcFreeFreeModeShape(mode.gamma_L, x_over_L));
  }
  const BodyMotion& m = motions_[body];
  const double dx = offset[0], dy = offset[1], dz = offset[2];
  point.jacobian = {std::vector<double>(m.yaw.size(), 0.0), m.y, m.z};
  addScaled(point.jacobian[0], m.yaw, -dy);
  addScaled(point.jacobian[1], m.yaw, dx);
  addScaled(point.jacobian[1], m.roll, -dz);
  addScaled(point.jacobian[2], m.pitch, dx);
  addScaled(point.jacobian[2], m.roll, dy);
  if (point.flexible >= 0 && hasVerticalMotion(plane_))
    for (size_t i = 0; i < point.mode_shapes.size(); ++i)
      point.jacobian[2][getBendingIndex(point.flexible, static_cast<int>(i))] +=
          point.mode_shapes[i];
  return point;
}

void VehicleLayout::buildEnds() {
  for (size_t e = 0; e < vehicle_.elements.size(); ++e) {
    const SuspensionElement& element = vehicle_.elements[e];
    for (const ElementEnd* end : {&element.upper, &element.lower}) {
      BodyPoint point = makePoint(end->body, end->offset_from_com_m);
      if (point.flexible >= 0 && hasVerticalMotion(plane_))
        support_points_.push_back({static_cast<int>(e), end == &element.upper});
      ends_.push_back(std::move(point));
    }
  }
}

void VehicleLayout::buildComponents() {
  for (size_t e = 0; e < vehicle_.elements.size(); ++e)
    for (LinearComponent& c :
         calcLinearComponents(*this, static_cast<int>(e), damper_of_element_[e] >= 0,
                              lateral_damper_of_element_[e] >= 0)) {
      const int damper =
          c.direction == LinearComponent::Direction::kVertical  ? damper_of_element_[e]
          : c.direction == LinearComponent::Direction::kLateral ? lateral_damper_of_element_[e]
                                                                : -1;
      if (damper >= 0) {
        c.damper = damper;
        c.damping = 0.0;
      }
      const int index = static_cast<int>(components_.size());
      if (c.internal_state >= 0) {
        const SuspensionElement& element = vehicle_.elements[e];
        c.internal_state = static_cast<int>(internal_states_.size());
        internal_states_.push_back({static_cast<int>(e), index,
                                    element.name + (c.antisymmetric ? ".roll.y" : ".y"),
                                    element.upper_stiffness_N_per_m,
                                    element.lower_stiffness_N_per_m, element.damping_N_s_per_m});
      }
      components_.push_back(std::move(c));
    }
}

std::vector<int> VehicleLayout::getControlledElements() const {
  std::vector<int> elements;
  for (int d : dampers_) elements.push_back(vehicle_.semi_active_dampers[d].element);
  return elements;
}

WheelLoads VehicleLayout::getWheelLoads(int wheelset) const {
  return wheel_loads_[wheelset];
}

ContactCoefficients VehicleLayout::calcContact(int wheelset) const {
  const WheelLoads& q = wheel_loads_[wheelset];
  return calcContactCoefficients(vehicle_.bodies[wheelset].contact, q.left_N, q.right_N);
}

void VehicleLayout::buildChannels() {
  const auto add = [this](std::string name, std::string unit, ChannelKind kind, int index) {
    channels_.push_back({std::move(name), std::move(unit), kind, index});
  };
  const auto unitOf = [](const Coordinate& c, bool acceleration) {
    const bool angle = c.kind == Coordinate::Kind::kPitch || c.kind == Coordinate::Kind::kRoll ||
                       c.kind == Coordinate::Kind::kYaw ||
                       c.kind == Coordinate::Kind::kWheelsetRoll;
    const std::string base = angle ? "rad" : "m";
    return acceleration ? base + "/s^2" : base;
  };
  add("time_s", "s", ChannelKind::kTime, -1);
  for (int k = 0; k < getNumConstrained(); ++k)
    add(constrained_[k].name, unitOf(constrained_[k], false), ChannelKind::kWheelsetInput, k);
  for (int k = 0; k < getNumFree(); ++k)
    add(free_[k].name, unitOf(free_[k], false), ChannelKind::kCoordinate, k);
  for (int k = 0; k < getNumFree(); ++k)
    add(free_[k].name + ".acc", unitOf(free_[k], true), ChannelKind::kCoordinateAcceleration, k);
  if (hasVerticalMotion(plane_)) {
    for (size_t p = 0; p < support_points_.size(); ++p) {
      const SupportPoint& s = support_points_[p];
      const std::string base =
          vehicle_.elements[s.element].name + (s.upper ? ".upper" : ".lower");
      add(base + ".z", "m", ChannelKind::kSupportPosition, static_cast<int>(p));
      add(base + ".acc", "m/s^2", ChannelKind::kSupportAcceleration, static_cast<int>(p));
    }
    for (size_t e = 0; e < vehicle_.elements.size(); ++e)
      add(vehicle_.elements[e].name + ".force", "N", ChannelKind::kElementForce,
          static_cast<int>(e));
    // The passive damper's own force, to compare with a semi-active damper's u_F (thesis ch.
    // 5). Not for a Nishimura air spring: its damper is in series with the upper spring k_U, so
    // the element's force has no viscous part of its own.
    for (size_t e = 0; e < vehicle_.elements.size(); ++e) {
      const SuspensionElement& element = vehicle_.elements[e];
      if (hasPassiveViscousPart(element.kind) && element.damping_N_s_per_m > 0.0 &&
          damper_of_element_[e] < 0)
        add(element.name + ".damper_force", "N", ChannelKind::kElementDamperForce,
            static_cast<int>(e));
    }
  }
  for (size_t d = 0; d < dampers_.size(); ++d) {
    const std::string& name = vehicle_.semi_active_dampers[dampers_[d]].name;
    const int i = static_cast<int>(d);
    add(name + ".u_R", "N", ChannelKind::kDamperRequiredForce, i);
    add(name + ".I_R", "1", ChannelKind::kDamperRequiredCurrent, i);
    add(name + ".I", "1", ChannelKind::kDamperCurrent, i);
    add(name + ".u_F", "N", ChannelKind::kDamperForce, i);
    add(name + ".rate", "m/s", ChannelKind::kDamperElongationRate, i);
  }
  if (hasLateralMotion(plane_))
    for (size_t w = 0; w < wheelsets_.size(); ++w)
      add(vehicle_.bodies[wheelsets_[w]].name + ".alignment", "m", ChannelKind::kWheelsetAlignment,
          static_cast<int>(w));
}

void requireLateralSpeed(double speed_m_s) {
  if (!(speed_m_s > 0.0) || !std::isfinite(speed_m_s))
    throw std::invalid_argument("the lateral model needs a positive speed, got " +
                                std::to_string(speed_m_s) + " m/s");
}

std::vector<std::string> VehicleLayout::getChannelNames() const {
  std::vector<std::string> names;
  for (const Channel& c : channels_) names.push_back(c.name);
  return names;
}

}  // namespace railsim
