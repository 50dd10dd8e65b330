// A small command-line parser: positional words and --options with one value each.
#pragma once

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace railsim {

// A mistake in the command line: the CLI prints it with the usage and exits with status 2.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Arguments {
 public:
  // Throws UsageError for an option not in `known_options`, an option without its value (a
  // value may not start with "--"), or an option given twice other than one of `kRepeatable`.
  Arguments(const std::vector<std::string>& words, const std::set<std::string>& known_options);
  static inline const std::set<std::string> kRepeatable = {"--param"};

  const std::vector<std::string>& positional() const { return positional_; }
  bool has(const std::string& option) const { return options_.count(option) > 0; }
  std::string get(const std::string& option, const std::string& fallback = "") const;
  // Every value of an option given several times, in order (get() returns the last).
  std::vector<std::string> getAll(const std::string& option) const;
  // An integer in [min, max]; throws UsageError otherwise.
  int getInt(const std::string& option, int fallback, int min, int max) const;
  // A number in [min, max], one in (0, max], a comma-separated list of those (`fallback` is
  // parsed the same way); `fallback` when the option is absent. Every numeric option has its
  // range, so that no absurd value reaches the physics. Throw UsageError otherwise.
  double getNumber(const std::string& option, double fallback, double min, double max) const;
  double getPositive(const std::string& option, double fallback, double max) const;
  // A number in (min, max], or [min, max] when min_closed.
  double getNumberIn(const std::string& option, double fallback, double min, bool min_closed,
                     double max) const;
  std::vector<double> getPositiveList(const std::string& option, const std::string& fallback,
                                      double max) const;

 private:
  std::vector<std::string> positional_;
  std::map<std::string, std::string> options_;
  std::map<std::string, std::vector<std::string>> all_;
};

}  // namespace railsim
