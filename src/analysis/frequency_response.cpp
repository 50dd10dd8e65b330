#include "analysis/frequency_response.h"

#include <cmath>

namespace railsim {

Eigen::VectorXcd calcHarmonicWheelsetPhasors(const std::vector<double>& start_m,
                                             double wavelength_m, double amplitude_m) {
  const std::complex<double> j(0.0, 1.0);
  Eigen::VectorXcd z(start_m.size());
  // A sin(W t + k s0) = Re(-j A e^{j k s0} e^{j W t}).
  for (size_t k = 0; k < start_m.size(); ++k)
    z(k) = -j * amplitude_m * std::exp(j * (2.0 * M_PI * start_m[k] / wavelength_m));
  return z;
}

Eigen::VectorXcd calcHarmonicResponse(const StateSpaceModel& model, double omega_rad_s,
                                      const Eigen::VectorXcd& wheelset_phasors) {
  const std::complex<double> jw(0.0, omega_rad_s);
  const int n_c = static_cast<int>(wheelset_phasors.size()), n = model.getNumStates();
  Eigen::VectorXcd u(2 * n_c);
  u << jw * wheelset_phasors, wheelset_phasors;
  const Eigen::MatrixXcd lhs =
      jw * Eigen::MatrixXcd::Identity(n, n) - model.getA().cast<std::complex<double>>();
  return lhs.partialPivLu().solve(model.getBC().cast<std::complex<double>>() * u);
}

std::complex<double> fitPhasor(const std::vector<double>& t, const std::vector<double>& x,
                               double omega_rad_s) {
  Eigen::MatrixXd basis(t.size(), 3);
  Eigen::VectorXd values(t.size());
  for (size_t k = 0; k < t.size(); ++k) {
    basis(k, 0) = std::cos(omega_rad_s * t[k]);
    basis(k, 1) = std::sin(omega_rad_s * t[k]);
    basis(k, 2) = 1.0;
    values(k) = x[k];
  }
  const Eigen::Vector3d c = basis.colPivHouseholderQr().solve(values);
  return {c(0), -c(1)};  // a cos + b sin = Re((a - j b) e^{j W t})
}

}  // namespace railsim
