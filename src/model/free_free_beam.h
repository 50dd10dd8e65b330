// Bending modes of a uniform free-free Euler-Bernoulli beam (thesis section 3.1, appendix 7.1).
//
// EJ w'''' = -lambda w_tt with zero shear and moment at both ends gives the mode shapes
//   Phi_i(x) = cos(g x) + cosh(g x) + K_i (sin(g x) + sinh(g x)),
//   K_i = (sin(gL) + sinh(gL)) / (cos(gL) - cosh(gL)),
// where g L is the i-th non-zero root of cosh(gL) cos(gL) = 1 and omega_i^2 = EJ g^4 / lambda.
#pragma once

namespace railsim {

// The i-th non-zero root (i >= 1) of cosh(x) cos(x) = 1; it lies in (i pi, (i+1) pi).
// Throws std::invalid_argument for i < 1.
double calcFreeFreeRoot(int i);

// Phi at the position x_over_L in [0, 1] along the beam, for the root gamma_L. Evaluated in a form
// that avoids the cancellation of cosh and K sinh for the higher modes.
double calcFreeFreeModeShape(double gamma_L, double x_over_L);

// Modal mass lambda * integral_0^L Phi^2 dx by composite Simpson integration over `intervals`
// (even) sub-intervals. The exact value for this normalisation is lambda * L.
double calcFreeFreeModalMass(double gamma_L, double length_m, double linear_density_kg_m,
                             int intervals = 2000);

// omega = (gL)^2 sqrt(EJ / (lambda L^4)), in rad/s.
double calcFreeFreeAngularFrequency(double gamma_L, double length_m, double linear_density_kg_m,
                                    double bending_stiffness_N_m2);

}  // namespace railsim
