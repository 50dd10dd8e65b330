#include "run/static_loads.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "model/model_error.h"
#include "model/number_text.h"
#include "model/wheel_rail_contact.h"
#include "run/element_components.h"

namespace railsim {
namespace {

// The rigid assembly a body belongs to: the end of its weld chain.
int findHost(const VehicleDescription& v, int body) {
  int host = body;
  for (size_t guard = 0; v.bodies[host].welded_to >= 0 && guard <= v.bodies.size(); ++guard)
    host = v.bodies[host].welded_to;
  return host;
}

// Statics over bounce, pitch and roll of every free assembly; the rest is held.
class Statics {
 public:
  explicit Statics(const VehicleDescription& v) : v_(v), first_(v.bodies.size(), -1) {
    int n = 0;
    for (size_t b = 0; b < v.bodies.size(); ++b)
      if (v.bodies[b].welded_to < 0 && v.bodies[b].role == BodyRole::kFree) first_[b] = n, n += 3;
    stiffness_ = Eigen::MatrixXd::Zero(n, n);
    load_ = Eigen::VectorXd::Zero(n);
  }

  // The vertical displacement of a point (absolute position p) of `body` over the coordinates:
  // z + (X - X_h) theta + (Y - Y_h) phi of its assembly, zero when the assembly is held.
  Eigen::VectorXd calcRow(int body, const Vec3& p) const {
    Eigen::VectorXd row = Eigen::VectorXd::Zero(load_.size());
    const int host = findHost(v_, body), k = first_[host];
    if (k < 0) return row;
    const Vec3& c = v_.bodies[host].com_position_m;
    row(k) = 1.0, row(k + 1) = p[0] - c[0], row(k + 2) = p[1] - c[1];
    return row;
  }
  // The relative roll of two bodies' assemblies (an anti-roll bar's), zero where held.
  Eigen::VectorXd calcRollRow(int upper, int lower) const {
    Eigen::VectorXd row = Eigen::VectorXd::Zero(load_.size());
    for (const auto& [body, sign] : {std::pair<int, double>{upper, 1.0}, {lower, -1.0}}) {
      const int k = first_[findHost(v_, body)];
      if (k >= 0) row(k + 2) += sign;
    }
    return row;
  }
  void addSpring(const Eigen::VectorXd& row, double k) { stiffness_ += k * row * row.transpose(); }
  void addWeight(const Eigen::VectorXd& row, double force_N) { load_ += force_N * row; }
  bool isFree(int body) const { return first_[findHost(v_, body)] >= 0; }

  // K x = f, or the assembly whose weight nothing carries.
  Eigen::VectorXd solve() const {
    if (load_.size() == 0) return load_;
    const Eigen::VectorXd x = stiffness_.completeOrthogonalDecomposition().solve(load_);
    const Eigen::VectorXd residual = stiffness_ * x - load_;
    Eigen::Index worst = 0;
    if (residual.cwiseAbs().maxCoeff(&worst) > 1e-9 * load_.cwiseAbs().maxCoeff()) {
      const auto it = std::find(first_.begin(), first_.end(), static_cast<int>(worst / 3) * 3);
      const Body& body = v_.bodies[it - first_.begin()];
      const char* what[] = {"its weight", "its weight's pitch moment", "its weight's roll moment"};
      throw ModelError(v_.source_file + ":" + std::to_string(body.source_line) + ": <link name=\"" +
                       body.name + "\">: no vertical element carries " + what[worst % 3] +
                       " (statics has no solution; the weight terms and the wheel loads need "
                       "one, --weight-terms none and wheel_load on each <rail:wheelset> do "
                       "without)");
    }
    return x;
  }

 private:
  const VehicleDescription& v_;
  std::vector<int> first_;  // per host body: its bounce's index, -1 when held
  Eigen::MatrixXd stiffness_;
  Eigen::VectorXd load_;
};

Vec3 add(const Vec3& a, const Vec3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}

// An element side: its two ends' offsets (moved dy across the track) and its stiffness.
struct Side {
  Vec3 upper, lower;
  double stiffness;
};

std::vector<Side> getSides(const SuspensionElement& e) {
  const double k = calcStaticVerticalStiffness(e), s = e.half_spacing_m;
  if (s == 0.0) return {{e.upper.offset_from_com_m, e.lower.offset_from_com_m, k}};
  std::vector<Side> sides;
  for (double dy : {s, -s})
    sides.push_back({add(e.upper.offset_from_com_m, {0, dy, 0}),
                     add(e.lower.offset_from_com_m, {0, dy, 0}), 0.5 * k});
  return sides;
}

}  // namespace

WeightTerms parseWeightTerms(const std::string& name) {
  if (name == "none") return WeightTerms::kNone;
  if (name == "roll") return WeightTerms::kRoll;
  if (name == "all") return WeightTerms::kAll;
  throw std::invalid_argument("weight terms \"" + name + "\": expected none, roll or all");
}

const char* getWeightTermsName(WeightTerms terms) {
  switch (terms) {
    case WeightTerms::kNone:
      return "none";
    case WeightTerms::kRoll:
      return "roll";
    case WeightTerms::kAll:
      return "all";
  }
  return "?";
}

StaticLoads calcStaticLoads(const VehicleDescription& v) {
  const int n_bodies = static_cast<int>(v.bodies.size());
  Statics statics(v);
  const auto at = [&v](int body, const Vec3& offset) {
    return add(v.bodies[body].com_position_m, offset);
  };
  double stiffest = 0.0;
  for (const SuspensionElement& e : v.elements)
    stiffest = std::max(stiffest, calcStaticVerticalStiffness(e));
  const double wheel_stiffness = 1e4 * (stiffest > 0.0 ? stiffest : 1e6);
  // Welded wheelsets stand on their two wheels; the weight of every body of a free assembly.
  const auto wheelOffset = [&v](int w, double side) {
    const WheelRailContact& c = v.bodies[w].contact;
    return Vec3{0.0, side * c.contact_half_distance_m, -c.rolling_radius_m};
  };
  for (int b = 0; b < n_bodies; ++b) {
    const Body& body = v.bodies[b];
    if (body.role == BodyRole::kGround) continue;
    statics.addWeight(statics.calcRow(b, body.com_position_m), -body.mass_kg * kGravity_m_s2);
    if (body.role == BodyRole::kWheelset && body.welded_to >= 0)
      for (double side : {1.0, -1.0})
        statics.addSpring(statics.calcRow(b, at(b, wheelOffset(b, side))), wheel_stiffness);
  }
  for (const SuspensionElement& e : v.elements) {
    for (const Side& s : getSides(e))
      statics.addSpring(statics.calcRow(e.upper.body, at(e.upper.body, s.upper)) -
                            statics.calcRow(e.lower.body, at(e.lower.body, s.lower)),
                        s.stiffness);
    // An anti-roll bar shares the roll moment; its couple has no lever (no weight term).
    statics.addSpring(statics.calcRollRow(e.upper.body, e.lower.body),
                      e.roll_stiffness_N_m_per_rad);
  }
  const Eigen::VectorXd x = statics.solve();

  StaticLoads loads;
  loads.wheels.assign(n_bodies, {});
  // Per held wheelset: the vertical force and the roll moment (about its centre line) that the
  // rails take; a welded wheelset's are its wheel springs'.
  std::vector<double> carried(n_bodies, 0.0), moment(n_bodies, 0.0);
  const auto onHeldWheelset = [&](int body, const Vec3& p, double force_N) {
    const int host = findHost(v, body);
    if (v.bodies[host].role != BodyRole::kWheelset) return;
    carried[host] -= force_N;
    moment[host] -= force_N * (p[1] - v.bodies[host].com_position_m[1]);
  };
  // A body stands on the rails when its assembly holds a welded wheelset: no weight forces.
  std::vector<bool> on_rails(n_bodies, false);
  for (int b = 0; b < n_bodies; ++b)
    if (v.bodies[b].role == BodyRole::kWheelset && v.bodies[b].welded_to >= 0)
      on_rails[findHost(v, b)] = true;
  const auto addForce = [&](int body, const Vec3& offset, double force_N) {
    onHeldWheelset(body, at(body, offset), force_N);
    const int host = findHost(v, body);
    if (statics.isFree(body) && !on_rails[host]) loads.forces.push_back({body, offset, force_N});
  };
  for (int b = 0; b < n_bodies; ++b)
    if (v.bodies[b].role != BodyRole::kGround)
      addForce(b, {0.0, 0.0, 0.0}, -v.bodies[b].mass_kg * kGravity_m_s2);
  for (const SuspensionElement& e : v.elements) {
    for (const Side& s : getSides(e)) {
      const double force =
          -s.stiffness * (statics.calcRow(e.upper.body, at(e.upper.body, s.upper)) -
                          statics.calcRow(e.lower.body, at(e.lower.body, s.lower)))
                             .dot(x);
      addForce(e.upper.body, s.upper, force);
      addForce(e.lower.body, s.lower, -force);
    }
    // An anti-roll bar's couple on a held wheelset is the rails' to take too.
    const double couple =
        -e.roll_stiffness_N_m_per_rad * statics.calcRollRow(e.upper.body, e.lower.body).dot(x);
    for (const auto& [body, c] :
         {std::pair<int, double>{e.upper.body, couple}, {e.lower.body, -couple}}) {
      const int host = findHost(v, body);
      if (v.bodies[host].role == BodyRole::kWheelset) moment[host] -= c;
      if (c != 0.0 && statics.isFree(body) && !on_rails[host]) loads.couples.push_back({body, c});
    }
  }
  for (int w = 0; w < n_bodies; ++w) {
    const Body& body = v.bodies[w];
    if (body.role != BodyRole::kWheelset) continue;
    WheelLoads& q = loads.wheels[w];
    if (body.welded_to >= 0) {
      q.left_N = -wheel_stiffness * statics.calcRow(w, at(w, wheelOffset(w, 1.0))).dot(x);
      q.right_N = -wheel_stiffness * statics.calcRow(w, at(w, wheelOffset(w, -1.0))).dot(x);
    } else {
      const double l0 = body.contact.contact_half_distance_m;
      const double split = l0 > 0.0 ? moment[w] / (2 * l0) : 0.0;
      q.left_N = 0.5 * carried[w] + split;
      q.right_N = 0.5 * carried[w] - split;
    }
    if (body.contact.present && needsWheelLoad(body.contact) &&
        !(std::min(q.left_N, q.right_N) > 0.0))
      throw ModelError(v.source_file + ":" + std::to_string(body.source_line) + ": <link name=\"" +
                       body.name + "\">: at rest its wheels would carry " + formatNumber(q.left_N) +
                       " N (left) and " + formatNumber(q.right_N) +
                       " N (right); a wheel in contact needs a positive load");
  }
  return loads;
}

}  // namespace railsim
