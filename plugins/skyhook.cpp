// Two-state SkyHook, thesis eq. 4.3.1 with Table 4.1: u_R = -1/2 (G_z zdot_B + x G_theta
// thetadot_B) when xdot dL' > 0, else 0; 1/n and a roll term with dampers on both sides
// (hook_force.h).
#include "hook_force.h"

namespace railsim_plugins {
namespace {

struct SkyHook : HookLaw {
  static constexpr const char* kName = "skyhook";
  static constexpr const char* kDescription =
      "two-state SkyHook, thesis eq. 4.3.1 and Table 4.1: u_R = -1/n (G_z zdot_B + x G_theta "
      "thetadot_B + y G_phi phidot_B) when xdot dL' > 0, else 0";

  static double calcForce(const double* values, const RailsimSample& sample,
                          const RailsimDamperSample& damper) {
    const double xdot = getTestedRate(values[kReferenceIndex], sample, damper);
    return calcSwitchedForce(xdot, values, sample, damper);
  }
};

}  // namespace
}  // namespace railsim_plugins

RAILSIM_DEFINE_CONTROLLER(railsim_plugins::LawPlugin<railsim_plugins::SkyHook>::kDescriptor)
