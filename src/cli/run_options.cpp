#include "cli/run_options.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <thread>

namespace railsim {
namespace {

// NAME=VALUE pairs from every --param, each possibly a comma-separated list.
std::map<std::string, double> getParameters(const Arguments& args) {
  std::map<std::string, double> given;
  for (const std::string& list : args.getAll("--param")) {
    std::istringstream items(list);
    for (std::string item; std::getline(items, item, ',');) {
      const size_t equals = item.find('=');
      char* end = nullptr;
      const std::string value = equals == std::string::npos ? "" : item.substr(equals + 1);
      const double number = std::strtod(value.c_str(), &end);
      const bool printable =
          std::all_of(item.begin(), item.end(), [](unsigned char c) { return std::isprint(c); });
      if (equals == 0 || equals == std::string::npos || value.empty() || *end != '\0' ||
          !std::isfinite(number) || std::abs(number) > kMaxControllerParameter || !printable)
        throw UsageError("--param expects NAME=VALUE with a number of magnitude up to " +
                         formatNumber(kMaxControllerParameter) + ", got \"" + item + "\"");
      if (!given.emplace(item.substr(0, equals), number).second)
        throw UsageError("--param gives \"" + item.substr(0, equals) + "\" twice");
    }
  }
  return given;
}

}  // namespace

int getJobs(const Arguments& args) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return args.getInt("--jobs", cores, 1, 1024);
}

EngineKind getEngine(const Arguments& args) {
  try {
    return parseEngineKind(args.get("--engine", "statespace"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

WeightTerms getWeightTerms(const Arguments& args) {
  try {
    return parseWeightTerms(args.get("--weight-terms", "roll"));
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--weight-terms: ") + e.what());
  }
}

std::optional<ControlOptions> getControlOptions(const Arguments& args) {
  const std::string name = args.get("--controller", "passive");
  if (name == "passive") {
    for (const char* option : kControlOptions)
      if (args.has(option) && std::string(option) != "--controller")
        throw UsageError(std::string(option) + " needs a --controller other than passive");
    return std::nullopt;
  }
  if (name.empty()) throw UsageError("--controller expects passive, a plugin name or a path");
  ControlRequest request;
  request.controller = name;
  // A control value out of its range is one line (the usage is not what is wrong).
  try {
    for (const ControlOptionSpec& spec : kControlOptionSpecs)
      if (args.has(spec.flag))
        setControlOption(request, spec.option,
                         args.getNumberIn(spec.flag, 0.0, spec.min, spec.min_closed, spec.max));
    checkControlRequest(request, args.getPositive("--dt", 1e-3, 1.0), [](ControlOption option) {
      return std::string("option ") + getControlOptionSpec(option).flag;
    });
  } catch (const std::exception& e) {
    throw ControllerSetupError(e.what());
  }
  request.parameters = getParameters(args);
  return makeControlOptions(request);
}

}  // namespace railsim
