// The frequency-domain studies of thesis sections 3.3.3 and 3.4.5 built on calcHarmonicResponse:
// track-to-vehicle frequency responses along a sweep (fixed speed with the wavelength varied,
// Fig. 3.9; fixed wavelength with the speed varied, Fig. 3.10, 3.21), the critical-velocity map
// (Fig. 3.8, 3.20) and the Nishimura air spring's own response (eq. 3.4.5, Fig. 3.16, 3.17).
#pragma once

#include <complex>
#include <string>
#include <vector>

#include "model/vehicle_description.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"

namespace railsim {

struct SweepPoint {
  double speed_m_s;
  double wavelength_m;
};

// Per point: the response of every free coordinate and of every support point to a unit-amplitude
// harmonic track (per metre of track amplitude), with the wheelbase phase delays. Each response is
// a ratio H to the rear wheelset's input: its z = sin(W t) gives x = |H| sin(W t + arg H).
struct FrequencySweep {
  std::vector<std::string> channels;  // free coordinates, then "<element>.<end>.z"
  std::vector<double> frequency_Hz;
  std::vector<SweepPoint> points;
  std::vector<std::vector<std::complex<double>>> response;  // [point][channel]
};

FrequencySweep calcFrequencySweep(const StateSpaceModel& model, const VehicleDescription& vehicle,
                                  const std::vector<SweepPoint>& points);

// The same for any plane's linear model (lateral, 3d) and one harmonic track component: the
// vertical profile (each wheelset's bounce), the cross-level (each wheelset's roll, per radian)
// or the alignment (y_a under each wheelset), (j W I - A(V)) v0 = B(V) u0 with
// u0 = {j W x_C0; x_C0; y_a0}. Channels: the free coordinates, then the support points' "<...>.z"
// and, with the lateral plane, their ".y". A component the model has no input for (the alignment
// in the vertical plane, the vertical profile in the lateral plane) throws std::invalid_argument.
enum class HarmonicInput { kVertical, kCrossLevel, kAlignment };
HarmonicInput parseHarmonicInput(
    const std::string& name);  // "vertical", "cross-level", "alignment"
FrequencySweep calcFrequencySweep(const LinearModel& model, const std::vector<SweepPoint>& points,
                                  HarmonicInput input);

// n points with the frequency spaced evenly from f_min to f_max at a fixed speed (wavelength
// v / f) or at a fixed wavelength (speed f lambda).
std::vector<SweepPoint> makeSpeedSweep(double wavelength_m, double f_min_Hz, double f_max_Hz,
                                       int n);
std::vector<SweepPoint> makeWavelengthSweep(double speed_m_s, double f_min_Hz, double f_max_Hz,
                                            int n);

// Distance between the outermost bogie centres (2a for the thesis's vehicles); 0 with fewer than
// two bogies (free bodies joined to wheelsets).
double calcBogieSpacing(const VehicleDescription& vehicle);

// The Nishimura air spring's dynamic stiffness H(W) = F / dL magnitude (eq. 3.4.3-3.4.4):
// H = k + k_U (k_L + j W c) / (k_L + k_U + j W c); k_eq = Re H, c_eq = Im H / W.
std::complex<double> calcAirSpringStiffness(const SuspensionElement& air, double omega_rad_s);
// c_eq = Im H / W, with its limit k_U^2 c / (k_U + k_L)^2 at W = 0.
double calcAirSpringEquivalentDamping(const SuspensionElement& air, double omega_rad_s);

}  // namespace railsim
