#include "run/element_components.h"

#include <algorithm>

#include "model/element_law.h"
#include "model/model_error.h"

namespace railsim {
namespace {

using Direction = LinearComponent::Direction;

struct Part {
  Direction direction;
  double stiffness, damping;
  bool internal_state;
};

// The kind's parts: its vertical one by kind, the lateral-plane attributes alike for all kinds.
std::vector<Part> getParts(const SuspensionElement& e) {
  std::vector<Part> parts;
  switch (e.kind) {
    case ElementKind::kSpringDamper:
      parts.push_back({Direction::kVertical, e.stiffness_N_per_m, e.damping_N_s_per_m, false});
      break;
    case ElementKind::kNishimuraAirSpring:
      // The damper is in the internal state (c y' + k_L y = k_U (dL - y)), not in parallel.
      parts.push_back({Direction::kVertical, e.stiffness_N_per_m, 0.0, true});
      break;
    case ElementKind::kNonlinear:  // no linear part: the linear models refuse it by name
      break;
  }
  parts.push_back({Direction::kLateral, e.lateral_stiffness_N_per_m,
                   e.lateral_damping_N_s_per_m, false});
  parts.push_back({Direction::kLongitudinal, e.longitudinal_stiffness_N_per_m,
                   e.longitudinal_damping_N_s_per_m, false});
  parts.push_back({Direction::kRoll, e.roll_stiffness_N_m_per_rad, 0.0, false});
  return parts;
}

int getAxis(Direction d) {
  switch (d) {
    case Direction::kLongitudinal:
      return 0;
    case Direction::kLateral:
      return 1;
    case Direction::kVertical:
      return 2;
    case Direction::kRoll:
      return -1;
  }
  return -1;
}

std::vector<double> difference(const std::vector<double>& a, const std::vector<double>& b) {
  std::vector<double> d(a.size());
  for (size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

bool isZero(const std::vector<double>& row) {
  return std::all_of(row.begin(), row.end(), [](double x) { return x == 0.0; });
}

// The relative displacement along `axis` of the element's ends moved dy across the track.
std::vector<double> calcRelativeRow(const VehicleLayout& layout, const SuspensionElement& e,
                                    int axis, double dy) {
  Vec3 upper = e.upper.offset_from_com_m, lower = e.lower.offset_from_com_m;
  upper[1] += dy;
  lower[1] += dy;
  return difference(layout.makePoint(e.upper.body, upper).jacobian[axis],
                    layout.makePoint(e.lower.body, lower).jacobian[axis]);
}

}  // namespace

std::vector<LinearComponent> calcLinearComponents(const VehicleLayout& layout, int element,
                                                  bool keep_vertical, bool keep_lateral) {
  const SuspensionElement& e = layout.getVehicle().elements[element];
  std::vector<LinearComponent> components;
  const auto add = [&](const Part& p, std::vector<double> row, bool antisymmetric) {
    const bool kept = p.internal_state || (keep_vertical && p.direction == Direction::kVertical) ||
                      (keep_lateral && p.direction == Direction::kLateral);
    if (isZero(row) || (p.stiffness == 0.0 && p.damping == 0.0 && !kept)) return;
    components.push_back({element, p.direction, antisymmetric, std::move(row), p.stiffness,
                          p.damping, p.internal_state ? 0 : -1, -1});
  };
  for (const Part& p : getParts(e)) {
    const int axis = getAxis(p.direction);
    if (axis < 0) {  // an anti-roll bar: the two bodies' relative roll
      add(p, difference(layout.getMotion(e.upper.body).roll, layout.getMotion(e.lower.body).roll),
          false);
      continue;
    }
    const double s = e.half_spacing_m;
    if (s == 0.0) {
      add(p, calcRelativeRow(layout, e, axis, 0.0), false);
      continue;
    }
    const std::vector<double> left = calcRelativeRow(layout, e, axis, s);
    const std::vector<double> right = calcRelativeRow(layout, e, axis, -s);
    std::vector<double> mean(left.size()), half_difference(left.size());
    for (size_t k = 0; k < left.size(); ++k) {
      mean[k] = 0.5 * (left[k] + right[k]);
      half_difference[k] = 0.5 * (left[k] - right[k]);
    }
    add(p, std::move(mean), false);
    add(p, std::move(half_difference), true);
  }
  return components;
}

bool hasPassiveViscousPart(ElementKind kind) {
  switch (kind) {
    case ElementKind::kSpringDamper:
      return true;
    case ElementKind::kNishimuraAirSpring:
    case ElementKind::kNonlinear:
      return false;
  }
  return false;
}

bool isLinear(ElementKind kind) {
  switch (kind) {
    case ElementKind::kSpringDamper:
    case ElementKind::kNishimuraAirSpring:
      return true;
    case ElementKind::kNonlinear:
      return false;
  }
  return false;
}

void requireLinearElements(const VehicleDescription& v, const std::string& model) {
  for (const SuspensionElement& e : v.elements)
    if (!isLinear(e.kind))
      throw ModelError(v.source_file + ":" + std::to_string(e.source_line) + ": element \"" +
                       e.name + "\": a " + e.law->getKindName() + " is nonlinear, and " + model +
                       " is linear (only railsim simulate and study on the Simbody engine take "
                       "it)");
}

double calcStaticVerticalStiffness(const SuspensionElement& e) {
  switch (e.kind) {
    case ElementKind::kSpringDamper:
      return e.stiffness_N_per_m;
    case ElementKind::kNishimuraAirSpring: {
      const double series = e.upper_stiffness_N_per_m + e.lower_stiffness_N_per_m;
      return e.stiffness_N_per_m +
             (series > 0.0 ? e.upper_stiffness_N_per_m * e.lower_stiffness_N_per_m / series : 0.0);
    }
    case ElementKind::kNonlinear:  // carries nothing at rest (element_law.h)
      return 0.0;
  }
  return 0.0;
}

}  // namespace railsim
