// Standard vertical track-irregularity spectra and random profiles synthesized from them.
//
// ORE/ERRI B176 (ERRI B176/DT 290, 1993; as quoted in the issue):
//   S(W) = A Wc^2 / ((W^2 + Wr^2) (W^2 + Wc^2)),  Wc = 0.8246 rad/m, Wr = 0.0206 rad/m,
//   A = 4.032e-7 m rad (low level), 1.080e-6 m rad (high level).
// S is taken as one-sided in m^2/(rad/m): the profile's variance is the integral of S over W > 0.
#pragma once

#include <string>
#include <vector>

#include "track/track_profile.h"

namespace railsim {

enum class TrackSpectrum { kOreB176Low, kOreB176High };

// Throws std::invalid_argument for an unknown name; names: "ore-b176-low", "ore-b176-high".
TrackSpectrum parseTrackSpectrum(const std::string& name);

// S(W) in m^2/(rad/m) at spatial angular frequency W in rad/m.
double calcTrackPsd(TrackSpectrum spectrum, double omega_rad_m);

struct ProfileSynthesis {
  double length_m = 10000.0;  // the profile is periodic over this length
  double spacing_m = 0.05;    // grid of the tabulated result
  double shortest_wavelength_m = 1.0;
  double longest_wavelength_m = 150.0;
  unsigned seed = 1;
};

// z(s) = sum_k a_k cos(W_k s + phi_k) over the grid's wave numbers W_k = 2 pi k / length inside
// the wavelength band, a_k = sqrt(2 S(W_k) dW), phases uniform from the seed; z, dz/ds, d2z/ds2
// by inverse FFT, tabulated on [0, length]. The same seed gives the same profile.
TabulatedProfile synthesizeTrackProfile(TrackSpectrum spectrum, const ProfileSynthesis& options);

}  // namespace railsim
