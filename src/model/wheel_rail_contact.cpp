#include "model/wheel_rail_contact.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace railsim {
namespace {

// Kalker's Table E3: one row per node, the nodes a/b = 0.1 .. 1 then b/a = 0.9 .. 0.1; each
// coefficient at nu = 0, 0.25, 0.5. C11, C22, C23 as CONTACT's m_hertz.f90 transcribes the table
// (three significant digits, cross-checked with two other transcriptions); C33 from the one
// transcription found that has it, to two decimals below 1.
struct KalkerRow {
  std::array<double, 3> c11, c22, c23, c33;
};
constexpr int kRows = 19;
constexpr KalkerRow kTable[kRows] = {
    {{2.51, 3.31, 4.85}, {2.51, 2.52, 2.53}, {0.334, 0.473, 0.731}, {6.42, 8.28, 11.7}},
    {{2.59, 3.37, 4.81}, {2.59, 2.63, 2.66}, {0.483, 0.603, 0.809}, {3.46, 4.27, 5.66}},
    {{2.68, 3.44, 4.80}, {2.68, 2.75, 2.81}, {0.607, 0.715, 0.889}, {2.49, 2.96, 3.72}},
    {{2.78, 3.53, 4.82}, {2.78, 2.88, 2.98}, {0.720, 0.823, 0.977}, {2.02, 2.32, 2.77}},
    {{2.88, 3.62, 4.83}, {2.88, 3.01, 3.14}, {0.827, 0.929, 1.07}, {1.74, 1.93, 2.22}},
    {{2.98, 3.72, 4.91}, {2.98, 3.14, 3.31}, {0.930, 1.03, 1.18}, {1.56, 1.68, 1.86}},
    {{3.09, 3.81, 4.97}, {3.09, 3.28, 3.48}, {1.03, 1.14, 1.29}, {1.43, 1.50, 1.60}},
    {{3.19, 3.91, 5.05}, {3.19, 3.41, 3.65}, {1.13, 1.25, 1.40}, {1.34, 1.37, 1.42}},
    {{3.29, 4.01, 5.12}, {3.29, 3.54, 3.82}, {1.23, 1.36, 1.51}, {1.27, 1.27, 1.27}},
    {{3.40, 4.12, 5.20}, {3.40, 3.67, 3.98}, {1.33, 1.47, 1.63}, {1.21, 1.19, 1.16}},
    {{3.51, 4.22, 5.30}, {3.51, 3.81, 4.16}, {1.44, 1.59, 1.77}, {1.16, 1.11, 1.06}},
    {{3.65, 4.36, 5.42}, {3.65, 3.99, 4.39}, {1.58, 1.75, 1.94}, {1.10, 1.04, 0.95}},
    {{3.82, 4.54, 5.58}, {3.82, 4.21, 4.67}, {1.76, 1.95, 2.18}, {1.05, 0.97, 0.85}},
    {{4.06, 4.78, 5.80}, {4.06, 4.50, 5.04}, {2.01, 2.23, 2.50}, {1.01, 0.89, 0.75}},
    {{4.37, 5.10, 6.11}, {4.37, 4.90, 5.56}, {2.35, 2.62, 2.96}, {0.96, 0.82, 0.65}},
    {{4.84, 5.57, 6.57}, {4.84, 5.48, 6.31}, {2.88, 3.24, 3.70}, {0.91, 0.75, 0.55}},
    {{5.57, 6.34, 7.34}, {5.57, 6.40, 7.51}, {3.79, 4.32, 5.01}, {0.87, 0.67, 0.45}},
    {{6.96, 7.78, 8.82}, {6.96, 8.14, 9.79}, {5.72, 6.63, 7.89}, {0.83, 0.60, 0.34}},
    {{10.7, 11.7, 12.9}, {10.7, 12.8, 16.0}, {12.2, 14.6, 18.0}, {0.80, 0.53, 0.23}},
};

// The table's abscissa: s = a/b up to 1, 2 - b/a beyond; nodes 0.1, 0.2, .., 1.9.
double toAbscissa(double a_over_b) {
  return a_over_b <= 1.0 ? a_over_b : 2.0 - 1.0 / a_over_b;
}

// CONTACT's rule in nu: the quadratic through the three columns, in 1/C.
double interpolateNu(const std::array<double, 3>& c, double nu) {
  const double inverse = 8 * (nu - 0.25) * (nu - 0.5) / c[0] - 16 * nu * (nu - 0.5) / c[1] +
                         8 * nu * (nu - 0.25) / c[2];
  return 1.0 / inverse;
}

void requirePositive(double value, const char* what) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw std::invalid_argument(std::string("Hertz contact: ") + what + " must be positive");
}

// (long/short)^2 E - K over K - E, the curvature ratio of an ellipse of axis ratio k = short/long.
double calcCurvatureRatio(double k) {
  const double e = std::sqrt(1.0 - k * k);
  const double big_k = std::comp_ellint_1(e), big_e = std::comp_ellint_2(e);
  return (big_e / (k * k) - big_k) / (big_k - big_e);
}

}  // namespace

ContactEllipse calcHertzEllipse(double normal_load_N, double curvature_x_per_m,
                                double curvature_y_per_m, double youngs_modulus_Pa,
                                double poisson_ratio) {
  requirePositive(normal_load_N, "the normal load");
  requirePositive(curvature_x_per_m, "the curvature along the rail");
  requirePositive(curvature_y_per_m, "the curvature across the rail");
  requirePositive(youngs_modulus_Pa, "Young's modulus");
  if (!(poisson_ratio >= 0.0 && poisson_ratio < 0.5))
    throw std::invalid_argument("Hertz contact: Poisson's ratio must be in [0, 0.5)");
  const double e_star = youngs_modulus_Pa / (2 * (1 - poisson_ratio * poisson_ratio));
  const double small = std::min(curvature_x_per_m, curvature_y_per_m);
  const double ratio = std::max(curvature_x_per_m, curvature_y_per_m) / small;
  double long_axis = 0.0, k = 1.0;
  if (ratio < 1.0 + 1e-12) {
    long_axis = std::cbrt(3 * normal_load_N / (2 * small) / (4 * e_star));  // R = 1 / (2 A)
  } else {
    // calcCurvatureRatio falls from infinity (k -> 0) to 1 (k = 1): bisect in log k.
    double low = std::log(1e-8), high = 0.0;
    for (int i = 0; i < 200 && high - low > 1e-15; ++i) {
      const double mid = 0.5 * (low + high);
      (calcCurvatureRatio(std::exp(mid)) > ratio ? low : high) = mid;
    }
    k = std::exp(0.5 * (low + high));
    const double e2 = 1.0 - k * k, e = std::sqrt(e2);
    const double k_minus_e = std::comp_ellint_1(e) - std::comp_ellint_2(e);
    long_axis = std::cbrt(3 * normal_load_N * k_minus_e / (2 * M_PI * e_star * e2 * small));
  }
  const double short_axis = k * long_axis;
  // The long axis lies along the smaller curvature.
  if (curvature_x_per_m <= curvature_y_per_m) return {long_axis, short_axis};
  return {short_axis, long_axis};
}

KalkerCoefficients calcKalkerCoefficients(double a_over_b, double poisson_ratio) {
  if (!(a_over_b >= 0.1 - 1e-12 && a_over_b <= 10.0 + 1e-9))
    throw std::invalid_argument("Kalker's table covers a/b from 0.1 to 10, got " +
                                std::to_string(a_over_b));
  if (!(poisson_ratio >= 0.0 && poisson_ratio <= 0.5))
    throw std::invalid_argument("Kalker's table covers Poisson's ratio 0 to 0.5");
  const double s = std::clamp(toAbscissa(a_over_b), 0.1, 1.9);
  const int row = std::min(kRows - 2, static_cast<int>(std::floor(s * 10 + 1e-9)) - 1);
  const double t = std::clamp(s * 10 - (row + 1), 0.0, 1.0);
  const auto at = [&](std::array<double, 3> KalkerRow::*column) {
    const double low = interpolateNu(kTable[row].*column, poisson_ratio);
    const double high = interpolateNu(kTable[row + 1].*column, poisson_ratio);
    return low + t * (high - low);
  };
  return {at(&KalkerRow::c11), at(&KalkerRow::c22), at(&KalkerRow::c23), at(&KalkerRow::c33)};
}

bool needsWheelLoad(const WheelRailContact& contact) {
  return !(contact.wheel_load_N > 0.0) &&
         (!(contact.f11_N > 0.0) || contact.gravitational_stiffness_N_m < 0.0);
}

ContactCoefficients calcContactCoefficients(const WheelRailContact& contact, double wheel_load_N) {
  ContactCoefficients c;
  const double load = contact.wheel_load_N > 0.0 ? contact.wheel_load_N : wheel_load_N;
  if (contact.f11_N > 0.0) {
    c.f11_N = contact.f11_N, c.f22_N = contact.f22_N;
    c.f23_N_m = contact.f23_N_m, c.f33_N_m2 = contact.f33_N_m2;
  } else {
    const double across =
        1.0 / contact.rail_transverse_radius_m +
        (contact.wheel_transverse_radius_m > 0.0 ? 1.0 / contact.wheel_transverse_radius_m : 0.0);
    c.ellipse = calcHertzEllipse(load, 0.5 / contact.rolling_radius_m, 0.5 * across,
                                 contact.youngs_modulus_Pa, contact.poisson_ratio);
    const KalkerCoefficients k =
        calcKalkerCoefficients(c.ellipse.a_m / c.ellipse.b_m, contact.poisson_ratio);
    const double g = contact.youngs_modulus_Pa / (2 * (1 + contact.poisson_ratio));
    const double ab = c.ellipse.a_m * c.ellipse.b_m;
    c.f11_N = g * ab * k.c11, c.f22_N = g * ab * k.c22;
    c.f23_N_m = g * std::pow(ab, 1.5) * k.c23, c.f33_N_m2 = g * ab * ab * k.c33;
  }
  if (!contact.spin) c.f23_N_m = 0.0, c.f33_N_m2 = 0.0;
  c.gravitational_stiffness_N_m =
      contact.gravitational_stiffness_N_m >= 0.0
          ? contact.gravitational_stiffness_N_m
          : 2 * load * contact.conicity / contact.contact_half_distance_m;
  return c;
}

ContactCoefficients calcContactCoefficients(const WheelRailContact& contact, double left_load_N,
                                            double right_load_N) {
  const ContactCoefficients left = calcContactCoefficients(contact, left_load_N);
  if (contact.wheel_load_N > 0.0 || left_load_N == right_load_N) return left;
  const ContactCoefficients right = calcContactCoefficients(contact, right_load_N);
  ContactCoefficients c = left;
  c.f11_N = 0.5 * (left.f11_N + right.f11_N), c.f22_N = 0.5 * (left.f22_N + right.f22_N);
  c.f23_N_m = 0.5 * (left.f23_N_m + right.f23_N_m);
  c.f33_N_m2 = 0.5 * (left.f33_N_m2 + right.f33_N_m2);
  c.gravitational_stiffness_N_m =
      0.5 * (left.gravitational_stiffness_N_m + right.gravitational_stiffness_N_m);
  return c;
}

}  // namespace railsim
