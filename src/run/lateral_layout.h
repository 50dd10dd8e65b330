// The engine-neutral layout of a vehicle's lateral plane (issue 13), from the same description
// as the vertical one: the lateral coordinates and their order, every body's lateral
// displacement, roll and yaw as rows over them, and the wheelsets in contact.
//
//   q: per body in file order, a wheelset's lateral displacement y and yaw psi, a free body's y,
//   roll phi and yaw psi; a ground link has none, and a body welded by a fixed joint moves with
//   the body it is welded to (its rows are that body's, moved to its centre of mass).
//
// Frames as in vehicle_description.h: x forward, y left, z up; roll and yaw right-handed about x
// and z, so a point at (dx, dy, dz) from a centre of mass moves across the track by
// y + dx psi - dz phi. A flexible carbody is rigid here (its modes are vertical).
#pragma once

#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "run/vehicle_layout.h"

namespace railsim {

struct LateralCoordinate {
  enum class Kind { kLateral, kRoll, kYaw };
  Kind kind;
  int body;          // index into VehicleDescription::bodies
  std::string name;  // "wheelset_11.y", "bogie_1.roll", "carbody.yaw"
};

// A body's lateral displacement, roll and yaw at its centre of mass, each a row over q; and its
// roll imposed by the track's cross-level, a row over the wheelsets (a wheelset on its own
// mobilizer rolls with the track; every other body does not).
struct LateralRows {
  std::vector<double> y, roll, yaw;
  std::vector<double> track_roll;
};

class LateralLayout {
 public:
  // Throws ModelError "FILE:LINE: <link ...>: what" for a vehicle the lateral model cannot take:
  // a wheelset without contact data or without mass and yaw inertia, an element end off the
  // centre plane (y != 0: elements are symmetric pairs, see half_spacing), no coordinate at all;
  // and VehicleLayout's for the lateral plane with `weight` (its statics among them).
  explicit LateralLayout(VehicleDescription vehicle, WeightTerms weight = WeightTerms::kRoll);

  const VehicleDescription& getVehicle() const { return layout_.getVehicle(); }
  // The one layout's lateral plane, of which this is a view (its wheel loads, contact
  // coefficients and weight forces).
  const VehicleLayout& getLayout() const { return layout_; }
  const std::vector<LateralCoordinate>& getCoordinates() const { return coordinates_; }
  int getNumCoordinates() const { return static_cast<int>(coordinates_.size()); }
  const LateralRows& getRows(int body) const { return rows_[body]; }
  // The lateral displacement of a point `offset` from body's centre of mass: y + dx psi - dz phi;
  // and its part imposed by the track's roll, -dz phi_track, over the wheelsets.
  std::vector<double> calcLateralRow(int body, const Vec3& offset) const;
  std::vector<double> calcTrackLateralRow(int body, const Vec3& offset) const;

  // The wheelsets (body indices) in file order, all in contact.
  const std::vector<int>& getWheelsets() const { return wheelsets_; }
  // The recorded channels, in order: time_s; every coordinate (m, rad); every coordinate's
  // acceleration "<coordinate>.acc"; each wheelset's "<wheelset>.alignment" [m] and
  // "<wheelset>.cross_level" [rad].
  std::vector<std::string> getChannelNames() const;

 private:
  static const VehicleDescription& checkEnds(const VehicleDescription& v);
  // Coordinates, wheelsets and rows from the lateral plane of the one layout.
  void buildFrom(const VehicleLayout& layout);

  VehicleLayout layout_;
  std::vector<LateralCoordinate> coordinates_;
  std::vector<LateralRows> rows_;
  std::vector<int> wheelsets_;
};

// Throws std::invalid_argument unless speed_m_s is positive and finite (the contact's creepages
// divide by it).
void requireLateralSpeed(double speed_m_s);

}  // namespace railsim
