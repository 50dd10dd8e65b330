#include "run/time_history.h"

#include <stdexcept>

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

}  // namespace railsim
