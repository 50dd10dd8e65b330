#include "analysis/engine_comparison.h"

#include "analysis/spectrum.h"

#include <cmath>
#include <stdexcept>

namespace railsim {

std::vector<EigenvalueMatch> matchEigenvalues(const Eigen::VectorXcd& reference,
                                              const Eigen::VectorXcd& other) {
  std::vector<EigenvalueMatch> matches;
  for (int i = 0; i < reference.size(); ++i) {
    if (reference(i).imag() < 0.0) continue;
    EigenvalueMatch m{reference(i), other(0), 0.0};
    for (int j = 1; j < other.size(); ++j)
      if (std::abs(other(j) - reference(i)) < std::abs(m.nearest - reference(i)))
        m.nearest = other(j);
    // Relative to |lambda|; for a zero eigenvalue (a body without suspension), to 1 1/s.
    const double scale = std::abs(m.reference) > 0.0 ? std::abs(m.reference) : 1.0;
    m.relative_difference = std::abs(m.nearest - m.reference) / scale;
    matches.push_back(m);
  }
  return matches;
}

std::vector<ChannelDifference> compareHistories(const TimeHistory& reference,
                                                const TimeHistory& other) {
  if (reference.names != other.names || reference.getNumSamples() != other.getNumSamples())
    throw std::invalid_argument("histories with different channels or samples");
  std::vector<ChannelDifference> differences;
  for (size_t c = 1; c < reference.names.size(); ++c) {
    ChannelDifference d{reference.names[c]};
    double largest = 0.0;
    for (size_t k = 0; k < reference.getNumSamples(); ++k) {
      d.peak = std::max(d.peak, std::abs(reference.columns[c][k]));
      const double diff = std::abs(other.columns[c][k] - reference.columns[c][k]);
      largest = std::isnan(diff) ? INFINITY : std::max(largest, diff);
    }
    if (d.peak == 0.0) continue;
    d.relative_difference = largest / d.peak;
    differences.push_back(d);
  }
  return differences;
}

RmsDifference findWorstRmsDifference(const TimeHistory& reference, const TimeHistory& other,
                                     const std::vector<std::string>& names) {
  RmsDifference worst;
  for (const std::string& name : names) {
    const int r = reference.findChannel(name), o = other.findChannel(name);
    if (r < 0 || o < 0) throw std::invalid_argument("no channel " + name + " to compare");
    const double a = calcRms(reference.columns[r]), b = calcRms(other.columns[o]);
    const double diff = a > 0.0 ? std::abs(b - a) / a : std::abs(b);
    if (diff >= worst.relative_difference) worst = {name, diff};
  }
  return worst;
}

}  // namespace railsim
