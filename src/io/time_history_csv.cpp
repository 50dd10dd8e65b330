#include "io/time_history_csv.h"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "model/model_error.h"

namespace railsim {

TimeHistory readTimeHistoryCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ModelError(path + ":0: cannot open the time history: " + std::strerror(errno));
  TimeHistory history;
  std::string line;
  if (!std::getline(in, line)) throw ModelError(path + ":1: empty file");
  std::istringstream header(line);
  for (std::string name; std::getline(header, name, ',');) history.names.push_back(name);
  if (history.names.empty() || history.names[0] != "time_s")
    throw ModelError(path + ":1: expected a header starting with time_s");
  std::vector<double> values(history.names.size());
  for (int number = 2; std::getline(in, line); ++number) {
    std::istringstream fields(line);
    size_t count = 0;
    for (std::string field; std::getline(fields, field, ',');) {
      char* end = nullptr;
      const double value = std::strtod(field.c_str(), &end);
      if (field.empty() || (*end != '\0' && *end != '\r') || count >= values.size())
        throw ModelError(path + ":" + std::to_string(number) + ": expected " +
                         std::to_string(values.size()) + " numbers, got \"" + line + "\"");
      values[count++] = value;
    }
    if (count != values.size())
      throw ModelError(path + ":" + std::to_string(number) + ": expected " +
                       std::to_string(values.size()) + " numbers, got " + std::to_string(count));
    history.appendSample(values);
  }
  if (history.getNumSamples() < 2) throw ModelError(path + ":0: fewer than two samples");
  return history;
}

}  // namespace railsim
