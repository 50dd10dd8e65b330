#include "analysis/frequency_sweeps.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "analysis/frequency_response.h"
#include "track/track_profile.h"

namespace railsim {

FrequencySweep calcFrequencySweep(const StateSpaceModel& model, const VehicleDescription& vehicle,
                                  const std::vector<SweepPoint>& points) {
  FrequencySweep sweep;
  for (const Coordinate& c : model.getFreeCoordinates()) sweep.channels.push_back(c.name);
  const std::vector<SupportPoint>& supports = model.getLayout().getSupportPoints();
  for (const SupportPoint& p : supports)
    sweep.channels.push_back(vehicle.elements[p.element].name + (p.upper ? ".upper" : ".lower") +
                             ".z");
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  const int n_c = static_cast<int>(offsets.size()), n_f = model.getNumFree();
  for (const SweepPoint& point : points) {
    const double f = point.speed_m_s / point.wavelength_m;
    // Wheelset k at distance p_k ahead of the rear one (thesis eq. 3.3.11, unit amplitude), each
    // input relative to the reference, the rear wheelset's z = sin(W t): the response is then the
    // ratio H, x = |H| sin(W t + arg H), and not the phasor against a cosine (a sine is -j there).
    const std::complex<double> reference =
        calcHarmonicWheelsetPhasors({0.0}, point.wavelength_m, 1.0)(0);
    const Eigen::VectorXcd z =
        calcHarmonicWheelsetPhasors(offsets, point.wavelength_m, 1.0) / reference;
    const Eigen::VectorXcd v0 = calcHarmonicResponse(model, 2 * M_PI * f, z);
    Eigen::VectorXcd x(n_c + n_f);
    x << z, v0.segment(model.displacementOffset(), n_f);
    std::vector<std::complex<double>> row(x.data() + n_c, x.data() + n_c + n_f);
    for (const SupportPoint& p : supports)
      row.push_back(model.getEndJacobian(p.element, p.upper).cast<std::complex<double>>().dot(x));
    sweep.frequency_Hz.push_back(f);
    sweep.points.push_back(point);
    sweep.response.push_back(std::move(row));
  }
  return sweep;
}

HarmonicInput parseHarmonicInput(const std::string& name) {
  if (name == "vertical") return HarmonicInput::kVertical;
  if (name == "cross-level") return HarmonicInput::kCrossLevel;
  if (name == "alignment") return HarmonicInput::kAlignment;
  throw std::invalid_argument("expected vertical, cross-level or alignment, got \"" + name + "\"");
}

FrequencySweep calcFrequencySweep(const LinearModel& model, const std::vector<SweepPoint>& points,
                                  HarmonicInput input) {
  const VehicleLayout& layout = model.getLayout();
  const VehicleDescription& vehicle = layout.getVehicle();
  const bool lateral = layout.getPlane() != Plane::kVertical;
  FrequencySweep sweep;
  for (const Coordinate& c : layout.getFreeCoordinates()) sweep.channels.push_back(c.name);
  const std::vector<SupportPoint>& supports = layout.getSupportPoints();
  for (int axis : lateral ? std::vector<int>{2, 1} : std::vector<int>{2})
    for (const SupportPoint& p : supports)
      sweep.channels.push_back(vehicle.elements[p.element].name + (p.upper ? ".upper" : ".lower") +
                               (axis == 2 ? ".z" : ".y"));
  const std::vector<Coordinate>& constrained = layout.getConstrainedCoordinates();
  const std::vector<int>& wheelsets = layout.getWheelsets();
  const auto wheelsetOf = [&](int body) {
    return static_cast<int>(std::find(wheelsets.begin(), wheelsets.end(), body) -
                            wheelsets.begin());
  };
  const Coordinate::Kind driven = input == HarmonicInput::kVertical
                                      ? Coordinate::Kind::kWheelsetBounce
                                      : Coordinate::Kind::kWheelsetRoll;
  // The alignment has its own inputs after u = {x_C'; x_C}; the others drive constrained ones.
  bool has_input = false;
  if (input == HarmonicInput::kAlignment)
    has_input = model.getNumInputs() > 2 * static_cast<int>(constrained.size());
  else
    for (const Coordinate& c : constrained) has_input = has_input || c.kind == driven;
  if (!has_input)
    throw std::invalid_argument(std::string("the ") + getPlaneName(layout.getPlane()) +
                                " plane has no " +
                                (input == HarmonicInput::kVertical     ? "vertical profile"
                                 : input == HarmonicInput::kCrossLevel ? "cross-level"
                                                                       : "alignment") +
                                " input");
  const std::vector<double> offsets = calcWheelsetOffsets(vehicle);
  const int n_c = static_cast<int>(constrained.size()), n_f = model.getNumFree();
  const int n = model.getNumStates(), n_u = model.getNumInputs();
  for (const SweepPoint& point : points) {
    const double f = point.speed_m_s / point.wavelength_m;
    const std::complex<double> jw(0.0, 2 * M_PI * f);
    // As the vertical sweep: each input relative to the reference's z = sin(W t).
    const std::complex<double> reference =
        calcHarmonicWheelsetPhasors({0.0}, point.wavelength_m, 1.0)(0);
    const Eigen::VectorXcd z =
        calcHarmonicWheelsetPhasors(offsets, point.wavelength_m, 1.0) / reference;
    Eigen::VectorXcd x_c = Eigen::VectorXcd::Zero(n_c), u = Eigen::VectorXcd::Zero(n_u);
    if (input != HarmonicInput::kAlignment) {
      for (int k = 0; k < n_c; ++k)
        if (constrained[k].kind == driven) x_c(k) = z(wheelsetOf(constrained[k].body));
    } else {
      for (int k = 2 * n_c; k < n_u; ++k) u(k) = z(k - 2 * n_c);
    }
    u.head(n_c) = jw * x_c;
    u.segment(n_c, n_c) = x_c;
    const Eigen::MatrixXcd lhs = jw * Eigen::MatrixXcd::Identity(n, n) -
                                 model.calcA(point.speed_m_s).cast<std::complex<double>>();
    const Eigen::VectorXcd v0 =
        lhs.partialPivLu().solve(model.calcB(point.speed_m_s).cast<std::complex<double>>() * u);
    Eigen::VectorXcd x(n_c + n_f);
    x << x_c, v0.segment(n_f, n_f);
    std::vector<std::complex<double>> row(x.data() + n_c, x.data() + n_c + n_f);
    for (int axis : lateral ? std::vector<int>{2, 1} : std::vector<int>{2})
      for (const SupportPoint& p : supports) {
        const std::vector<double>& jacobian = layout.getEnd(p.element, p.upper).jacobian[axis];
        std::complex<double> value = 0.0;
        for (int k = 0; k < n_c + n_f; ++k) value += jacobian[k] * x(k);
        row.push_back(value);
      }
    sweep.frequency_Hz.push_back(f);
    sweep.points.push_back(point);
    sweep.response.push_back(std::move(row));
  }
  return sweep;
}

namespace {

std::vector<double> spaceEvenly(double from, double to, int n) {
  std::vector<double> values;
  for (int k = 0; k < n; ++k) values.push_back(n > 1 ? from + (to - from) * k / (n - 1) : from);
  return values;
}

}  // namespace

std::vector<SweepPoint> makeSpeedSweep(double wavelength_m, double f_min_Hz, double f_max_Hz,
                                       int n) {
  std::vector<SweepPoint> points;
  for (double f : spaceEvenly(f_min_Hz, f_max_Hz, n))
    points.push_back({f * wavelength_m, wavelength_m});
  return points;
}

std::vector<SweepPoint> makeWavelengthSweep(double speed_m_s, double f_min_Hz, double f_max_Hz,
                                            int n) {
  std::vector<SweepPoint> points;
  for (double f : spaceEvenly(f_min_Hz, f_max_Hz, n)) points.push_back({speed_m_s, speed_m_s / f});
  return points;
}

double calcBogieSpacing(const VehicleDescription& vehicle) {
  const std::set<int> bogies = vehicle.findBogies();
  if (bogies.size() < 2) return 0.0;
  double lo = INFINITY, hi = -INFINITY;
  for (int b : bogies) {
    lo = std::min(lo, vehicle.bodies[b].com_position_m[0]);
    hi = std::max(hi, vehicle.bodies[b].com_position_m[0]);
  }
  return hi - lo;
}

std::complex<double> calcAirSpringStiffness(const SuspensionElement& air, double omega_rad_s) {
  const std::complex<double> damper(0.0, omega_rad_s * air.damping_N_s_per_m);
  return air.stiffness_N_per_m +
         air.upper_stiffness_N_per_m * (air.lower_stiffness_N_per_m + damper) /
             (air.lower_stiffness_N_per_m + air.upper_stiffness_N_per_m + damper);
}

double calcAirSpringEquivalentDamping(const SuspensionElement& air, double omega_rad_s) {
  if (omega_rad_s > 0.0) return calcAirSpringStiffness(air, omega_rad_s).imag() / omega_rad_s;
  const double k_u = air.upper_stiffness_N_per_m, k_l = air.lower_stiffness_N_per_m;
  return k_u * k_u * air.damping_N_s_per_m / ((k_u + k_l) * (k_u + k_l));
}

}  // namespace railsim
