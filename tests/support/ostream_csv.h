// The time-history CSV as the old ostream writer made it (precision 10): the reference the fast
// writer's text is checked against (tests/io) and timed against (benchmarks/).
#pragma once

#include <sstream>
#include <string>

#include "run/time_history.h"

namespace railsim::test {

inline std::string formatWithOstream(const TimeHistory& history) {
  std::ostringstream csv;
  csv.precision(10);
  for (const std::string& note : history.notes) csv << "# " << note << "\n";
  for (size_t c = 0; c < history.names.size(); ++c) csv << (c ? "," : "") << history.names[c];
  csv << "\n";
  for (size_t k = 0; k < history.getNumSamples(); ++k) {
    for (size_t c = 0; c < history.columns.size(); ++c)
      csv << (c ? "," : "") << history.columns[c][k];
    csv << "\n";
  }
  return csv.str();
}

}  // namespace railsim::test
