#include "simbody/lateral_simbody.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "model/model_error.h"
#include "model/wheel_rail_contact.h"
#include "run/element_components.h"
#include "run/simulation_options.h"
#include "simbody/simbody_include.h"

namespace railsim {
namespace {

using SimTK::MobilizedBody;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

// Slider frames whose X axis is Ground y; pin frames whose Z axis is Ground x (roll). A yaw pin's
// Z axis is Ground z already.
const Rotation kLateralX(SimTK::Pi / 2, SimTK::ZAxis);
const Rotation kRollZ(SimTK::Pi / 2, SimTK::YAxis);

Vec3 toSimTK(const railsim::Vec3& v) {
  return Vec3(v[0], v[1], v[2]);
}

// A station of a body: its mobilized body (Ground for a ground link), the station in that body's
// frame and its Ground position in the reference configuration.
struct Station {
  MobilizedBody body;
  Vec3 station_B, reference_G;
  int track = -1;  // a wheelset on its own mobilizer: its index, for the track's imposed roll
};

// The track's imposed roll phi_c and its rate at wheelset `track` (-1, or no track: none).
SimTK::Vec2 calcTrackRoll(const LateralExcitation* excitation, int track, double t) {
  if (excitation == nullptr || track < 0) return SimTK::Vec2(0, 0);
  const WheelsetMotion m = excitation->cross_level.calcMotion(track, t);
  return SimTK::Vec2(m.z_m, m.zdot_m_s);
}

// A station's displacement from its reference and its velocity, in Ground, with its wheelset's
// imposed roll: (0, -dz phi_c, dy phi_c) at the offset (dx, dy, dz) from the wheelset's centre.
std::pair<Vec3, Vec3> calcStationMotion(const SimTK::State& s, const Station& st,
                                        const LateralExcitation* excitation) {
  Vec3 position = st.body.findStationLocationInGround(s, st.station_B) - st.reference_G;
  Vec3 velocity = st.body.findStationVelocityInGround(s, st.station_B);
  const SimTK::Vec2 roll = calcTrackRoll(excitation, st.track, s.getTime());
  position += Vec3(0, -st.station_B[2] * roll[0], st.station_B[1] * roll[0]);
  velocity += Vec3(0, -st.station_B[2] * roll[1], st.station_B[1] * roll[1]);
  return {position, velocity};
}

// A linear spring-damper between two stations along a fixed Ground direction.
class DirectedSpringImpl : public SimTK::Force::Custom::Implementation {
 public:
  DirectedSpringImpl(Station upper, Station lower, Vec3 direction, double k, double c,
                     const LateralExcitation* track)
      : upper_(std::move(upper)),
        lower_(std::move(lower)),
        direction_(direction),
        k_(k),
        c_(c),
        track_(track) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    const auto [du, vu] = calcStationMotion(s, upper_, track_);
    const auto [dl, vl] = calcStationMotion(s, lower_, track_);
    const double force =
        -k_ * SimTK::dot(direction_, du - dl) - c_ * SimTK::dot(direction_, vu - vl);
    upper_.body.applyForceToBodyPoint(s, upper_.station_B, force * direction_, body_forces);
    lower_.body.applyForceToBodyPoint(s, lower_.station_B, -force * direction_, body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  Station upper_, lower_;
  Vec3 direction_;
  double k_, c_;
  const LateralExcitation* track_;
};

// The two ends of a roll element: their bodies and, for a wheelset on its own mobilizer, its index
// for the track's imposed roll.
struct RollEnds {
  MobilizedBody upper, lower;
  int upper_track = -1, lower_track = -1;
  const LateralExcitation* excitation = nullptr;
};

// The relative roll phi_upper - phi_lower about Ground x, for small angles, with the track's roll
// of a wheelset end.
double calcRelativeRoll(const SimTK::State& s, const RollEnds& ends) {
  const SimTK::Rotation relative = ~ends.lower.getBodyRotation(s) * ends.upper.getBodyRotation(s);
  const double t = s.getTime();
  return 0.5 * (relative[2][1] - relative[1][2]) +
         calcTrackRoll(ends.excitation, ends.upper_track, t)[0] -
         calcTrackRoll(ends.excitation, ends.lower_track, t)[0];
}

// An anti-roll bar: a torque -k (phi_upper - phi_lower) about Ground x.
class RollSpringImpl : public SimTK::Force::Custom::Implementation {
 public:
  RollSpringImpl(RollEnds ends, double k) : ends_(std::move(ends)), k_(k) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    const double roll = calcRelativeRoll(s, ends_);
    ends_.upper.applyBodyTorque(s, Vec3(-k_ * roll, 0, 0), body_forces);
    ends_.lower.applyBodyTorque(s, Vec3(k_ * roll, 0, 0), body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  RollEnds ends_;
  double k_;
};

// An air spring pair's upper spring in series with its internal node, in roll: e = d (phi_upper -
// phi_lower), c y' = k_U (e - y) - k_L y, a moment -d k_U (e - y) on the upper body and its
// reaction on the lower (the main spring is a pair of directed springs). y is a z-variable.
class AirSpringRollImpl : public SimTK::Force::Custom::Implementation {
 public:
  AirSpringRollImpl(const SimTK::GeneralForceSubsystem& forces, RollEnds ends,
                    double half_spacing_m, const SuspensionElement& e)
      : forces_(forces),
        ends_(std::move(ends)),
        d_(half_spacing_m),
        k_upper_(e.upper_stiffness_N_per_m),
        k_lower_(e.lower_stiffness_N_per_m),
        c_(e.damping_N_s_per_m) {}
  void realizeTopology(SimTK::State& s) const override {
    z_index_ = forces_.allocateZ(s, SimTK::Vector(1, 0.0));
  }
  SimTK::ZIndex getZIndex() const { return z_index_; }
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    const double e = d_ * calcRelativeRoll(s, ends_), y = forces_.getZ(s)[z_index_];
    const double moment = -d_ * k_upper_ * (e - y);
    ends_.upper.applyBodyTorque(s, Vec3(moment, 0, 0), body_forces);
    ends_.lower.applyBodyTorque(s, Vec3(-moment, 0, 0), body_forces);
  }
  void realizeAcceleration(const SimTK::State& s) const override {
    const double e = d_ * calcRelativeRoll(s, ends_), y = forces_.getZ(s)[z_index_];
    forces_.updZDot(s)[z_index_] = (k_upper_ * (e - y) - k_lower_ * y) / c_;
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  const SimTK::GeneralForceSubsystem& forces_;
  RollEnds ends_;
  double d_, k_upper_, k_lower_, c_;
  mutable SimTK::ZIndex z_index_;
};

// The linear wheel-rail contact of one wheelset at speed V (lateral_model.h's law).
class WheelRailContactImpl : public SimTK::Force::Custom::Implementation {
 public:
  WheelRailContactImpl(MobilizedBody wheelset, Vec3 reference_G, const WheelRailContact& contact,
                       const ContactCoefficients& c, double speed_m_s,
                       const LateralExcitation* track, int index)
      : wheelset_(wheelset),
        reference_G_(reference_G),
        contact_(contact),
        c_(c),
        speed_m_s_(speed_m_s),
        track_(track),
        index_(index) {}
  void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& body_forces,
                 SimTK::Vector_<Vec3>&, SimTK::Vector&) const override {
    // Across the track from the rail's alignment under the wheelset.
    const double alignment = track_ ? track_->alignment.calcMotion(index_, s.getTime()).z_m : 0.0;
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
        -2 * c_.f11_N * l0 *
            (l0 * yaw_rate / v + contact_.conicity * y / contact_.rolling_radius_m) +
        2 * c_.f23_N_m * lateral_creep - 2 * c_.f33_N_m2 * yaw_rate / v;
    wheelset_.applyForceToBodyPoint(s, Vec3(0), Vec3(0, force, 0), body_forces);
    wheelset_.applyBodyTorque(s, Vec3(0, 0, moment), body_forces);
  }
  SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0.0; }

 private:
  MobilizedBody wheelset_;
  Vec3 reference_G_;
  WheelRailContact contact_;
  ContactCoefficients c_;
  double speed_m_s_;
  const LateralExcitation* track_;
  int index_;
};

// The Simbody system of the lateral plane at one speed, and where each layout coordinate is.
class LateralSystem {
 public:
  // `track` (may be null: a straight, level track) must outlive the system.
  LateralSystem(const LateralLayout& layout, double speed_m_s, const LateralExcitation* track)
      : layout_(layout), track_(track), matter_(system_), forces_(system_) {
    buildBodies();
    buildElements();
    buildWeight();
    buildContacts(speed_m_s);
    system_.realizeTopology();
  }

  // dv'/dv over v = {q'; q; y} in the layout's order (y: the air springs' roll states, element
  // order, as the state-space model has them), by central differences.
  Eigen::MatrixXd linearize(double step) const {
    const int n = layout_.getNumCoordinates(), n_y = static_cast<int>(air_springs_.size());
    SimTK::State state = system_.getDefaultState();
    std::vector<SimTK::QIndex> q(n);
    std::vector<SimTK::UIndex> u(n);
    for (int k = 0; k < n; ++k) {
      q[k] = mobilizers_[k].getFirstQIndex(state);
      u[k] = mobilizers_[k].getFirstUIndex(state);
    }
    // u' and y' of a state.
    const auto rates = [&](SimTK::State& s) {
      system_.realize(s, SimTK::Stage::Acceleration);
      Eigen::VectorXd r(n + n_y);
      for (int k = 0; k < n; ++k) r(k) = s.getUDot()[u[k]];
      for (int k = 0; k < n_y; ++k) r(n + k) = forces_.getZDot(s)[air_springs_[k]->getZIndex()];
      return r;
    };
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n + n_y, 2 * n + n_y);
    for (int j = 0; j < 2 * n + n_y; ++j) {
      Eigen::VectorXd plus, minus;
      for (int sign : {1, -1}) {
        SimTK::State s = state;
        if (j < n)
          s.updU()[u[j]] = sign * step;
        else if (j < 2 * n)
          s.updQ()[q[j - n]] = sign * step;
        else
          forces_.updZ(s)[air_springs_[j - 2 * n]->getZIndex()] = sign * step;
        (sign > 0 ? plus : minus) = rates(s);
      }
      const Eigen::VectorXd column = (plus - minus) / (2 * step);
      a.block(0, j, n, 1) = column.head(n);
      a.block(2 * n, j, n_y, 1) = column.tail(n_y);
    }
    a.block(n, 0, n, n).setIdentity();
    return a;
  }

  // From rest over options.duration_s, the integrator stepped to each output time; the layout's
  // channels.
  TimeHistory simulate(const SimulationOptions& options) const {
    const int n = layout_.getNumCoordinates();
    const int n_w = static_cast<int>(layout_.getWheelsets().size());
    SimTK::State initial = system_.getDefaultState();
    system_.realize(initial, SimTK::Stage::Instance);
    initial.updUWeights() /= options.amplitude_scale_m;  // q errors are weighted through these
    initial.updZWeights() /= options.amplitude_scale_m;
    SimTK::RungeKuttaMersonIntegrator integrator(system_);
    integrator.setAccuracy(options.accuracy);
    integrator.initialize(initial);
    std::vector<SimTK::QIndex> q(n);
    std::vector<SimTK::UIndex> u(n);
    for (int k = 0; k < n; ++k) {
      q[k] = mobilizers_[k].getFirstQIndex(initial);
      u[k] = mobilizers_[k].getFirstUIndex(initial);
    }
    TimeHistory history;
    history.names = layout_.getChannelNames();
    history.columns.assign(history.names.size(), {});
    std::vector<double> row(history.names.size());
    const long samples = std::lround(options.duration_s / options.output_interval_s);
    for (long k = 0; k <= samples; ++k) {
      // stepTo may return before the time (at the start of the simulation, for one).
      const double target = k * options.output_interval_s;
      while (k > 0 && integrator.getTime() < target) integrator.stepTo(target);
      const SimTK::State& s = integrator.getState();
      system_.realize(s, SimTK::Stage::Acceleration);
      row[0] = s.getTime();
      for (int i = 0; i < n; ++i) row[1 + i] = s.getQ()[q[i]], row[1 + n + i] = s.getUDot()[u[i]];
      for (int i = 0; i < n_w; ++i) {
        row[1 + 2 * n + i] = track_ ? track_->alignment.calcMotion(i, s.getTime()).z_m : 0.0;
        row[1 + 2 * n + n_w + i] = calcTrackRoll(track_, i, s.getTime())[0];
      }
      history.appendSample(row);
    }
    return history;
  }

 private:
  Vec3 getReference(int body, const railsim::Vec3& offset) const {
    return toSimTK(layout_.getVehicle().bodies[body].com_position_m) + toSimTK(offset);
  }

  // The index of body `b` among the layout's wheelsets when the track rolls it, else -1.
  int findTrackIndex(int b) const {
    const std::vector<int>& w = layout_.getWheelsets();
    for (size_t i = 0; i < w.size(); ++i)
      if (w[i] == b && layout_.getVehicle().bodies[b].welded_to < 0) return static_cast<int>(i);
    return -1;
  }

  // Station on body `b` at `offset` from its centre of mass (vehicle axes = body axes at q = 0).
  Station makeStation(int b, const railsim::Vec3& offset) const {
    const Vec3 reference = getReference(b, offset);
    if (layout_.getVehicle().bodies[b].role == BodyRole::kGround)
      return {matter_.getGround(), reference, reference, -1};
    return {bodies_[b], toSimTK(offset), reference, findTrackIndex(b)};
  }

  void buildBodies() {
    const VehicleDescription& v = layout_.getVehicle();
    bodies_.resize(v.bodies.size());
    std::vector<MobilizedBody> lateral(v.bodies.size()), roll(v.bodies.size()),
        yaw(v.bodies.size());
    for (size_t b = 0; b < v.bodies.size(); ++b) {
      const Body& body = v.bodies[b];
      if (body.role == BodyRole::kGround || body.welded_to >= 0) continue;
      const SimTK::Body::Rigid rigid(
          SimTK::MassProperties(body.mass_kg, Vec3(0),
                                SimTK::Inertia(body.roll_inertia_kg_m2, body.pitch_inertia_kg_m2,
                                               body.yaw_inertia_kg_m2)));
      const Transform at_com(kLateralX, toSimTK(body.com_position_m));
      MobilizedBody::Slider slider(matter_.Ground(), at_com, SimTK::Body::Massless(),
                                   Transform(kLateralX));
      lateral[b] = slider;
      if (body.role == BodyRole::kWheelset) {
        yaw[b] = MobilizedBody::Pin(slider, Transform(), rigid, Transform());
        bodies_[b] = yaw[b];
        continue;
      }
      yaw[b] = MobilizedBody::Pin(slider, Transform(), SimTK::Body::Massless(), Transform());
      roll[b] = MobilizedBody::Pin(yaw[b], Transform(kRollZ), rigid, Transform(kRollZ));
      bodies_[b] = roll[b];
    }
    // Welded bodies (their hosts are built above: welds chain to a body with its own motion).
    for (size_t b = 0; b < v.bodies.size(); ++b) {
      const Body& body = v.bodies[b];
      if (body.welded_to < 0) continue;
      const Vec3 offset =
          toSimTK(body.com_position_m) - toSimTK(v.bodies[body.welded_to].com_position_m);
      bodies_[b] =
          MobilizedBody::Weld(bodies_[body.welded_to], Transform(offset),
                              SimTK::Body::Rigid(SimTK::MassProperties(
                                  body.mass_kg > 0 ? body.mass_kg : 0.0, Vec3(0),
                                  SimTK::Inertia(body.roll_inertia_kg_m2, body.pitch_inertia_kg_m2,
                                                 body.yaw_inertia_kg_m2))),
                              Transform());
    }
    for (const LateralCoordinate& c : layout_.getCoordinates()) {
      switch (c.kind) {
        case LateralCoordinate::Kind::kLateral:
          mobilizers_.push_back(lateral[c.body]);
          break;
        case LateralCoordinate::Kind::kRoll:
          mobilizers_.push_back(roll[c.body]);
          break;
        case LateralCoordinate::Kind::kYaw:
          mobilizers_.push_back(yaw[c.body]);
          break;
      }
    }
  }

  void addSpring(const Station& upper, const Station& lower, const Vec3& direction, double k,
                 double c) {
    if (k == 0.0 && c == 0.0) return;
    SimTK::Force::Custom(forces_, new DirectedSpringImpl(upper, lower, direction, k, c, track_));
  }

  void buildElements() {
    const VehicleDescription& v = layout_.getVehicle();
    for (const SuspensionElement& e : v.elements) {
      const railsim::Vec3 &up = e.upper.offset_from_com_m, &down = e.lower.offset_from_com_m;
      addSpring(makeStation(e.upper.body, up), makeStation(e.lower.body, down), Vec3(0, 1, 0),
                e.lateral_stiffness_N_per_m, e.lateral_damping_N_s_per_m);
      // The pair across the track: each side half the pair's stiffness and damping.
      const double d = e.half_spacing_m;
      if (d > 0.0) {
        for (double side : {d, -d}) {
          const railsim::Vec3 up_side = {up[0], up[1] + side, up[2]};
          const railsim::Vec3 down_side = {down[0], down[1] + side, down[2]};
          const Station u = makeStation(e.upper.body, up_side);
          const Station l = makeStation(e.lower.body, down_side);
          addSpring(u, l, Vec3(1, 0, 0), 0.5 * e.longitudinal_stiffness_N_per_m,
                    0.5 * e.longitudinal_damping_N_s_per_m);
          addSpring(u, l, Vec3(0, 0, 1), 0.5 * e.stiffness_N_per_m,
                    hasPassiveViscousPart(e.kind) ? 0.5 * e.damping_N_s_per_m : 0.0);
        }
      }
      const auto body = [&](int b) {
        return v.bodies[b].role == BodyRole::kGround ? MobilizedBody(matter_.Ground()) : bodies_[b];
      };
      const RollEnds ends{body(e.upper.body), body(e.lower.body), findTrackIndex(e.upper.body),
                          findTrackIndex(e.lower.body), track_};
      if (e.roll_stiffness_N_m_per_rad > 0.0)
        SimTK::Force::Custom(forces_, new RollSpringImpl(ends, e.roll_stiffness_N_m_per_rad));
      switch (e.kind) {
        case ElementKind::kNishimuraAirSpring:
          if (d > 0.0) {
            auto* roll = new AirSpringRollImpl(forces_, ends, d, e);
            SimTK::Force::Custom(forces_, roll);  // takes ownership
            air_springs_.push_back(roll);
          }
          break;
        case ElementKind::kSpringDamper:
          break;
        case ElementKind::kNonlinear:  // VehicleLayout's lateral plane refuses it
          throw std::logic_error("a nonlinear element in the lateral Simbody engine");
      }
    }
  }

  // The weight's forces, constant and vertical at their stations: in balance at q = 0, their
  // levers turn with the bodies (the weight terms of run/static_loads.h).
  void buildWeight() {
    for (const WeightForce& f : layout_.getLayout().getWeightForces())
      SimTK::Force::ConstantForce(forces_, bodies_[f.body], toSimTK(f.offset_from_com_m),
                                  Vec3(0, 0, f.force_N));
  }

  void buildContacts(double speed_m_s) {
    const VehicleDescription& v = layout_.getVehicle();
    const std::vector<int>& wheelsets = layout_.getWheelsets();
    for (size_t i = 0; i < wheelsets.size(); ++i) {
      const int w = wheelsets[i];
      const WheelRailContact& contact = v.bodies[w].contact;
      const ContactCoefficients c = layout_.getLayout().calcContact(w);
      SimTK::Force::Custom(
          forces_, new WheelRailContactImpl(bodies_[w], getReference(w, {0, 0, 0}), contact, c,
                                            speed_m_s, track_, static_cast<int>(i)));
    }
  }

  const LateralLayout& layout_;
  const LateralExcitation* track_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_;
  SimTK::GeneralForceSubsystem forces_;
  std::vector<MobilizedBody> bodies_;                  // per body (unset for ground links)
  std::vector<MobilizedBody> mobilizers_;              // per layout coordinate
  std::vector<const AirSpringRollImpl*> air_springs_;  // owned by their forces, element order
};

}  // namespace

LateralSimbodyEngine::LateralSimbodyEngine(const LateralLayout& layout) : layout_(layout) {}

LateralSimbodyEngine::~LateralSimbodyEngine() = default;

Eigen::MatrixXd LateralSimbodyEngine::calcStateMatrix(double speed_m_s) const {
  requireLateralSpeed(speed_m_s);
  return LateralSystem(layout_, speed_m_s, nullptr).linearize(1e-6);
}

TimeHistory LateralSimbodyEngine::simulate(double speed_m_s, const LateralExcitation& track,
                                           const SimulationOptions& options) const {
  requireLateralSpeed(speed_m_s);
  checkSimulationOptions(options, layout_.getChannelNames().size());
  try {
    TimeHistory history = LateralSystem(layout_, speed_m_s, &track).simulate(options);
    requireFiniteHistory(history);
    return history;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const SimulationError&) {
    throw;
  } catch (const std::exception& e) {
    throw SimulationError(std::string("the Simbody lateral run failed: ") + joinLines(e.what()));
  }
}

}  // namespace railsim
