#include "run/time_history.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "run/simulation_options.h"

namespace railsim {

int TimeHistory::findChannel(const std::string& name) const {
  for (size_t c = 0; c < names.size(); ++c)
    if (names[c] == name) return static_cast<int>(c);
  return -1;
}

void TimeHistory::appendSample(const std::vector<double>& values) {
  if (values.size() != names.size())
    throw std::logic_error("sample size does not match the channels");
  if (columns.size() != names.size()) columns.resize(names.size());
  for (size_t c = 0; c < values.size(); ++c) columns[c].push_back(values[c]);
}

std::optional<NonFiniteValue> findFirstNonFinite(const TimeHistory& history,
                                                 const std::vector<size_t>& channels) {
  const size_t samples = history.getNumSamples();
  size_t first = samples, channel = 0;
  for (size_t c : channels) {
    const double* const x = history.columns[c].data();
    const double* const bad =
        std::find_if(x, x + first, [](double v) { return !std::isfinite(v); });
    if (bad != x + first) first = static_cast<size_t>(bad - x), channel = c;
  }
  if (first == samples) return std::nullopt;
  return NonFiniteValue{first, channel};
}

void requireFiniteHistory(const TimeHistory& history) {
  std::vector<size_t> all(history.columns.size());
  for (size_t c = 0; c < all.size(); ++c) all[c] = c;
  const std::optional<NonFiniteValue> bad = findFirstNonFinite(history, all);
  if (!bad) return;
  std::ostringstream message;
  message << "the run went non-finite at t = " << history.columns[0][bad->sample]
          << " s: " << history.names[bad->channel] << " is "
          << history.columns[bad->channel][bad->sample]
          << "; check the parameters of the element or body it belongs to (or the controller's "
             "output), or try the other engine";
  throw SimulationError(message.str());
}

}  // namespace railsim
