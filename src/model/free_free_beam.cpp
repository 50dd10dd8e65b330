#include "model/free_free_beam.h"

#include <cmath>
#include <stdexcept>

namespace railsim {
namespace {

// cos(x) - 1/cosh(x) has the roots of cosh(x) cos(x) = 1 and stays of order one.
double characteristic(double x) {
  return std::cos(x) - 1.0 / std::cosh(x);
}

}  // namespace

double calcFreeFreeRoot(int i) {
  if (i < 1) throw std::invalid_argument("free-free beam mode index must be >= 1");
  // The sign of the characteristic function is (-1)^i at i pi and flips at (i+1) pi: bisect.
  double lo = i * M_PI;
  double hi = (i + 1) * M_PI;
  double f_lo = characteristic(lo);
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15 * hi; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    const double f_mid = characteristic(mid);
    if ((f_mid < 0.0) == (f_lo < 0.0)) {
      lo = mid;
      f_lo = f_mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

double calcFreeFreeModeShape(double gamma_L, double x_over_L) {
  const double c = std::cos(gamma_L);
  const double s = std::sin(gamma_L);
  // K + 1 = (sin + cos - e^-gL) / (cos - cosh), exact rearrangement of the definition of K.
  const double k_plus_1 = (s + c - std::exp(-gamma_L)) / (c - std::cosh(gamma_L));
  const double k = k_plus_1 - 1.0;
  const double u = gamma_L * x_over_L;
  // cosh u + K sinh u = e^-u + (K + 1) sinh u.
  return std::cos(u) + k * std::sin(u) + std::exp(-u) + k_plus_1 * std::sinh(u);
}

double calcFreeFreeModalMass(double gamma_L, double length_m, double linear_density_kg_m,
                             int intervals) {
  if (intervals < 2 || intervals % 2 != 0)
    throw std::invalid_argument("Simpson integration needs an even number of intervals");
  double sum = 0.0;
  for (int k = 0; k <= intervals; ++k) {
    const double phi = calcFreeFreeModeShape(gamma_L, static_cast<double>(k) / intervals);
    const double weight = (k == 0 || k == intervals) ? 1.0 : (k % 2 == 1 ? 4.0 : 2.0);
    sum += weight * phi * phi;
  }
  const double dx = length_m / intervals;
  return linear_density_kg_m * sum * dx / 3.0;
}

double calcFreeFreeAngularFrequency(double gamma_L, double length_m, double linear_density_kg_m,
                                    double bending_stiffness_N_m2) {
  const double L2 = length_m * length_m;
  return gamma_L * gamma_L * std::sqrt(bending_stiffness_N_m2 / (linear_density_kg_m * L2 * L2));
}

}  // namespace railsim
