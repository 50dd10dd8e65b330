#include "study/design_parameters.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "model/number_text.h"
#include "study/study_results.h"

namespace railsim {
namespace {

constexpr double kMaxValue = 1e12;

bool isWheelset(const VehicleDescription& v, int body) {
  return v.bodies[body].role == BodyRole::kWheelset;
}

// The vertical elements of one suspension stage: primary (a free body over a wheelset) or
// secondary (two free bodies); an element for the lateral model alone (no vertical stiffness: a
// yaw damper) is in neither.
std::vector<SuspensionElement*> findStage(VehicleDescription& v, bool primary) {
  std::vector<SuspensionElement*> elements;
  for (SuspensionElement& e : v.elements) {
    if (!(e.stiffness_N_per_m > 0.0)) continue;
    const int wheelsets = isWheelset(v, e.upper.body) + isWheelset(v, e.lower.body);
    if ((primary && wheelsets == 1) || (!primary && wheelsets == 0)) elements.push_back(&e);
  }
  return elements;
}

// The i of "bending_frequency_<i>" or "bending_damping_<i>" (>= 1), or 0.
int findModeNumber(const std::string& name, const std::string& stem) {
  if (name.rfind(stem, 0) != 0 || name.size() == stem.size()) return 0;
  const std::string digits = name.substr(stem.size());
  if (digits.size() > 3 || digits.find_first_not_of("0123456789") != std::string::npos ||
      digits[0] == '0')
    return 0;
  return std::stoi(digits);
}

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw std::invalid_argument(name + ": " + what);
}

void requireRange(const std::string& name, double value, double min, double max, bool open_min,
                  const char* unit) {
  if (!std::isfinite(value) || value > max || value < min || (open_min && value == min))
    fail(name, "expected a value in " + std::string(open_min ? "(" : "[") + formatNumber(min) +
                   ", " + formatNumber(max) + "] " + unit + ", got " + formatNumber(value));
}

// Moves bogie frame `bogie` by dx_m forward, with its wheelsets (the bodies its primary elements
// join it to) and the carbody's end of every element joining the two.
void moveBogie(VehicleDescription& v, int bogie, int carbody, double dx_m) {
  v.bodies[bogie].com_position_m[0] += dx_m;
  for (const SuspensionElement* e : findStage(v, true)) {
    const int other = e->upper.body == bogie   ? e->lower.body
                      : e->lower.body == bogie ? e->upper.body
                                               : -1;
    if (other >= 0) v.bodies[other].com_position_m[0] += dx_m;
  }
  for (SuspensionElement& e : v.elements) {
    if (e.upper.body == carbody && e.lower.body == bogie) e.upper.offset_from_com_m[0] += dx_m;
    if (e.lower.body == carbody && e.upper.body == bogie) e.lower.offset_from_com_m[0] += dx_m;
  }
}

// The longitudinal extent [min, max] of a bogie's wheelsets (its own position without any).
std::pair<double, double> findWheelbase(VehicleDescription& v, int bogie) {
  double low = v.bodies[bogie].com_position_m[0], high = low;
  for (const SuspensionElement* e : findStage(v, true))
    for (int w : {e->upper.body, e->lower.body})
      if (isWheelset(v, w) && (e->upper.body == bogie || e->lower.body == bogie)) {
        low = std::min(low, v.bodies[w].com_position_m[0]);
        high = std::max(high, v.bodies[w].com_position_m[0]);
      }
  return {low, high};
}

void applyBogieSpacing(VehicleDescription& v, double value) {
  const std::string name = "bogie_spacing";
  requireRange(name, value, 0.0, 1000.0, true, "m");
  const int carbody = findCarbody(v);
  std::set<int> set = v.findBogies();
  set.erase(carbody);
  if (carbody < 0 || set.size() != 2)
    fail(name, "needs a carbody on exactly two bogie frames, the vehicle has " +
                   std::to_string(set.size()));
  std::vector<int> bogies(set.begin(), set.end());
  if (v.bodies[bogies[0]].com_position_m[0] > v.bodies[bogies[1]].com_position_m[0])
    std::swap(bogies[0], bogies[1]);  // rear, front
  const double rear = v.bodies[bogies[0]].com_position_m[0];
  const double front = v.bodies[bogies[1]].com_position_m[0];
  const double half_change = (value - (front - rear)) / 2;
  moveBogie(v, bogies[0], carbody, -half_change);
  moveBogie(v, bogies[1], carbody, half_change);
  if (findWheelbase(v, bogies[0]).second >= findWheelbase(v, bogies[1]).first)
    fail(name, formatNumber(value) + " m puts the bogies' wheelsets on top of each other");
  for (const FlexibleBody& f : v.flexible_bodies) {
    if (f.body != carbody) continue;
    for (const SuspensionElement& e : v.elements) {
      const bool up = e.upper.body == carbody, down = e.lower.body == carbody;
      if (!up && !down) continue;
      const double x = (up ? e.upper : e.lower).offset_from_com_m[0];
      if (std::abs(x) > f.length_m / 2)
        fail(name, formatNumber(value) + " m puts \"" + e.name + "\" off the carbody's " +
                       formatNumber(f.length_m) + " m beam");
    }
  }
}

// The lateral design parameters: a stage's lateral or longitudinal stiffness or damping (the
// pair's totals), the yaw dampers' damping, every wheelset's conicity.
struct LateralParameter {
  const char* name;
  int stage;  // 1 primary, 2 secondary, 0 the yaw dampers, -1 the wheelsets
  double SuspensionElement::*field;
};
constexpr LateralParameter kLateralParameters[] = {
    {"primary_lateral_stiffness", 1, &SuspensionElement::lateral_stiffness_N_per_m},
    {"primary_longitudinal_stiffness", 1, &SuspensionElement::longitudinal_stiffness_N_per_m},
    {"secondary_lateral_stiffness", 2, &SuspensionElement::lateral_stiffness_N_per_m},
    {"secondary_lateral_damping", 2, &SuspensionElement::lateral_damping_N_s_per_m},
    {"yaw_damping", 0, &SuspensionElement::longitudinal_damping_N_s_per_m},
    {"conicity", -1, nullptr},
};

// Elements for the lateral model alone (no vertical stiffness) between two free bodies with a
// longitudinal damping: the yaw dampers.
std::vector<SuspensionElement*> findYawDampers(VehicleDescription& v) {
  std::vector<SuspensionElement*> elements;
  for (SuspensionElement& e : v.elements)
    if (!(e.stiffness_N_per_m > 0.0) && e.longitudinal_damping_N_s_per_m > 0.0 &&
        !isWheelset(v, e.upper.body) && !isWheelset(v, e.lower.body))
      elements.push_back(&e);
  return elements;
}

void applyLateralParameter(VehicleDescription& v, const LateralParameter& p, double value) {
  const std::string name = p.name;
  if (p.stage < 0) {
    requireRange(name, value, 0.0, 1.0, true, "(equivalent conicity)");
    int wheelsets = 0;
    for (Body& b : v.bodies)
      if (b.role == BodyRole::kWheelset && b.contact.present)
        b.contact.conicity = value, ++wheelsets;
    if (wheelsets == 0) fail(name, "the vehicle has no wheelset with lateral data");
    return;
  }
  const bool stiffness = name.find("stiffness") != std::string::npos;
  requireRange(name, value, 0.0, kMaxValue, stiffness, stiffness ? "N/m" : "N s/m");
  const std::vector<SuspensionElement*> elements =
      p.stage == 0 ? findYawDampers(v) : findStage(v, p.stage == 1);
  if (elements.empty())
    fail(name, p.stage == 0 ? "the vehicle has no yaw damper (an element with a longitudinal "
                              "damping and no vertical stiffness between two free bodies)"
                            : "the vehicle has no element of that stage");
  bool lateral = false;
  for (const SuspensionElement* e : elements)
    lateral = lateral || e->lateral_stiffness_N_per_m > 0.0 || e->half_spacing_m > 0.0;
  if (!lateral) fail(name, "the vehicle's elements of that stage have no lateral data");
  for (SuspensionElement* e : elements) e->*p.field = value;
}

}  // namespace

std::string listDesignParameters() {
  return "primary_stiffness, primary_damping, secondary_stiffness, secondary_damping, bogie_mass, "
         "bogie_pitch_inertia, carbody_mass, bogie_spacing, bending_frequency_<i>, "
         "bending_damping_<i>, primary_lateral_stiffness, primary_longitudinal_stiffness, "
         "secondary_lateral_stiffness, secondary_lateral_damping, yaw_damping, conicity";
}

bool isDesignParameter(const std::string& name) {
  for (const LateralParameter& p : kLateralParameters)
    if (name == p.name) return true;
  static const char* kNames[] = {"primary_stiffness", "primary_damping", "secondary_stiffness",
                                 "secondary_damping", "bogie_mass",      "bogie_pitch_inertia",
                                 "carbody_mass",      "bogie_spacing"};
  for (const char* known : kNames)
    if (name == known) return true;
  return findModeNumber(name, "bending_frequency_") > 0 ||
         findModeNumber(name, "bending_damping_") > 0;
}

void applyDesignParameter(VehicleDescription& v, const std::string& name, double value) {
  if (!isDesignParameter(name))
    fail(name, "unknown design parameter; known: " + listDesignParameters());
  const bool stiffness = name.find("stiffness") != std::string::npos;
  if (name == "primary_stiffness" || name == "primary_damping" || name == "secondary_stiffness" ||
      name == "secondary_damping") {
    requireRange(name, value, 0.0, kMaxValue, stiffness, stiffness ? "N/m" : "N s/m");
    const std::vector<SuspensionElement*> stage = findStage(v, name.rfind("primary", 0) == 0);
    if (stage.empty()) fail(name, "the vehicle has no element of that stage");
    // A Nishimura air spring's damper sits in series with its lower spring: it must be > 0.
    for (const SuspensionElement* e : stage)
      if (!stiffness && value == 0.0 && e->kind == ElementKind::kNishimuraAirSpring)
        fail(name, "the air spring \"" + e->name +
                       "\" needs a damping > 0 (its damper is in "
                       "series with the lower spring)");
    for (SuspensionElement* e : stage)
      (stiffness ? e->stiffness_N_per_m : e->damping_N_s_per_m) = value;
    return;
  }
  if (name == "bogie_mass" || name == "bogie_pitch_inertia") {
    requireRange(name, value, 0.0, kMaxValue, true, name == "bogie_mass" ? "kg" : "kg m^2");
    // Bogie frames: free bodies over wheelsets, not the carbody (a two-axle vehicle has none).
    std::set<int> bogies = v.findBogies();
    bogies.erase(findCarbody(v));
    if (bogies.empty()) fail(name, "the vehicle has no bogie frame");
    for (int b : bogies)
      (name == "bogie_mass" ? v.bodies[b].mass_kg : v.bodies[b].pitch_inertia_kg_m2) = value;
    return;
  }
  if (name == "bogie_spacing") return applyBogieSpacing(v, value);
  for (const LateralParameter& p : kLateralParameters)
    if (name == p.name) return applyLateralParameter(v, p, value);
  const int carbody = findCarbody(v);
  if (carbody < 0) fail(name, "the vehicle has no carbody");
  FlexibleBody* beam = nullptr;
  for (FlexibleBody& f : v.flexible_bodies)
    if (f.body == carbody) beam = &f;
  if (name == "carbody_mass") {
    requireRange(name, value, 0.0, kMaxValue, true, "kg");
    // A beam's density and modal masses follow the mass; its frequencies are kept.
    const double ratio = value / v.bodies[carbody].mass_kg;
    v.bodies[carbody].mass_kg = value;
    if (beam) {
      beam->linear_density_kg_m *= ratio;
      for (BendingMode& m : beam->modes) m.modal_mass_kg *= ratio;
    }
    return;
  }
  const int frequency_mode = findModeNumber(name, "bending_frequency_");
  const int mode = frequency_mode > 0 ? frequency_mode : findModeNumber(name, "bending_damping_");
  if (!beam || mode > static_cast<int>(beam->modes.size()))
    fail(name, "the carbody has no bending mode " + std::to_string(mode));
  BendingMode& m = beam->modes[mode - 1];
  if (frequency_mode > 0) {
    requireRange(name, value, 0.0, 1000.0, true, "Hz");
    m.angular_frequency_rad_s = 2 * M_PI * value;
  } else {
    requireRange(name, value, 0.0, 0.999, false, "(damping ratio)");
    m.damping_ratio = value;
  }
}

}  // namespace railsim
