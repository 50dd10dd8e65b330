#include "analysis/modal_analysis.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

namespace railsim {
namespace {

double wrapDegrees(double degrees) {
  while (degrees > 180.0) degrees -= 360.0;
  while (degrees <= -180.0) degrees += 360.0;
  return degrees;
}

std::string nameMode(const Mode& mode, const std::vector<Coordinate>& free,
                     const VehicleDescription& vehicle, const std::set<int>& bogies) {
  const Coordinate& c = free[mode.dominant];
  const bool is_bogie = bogies.count(c.body) > 0;
  const std::string& body_name = vehicle.bodies[c.body].name;
  switch (c.kind) {
    case Coordinate::Kind::kBending:
      return "bending " + std::to_string(c.mode + 1);
    case Coordinate::Kind::kPitch:
      return is_bogie ? "bogie pitch (" + body_name + ")" : body_name + " pitch";
    // The lateral plane's: the dominant body and its motion (a wheelset's yaw is its hunting).
    case Coordinate::Kind::kLateral:
      return body_name + " lateral";
    case Coordinate::Kind::kRoll:
      return body_name + " roll";
    case Coordinate::Kind::kYaw:
      return body_name + " yaw";
    case Coordinate::Kind::kBounce:
      break;
    case Coordinate::Kind::kWheelsetBounce:
    case Coordinate::Kind::kWheelsetRoll:
      throw std::logic_error("a mode dominated by a constrained coordinate");
  }
  if (!is_bogie) return body_name + " bounce";
  // Bogie bounce: in phase when every bogie's bounce moves within 90 degrees of the dominant one.
  if (bogies.size() < 2) return "bogie bounce";
  bool in_phase = true;
  for (size_t k = 0; k < free.size(); ++k)
    if (free[k].kind == Coordinate::Kind::kBounce && bogies.count(free[k].body) &&
        std::abs(mode.phase_deg[k]) > 90.0)
      in_phase = false;
  return in_phase ? "in-phase bogie bounce" : "counter-phase bogie bounce";
}

// A real mode carried by the air-spring states: their relaxation, in or out of phase.
std::string nameAirSpringMode(const Eigen::VectorXcd& y) {
  if (y.size() < 2) return "air-spring relaxation";
  Eigen::Index dominant = 0;
  y.cwiseAbs().maxCoeff(&dominant);
  for (Eigen::Index k = 0; k < y.size(); ++k)
    if ((y(k) / y(dominant)).real() < 0.0) return "counter-phase air-spring relaxation";
  return "in-phase air-spring relaxation";
}

// Eigenvalues this close (relative to |lambda|) are taken as one repeated eigenvalue: the solver's
// basis of its eigenspace is arbitrary, e.g. mixing the two identical bogies' pitch.
constexpr double kRepeatedTolerance = 1e-7;

// Within each repeated eigenvalue (Im >= 0) of `values`, replaces the solver's eigenvectors by the
// combinations that each move one coordinate of the cluster's k most independent ones and leave
// the other k-1 at rest. `weight` scales the rows of the displacement part (sqrt of inertia) so
// that the choice compares kinetic-energy shares. A cluster whose combinations would not be
// eigenvectors of `a` to 1e-8 (nearly defective, or two close but distinct eigenvalues) keeps the
// solver's vectors. Returns, per eigenvalue, the index of the first eigenvalue of its cluster.
std::vector<int> localizeRepeatedModes(const Eigen::MatrixXd& a, const Eigen::VectorXcd& values,
                                       Eigen::MatrixXcd& vectors, int offset,
                                       const Eigen::VectorXd& weight) {
  const double scale = values.cwiseAbs().maxCoeff();
  std::vector<int> cluster_of(values.size(), -1);
  for (int j = 0; j < values.size(); ++j) {
    if (cluster_of[j] >= 0) continue;
    std::vector<int> cluster{j};
    for (int i = j + 1; i < values.size(); ++i)
      if (cluster_of[i] < 0 &&
          std::abs(values(i) - values(j)) <= kRepeatedTolerance * std::abs(values(j)))
        cluster.push_back(i);
    for (int i : cluster) cluster_of[i] = j;
    const int k = static_cast<int>(cluster.size());
    if (k < 2 || values(j).imag() < -1e-12 * scale) continue;
    Eigen::MatrixXcd basis(vectors.rows(), k);
    for (int c = 0; c < k; ++c) basis.col(c) = vectors.col(cluster[c]);
    // Pivoted QR of the weighted displacement rows picks the k most independent coordinates.
    const Eigen::MatrixXcd rows =
        (weight.asDiagonal() * basis.middleRows(offset, weight.size())).transpose();
    Eigen::ColPivHouseholderQR<Eigen::MatrixXcd> qr(rows.rows(), rows.cols());
    qr.setThreshold(1e-8);
    qr.compute(rows);
    if (qr.rank() < k) continue;
    Eigen::MatrixXcd pivot_rows(k, k);
    for (int c = 0; c < k; ++c)
      pivot_rows.row(c) = basis.row(offset + qr.colsPermutation().indices()(c));
    // localized = basis * pivot_rows^-1, i.e. the identity on the pivot rows.
    const Eigen::MatrixXcd localized =
        pivot_rows.transpose().partialPivLu().solve(basis.transpose()).transpose();
    const Eigen::MatrixXcd residual = a * localized - values(j) * localized;
    if (residual.norm() > 1e-8 * a.norm() * localized.norm()) continue;
    for (int c = 0; c < k; ++c) vectors.col(cluster[c]) = localized.col(c);
  }
  return cluster_of;
}

// The modes of `a` over v = {x_F'; x_F; y}: `free` the coordinates of x_F, `inertia` their
// diagonal mass, n_y internal states.
std::vector<Mode> calcModesOf(const std::vector<Coordinate>& free, const Eigen::VectorXd& inertia,
                              int n_y, const VehicleDescription& vehicle,
                              const Eigen::MatrixXd& a) {
  const int n_f = static_cast<int>(free.size());
  const int displacement_offset = n_f, internal_offset = 2 * n_f;
  if (a.rows() != 2 * n_f + n_y || a.cols() != a.rows())
    throw std::invalid_argument("calcModes: a state matrix of the wrong size");
  const std::set<int> bogies = vehicle.findBogies();

  Eigen::EigenSolver<Eigen::MatrixXd> solver(a);
  const Eigen::VectorXcd values = solver.eigenvalues();
  Eigen::MatrixXcd vectors = solver.eigenvectors();
  const std::vector<int> cluster_of =
      localizeRepeatedModes(a, values, vectors, displacement_offset, inertia.cwiseSqrt());
  const double scale = values.cwiseAbs().maxCoeff();

  std::vector<Mode> modes;
  std::vector<double> sort_key;  // |lambda| of the mode's cluster, so that a cluster stays together
  for (int j = 0; j < values.size(); ++j) {
    Mode mode;
    mode.eigenvalue = values(j);
    const double re = values(j).real(), im = values(j).imag();
    if (im < -1e-12 * scale) continue;  // keep one of each conjugate pair
    mode.oscillatory = im > 1e-12 * scale;
    mode.damped_angular_frequency_rad_s = mode.oscillatory ? im : 0.0;
    mode.natural_angular_frequency_rad_s = std::abs(values(j));
    mode.damping_ratio = -re / std::abs(values(j));
    mode.damping_ratio_thesis = mode.oscillatory ? -re / im : 0.0;

    Eigen::VectorXcd x = vectors.col(j).segment(displacement_offset, n_f);
    const Eigen::VectorXcd y = vectors.col(j).segment(internal_offset, n_y);
    const double norm = x.norm();
    if (norm > 0.0) x /= norm;
    Eigen::Index dominant = 0;
    (inertia.array() * x.array().abs2()).maxCoeff(&dominant);
    mode.dominant = static_cast<int>(dominant);
    for (int k = 0; k < n_f; ++k) {
      mode.amplitude.push_back(std::abs(x(k)));
      const double phase = std::arg(x(k) / x(dominant)) * 180.0 / M_PI;
      mode.phase_deg.push_back(std::abs(x(k)) > 0.0 ? wrapDegrees(phase) : 0.0);
    }
    if (!mode.oscillatory && n_y > 0 && y.cwiseAbs().maxCoeff() > norm) {
      mode.name = nameAirSpringMode(y);
    } else {
      mode.name = nameMode(mode, free, vehicle, bogies);
      if (!mode.oscillatory) mode.name += " (overdamped)";
    }
    modes.push_back(mode);
    sort_key.push_back(std::abs(values(cluster_of[j])));
  }
  // By frequency; a repeated one in the order of its modes' dominant coordinates.
  std::vector<size_t> order(modes.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](size_t l, size_t r) {
    if (sort_key[l] != sort_key[r]) return sort_key[l] < sort_key[r];
    return modes[l].dominant < modes[r].dominant;
  });
  std::vector<Mode> sorted;
  for (size_t k : order) sorted.push_back(std::move(modes[k]));
  return sorted;
}

}  // namespace

std::vector<Mode> calcModes(const StateSpaceModel& model, const VehicleDescription& vehicle,
                            const Eigen::MatrixXd& a) {
  if (model.displacementOffset() != model.getNumFree() ||
      model.airSpringOffset() != 2 * model.getNumFree())
    throw std::logic_error("calcModes: the state-space model's order is not {x_F'; x_F; y}");
  return calcModesOf(model.getFreeCoordinates(),
                     model.getMassMatrix().diagonal().tail(model.getNumFree()),
                     model.getNumAirSpringStates(), vehicle, a);
}

std::vector<Mode> calcModes(const StateSpaceModel& model, const VehicleDescription& vehicle) {
  return calcModes(model, vehicle, model.getA());
}

std::vector<Mode> calcModes(const LinearModel& model, const Eigen::MatrixXd& a) {
  const VehicleLayout& layout = model.getLayout();
  return calcModesOf(layout.getFreeCoordinates(),
                     model.getMassMatrix().diagonal().tail(model.getNumFree()),
                     model.getNumInternalStates(), layout.getVehicle(), a);
}

}  // namespace railsim
