#include "run/simulation_options.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace railsim {
namespace {

std::string formatSeconds(double value) {
  std::ostringstream text;
  text.precision(6);
  text << value << " s";
  return text.str();
}

}  // namespace

double getMemoryBudgetBytes() {
  const double physical =
      static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  constexpr double kCap = 8.0 * (1ull << 30);
  return physical > 0.0 ? std::min(kCap, 0.5 * physical) : kCap;
}

void checkSimulationOptions(const SimulationOptions& options, size_t channels) {
  const double duration = options.duration_s, dt = options.output_interval_s;
  if (!(std::isfinite(duration) && duration > 0.0) || !(std::isfinite(dt) && dt > 0.0))
    throw std::invalid_argument("the duration and the output interval must be positive numbers");
  if (dt > duration)
    throw std::invalid_argument("the output interval (" + formatSeconds(dt) +
                                ") is longer than the duration (" + formatSeconds(duration) +
                                "): there would be one sample");
  // The last sample falls on the duration (both engines record round(duration / interval) + 1).
  const double intervals = duration / dt;
  if (std::abs(intervals - std::round(intervals)) > 1e-6 * intervals)
    throw std::invalid_argument("the duration (" + formatSeconds(duration) +
                                ") is not a whole number of output intervals (" +
                                formatSeconds(dt) + ")");
  if (!(options.accuracy >= 1e-12 && options.accuracy <= 0.1))
    throw std::invalid_argument("the accuracy must be in [1e-12, 0.1]");
  // What the history will hold, before anything is allocated.
  const double samples = duration / dt + 1.0;
  const double bytes = samples * static_cast<double>(channels) * sizeof(double);
  const double budget = getMemoryBudgetBytes();
  if (!(samples < 1e9) || bytes > budget) {
    std::ostringstream message;
    message.precision(3);
    message << "the run would record " << samples << " samples of " << channels << " channels, "
            << bytes / (1 << 30) << " GiB, more than the " << budget / (1 << 30)
            << " GiB allowed (half the memory, at most 8 GiB): shorten the duration or sample "
               "less often";
    throw std::invalid_argument(message.str());
  }
}

RunClock::RunClock(const SimulationOptions& options)
    : options_(options), start_(std::chrono::steady_clock::now()), last_report_(start_) {}

void RunClock::check(double time_s) {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  if (options_.wall_budget_s > 0.0 && elapsed > options_.wall_budget_s) {
    std::ostringstream message;
    message << "the run exceeded its wall-time budget of " << options_.wall_budget_s
            << " s at t = " << time_s << " s of " << options_.duration_s
            << " s; shorten the duration or raise the budget (--max-wall)";
    throw SimulationError(message.str());
  }
  if (options_.on_progress && now - last_report_ > std::chrono::milliseconds(250)) {
    last_report_ = now;
    options_.on_progress(time_s);
  }
}

}  // namespace railsim
