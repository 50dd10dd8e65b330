#include "cli/arguments.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "model/number_text.h"

namespace railsim {

Arguments::Arguments(const std::vector<std::string>& words,
                     const std::set<std::string>& known_options) {
  for (size_t i = 0; i < words.size(); ++i) {
    const std::string& word = words[i];
    if (word.rfind("--", 0) != 0) {
      positional_.push_back(word);
      continue;
    }
    if (known_options.count(word) == 0) throw UsageError("unknown option " + word);
    if (i + 1 >= words.size() || words[i + 1].rfind("--", 0) == 0)
      throw UsageError("option " + word + " needs a value");
    if (options_.count(word) && kRepeatable.count(word) == 0)
      throw UsageError("option " + word + " is given twice");
    options_[word] = words[++i];
    all_[word].push_back(words[i]);
  }
}

std::vector<std::string> Arguments::getAll(const std::string& option) const {
  const auto it = all_.find(option);
  return it == all_.end() ? std::vector<std::string>{} : it->second;
}

std::string Arguments::get(const std::string& option, const std::string& fallback) const {
  const auto it = options_.find(option);
  return it == options_.end() ? fallback : it->second;
}

int Arguments::getInt(const std::string& option, int fallback, int min, int max) const {
  if (!has(option)) return fallback;
  const std::string text = get(option);
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || value < min || value > max)
    throw UsageError("option " + option + " expects an integer from " + std::to_string(min) +
                     " to " + std::to_string(max) + ", got \"" + text + "\"");
  return static_cast<int>(value);
}

namespace {

// A finite plain decimal number (isPlainDecimal: no spaces, no hexadecimal, no inf or nan).
bool parseNumber(const std::string& text, double& value) {
  if (!isPlainDecimal(text)) return false;
  value = std::strtod(text.c_str(), nullptr);
  return std::isfinite(value);
}

}  // namespace

double Arguments::getNumber(const std::string& option, double fallback, double min,
                            double max) const {
  if (!has(option)) return fallback;
  double value = 0.0;
  if (!parseNumber(get(option), value) || value < min || value > max)
    throw UsageError("option " + option + " expects a number from " + formatNumber(min) + " to " +
                     formatNumber(max) + ", got \"" + get(option) + "\"");
  return value;
}

double Arguments::getPositive(const std::string& option, double fallback, double max) const {
  if (!has(option)) return fallback;
  double value = 0.0;
  if (!parseNumber(get(option), value) || !(value > 0.0) || value > max)
    throw UsageError("option " + option + " expects a positive number up to " + formatNumber(max) +
                     ", got \"" + get(option) + "\"");
  return value;
}

double Arguments::getNumberIn(const std::string& option, double fallback, double min,
                              bool min_closed, double max) const {
  if (!has(option)) return fallback;
  double value = 0.0;
  if (!parseNumber(get(option), value) || !(min_closed ? value >= min : value > min) || value > max)
    throw UsageError("option " + option + " expects a number in " + (min_closed ? "[" : "(") +
                     formatNumber(min) + ", " + formatNumber(max) + "], got \"" + get(option) +
                     "\"");
  return value;
}

std::vector<double> Arguments::getPositiveList(const std::string& option,
                                               const std::string& fallback, double max) const {
  const std::string text = get(option, fallback);
  std::vector<double> values;
  size_t begin = 0;
  for (;;) {  // every item between commas, the empty ones too ("1,,2", "100,")
    const size_t comma = text.find(',', begin);
    const std::string item = text.substr(begin, comma - begin);
    double value = 0.0;
    if (!parseNumber(item, value) || !(value > 0.0) || value > max)
      throw UsageError("option " + option + " expects positive numbers up to " + formatNumber(max) +
                       " separated by commas, got \"" + text + "\"");
    values.push_back(value);
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return values;
}

}  // namespace railsim
