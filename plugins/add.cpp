// Acceleration-Driven Damper, thesis eq. 4.4.1: the SkyHook force of eq. 4.3.1, switched on
// xddot dL' > 0 instead of xdot dL' > 0.
#include "hook_force.h"

namespace railsim_plugins {
namespace {

struct Add : HookLaw {
  static constexpr const char* kName = "add";
  static constexpr const char* kDescription =
      "Acceleration-Driven Damper, thesis eq. 4.4.1: u_R = -1/n (G_z zdot_B + x G_theta "
      "thetadot_B + y G_phi phidot_B) when xddot dL' > 0, else 0";

  static double calcForce(const double* values, const RailsimSample& sample,
                          const RailsimDamperSample& damper) {
    // xddot is railsim's filtered estimate (Butterworth + difference), not the plugin's, so that
    // both engines feed the law the same number.
    const double xddot = getTestedAcceleration(values[kReferenceIndex], sample, damper);
    return calcSwitchedForce(xddot, values, sample, damper);
  }
};

}  // namespace
}  // namespace railsim_plugins

RAILSIM_DEFINE_CONTROLLER(railsim_plugins::LawPlugin<railsim_plugins::Add>::kDescriptor)
