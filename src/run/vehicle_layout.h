// The engine-neutral layout of one vehicle for one kind of run, built from its description: the
// coordinates both engines use and their order for the run's planes, every body's small-angle
// motion and every element end as a body point (with its displacement Jacobian and the
// bending-mode shapes there), the elements' linear components and internal states, the carbody
// support points, the semi-active dampers in use, and the recorded channels with their units.
// Both engines are built from a layout and fill the channels in its order, so that their results
// compare column by column.
//
//   x = {x_C; x_F}. Vertical plane: x_C the wheelsets' imposed bounce, in file order; x_F every
//   free body's bounce and pitch (file order), then every flexible body's bending coordinates
//   G_1..G_N. Lateral plane: x_C every wheelset's imposed roll (the track's cross-level); x_F per
//   body in file order a wheelset's lateral displacement and yaw, a free body's lateral
//   displacement, roll and yaw (a ground link has none; a body welded by a fixed joint moves with
//   its host). 3d: the vertical plane's x_C then the lateral's, the vertical x_F then the lateral.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "model/wheel_rail_contact.h"
#include "run/plane.h"
#include "run/static_loads.h"

namespace railsim {

struct Coordinate {
  enum class Kind {
    kWheelsetBounce,  // constrained: the track's vertical profile under the wheelset, m
    kWheelsetRoll,    // constrained: the track's cross-level angle under the wheelset, rad
    kBounce,
    kPitch,
    kBending,
    kLateral,
    kRoll,
    kYaw,
  };
  Kind kind;
  int body;          // index into VehicleDescription::bodies
  int mode = -1;     // bending mode index (0-based) for kBending
  std::string name;  // e.g. "bogie_1.z", "carbody.pitch", "carbody.G1", "wheelset_11.yaw"
};

// A body's small-angle motion at its centre of mass, each a row over x = {x_C; x_F}; rows of
// motions the run's planes leave out are zero. A wheelset's bounce and roll are its constrained
// coordinates (the track's), a ground link's rows are all zero, and a welded body's are its
// host's moved to its centre of mass.
struct BodyMotion {
  std::vector<double> y, z, roll, pitch, yaw;
};

// A point fixed to a body, `offset` (dx, dy, dz) from its centre of mass. Its displacement is a
// row over x per axis (the small-angle Jacobian; roll and yaw right-handed about x and z, pitch
// positive nose-up as in the thesis):
//   x: -dy psi   (no body has a longitudinal coordinate; pitch's -dz theta is left out with it,
//                 since a longitudinal spring would otherwise hold the pitch of bodies that are
//                 in truth free to move along the track)
//   y: y + dx psi - dz phi
//   z: z + dx theta + dy phi (+ sum_i Phi_i G_i on a flexible body)
// In the vertical plane the z row is the thesis's (Table 3.9); in the lateral plane the y row is
// issue 13's.
struct BodyPoint {
  int body = -1;
  Vec3 offset_from_com_m{};
  int flexible = -1;                // index into VehicleDescription::flexible_bodies, or -1
  std::vector<double> mode_shapes;  // Phi_i at the point, one per mode of that flexible body
  std::array<std::vector<double>, 3> jacobian;  // x, y, z rows over x = {x_C; x_F}
};

// One linear part of an element: a relative displacement (upper minus lower end) along one
// direction, as a row over x, with its stiffness and damping. An element that is a pair of
// identical elements at +-half_spacing across the track (the values being the pair's totals) is
// split into its symmetric part (the two sides' mean: bounce, pitch, lateral) and its
// antisymmetric part (half their difference: roll from vertical springs, yaw from longitudinal
// ones), each with the pair's totals; for linear elements this is exact, and the parts of a
// symmetric vehicle fall into the planes. A part whose row is zero in the run's planes is left out.
struct LinearComponent {
  enum class Direction { kLongitudinal, kLateral, kVertical, kRoll };
  int element = -1;
  Direction direction = Direction::kVertical;
  bool antisymmetric = false;  // the pair's difference part (a lever of half_spacing)
  std::vector<double> row;     // over x = {x_C; x_F}; m, or rad for kRoll (an anti-roll bar)
  double stiffness = 0.0;      // N/m (N m/rad for kRoll)
  double damping = 0.0;        // N s/m; 0 where an internal state or semi-active damper holds it
  int internal_state = -1;     // index into getInternalStates(), or -1
  int damper = -1;             // position in getSemiActiveDampers() of the damper that acts
                               // here instead of `damping` (an input u_F), or -1
};

// The first-order state of a component (a Nishimura air spring's internal node, thesis eq.
// 3.4.4): the upper spring k_U from the component's displacement to the node, the lower spring
// k_L and the damper c from the node to the lower end:  c y' + k_L y = k_U (row x - y).
struct InternalState {
  int element = -1;
  int component = -1;  // index into getComponents()
  std::string name;    // "<element>.y", "<element>.roll.y"
  double upper_stiffness = 0.0, lower_stiffness = 0.0, damping = 0.0;
};

struct SupportPoint {
  int element;
  bool upper;
};

// What a recorded channel holds; `index` says of which coordinate, point, element or damper.
enum class ChannelKind {
  kTime,                    // s
  kWheelsetInput,           // constrained coordinate `index`, m
  kCoordinate,              // free coordinate `index`: m, rad, or m for a modal coordinate
  kCoordinateAcceleration,  // its second derivative
  kSupportPosition,         // support point `index`, m
  kSupportAcceleration,     // m/s^2
  kElementForce,            // element `index`'s total force on its upper end, N (up)
  kElementDamperForce,      // its viscous part -c dL', N (up): spring-dampers keeping c > 0
  kWheelsetAlignment,       // the track's alignment under wheelset `index` (of getWheelsets()), m
  kDamperRequiredForce,     // semi-active damper `index` (of the run): u_R, N, held per sample
  kDamperRequiredCurrent,   // I_R, held per sample, 1
  kDamperCurrent,           // I, 1
  kDamperForce,             // u_F on the upper end, N
  kDamperElongationRate,    // dL', m/s
};

struct Channel {
  std::string name;
  std::string unit;
  ChannelKind kind;
  int index = -1;
  // Held from one control sample to the next (u_R, I_R) rather than continuous in time.
  bool isHeld() const {
    return kind == ChannelKind::kDamperRequiredForce || kind == ChannelKind::kDamperRequiredCurrent;
  }
};

class VehicleLayout {
 public:
  // `semi_active`: the description's semi-active dampers replace their elements' dampers (a
  // controlled run); otherwise every element keeps its own damping (a passive run). `plane`: the
  // planes of motion. Throws ModelError "FILE:LINE: ...: what" for a vehicle the planes cannot
  // take (see checkVertical/checkLateral in the source: ground links and welds only in the
  // lateral plane, wheelsets in contact for the lateral one, a semi-active damper on one side).
  // `weight`: the weight terms the engines include (static_loads.h); the vehicle's statics are
  // solved for the lateral plane (its wheel loads) and for the weight terms, and a vehicle that
  // statics cannot hold is a ModelError then.
  explicit VehicleLayout(VehicleDescription vehicle, bool semi_active = false,
                         Plane plane = Plane::kVertical, WeightTerms weight = WeightTerms::kRoll);

  const VehicleDescription& getVehicle() const { return vehicle_; }
  bool isSemiActive() const { return semi_active_; }
  Plane getPlane() const { return plane_; }
  WeightTerms getWeightTerms() const { return weight_; }
  int getNumCoordinates() const { return getNumConstrained() + getNumFree(); }

  const std::vector<Coordinate>& getConstrainedCoordinates() const { return constrained_; }
  const std::vector<Coordinate>& getFreeCoordinates() const { return free_; }
  int getNumConstrained() const { return static_cast<int>(constrained_.size()); }
  int getNumFree() const { return static_cast<int>(free_.size()); }
  // Positions in x = {x_C; x_F}, or -1: a body's bounce and pitch, a flexible body's modes.
  int getBounceIndex(int body) const { return bounce_index_[body]; }
  int getPitchIndex(int body) const { return pitch_index_[body]; }
  int getBendingIndex(int flexible, int mode) const { return bending_index_[flexible][mode]; }
  // A body's motion over x (rows of length getNumCoordinates()).
  const BodyMotion& getMotion(int body) const { return motions_[body]; }
  // The point `offset` from body's centre of mass, with its Jacobian (and mode shapes).
  BodyPoint makePoint(int body, const Vec3& offset) const;

  // The wheelsets (body indices) in file order; in the lateral plane all in contact. A wheelset's
  // static wheel loads from the vehicle's statics (static_loads.h; zero where statics was not
  // needed: the vertical plane without pitch weight terms); the contact's coefficients take the
  // file's wheel_load instead where it gives one.
  const std::vector<int>& getWheelsets() const { return wheelsets_; }
  WheelLoads getWheelLoads(int wheelset) const;
  // The contact's coefficients of wheelset `wheelset` (a body index) at its static loads.
  ContactCoefficients calcContact(int wheelset) const;
  // The weight's forces whose levers give the weight terms (empty with WeightTerms::kNone).
  const std::vector<WeightForce>& getWeightForces() const { return weight_forces_; }
  // The anti-roll bars' static couples that balance those forces (no lever, no weight term).
  const std::vector<WeightCouple>& getWeightCouples() const { return weight_couples_; }

  // Every element's linear components, element by element (see LinearComponent), and the
  // internal states they hold, in that order.
  const std::vector<LinearComponent>& getComponents() const { return components_; }
  const std::vector<InternalState>& getInternalStates() const { return internal_states_; }

  // Element `element`'s upper or lower end.
  const BodyPoint& getEnd(int element, bool upper) const { return ends_[2 * element + !upper]; }
  // Element ends on flexible bodies (the carbody's secondary-suspension points), element order.
  const std::vector<SupportPoint>& getSupportPoints() const { return support_points_; }

  // The semi-active dampers of this run (indices into the description's list; empty when
  // passive; a lateral one only with the lateral plane), and per element the position in that
  // list of its vertical damper, or -1, and of its lateral one.
  const std::vector<int>& getSemiActiveDampers() const { return dampers_; }
  int getDamperOfElement(int element) const { return damper_of_element_[element]; }
  int getLateralDamperOfElement(int element) const { return lateral_damper_of_element_[element]; }
  // Elements whose damper is an input u_F in this run, in the order of getSemiActiveDampers().
  std::vector<int> getControlledElements() const;

  // time_s; each constrained coordinate, the wheelset's input "<wheelset>.z" [m] or
  // "<wheelset>.cross_level" [rad]; each free coordinate and its acceleration "<coord>.acc";
  // with the vertical plane, each support point "<element>.<upper|lower>.z" and ".acc", each
  // element's vertical force "<element>.force" and each spring-damper's passive damper force
  // "<element>.damper_force" (c > 0, not replaced by a semi-active damper); per semi-active
  // damper "<damper>.u_R", ".I_R", ".I", ".u_F", ".rate"; with the lateral plane, each
  // wheelset's "<wheelset>.alignment" [m]. The vertical plane's list is the thesis's alone.
  const std::vector<Channel>& getChannels() const { return channels_; }
  std::vector<std::string> getChannelNames() const;

 private:
  void checkVertical() const;
  void checkLateral() const;
  void buildCoordinates();
  void buildMotions();
  void buildEnds();
  void buildComponents();
  void buildChannels();

  VehicleDescription vehicle_;
  bool semi_active_;
  Plane plane_;
  WeightTerms weight_;
  std::vector<WheelLoads> wheel_loads_;  // per body, when statics was solved
  std::vector<WeightForce> weight_forces_;
  std::vector<WeightCouple> weight_couples_;
  std::vector<Coordinate> constrained_, free_;
  std::vector<int> wheelsets_;
  std::vector<BodyMotion> motions_;
  std::vector<LinearComponent> components_;
  std::vector<InternalState> internal_states_;
  std::vector<int> bounce_index_, pitch_index_;
  std::vector<std::vector<int>> bending_index_;
  std::vector<BodyPoint> ends_;  // 2e: upper end of element e, 2e + 1: lower end
  std::vector<SupportPoint> support_points_;
  std::vector<int> dampers_, damper_of_element_, lateral_damper_of_element_;
  std::vector<Channel> channels_;
};

// Throws std::invalid_argument unless speed_m_s is positive and finite (the contact's creepages
// divide by it: the lateral plane and 3d).
void requireLateralSpeed(double speed_m_s);

}  // namespace railsim
