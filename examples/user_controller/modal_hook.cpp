// A user's controller that looks at the carbody's flexibility (interface version 2): the bogie's
// sky-hook plus a sky-hook on the carbody's first bending mode,
//
//   u_R = -1/n (g_z zdot_B + g_m Gdot_1)   when zdot_B dL' > 0, else 0,
//
// n the dampers on the bogie (num_sharing), zdot_B the bogie's bounce rate, Gdot_1 the rate of
// the first bending mode of the first flexible body (RailsimSample::modes). An illustration of
// the measurements, not a tuned law (for vertical dampers; a lateral one is left at F_min): the
// primary dampers reach the carbody's bending only through the bogies and the secondary
// suspension. A model without a flexible body has no mode
// to hook on to, and the plugin fails the run with a message saying so.
//
// It needs only plugins/include/railsim_controller.h. Built alone, from the project's root:
//
//   g++ -shared -fPIC -I plugins/include examples/user_controller/modal_hook.cpp -o libmodal.so
//   ./build/railsim simulate models/config1.urdf --controller ./libmodal.so --param gain_mode=1e6
#include <cmath>
#include <cstdio>

#include "railsim_controller.h"

namespace {

const RailsimParameter kParameters[] = {
    {"gain_z", 300000.0, "g_z, the bogie's bounce sky-hook gain [N s/m]"},
    {"gain_mode", 300000.0, "g_m, the first bending mode's sky-hook gain [N s/m]"}};

struct Gains {
  double z, mode;
};

void* create(const double* values, int, int, char* error, size_t error_size) {
  for (int i = 0; i < 2; ++i)
    if (!(std::isfinite(values[i]) && values[i] >= 0)) {
      std::snprintf(error, error_size, "%s must be finite and not negative, got %g",
                    kParameters[i].name, values[i]);
      return nullptr;
    }
  return new Gains{values[0], values[1]};
}

int compute(void* instance, const RailsimSample* sample, double* required_force_N, char* error,
            size_t error_size) {
  const Gains& g = *static_cast<const Gains*>(instance);
  if (sample->num_modes < 1) {
    std::snprintf(error, error_size,
                  "the model has no bending mode (no <rail:flexible_body>) to hook on to");
    return 1;
  }
  const double mode_rate = sample->modes[0].q_rate_m_s;
  for (int i = 0; i < sample->num_dampers; ++i) {
    const RailsimDamperSample& damper = sample->dampers[i];
    if (damper.direction != RAILSIM_DIRECTION_VERTICAL) continue;  // a lateral damper: F_min
    const double bogie_rate = sample->bodies[damper.body].z_rate_m_s;
    if (bogie_rate * damper.elongation_rate_m_s > 0)
      required_force_N[i] = -(g.z * bogie_rate + g.mode * mode_rate) / damper.num_sharing;
  }
  return 0;
}

void destroy(void* instance) {
  delete static_cast<Gains*>(instance);
}

const RailsimController kModalHook = {
    RAILSIM_CONTROLLER_INTERFACE_VERSION,
    "modal_hook",
    "example: u_R = -1/n (g_z zdot_B + g_m Gdot_1) when zdot_B dL' > 0, else 0",
    2,
    kParameters,
    &create,
    &compute,
    &destroy};

}  // namespace

RAILSIM_DEFINE_CONTROLLER(kModalHook)
