// Numbers in messages and notes: 10 significant digits, as the CSVs write them.
#pragma once

#include <sstream>
#include <string>

namespace railsim {

inline std::string formatNumber(double value) {
  std::ostringstream text;
  text.precision(10);
  text << value;
  return text.str();
}

}  // namespace railsim
