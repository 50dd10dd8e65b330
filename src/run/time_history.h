// Named channels sampled at common times: what both engines' simulations return.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace railsim {

struct TimeHistory {
  std::vector<std::string> names;  // names[0] is "time_s"
  // What the run was (controller, parameters, ...): "key=value" lines written ahead of the CSV
  // header as "# " comments.
  std::vector<std::string> notes;
  std::vector<std::vector<double>> columns;  // columns[c][k]: channel c at sample k

  // Index of the channel `name`, or -1.
  int findChannel(const std::string& name) const;
  size_t getNumSamples() const { return columns.empty() ? 0 : columns[0].size(); }
  void appendSample(const std::vector<double>& values);
};

// The earliest sample holding a non-finite value in one of `channels` (column indices), and the
// first such channel there; nullopt when every value is finite.
struct NonFiniteValue {
  size_t sample, channel;
};
std::optional<NonFiniteValue> findFirstNonFinite(const TimeHistory& history,
                                                 const std::vector<size_t>& channels);

// Both engines' last step: a run whose state went non-finite throws SimulationError naming the
// time and the channel where it first did, and what to check.
void requireFiniteHistory(const TimeHistory& history);

}  // namespace railsim
