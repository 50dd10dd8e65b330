#include "track/measured_profile.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "model/model_error.h"
#include "model/number_text.h"

namespace railsim {

TabulatedProfile loadMeasuredProfile(const std::string& path) {
  if (std::filesystem::is_directory(path))
    throw ModelError(path + ":0: is a directory, expected a profile CSV file");
  std::ifstream in(path);
  if (!in) throw ModelError(path + ":0: cannot open the profile file: " + std::strerror(errno));
  std::vector<double> s, z;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty() || (number == 1 && !std::isdigit(static_cast<unsigned char>(line[0])) &&
                         line[0] != '-' && line[0] != '+' && line[0] != '.'))
      continue;
    const size_t comma = line.find(',');
    char* end_s = nullptr;
    char* end_z = nullptr;
    const std::string first = line.substr(0, comma);
    const std::string second = comma == std::string::npos ? "" : line.substr(comma + 1);
    const double distance = std::strtod(first.c_str(), &end_s);
    const double height = std::strtod(second.c_str(), &end_z);
    if (comma == std::string::npos || first.empty() || second.empty() || *end_s != '\0' ||
        (*end_z != '\0' && *end_z != '\r') || !std::isfinite(distance) || !std::isfinite(height))
      throw ModelError(path + ":" + std::to_string(number) +
                       ": expected \"distance_m,z_m\" with two finite numbers, got " +
                       quoteInput(line));
    if (std::abs(height) > kMaxProfileHeight_m || std::abs(distance) > kMaxProfileDistance_m)
      throw ModelError(path + ":" + std::to_string(number) +
                       ": expected |z_m| <= " + formatNumber(kMaxProfileHeight_m) +
                       " and |distance_m| <= " + formatNumber(kMaxProfileDistance_m) + ", got " +
                       quoteInput(line));
    if (s.size() == 1 && !(distance - s[0] >= kMinProfileSpacing_m))
      throw ModelError(path + ":" + std::to_string(number) + ": the spacing must be at least " +
                       formatNumber(kMinProfileSpacing_m) + " m");
    if (s.size() >= 2) {
      const double spacing = s[1] - s[0];
      if (std::abs(distance - s.back() - spacing) > 1e-6 * spacing)
        throw ModelError(path + ":" + std::to_string(number) +
                         ": distances must increase at a uniform spacing of " +
                         std::to_string(spacing) + " m");
    } else if (!s.empty() && !(distance > s.back())) {
      throw ModelError(path + ":" + std::to_string(number) + ": distances must increase");
    }
    s.push_back(distance);
    z.push_back(height);
  }
  if (s.size() < 3) throw ModelError(path + ":0: a profile needs at least three points");
  const double h = s[1] - s[0];
  const size_t n = s.size();
  std::vector<ProfilePoint> nodes(n);
  for (size_t k = 0; k < n; ++k) {
    // Central differences inside, second-order one-sided ones at the ends.
    const size_t i = k == 0 ? 1 : (k == n - 1 ? n - 2 : k);
    double slope = (z[i + 1] - z[i - 1]) / (2 * h);
    if (k == 0) slope = (-3 * z[0] + 4 * z[1] - z[2]) / (2 * h);
    if (k == n - 1) slope = (3 * z[n - 1] - 4 * z[n - 2] + z[n - 3]) / (2 * h);
    nodes[k] = {z[k], slope, (z[i + 1] - 2 * z[i] + z[i - 1]) / (h * h)};
  }
  return TabulatedProfile(s[0], h, std::move(nodes));
}

}  // namespace railsim
