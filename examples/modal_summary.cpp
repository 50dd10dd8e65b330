// Example: the library API in a dozen lines. Loads a vehicle, builds the thesis's state-space
// model and prints each mode's name and frequency.
//   build/examples/modal_summary models/config1.urdf
#include <cmath>
#include <cstdio>

#include "analysis/modal_analysis.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "statespace/state_space_model.h"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: modal_summary MODEL\n");
    return 2;
  }
  try {
    const railsim::VehicleDescription vehicle = railsim::loadVehicle(argv[1]);
    const railsim::StateSpaceModel model(vehicle);
    for (const railsim::Mode& mode : railsim::calcModes(model, vehicle))
      if (mode.oscillatory)
        std::printf("%-30s %8.4f Hz\n", mode.name.c_str(),
                    mode.damped_angular_frequency_rad_s / (2 * M_PI));
  } catch (const railsim::ModelError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
