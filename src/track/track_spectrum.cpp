#include "track/track_spectrum.h"

#include <fftw3.h>

#include <cmath>
#include <complex>
#include <random>
#include <stdexcept>

namespace railsim {

TrackSpectrum parseTrackSpectrum(const std::string& name) {
  if (name == "ore-b176-low") return TrackSpectrum::kOreB176Low;
  if (name == "ore-b176-high") return TrackSpectrum::kOreB176High;
  throw std::invalid_argument("unknown track spectrum \"" + name +
                              "\" (expected ore-b176-low or ore-b176-high)");
}

double calcTrackPsd(TrackSpectrum spectrum, double omega_rad_m) {
  constexpr double kOmegaC = 0.8246, kOmegaR = 0.0206;                            // rad/m
  const double a = spectrum == TrackSpectrum::kOreB176Low ? 4.032e-7 : 1.080e-6;  // m rad
  const double w2 = omega_rad_m * omega_rad_m;
  return a * kOmegaC * kOmegaC / ((w2 + kOmegaR * kOmegaR) * (w2 + kOmegaC * kOmegaC));
}

TabulatedProfile synthesizeTrackProfile(TrackSpectrum spectrum, const ProfileSynthesis& o) {
  const long n = std::lround(o.length_m / o.spacing_m);
  if (n < 4 || !(o.shortest_wavelength_m >= 2 * o.spacing_m) ||
      !(o.longest_wavelength_m > o.shortest_wavelength_m) ||
      !(o.longest_wavelength_m <= o.length_m))
    throw std::invalid_argument(
        "profile synthesis needs spacing <= shortest/2 < longest <= length");
  const double length = n * o.spacing_m, d_omega = 2.0 * M_PI / length;

  // Half spectra of z, z', z'': Z_k = a_k e^{j phi} / 2 so that the c2r sum gives a_k cos(...).
  std::mt19937 generator(o.seed);
  std::uniform_real_distribution<double> phase(0.0, 2.0 * M_PI);
  const long half = n / 2 + 1;
  std::vector<std::complex<double>> z(half), dz(half), ddz(half);
  for (long k = 1; k < half; ++k) {
    const double omega = k * d_omega, wavelength = 2.0 * M_PI / omega;
    const double phi = phase(generator);  // drawn for every k, so the band does not shift phases
    if (wavelength < o.shortest_wavelength_m || wavelength > o.longest_wavelength_m) continue;
    const double amplitude = std::sqrt(2.0 * calcTrackPsd(spectrum, omega) * d_omega);
    z[k] = 0.5 * amplitude * std::polar(1.0, phi);
    dz[k] = std::complex<double>(0.0, omega) * z[k];
    ddz[k] = -omega * omega * z[k];
  }

  std::vector<std::vector<double>> values;
  for (std::vector<std::complex<double>>* spectrum_half : {&z, &dz, &ddz}) {
    std::vector<double> out(n);
    fftw_plan plan = fftw_plan_dft_c2r_1d(
        static_cast<int>(n), reinterpret_cast<fftw_complex*>(spectrum_half->data()), out.data(),
        FFTW_ESTIMATE);  // may overwrite its input: each half is used once
    fftw_execute(plan);
    fftw_destroy_plan(plan);
    values.push_back(std::move(out));
  }
  std::vector<ProfilePoint> nodes(n + 1);
  for (long k = 0; k <= n; ++k) {
    const long i = k % n;  // periodic: the last node repeats the first
    nodes[k] = {values[0][i], values[1][i], values[2][i]};
  }
  return TabulatedProfile(0.0, o.spacing_m, std::move(nodes));
}

}  // namespace railsim
