// Typed, range-checked reading of TOML files (toml++) for the study layer: every value wrong is
// one ModelError "FILE:LINE: KEY: what was expected".
#pragma once

#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace railsim {

// Parses `path`; a missing file, a directory or a syntax error is a ModelError naming `what`.
toml::table parseTomlFile(const std::string& path, const std::string& what);

// Reads one table; `prefix` ("run.") is put before every key in messages.
class TableReader {
 public:
  TableReader(const std::string& path, const toml::table& table, std::string prefix)
      : path_(path), table_(table), prefix_(std::move(prefix)) {}

  // At the node's line, or the table's when `node` is null (a missing key).
  [[noreturn]] void fail(const toml::node* node, const std::string& key,
                         const std::string& what) const;
  void checkKeys(const std::set<std::string>& allowed) const;

  bool has(const std::string& key) const { return table_.contains(key); }
  const toml::node* find(const std::string& key) const { return table_.get(key); }

  // A non-empty string without control characters.
  std::string getString(const std::string& key, const std::string& fallback,
                        bool required = false) const;
  double toNumber(const toml::node* node, const std::string& key) const;  // finite
  // A number in (min, max] (open below) or [min, max] when `closed`.
  double getNumber(const std::string& key, double fallback, double min, double max,
                   bool closed = false, bool required = false) const;
  long getInteger(const std::string& key, long fallback, long min, long max) const;
  // One positive number or an array of them, each in (0, max].
  std::vector<double> getPositiveList(const std::string& key, double max, bool required) const;
  // A non-empty array of finite numbers, or of strings.
  std::vector<double> getNumberArray(const std::string& key) const;
  std::vector<std::string> getStringArray(const std::string& key) const;
  // A [key] table (null when absent), or the tables of [[key]] (empty when absent).
  const toml::table* getTable(const std::string& key) const;
  std::vector<const toml::table*> getTableArray(const std::string& key, bool required) const;

  int getLine() const { return static_cast<int>(table_.source().begin.line); }
  const std::string& getPath() const { return path_; }

 private:
  const std::string& path_;
  const toml::table& table_;
  std::string prefix_;
};

}  // namespace railsim
