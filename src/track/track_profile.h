// Vertical track irregularity as a function of distance along the track, and the wheelset
// excitation it produces at a given speed: each wheelset sees the profile at its own distance
// ahead of the rear one (thesis eq. 3.3.10), with z' = v dz/ds and z'' = v^2 d2z/ds2.
#pragma once

#include <memory>
#include <vector>

#include "model/vehicle_description.h"
#include "track/wheelset_excitation.h"

namespace railsim {

struct ProfilePoint {
  double z_m = 0.0;
  double slope = 0.0;            // dz/ds
  double curvature_per_m = 0.0;  // d2z/ds2
};

class TrackProfile {
 public:
  virtual ~TrackProfile() = default;
  virtual ProfilePoint calcAt(double s_m) const = 0;
};

// z = amplitude sin(2 pi s / wavelength).
class HarmonicProfile : public TrackProfile {
 public:
  HarmonicProfile(double wavelength_m, double amplitude_m);
  ProfilePoint calcAt(double s_m) const override;

 private:
  double wave_number_rad_m_, amplitude_m_;
};

// A sum of sines, z = sum_k a_k sin(2 pi s / lambda_k + phi_k): a broadband but deterministic
// input (benchmarks, engine comparisons) until the standard random spectra arrive.
class SumOfSinesProfile : public TrackProfile {
 public:
  struct Component {
    double wavelength_m, amplitude_m, phase_rad;
  };
  explicit SumOfSinesProfile(std::vector<Component> components);
  // `count` components with wavelengths spaced logarithmically from `longest` to `shortest`,
  // amplitudes proportional to the wavelength (a falling spectrum, as real track has) scaled so the
  // largest is `amplitude`, and phases from a fixed sequence.
  static SumOfSinesProfile makeBroadband(double longest_m, double shortest_m, int count,
                                         double amplitude_m);
  ProfilePoint calcAt(double s_m) const override;

 private:
  std::vector<Component> components_;
};

// Another profile sampled on a uniform grid (z, dz/ds, d2z/ds2 at each node) and evaluated by
// quintic Hermite interpolation, which matches value, slope and curvature at both ends of each
// interval: cheap to evaluate whatever the source, and the form random and measured profiles take.
// Outside the grid the end values are held.
class TabulatedProfile : public TrackProfile {
 public:
  TabulatedProfile(const TrackProfile& source, double start_m, double end_m, double spacing_m);
  // From nodes already computed: node k at start + k spacing. Throws for fewer than 2 nodes.
  TabulatedProfile(double start_m, double spacing_m, std::vector<ProfilePoint> nodes);
  ProfilePoint calcAt(double s_m) const override;
  double getStart() const { return start_m_; }
  double getEnd() const { return start_m_ + spacing_m_ * static_cast<double>(nodes_.size() - 1); }

 private:
  double start_m_, spacing_m_;
  std::vector<ProfilePoint> nodes_;
};

// A rise of `height` centred at distance `start + ramp_length / 2`, smoothed by a Gaussian:
// z = h (1 + erf(2 (s - s_mid) / ramp_length)) / 2, which climbs from 8 % to 92 % of the height
// over the ramp length. Every derivative is continuous, so neither engine's interpolation meets
// a kink; 3 ramp lengths before the middle the profile is flat to 1e-20 of the height.
class StepProfile : public TrackProfile {
 public:
  StepProfile(double height_m, double ramp_length_m, double start_m);
  ProfilePoint calcAt(double s_m) const override;

 private:
  double height_m_, ramp_length_m_, start_m_;
};

// Another profile repeated with period `period_m`: s is taken modulo the period, counted from
// `start_m`. For profiles that are periodic already (synthesized ones), so that a run of any length
// sees the same track, going round it again after one period.
class PeriodicProfile : public TrackProfile {
 public:
  // Throws std::invalid_argument for a period that is not positive or a null source.
  PeriodicProfile(std::shared_ptr<const TrackProfile> source, double start_m, double period_m);
  ProfilePoint calcAt(double s_m) const override;

 private:
  std::shared_ptr<const TrackProfile> source_;
  double start_m_, period_m_;
};

// Another profile faded in over [start, start + length] by the quintic smoothstep
// w(x) = 10 x^3 - 15 x^4 + 6 x^5, x = (s - start) / length, whose slope and curvature vanish at
// both ends: level track before `start`, the source after the fade, continuous z, z', z''.
// A run whose wheelsets all start before `start` begins at rest on level track, without the
// start-up transient of a profile that is already away from zero under the wheels.
class FadeInProfile : public TrackProfile {
 public:
  // Throws std::invalid_argument for a length that is not positive or a null source.
  FadeInProfile(std::shared_ptr<const TrackProfile> source, double start_m, double length_m);
  ProfilePoint calcAt(double s_m) const override;

 private:
  std::shared_ptr<const TrackProfile> source_;
  double start_m_, length_m_;
};

// Distance of each wheelset (in the model's constrained-coordinate order) ahead of the rearmost
// one: 0, 2b, 2a, 2(a+b) for the thesis's vehicles.
std::vector<double> calcWheelsetOffsets(const VehicleDescription& vehicle);

// The front wheelset is at distance `front_start` of the profile at t = 0; wheelset k is at
// s = front_start - (p_front - p_k) + v t.
class ProfileExcitation : public WheelsetExcitation {
 public:
  ProfileExcitation(std::shared_ptr<const TrackProfile> profile, double speed_m_s,
                    std::vector<double> offsets_m, double front_start_m = 0.0);
  WheelsetMotion calcMotion(int wheelset, double time_s) const override;
  // Each wheelset's distance along the profile at t = 0.
  const std::vector<double>& getStartPositions() const { return start_m_; }
  double getSpeed() const { return speed_m_s_; }

 private:
  std::shared_ptr<const TrackProfile> profile_;
  double speed_m_s_;
  std::vector<double> start_m_;  // per wheelset, distance at t = 0
};

}  // namespace railsim
