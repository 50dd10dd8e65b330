// Linear wheel-rail contact (issue 13): the Hertz contact ellipse and Kalker's linear creep
// coefficients, and what a wheelset's contact gives the lateral model.
//
// Hertz (Johnson, Contact Mechanics, sec. 4.2): the gap between the bodies near the contact is
// h = A x^2 + B y^2, x along the rail (curvatures 1/r0 of the wheel, 0 of the rail) and y across
// it (1/R_wheel + 1/R_rail), A = 1/(2 r0), B = (1/R_wheel + 1/R_rail) / 2. Under a normal load N
// the contact is an ellipse, semi-axes a (along x) and b; with e^2 = 1 - (short/long)^2 and the
// complete elliptic integrals K(e), E(e), the long axis lies along the smaller curvature and
//   larger / smaller curvature = ((long/short)^2 E - K) / (K - E),
//   long^3 = 3 N (K - E) / (2 pi E* e^2 (smaller curvature)),  1/E* = 2 (1 - nu^2) / E,
// (a circle of radius (3 N R / (4 E*))^(1/3), R = 1/(2A), when A = B).
//
// Kalker (Three-dimensional elastic bodies in rolling contact, 1990, Table E3; transcribed by
// Vollebregt's CONTACT, m_hertz.f90): C11, C22, C23, C33 at nu = 0, 0.25, 0.5 and at a/b = 0.1 ..
// 1 and b/a = 0.9 .. 0.1. Between the nodes: linear in a/b (below 1) or in b/a (above), and
// quadratic in nu through 1/C (CONTACT's rule). Per wheel, with G = E / (2 (1 + nu)), c^2 = a b:
//   f11 = G c^2 C11,  f22 = G c^2 C22,  f23 = G c^3 C23,  f33 = G c^4 C33.
#pragma once

#include "model/vehicle_description.h"

namespace railsim {

struct ContactEllipse {
  double a_m = 0.0;  // semi-axis along the rail
  double b_m = 0.0;  // across it
};

// Throws std::invalid_argument for a non-positive load, curvature or modulus, or nu outside
// [0, 0.5).
ContactEllipse calcHertzEllipse(double normal_load_N, double curvature_x_per_m,
                                double curvature_y_per_m, double youngs_modulus_Pa,
                                double poisson_ratio);

struct KalkerCoefficients {
  double c11 = 0.0, c22 = 0.0, c23 = 0.0, c33 = 0.0;
};

// Kalker's table at a/b (in [0.1, 10]) and nu (in [0, 0.5]). Throws std::invalid_argument
// outside the table.
KalkerCoefficients calcKalkerCoefficients(double a_over_b, double poisson_ratio);

// What the lateral model needs of one wheelset's contact: per wheel f11 [N], f22 [N], f23 [N m],
// f33 [N m^2] (f23 = f33 = 0 unless `spin`), and the wheelset's lateral gravitational stiffness
// [N/m] (W_axle lambda / l0 for coned wheels on knife-edge rails unless the file gives it).
struct ContactCoefficients {
  double f11_N = 0.0, f22_N = 0.0, f23_N_m = 0.0, f33_N_m2 = 0.0;
  double gravitational_stiffness_N_m = 0.0;
  ContactEllipse ellipse;  // from Kalker's route only (the left wheel's, loads unequal)
};

// Whether the coefficients need the static wheel load: no wheel_load given, and f11 ... or the
// gravitational stiffness to come from it.
bool needsWheelLoad(const WheelRailContact& contact);

// `wheel_load_N` is used when the contact gives none (the static share of the vehicle's weight).
ContactCoefficients calcContactCoefficients(const WheelRailContact& contact, double wheel_load_N);

// With the static loads of the left and the right wheel (used when the contact gives none): each
// wheel's coefficients from its own ellipse, and their mean in f11 ... f33, so that the wheelset's
// 2 f is f_left + f_right; the gravitational stiffness from the axle load left + right; `ellipse`
// the left wheel's.
ContactCoefficients calcContactCoefficients(const WheelRailContact& contact, double left_load_N,
                                            double right_load_N);

}  // namespace railsim
