// Comparisons between the two engines' results, for `railsim validate` and the tests.
#pragma once

#include <Eigen/Dense>
#include <string>

#include "run/time_history.h"

namespace railsim {

// railsim validate's pass limits (and the accuracies it asks of Simbody for them), shared with the
// long-run invariant tests: eigenvalues relative; harmonic amplitudes relative to the largest of
// their kind; histories max |difference| / peak per channel; controlled coordinates' RMS relative.
struct ValidateLimits {
  static constexpr double kEigenvalue = 1e-6;
  static constexpr double kHarmonic = 1e-3;
  static constexpr double kHarmonicAccuracy = 1e-7;
  static constexpr double kHistory = 1e-4;
  static constexpr double kHistoryAccuracy = 1e-9;
  static constexpr double kControlledHistory = 1e-3;
  static constexpr double kControlledRms = 5e-3;
  static constexpr double kControlledAccuracy = 1e-7;
};

struct EigenvalueMatch {
  std::complex<double> reference;  // from the first set
  std::complex<double> nearest;    // the closest one in the second set
  double relative_difference;      // |nearest - reference| / |reference|
};

// For each eigenvalue of `reference` with Im >= 0, the nearest one of `other`.
std::vector<EigenvalueMatch> matchEigenvalues(const Eigen::VectorXcd& reference,
                                              const Eigen::VectorXcd& other);

struct ChannelDifference {
  std::string channel;
  double peak = 0.0;                 // of the reference channel
  double relative_difference = 0.0;  // max |other - reference| / peak
};

// Per channel (time excluded) of two histories with the same channels and sample times. Channels
// whose reference is identically zero are left out. Throws std::invalid_argument on a mismatch.
std::vector<ChannelDifference> compareHistories(const TimeHistory& reference,
                                                const TimeHistory& other);

struct RmsDifference {
  std::string channel;
  double relative_difference = 0.0;  // |RMS(other) - RMS(reference)| / RMS(reference)
};

// Of the channels `names` (each in both histories), the one whose RMS differs most; absolute for
// a reference RMS of zero. Throws std::invalid_argument for a name missing from either.
RmsDifference findWorstRmsDifference(const TimeHistory& reference, const TimeHistory& other,
                                     const std::vector<std::string>& names);

}  // namespace railsim
