#include "run/lateral_layout.h"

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

LateralLayout::LateralLayout(VehicleDescription vehicle) : vehicle_(std::move(vehicle)) {
  buildCoordinates();
  buildRows();
  check();
}

void LateralLayout::buildCoordinates() {
  for (size_t b = 0; b < vehicle_.bodies.size(); ++b) {
    const Body& body = vehicle_.bodies[b];
    if (body.role == BodyRole::kWheelset) wheelsets_.push_back(static_cast<int>(b));
    if (body.role == BodyRole::kGround || body.welded_to >= 0) continue;
    const int i = static_cast<int>(b);
    coordinates_.push_back({LateralCoordinate::Kind::kLateral, i, body.name + ".y"});
    if (body.role == BodyRole::kFree)
      coordinates_.push_back({LateralCoordinate::Kind::kRoll, i, body.name + ".roll"});
    coordinates_.push_back({LateralCoordinate::Kind::kYaw, i, body.name + ".yaw"});
  }
}

void LateralLayout::buildRows() {
  const size_t n = coordinates_.size(), n_w = wheelsets_.size();
  rows_.assign(vehicle_.bodies.size(),
               {std::vector<double>(n, 0.0), std::vector<double>(n, 0.0),
                std::vector<double>(n, 0.0), std::vector<double>(n_w, 0.0)});
  for (size_t i = 0; i < n_w; ++i)
    if (vehicle_.bodies[wheelsets_[i]].welded_to < 0) rows_[wheelsets_[i]].track_roll[i] = 1.0;
  for (size_t k = 0; k < n; ++k) {
    LateralRows& rows = rows_[coordinates_[k].body];
    switch (coordinates_[k].kind) {
      case LateralCoordinate::Kind::kLateral:
        rows.y[k] = 1.0;
        break;
      case LateralCoordinate::Kind::kRoll:
        rows.roll[k] = 1.0;
        break;
      case LateralCoordinate::Kind::kYaw:
        rows.yaw[k] = 1.0;
        break;
    }
  }
  // A welded body: its host's rows at the offset between the two centres of mass.
  for (size_t b = 0; b < vehicle_.bodies.size(); ++b) {
    const Body& body = vehicle_.bodies[b];
    if (body.welded_to < 0) continue;
    const Vec3& host = vehicle_.bodies[body.welded_to].com_position_m;
    const Vec3 offset = {body.com_position_m[0] - host[0], body.com_position_m[1] - host[1],
                         body.com_position_m[2] - host[2]};
    rows_[b].y = calcLateralRow(body.welded_to, offset);
    rows_[b].roll = rows_[body.welded_to].roll;
    rows_[b].yaw = rows_[body.welded_to].yaw;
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
  for (int w : wheelsets_) names.push_back(vehicle_.bodies[w].name + ".alignment");
  for (int w : wheelsets_) names.push_back(vehicle_.bodies[w].name + ".cross_level");
  return names;
}

void requireLateralSpeed(double speed_m_s) {
  if (!(speed_m_s > 0.0) || !std::isfinite(speed_m_s))
    throw std::invalid_argument("the lateral model needs a positive speed, got " +
                                std::to_string(speed_m_s) + " m/s");
}

double LateralLayout::getWheelLoad(int wheelset) const {
  return vehicle_.calcStaticWheelLoad(wheelset);
}

void LateralLayout::check() const {
  const VehicleDescription& v = vehicle_;
  for (const SuspensionElement& e : v.elements)
    for (const ElementEnd* end : {&e.upper, &e.lower})
      if (end->offset_from_com_m[1] != 0.0)
        fail(v, e.source_line,
             "element \"" + e.name +
                 "\": the lateral model takes elements as symmetric pairs about the centre "
                 "plane (y = 0, the pair's spread in half_spacing); an end is at y = " +
                 formatNumber(end->offset_from_com_m[1]) + " m");
  // The rest (contact, inertia, symmetry of the bodies) as the lateral plane of VehicleLayout.
  VehicleLayout(vehicle_, false, Plane::kLateral);
}

}  // namespace railsim
