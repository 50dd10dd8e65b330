// The engine-neutral layout of one vehicle for one kind of run, built from its description: the
// coordinates both engines use and their order, every element end as a body point (with the
// bending-mode shapes there), the carbody support points, the semi-active dampers in use, and the
// recorded channels with their units. Both engines are built from a layout and fill the channels in
// its order, so that their results compare column by column.
//
//   x = {x_C; x_F}: x_C the wheelsets' imposed bounce, in file order; x_F every free body's bounce
//   and pitch (file order), then every flexible body's bending coordinates G_1..G_N.
#pragma once

#include <string>
#include <vector>

#include "model/vehicle_description.h"

namespace railsim {

struct Coordinate {
  enum class Kind { kWheelsetBounce, kBounce, kPitch, kBending };
  Kind kind;
  int body;          // index into VehicleDescription::bodies
  int mode = -1;     // bending mode index (0-based) for kBending
  std::string name;  // e.g. "bogie_1.z", "carbody.pitch", "carbody.G1"
};

// A point fixed to a body: its vertical displacement is z + dx theta (+ sum_i Phi_i G_i on a
// flexible body), dx = offset_from_com_m[0].
struct BodyPoint {
  int body = -1;
  Vec3 offset_from_com_m{};
  int flexible = -1;                // index into VehicleDescription::flexible_bodies, or -1
  std::vector<double> mode_shapes;  // Phi_i at the point, one per mode of that flexible body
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
  // controlled run); otherwise every element keeps its own damping (a passive run).
  explicit VehicleLayout(VehicleDescription vehicle, bool semi_active = false);

  const VehicleDescription& getVehicle() const { return vehicle_; }
  bool isSemiActive() const { return semi_active_; }

  const std::vector<Coordinate>& getConstrainedCoordinates() const { return constrained_; }
  const std::vector<Coordinate>& getFreeCoordinates() const { return free_; }
  int getNumConstrained() const { return static_cast<int>(constrained_.size()); }
  int getNumFree() const { return static_cast<int>(free_.size()); }
  // Positions in x = {x_C; x_F}, or -1: a body's bounce and pitch, a flexible body's modes.
  int getBounceIndex(int body) const { return bounce_index_[body]; }
  int getPitchIndex(int body) const { return pitch_index_[body]; }
  int getBendingIndex(int flexible, int mode) const { return bending_index_[flexible][mode]; }

  // Element `element`'s upper or lower end.
  const BodyPoint& getEnd(int element, bool upper) const { return ends_[2 * element + !upper]; }
  // Element ends on flexible bodies (the carbody's secondary-suspension points), element order.
  const std::vector<SupportPoint>& getSupportPoints() const { return support_points_; }

  // The semi-active dampers of this run (indices into the description's list; empty when
  // passive), and per element the position in that list of its damper, or -1.
  const std::vector<int>& getSemiActiveDampers() const { return dampers_; }
  int getDamperOfElement(int element) const { return damper_of_element_[element]; }
  // Elements whose damper is an input u_F in this run, in the order of getSemiActiveDampers().
  std::vector<int> getControlledElements() const;

  // time_s; each wheelset's input "<wheelset>.z"; each free coordinate and its acceleration
  // "<coord>.acc"; each support point "<element>.<upper|lower>.z" and ".acc"; each element's
  // force "<element>.force"; each spring-damper's passive damper force "<element>.damper_force"
  // (c > 0, not replaced by a semi-active damper); per semi-active damper "<damper>.u_R", ".I_R",
  // ".I", ".u_F", ".rate".
  const std::vector<Channel>& getChannels() const { return channels_; }
  std::vector<std::string> getChannelNames() const;

 private:
  void buildCoordinates();
  void buildEnds();
  void buildChannels();

  VehicleDescription vehicle_;
  bool semi_active_;
  std::vector<Coordinate> constrained_, free_;
  std::vector<int> bounce_index_, pitch_index_;
  std::vector<std::vector<int>> bending_index_;
  std::vector<BodyPoint> ends_;  // 2e: upper end of element e, 2e + 1: lower end
  std::vector<SupportPoint> support_points_;
  std::vector<int> dampers_, damper_of_element_;
  std::vector<Channel> channels_;
};

}  // namespace railsim
