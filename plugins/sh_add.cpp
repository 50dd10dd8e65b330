// Mixed SkyHook-ADD (Savaresi and Spelta, ASME J. Dyn. Syst. Meas. Control 129 (2007) 382-392):
// the SkyHook condition where the motion is slow (xddot^2 <= alpha^2 xdot^2), the ADD condition
// where it is fast, alpha = 2 pi f_c the crossover angular frequency; the force of eq. 4.3.1.
#include "hook_force.h"

namespace railsim_plugins {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct SkyHookAdd : HookLaw {
  static constexpr const char* kName = "sh_add";
  static constexpr const char* kDescription =
      "mixed SkyHook-ADD, Savaresi and Spelta 2007: the force of thesis eq. 4.3.1 when xdot dL' > "
      "0 if xddot^2 <= (2 pi f_c xdot)^2, when xddot dL' > 0 otherwise";
  static constexpr RailsimParameter kParameters[] = {
      kGainZ,
      kGainPitch,
      kReference,
      kGainRoll,
      kGainLateral,
      kGainYaw,
      {"crossover_frequency_hz", 9.0,
       "f_c, SkyHook below, ADD above (default: sqrt(2) x config 1's bogie bounce) [Hz]"}};
  static constexpr int kCrossover = 6;

  static bool check(const double* values, char* error, size_t error_size) {
    return HookLaw::check(values, error, error_size) &&
           checkNonNegative("crossover_frequency_hz", values[kCrossover], error, error_size);
  }
  static double calcForce(const double* values, const RailsimSample& sample,
                          const RailsimDamperSample& damper) {
    const double xdot = getTestedRate(values[kReferenceIndex], sample, damper);
    const double xddot = getTestedAcceleration(values[kReferenceIndex], sample, damper);
    const double alpha = 2.0 * kPi * values[kCrossover];
    const bool slow = xddot * xddot <= alpha * alpha * xdot * xdot;
    return calcSwitchedForce(slow ? xdot : xddot, values, sample, damper);
  }
};

}  // namespace
}  // namespace railsim_plugins

RAILSIM_DEFINE_CONTROLLER(railsim_plugins::LawPlugin<railsim_plugins::SkyHookAdd>::kDescriptor)
