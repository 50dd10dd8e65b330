// The plain description of a vehicle, as loaded from a model file: SI units, no engine types.
//
// Frames: the vehicle frame has x forward (towards the front bogie), y to the left and z up; its
// origin is the root link's origin. Positions are of centres of mass in that frame. Pitch follows
// the thesis: positive nose-up, so a point at longitudinal offset dx from a body's centre of mass
// moves vertically by z + dx * theta for small motions.
#pragma once

#include <array>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace railsim {

using Vec3 = std::array<double, 3>;

// Standard gravity, m/s^2.
constexpr double kGravity_m_s2 = 9.80665;

// What a body does in the vertical model.
enum class BodyRole {
  kFree,      // bounce and pitch are degrees of freedom (carbody, bogie frames)
  kWheelset,  // vertical motion imposed by the track (constrained coordinate z_C)
  kGround,    // fixed in space (<rail:ground>): lateral models only, e.g. a test rig's frame
};

// A wheelset's wheel-rail contact for the lateral model (<rail:wheelset> attributes; thesis
// silent, issue 13). Linear: equivalent conicity, Kalker's linear creep, gravitational stiffness.
// The creep coefficients per wheel are given (f11 > 0) or follow from the Hertz ellipse of the
// wheel load and the curvatures with Kalker's coefficients (model/wheel_rail_contact.h).
struct WheelRailContact {
  bool present = false;                // false: the wheelset has no lateral data
  double rolling_radius_m = 0.0;       // r0
  double contact_half_distance_m = 0;  // l0, half the distance between the contact points
  double conicity = 0.0;               // lambda
  double f11_N = 0.0, f22_N = 0.0, f23_N_m = 0.0, f33_N_m2 = 0.0;  // given; 0: from Kalker
  bool spin = false;                                               // f23, f33 enter the equations
  double wheel_load_N = 0.0;                  // 0: the wheel's load at rest (run/static_loads.h)
  double rail_transverse_radius_m = 0.3;      // rail head's crown radius
  double wheel_transverse_radius_m = 0.0;     // 0: a cone (infinite)
  double youngs_modulus_Pa = 2.1e11;          // steel on steel
  double poisson_ratio = 0.25;                // a column of Kalker's table
  double gravitational_stiffness_N_m = -1.0;  // < 0: W_axle lambda / l0
};

struct Body {
  std::string name;
  BodyRole role = BodyRole::kFree;
  double mass_kg = 0.0;
  double pitch_inertia_kg_m2 = 0.0;  // about the centre of mass, axis y (URDF iyy)
  double roll_inertia_kg_m2 = 0.0;   // axis x (URDF ixx); the lateral model's
  double yaw_inertia_kg_m2 = 0.0;    // axis z (URDF izz)
  Vec3 com_position_m{};             // in the vehicle frame
  int welded_to = -1;                // a "fixed" joint's parent body: moves with it (lateral)
  WheelRailContact contact;          // wheelsets
  int source_line = 0;               // of the <link> element, for messages
};

// One end of a suspension element: a point fixed to a body.
struct ElementEnd {
  int body = -1;             // index into VehicleDescription::bodies
  Vec3 offset_from_com_m{};  // point position relative to the body's centre of mass, vehicle axes
};

enum class ElementKind {
  kSpringDamper,        // linear spring and damper in parallel
  kNishimuraAirSpring,  // thesis eq. 3.4.1-3.4.4
  kNonlinear,           // a registered law (element_law.h: a bump stop), the Simbody engine's
};

class ElementLaw;

// A suspension element acting vertically between two body points. Elongation is positive in
// tension: dL = z_upper - z_lower; the force on the upper end is -k dL - c d(dL)/dt.
struct SuspensionElement {
  std::string name;
  ElementKind kind = ElementKind::kSpringDamper;
  ElementEnd upper;
  ElementEnd lower;
  // kSpringDamper: stiffness k and damping c. kNishimuraAirSpring: main spring k in parallel with
  // the upper spring k_upper in series with (lower spring k_lower parallel to damper c).
  double stiffness_N_per_m = 0.0;
  double damping_N_s_per_m = 0.0;
  double upper_stiffness_N_per_m = 0.0;
  double lower_stiffness_N_per_m = 0.0;
  // The lateral model's view (all 0 in a vertical-only file): the element stands for a pair of
  // identical elements at +-half_spacing across the track, the values being the pair's totals.
  // Its vertical k and c then resist roll (k half_spacing^2); longitudinal ones resist yaw;
  // lateral ones act at the point; roll_stiffness (an anti-roll bar) on the relative roll.
  double lateral_stiffness_N_per_m = 0.0, lateral_damping_N_s_per_m = 0.0;
  double longitudinal_stiffness_N_per_m = 0.0, longitudinal_damping_N_s_per_m = 0.0;
  double half_spacing_m = 0.0;
  double roll_stiffness_N_m_per_rad = 0.0;
  // kNonlinear: its law (immutable, shared by copies of the description).
  std::shared_ptr<const ElementLaw> law;
  int source_line = 0;
};

// One free-free bending mode of a flexible body.
struct BendingMode {
  double gamma_L = 0.0;  // root of cosh(gL) cos(gL) = 1
  double angular_frequency_rad_s = 0.0;
  double damping_ratio = 0.0;
  double modal_mass_kg = 0.0;  // lambda * integral of Phi^2 over the length
};

// A body whose vertical bending is added to its rigid motion as a uniform free-free
// Euler-Bernoulli beam of the given length centred on the body's centre of mass.
struct FlexibleBody {
  int body = -1;
  double length_m = 0.0;
  double linear_density_kg_m = 0.0;  // body mass / length
  std::vector<BendingMode> modes;
};

// The performance curve of a semi-active damper (thesis section 4.2.1, Fig. 4.5) and the lag of
// its valve current (section 4.2.2). At elongation rate v, the force it can give lies between
//   F_min(v) = c_min |v|
//   F_max(v) = a |v| + q v^2                    for |v| <= v_k (concave: q < 0, F_max(v_k) = F_k)
//            = F_k + s (|v| - v_k)              beyond the knee, with a C1 join:
//   a = 2 F_k / v_k - s,  q = (s v_k - F_k) / v_k^2.
// The loader checks s < F_k / v_k (concave), s >= c_min and F_k > c_min v_k (F_max >= F_min).
struct DamperCurve {
  std::string name;
  double min_damping_N_s_per_m = 0.0;    // c_min
  double knee_velocity_m_s = 0.0;        // v_k
  double knee_force_N = 0.0;             // F_k
  double plateau_slope_N_s_per_m = 0.0;  // s
  double time_constant_s = 0.025;        // tau of tau I' + I = I_R
  int source_line = 0;
};

// Which of an element's dampers a semi-active damper replaces.
enum class DamperDirection {
  kVertical,  // the vertical damper `damping` of a spring-damper (the thesis's primary dampers)
  kLateral,   // the lateral damper `lateral_damping` of a spring-damper or an air spring (a
              // secondary lateral damper): runs with the lateral plane only
};

// A semi-active damper that replaces one damper of an element (working in parallel with that
// direction's spring) in semi-active runs; passive runs keep the element's own damping.
struct SemiActiveDamper {
  std::string name;
  int element = -1;  // index into VehicleDescription::elements
  int curve = -1;    // index into VehicleDescription::damper_curves
  DamperDirection direction = DamperDirection::kVertical;
  int source_line = 0;
};

// A point of a body where a study judges ride comfort (`<rail:comfort_point>`), beside the ones
// it always takes (the carbody's supports and centre).
struct ComfortPointSpec {
  std::string name;
  ElementEnd point;  // a free body and the offset from its centre of mass
  int source_line = 0;
};

struct VehicleDescription {
  std::string source_file;
  std::string name;
  std::vector<Body> bodies;
  std::vector<SuspensionElement> elements;
  std::vector<FlexibleBody> flexible_bodies;
  std::vector<DamperCurve> damper_curves;
  std::vector<SemiActiveDamper> semi_active_dampers;
  std::vector<ComfortPointSpec> comfort_points;

  // Index of the body called `name`, or -1.
  int findBody(const std::string& name) const;
  // The bogies: free bodies that a suspension element joins to a wheelset.
  std::set<int> findBogies() const;
};

}  // namespace railsim
