// Steady-state response of the state-space model to a harmonic track (thesis eq. 3.3.12, 3.4.19):
// (j W I - A) v0 = B_C u0, with u0 = {j W z0; z0} and z0 the wheelsets' phasors.
// Phasors follow x(t) = Re(X e^{j W t}).
#pragma once

#include <Eigen/Dense>
#include <vector>

#include "statespace/state_space_model.h"

namespace railsim {

// Wheelset phasors of z = amplitude sin(2 pi s / wavelength) for wheelsets at distances
// `start_m` along the profile at t = 0 (ProfileExcitation's convention, speed v: s = start + v t).
Eigen::VectorXcd calcHarmonicWheelsetPhasors(const std::vector<double>& start_m,
                                             double wavelength_m, double amplitude_m);

// The complex state v0 = {x_F'; x_F; y} at angular frequency `omega_rad_s`.
Eigen::VectorXcd calcHarmonicResponse(const StateSpaceModel& model, double omega_rad_s,
                                      const Eigen::VectorXcd& wheelset_phasors);

// Least-squares phasor of a sinusoid of known angular frequency (plus an offset) through samples
// (t_k, x_k): x ~ Re(X e^{j W t}) + c.
std::complex<double> fitPhasor(const std::vector<double>& t, const std::vector<double>& x,
                               double omega_rad_s);

}  // namespace railsim
