// What a study measures, per (run, speed): the RMS of the thesis's table quantities (carbody
// bounce, pitch, bending modes and support points; displacement and acceleration), the RMS of
// each damper's force, and the Welch PSD of the support points' accelerations.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "analysis/ride_comfort.h"
#include "analysis/spectrum.h"
#include "analysis/sperling.h"
#include "run/vehicle_layout.h"
#include "study/study_description.h"

namespace railsim {

// One column of the thesis's tables: a channel, shown in `unit` after multiplying by `factor`.
struct StudyQuantity {
  std::string label;    // "z_A", "theta_A", "G_1", "R", "F"
  std::string channel;  // displacement channel; the acceleration is channel + ".acc" or its pair
  std::string acceleration_channel;
  std::string unit, acceleration_unit;  // "mm" / "m/s^2", "mrad" / "rad/s^2"
  double factor = 1.0;                  // displacement channel unit -> unit
  bool support = false;                 // a support point (its acceleration PSD is recorded)
};

// The carbody: the first flexible body, else the heaviest free body; -1 without a free body.
int findCarbody(const VehicleDescription& vehicle);

// The table's quantities for a vehicle: its carbody (the first flexible body, else the heaviest
// free body) bounce, pitch and bending coordinates, then its support points, rear (smaller x)
// first; with two supports they are labelled R and F as in the thesis.
std::vector<StudyQuantity> findStudyQuantities(const VehicleLayout& layout);

// Per semi-active damper of a run in `plane` (a lateral one only with the lateral plane): the
// channel of its force in a controlled run (u_F) and that of the passive damper it replaces in the
// passive run (<element>.damper_force). A lateral damper has no passive channel (the element's
// lateral damper force is not recorded): empty, and it is left out of the mean force and its
// ratio (the thesis's, of the vertical dampers).
struct DamperChannels {
  std::string name;
  std::string controlled, passive;
};
std::vector<DamperChannels> findDamperChannels(const VehicleDescription& vehicle,
                                               Plane plane = Plane::kVertical);

// A carbody point where ride comfort is judged (EN 12299 measures on the floor above the bogies
// and at the centre): the rear support, the centre of mass, the front support, in that order. Its
// vertical acceleration is a sum over the carbody's coordinate accelerations, z'' + dx theta'' +
// sum_i Phi_i(x) G_i'' (the vertical model is linear in them), so that any point can be judged
// from a run's history.
// In a run with the lateral plane its lateral acceleration is likewise a sum, y'' + dx psi'' -
// dz phi'' (the layout's small-angle Jacobian at the point): R, F and the centre at the height of
// the carbody's secondary supports (the floor is not in the model: our choice), a model file's
// point at its own offset.
struct ComfortPoint {
  std::string label;  // "R", "centre", "F", or the support's channel name
  double dx_m = 0.0;  // from the carbody's centre of mass, forward
  std::vector<std::pair<std::string, double>> terms;  // coordinate acceleration channel, factor
  std::vector<std::pair<std::string, double>> lateral_terms;  // empty without the lateral plane
};
std::vector<ComfortPoint> findComfortPoints(const VehicleLayout& layout);

// What a run gives at a comfort point (analysis/ride_comfort.h), after the settling time: the
// Wb- and Wk-weighted RMS, EN 12299's mean comfort index (vertical part) with its class and
// Sperling's Wz (vertical, the study's method). mean_comfort.blocks is 0 when fewer than 5 s
// follow the settling time (no index); sperling_wz is empty when the record after it does not
// cover Sperling's band (canCalcSperling).
// With the lateral plane also the lateral direction's: the Wd-weighted RMS, Sperling's lateral Wz
// and EN 12299's index with its lateral term (mean_comfort_full; the longitudinal one left out).
struct ComfortSummary {
  double wb_rms_m_s2 = 0.0, wk_rms_m_s2 = 0.0;
  MeanComfort mean_comfort;
  std::optional<double> sperling_wz;
  std::optional<double> wd_rms_m_s2;  // none without the lateral plane
  MeanComfort mean_comfort_full;      // blocks 0: none
  std::optional<double> sperling_wz_lateral;
};

struct RunSummary {
  std::vector<double> displacement_rms, acceleration_rms;  // per quantity, in its unit
  std::vector<double> damper_force_rms;                    // per damper, N
  std::vector<bool> damper_in_mean;  // per damper: has a passive counterpart (calcMeanDamperForce)
  std::vector<Spectrum> support_psd;                       // per support quantity, (m/s^2)^2/Hz
  std::vector<Spectrum> lateral_psd;  // with the lateral plane: per comfort point, its lateral acc.
  std::vector<ComfortSummary> comfort;                     // per comfort point
  std::vector<std::string> notes;                          // what the run was
  double wall_s = 0.0;                                     // simulation's wall time
  double output_wall_s = 0.0;                              // writing its history
};

// RMS over [settle, end] of every quantity and damper force of `history`. Throws
// SimulationError for a non-finite value (a run that went wrong is not a result).
RunSummary summarizeRun(const TimeHistory& history, const std::vector<StudyQuantity>& quantities,
                        const std::vector<DamperChannels>& dampers,
                        const std::vector<ComfortPoint>& comfort_points, bool controlled,
                        const StudyDescription& study);

// Mean over the dampers with a passive counterpart (the vertical ones) of the RMS force.
double calcMeanDamperForce(const RunSummary& summary);

struct StudyResults {
  StudyDescription study;
  std::vector<StudyQuantity> quantities;
  std::vector<DamperChannels> dampers;
  std::vector<ComfortPoint> comfort_points;
  std::vector<std::vector<RunSummary>> runs;  // runs[run][speed], study.runs' order
  double wall_s = 0.0;
};

// Ratio of a run's mean damper force RMS, averaged over the speeds, to the passive run's (the
// thesis's 3.13 for SkyHook on configuration 1). 0 when the vehicle has no semi-active damper.
double calcForceRatio(const StudyResults& results, size_t run);

// Mean over the speeds of the variation % of a quantity's acceleration RMS.
double meanAccelerationVariation(const StudyResults& results, size_t run, size_t quantity);

// Where a controlled run's support-point accelerations (the sum of their PSDs) are below the
// passive run's: the largest reduction below 40 Hz, and the contiguous band around it where the
// ratio of the PSDs, each averaged over 5 bins, stays below 1 (the thesis's "effective region",
// Figs. 5.3, 5.9). All zero without support points.
struct EffectiveBand {
  double peak_Hz = 0.0, reduction_percent = 0.0;  // 100 (1 - controlled / passive) at the peak
  double low_Hz = 0.0, high_Hz = 0.0;
};
EffectiveBand findEffectiveBand(const RunSummary& passive, const RunSummary& controlled);

}  // namespace railsim
