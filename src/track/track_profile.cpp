#include "track/track_profile.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace railsim {

HarmonicProfile::HarmonicProfile(double wavelength_m, double amplitude_m)
    : wave_number_rad_m_(2.0 * M_PI / wavelength_m), amplitude_m_(amplitude_m) {
  if (!(wavelength_m > 0.0)) throw std::invalid_argument("wavelength must be > 0");
}

ProfilePoint HarmonicProfile::calcAt(double s_m) const {
  const double k = wave_number_rad_m_, phase = k * s_m;
  return {amplitude_m_ * std::sin(phase), amplitude_m_ * k * std::cos(phase),
          -amplitude_m_ * k * k * std::sin(phase)};
}

SumOfSinesProfile::SumOfSinesProfile(std::vector<Component> components)
    : components_(std::move(components)) {
  for (const Component& c : components_)
    if (!(c.wavelength_m > 0.0)) throw std::invalid_argument("wavelength must be > 0");
}

SumOfSinesProfile SumOfSinesProfile::makeBroadband(double longest_m, double shortest_m, int count,
                                                   double amplitude_m) {
  std::vector<Component> components;
  for (int k = 0; k < count; ++k) {
    const double fraction = count > 1 ? static_cast<double>(k) / (count - 1) : 0.0;
    const double wavelength = longest_m * std::pow(shortest_m / longest_m, fraction);
    // Golden-angle phases: spread, reproducible, no random generator needed.
    components.push_back({wavelength, amplitude_m * wavelength / longest_m, 2.399963 * k});
  }
  return SumOfSinesProfile(std::move(components));
}

ProfilePoint SumOfSinesProfile::calcAt(double s_m) const {
  ProfilePoint p;
  for (const Component& c : components_) {
    const double k = 2.0 * M_PI / c.wavelength_m, phase = k * s_m + c.phase_rad;
    const double sine = std::sin(phase), cosine = std::cos(phase);
    p.z_m += c.amplitude_m * sine;
    p.slope += c.amplitude_m * k * cosine;
    p.curvature_per_m -= c.amplitude_m * k * k * sine;
  }
  return p;
}

StepProfile::StepProfile(double height_m, double ramp_length_m, double start_m)
    : height_m_(height_m), ramp_length_m_(ramp_length_m), start_m_(start_m) {
  if (!(ramp_length_m > 0.0)) throw std::invalid_argument("step ramp length must be > 0");
}

ProfilePoint StepProfile::calcAt(double s_m) const {
  const double scale = 2.0 / ramp_length_m_;
  const double x = scale * (s_m - start_m_ - 0.5 * ramp_length_m_);
  const double slope = height_m_ * scale / std::sqrt(M_PI) * std::exp(-x * x);  // dz/ds
  return {0.5 * height_m_ * (1.0 + std::erf(x)), slope, -2.0 * x * scale * slope};
}

PeriodicProfile::PeriodicProfile(std::shared_ptr<const TrackProfile> source, double start_m,
                                 double period_m)
    : source_(std::move(source)), start_m_(start_m), period_m_(period_m) {
  if (!source_ || !(period_m > 0.0))
    throw std::invalid_argument("a periodic profile needs a profile and a period > 0");
}

ProfilePoint PeriodicProfile::calcAt(double s_m) const {
  double offset = std::fmod(s_m - start_m_, period_m_);
  if (offset < 0.0) offset += period_m_;
  return source_->calcAt(start_m_ + offset);
}

FadeInProfile::FadeInProfile(std::shared_ptr<const TrackProfile> source, double start_m,
                             double length_m)
    : source_(std::move(source)), start_m_(start_m), length_m_(length_m) {
  if (!source_ || !(length_m > 0.0))
    throw std::invalid_argument("a fade-in needs a profile and a length > 0");
}

ProfilePoint FadeInProfile::calcAt(double s_m) const {
  if (s_m <= start_m_) return {};
  const ProfilePoint p = source_->calcAt(s_m);
  const double x = (s_m - start_m_) / length_m_;
  if (x >= 1.0) return p;
  // w and its derivatives with respect to s.
  const double w = x * x * x * (10.0 + x * (-15.0 + 6.0 * x));
  const double dw = 30.0 * x * x * (1.0 - x) * (1.0 - x) / length_m_;
  const double ddw = 60.0 * x * (1.0 - x) * (1.0 - 2.0 * x) / (length_m_ * length_m_);
  return {w * p.z_m, dw * p.z_m + w * p.slope,
          ddw * p.z_m + 2.0 * dw * p.slope + w * p.curvature_per_m};
}

TabulatedProfile::TabulatedProfile(const TrackProfile& source, double start_m, double end_m,
                                   double spacing_m)
    : start_m_(start_m), spacing_m_(spacing_m) {
  if (!(spacing_m > 0.0) || !(end_m > start_m))
    throw std::invalid_argument("tabulated profile needs spacing > 0 and end > start");
  const long n = static_cast<long>(std::ceil((end_m - start_m) / spacing_m));
  for (long k = 0; k <= n; ++k) nodes_.push_back(source.calcAt(start_m + k * spacing_m));
}

TabulatedProfile::TabulatedProfile(double start_m, double spacing_m,
                                   std::vector<ProfilePoint> nodes)
    : start_m_(start_m), spacing_m_(spacing_m), nodes_(std::move(nodes)) {
  if (!(spacing_m > 0.0) || nodes_.size() < 2)
    throw std::invalid_argument("tabulated profile needs spacing > 0 and two nodes");
}

ProfilePoint TabulatedProfile::calcAt(double s_m) const {
  const double x = (s_m - start_m_) / spacing_m_;
  const long last = static_cast<long>(nodes_.size()) - 1;
  // Within a rounding error of the ends (e.g. a period's end computed as spacing * n) still inside.
  constexpr double kEdge = 1e-9;
  if (x < -kEdge) return {nodes_.front().z_m, 0.0, 0.0};
  if (x > last + kEdge) return {nodes_.back().z_m, 0.0, 0.0};
  const long k = std::clamp(static_cast<long>(x), 0L, last - 1);
  const double u = x - k, h = spacing_m_;
  const ProfilePoint& a = nodes_[k];
  const ProfilePoint& b = nodes_[k + 1];
  // Quintic in u through value, slope and curvature at both nodes (scaled to u).
  const double p0 = a.z_m, p1 = a.slope * h, p2 = a.curvature_per_m * h * h;
  const double q0 = b.z_m, q1 = b.slope * h, q2 = b.curvature_per_m * h * h;
  const double c3 = 10 * (q0 - p0) - 6 * p1 - 4 * q1 - 1.5 * p2 + 0.5 * q2;
  const double c4 = -15 * (q0 - p0) + 8 * p1 + 7 * q1 + 1.5 * p2 - q2;
  const double c5 = 6 * (q0 - p0) - 3 * p1 - 3 * q1 - 0.5 * p2 + 0.5 * q2;
  const double c2 = 0.5 * p2;
  const double z = p0 + u * (p1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
  const double dz = p1 + u * (2 * c2 + u * (3 * c3 + u * (4 * c4 + u * 5 * c5)));
  const double ddz = 2 * c2 + u * (6 * c3 + u * (12 * c4 + u * 20 * c5));
  return {z, dz / h, ddz / (h * h)};
}

std::vector<double> calcWheelsetOffsets(const VehicleDescription& vehicle) {
  std::vector<double> x;
  for (const Body& body : vehicle.bodies)
    if (body.role == BodyRole::kWheelset) x.push_back(body.com_position_m[0]);
  if (x.empty()) return x;
  const double rear = *std::min_element(x.begin(), x.end());
  for (double& p : x) p -= rear;
  return x;
}

ProfileExcitation::ProfileExcitation(std::shared_ptr<const TrackProfile> profile, double speed_m_s,
                                     std::vector<double> offsets_m, double front_start_m)
    : profile_(std::move(profile)), speed_m_s_(speed_m_s) {
  const double front =
      offsets_m.empty() ? 0.0 : *std::max_element(offsets_m.begin(), offsets_m.end());
  for (double p : offsets_m) start_m_.push_back(front_start_m - (front - p));
}

WheelsetMotion ProfileExcitation::calcMotion(int wheelset, double time_s) const {
  const ProfilePoint p = profile_->calcAt(start_m_[wheelset] + speed_m_s_ * time_s);
  return {p.z_m, speed_m_s_ * p.slope, speed_m_s_ * speed_m_s_ * p.curvature_per_m};
}

}  // namespace railsim
