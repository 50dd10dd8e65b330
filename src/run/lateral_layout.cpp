#include "run/lateral_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/model_error.h"
#include "model/number_text.h"
#include "run/vehicle_layout.h"

namespace railsim {
namespace {

[[noreturn]] void fail(const VehicleDescription& v, int line, const std::string& what) {
  throw ModelError(v.source_file + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

LateralLayout::LateralLayout(VehicleDescription vehicle, WeightTerms weight)
    // The rest of the checks (contact, inertia, symmetry of the bodies) and the rows are the
    // lateral plane's of VehicleLayout.
    : layout_(checkEnds(vehicle), false, Plane::kLateral, weight) {
  buildFrom(layout_);
}

void LateralLayout::buildFrom(const VehicleLayout& layout) {
  wheelsets_ = layout.getWheelsets();
  const int n_c = layout.getNumConstrained();
  for (const Coordinate& c : layout.getFreeCoordinates()) {
    switch (c.kind) {
      case Coordinate::Kind::kLateral:
        coordinates_.push_back({LateralCoordinate::Kind::kLateral, c.body, c.name});
        continue;
      case Coordinate::Kind::kRoll:
        coordinates_.push_back({LateralCoordinate::Kind::kRoll, c.body, c.name});
        continue;
      case Coordinate::Kind::kYaw:
        coordinates_.push_back({LateralCoordinate::Kind::kYaw, c.body, c.name});
        continue;
      case Coordinate::Kind::kWheelsetBounce:
      case Coordinate::Kind::kWheelsetRoll:
      case Coordinate::Kind::kBounce:
      case Coordinate::Kind::kPitch:
      case Coordinate::Kind::kBending:
        break;
    }
    throw std::logic_error("the lateral plane has a coordinate " + c.name);
  }
  // The layout's rows over x = {x_C; x_F}: the free part is q, the constrained one (the roll of
  // each wheelset on its own mobilizer) the track's roll under that wheelset.
  const auto freePart = [n_c](const std::vector<double>& row) {
    return std::vector<double>(row.begin() + n_c, row.end());
  };
  for (size_t b = 0; b < getVehicle().bodies.size(); ++b) {
    const BodyMotion& m = layout.getMotion(static_cast<int>(b));
    LateralRows rows{freePart(m.y), freePart(m.roll), freePart(m.yaw),
                     std::vector<double>(wheelsets_.size(), 0.0)};
    for (int k = 0; k < n_c; ++k) {
      const int w = static_cast<int>(
          std::find(wheelsets_.begin(), wheelsets_.end(),
                    layout.getConstrainedCoordinates()[k].body) -
          wheelsets_.begin());
      rows.track_roll[w] = m.roll[k];
    }
    rows_.push_back(std::move(rows));
  }
}

std::vector<double> LateralLayout::calcTrackLateralRow(int body, const Vec3& offset) const {
  std::vector<double> row = rows_[body].track_roll;
  for (double& x : row) x *= -offset[2];
  return row;
}

std::vector<double> LateralLayout::calcLateralRow(int body, const Vec3& offset) const {
  const LateralRows& r = rows_[body];
  std::vector<double> row(r.y.size());
  for (size_t k = 0; k < row.size(); ++k)
    row[k] = r.y[k] + offset[0] * r.yaw[k] - offset[2] * r.roll[k];
  return row;
}

std::vector<std::string> LateralLayout::getChannelNames() const {
  std::vector<std::string> names = {"time_s"};
  for (const LateralCoordinate& c : coordinates_) names.push_back(c.name);
  for (const LateralCoordinate& c : coordinates_) names.push_back(c.name + ".acc");
  for (int w : wheelsets_) names.push_back(getVehicle().bodies[w].name + ".alignment");
  for (int w : wheelsets_) names.push_back(getVehicle().bodies[w].name + ".cross_level");
  return names;
}

void requireLateralSpeed(double speed_m_s) {
  if (!(speed_m_s > 0.0) || !std::isfinite(speed_m_s))
    throw std::invalid_argument("the lateral model needs a positive speed, got " +
                                std::to_string(speed_m_s) + " m/s");
}

const VehicleDescription& LateralLayout::checkEnds(const VehicleDescription& v) {
  for (const SuspensionElement& e : v.elements)
    for (const ElementEnd* end : {&e.upper, &e.lower})
      if (end->offset_from_com_m[1] != 0.0)
        fail(v, e.source_line,
             "element \"" + e.name +
                 "\": the lateral model takes elements as symmetric pairs about the centre "
                 "plane (y = 0, the pair's spread in half_spacing); an end is at y = " +
                 formatNumber(end->offset_from_com_m[1]) + " m");
  return v;
}

}  // namespace railsim
