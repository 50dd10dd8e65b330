#include "study/run_naming.h"

#include <cctype>
#include <cmath>

namespace railsim {

std::string getRunSlug(const StudyRun& run) {
  std::string slug;
  for (char c : run.label) {
    const char lower = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const bool keep = (lower >= 'a' && lower <= 'z') || (lower >= '0' && lower <= '9') || c == '.';
    if (keep)
      slug += lower;
    else if (!slug.empty() && slug.back() != '_')
      slug += '_';
  }
  while (!slug.empty() && slug.back() == '_') slug.pop_back();
  return slug.empty() ? "run" : slug;
}

std::string getSpeedTag(double speed_m_s) {
  const long tenths = std::lround(speed_m_s * 36.0);
  return std::to_string(tenths / 10) + (tenths % 10 ? "." + std::to_string(tenths % 10) : "") +
         "kmh";
}

std::string getHistoryFileName(const StudyRun& run, double speed_m_s) {
  return "history_" + getRunSlug(run) + "_" + getSpeedTag(speed_m_s) + ".csv";
}

}  // namespace railsim
