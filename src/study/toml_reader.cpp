#include "study/toml_reader.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "model/model_error.h"
#include "run/control_request.h"

namespace railsim {

toml::table parseTomlFile(const std::string& path, const std::string& what) {
  if (std::filesystem::is_directory(path))
    throw ModelError(path + ":0: is a directory, expected a " + what + " (TOML)");
  if (!std::ifstream(path)) throw ModelError(path + ":0: cannot open the " + what);
  try {
    return toml::parse_file(path);
  } catch (const toml::parse_error& e) {
    throw ModelError(path + ":" + std::to_string(e.source().begin.line) + ": " +
                     std::string(e.description()));
  }
}

void TableReader::fail(const toml::node* node, const std::string& key,
                       const std::string& what) const {
  const auto line = node ? node->source().begin.line : table_.source().begin.line;
  throw ModelError(path_ + ":" + std::to_string(line > 0 ? line : 1) + ": " + prefix_ + key + ": " +
                   what);
}

void TableReader::checkKeys(const std::set<std::string>& allowed) const {
  for (const auto& [key, node] : table_)
    if (!allowed.count(std::string(key.str()))) {
      std::string list;
      for (const std::string& k : allowed) list += (list.empty() ? "" : ", ") + k;
      fail(&node, std::string(key.str()), "unknown key (expected one of " + list + ")");
    }
}

std::string TableReader::getString(const std::string& key, const std::string& fallback,
                                   bool required) const {
  const toml::node* node = find(key);
  if (!node) {
    if (required) fail(nullptr, key, "missing (a string)");
    return fallback;
  }
  const std::optional<std::string> value = node->value<std::string>();
  if (!node->is_string() || !value) fail(node, key, "expected a string");
  if (value->empty()) fail(node, key, "expected a non-empty string");
  for (unsigned char c : *value)
    if (c < 0x20) fail(node, key, "control characters are not allowed");
  return *value;
}

double TableReader::toNumber(const toml::node* node, const std::string& key) const {
  if (!node->is_number()) fail(node, key, "expected a number");
  const double value = node->value<double>().value_or(std::nan(""));
  if (!std::isfinite(value)) fail(node, key, "expected a finite number");
  return value;
}

double TableReader::getNumber(const std::string& key, double fallback, double min, double max,
                              bool closed, bool required) const {
  const toml::node* node = find(key);
  if (!node) {
    if (required) fail(nullptr, key, "missing (a number)");
    return fallback;
  }
  const double value = toNumber(node, key);
  if (value > max || value < min || (!closed && value == min))
    fail(node, key,
         "expected a number in " + std::string(closed ? "[" : "(") + formatNumber(min) + ", " +
             formatNumber(max) + "], got " + formatNumber(value));
  return value;
}

long TableReader::getInteger(const std::string& key, long fallback, long min, long max) const {
  const toml::node* node = find(key);
  if (!node) return fallback;
  if (!node->is_integer()) fail(node, key, "expected an integer");
  const long value = static_cast<long>(*node->value<int64_t>());
  if (value < min || value > max)
    fail(node, key,
         "expected an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
             std::to_string(value));
  return value;
}

std::vector<double> TableReader::getPositiveList(const std::string& key, double max,
                                                 bool required) const {
  const toml::node* node = find(key);
  if (!node) {
    if (required) fail(nullptr, key, "missing (a number or an array of numbers)");
    return {};
  }
  std::vector<double> values;
  const auto add = [&](const toml::node& item) {
    const double value = toNumber(&item, key);
    if (!(value > 0.0 && value <= max))
      fail(&item, key,
           "expected numbers in (0, " + formatNumber(max) + "], got " + formatNumber(value));
    values.push_back(value);
  };
  if (const toml::array* array = node->as_array()) {
    if (array->empty()) fail(node, key, "expected at least one number");
    for (const toml::node& item : *array) add(item);
  } else {
    add(*node);
  }
  return values;
}

const toml::table* TableReader::getTable(const std::string& key) const {
  const toml::node* node = find(key);
  if (node && !node->is_table()) fail(node, key, "expected a table ([" + key + "])");
  return node ? node->as_table() : nullptr;
}

std::vector<double> TableReader::getNumberArray(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) fail(nullptr, key, "missing (an array of numbers)");
  const toml::array* array = node->as_array();
  if (!array || array->empty()) fail(node, key, "expected a non-empty array of numbers");
  std::vector<double> values;
  for (const toml::node& item : *array) values.push_back(toNumber(&item, key));
  return values;
}

std::vector<std::string> TableReader::getStringArray(const std::string& key) const {
  const toml::node* node = find(key);
  if (!node) fail(nullptr, key, "missing (an array of strings)");
  const toml::array* array = node->as_array();
  if (!array || array->empty()) fail(node, key, "expected a non-empty array of strings");
  std::vector<std::string> values;
  for (const toml::node& item : *array) {
    if (!item.is_string()) fail(&item, key, "expected a string");
    values.push_back(*item.value<std::string>());
  }
  return values;
}

std::vector<const toml::table*> TableReader::getTableArray(const std::string& key,
                                                           bool required) const {
  const toml::node* node = find(key);
  if (!node) {
    if (required) fail(nullptr, key, "missing ([[" + key + "]] tables)");
    return {};
  }
  const toml::array* array = node->as_array();
  if (!array || (!array->empty() && !array->is_array_of_tables()))
    fail(node, key, "expected [[" + key + "]] tables");
  std::vector<const toml::table*> tables;
  for (const toml::node& item : *array) tables.push_back(item.as_table());
  return tables;
}

}  // namespace railsim
