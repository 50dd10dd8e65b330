// Fuzz target: the model loader (urdfdom, tinyxml2 and our extension elements) and, for every
// model it accepts, the vehicle layout and the state-space model built from it, and the lateral
// and 3d layouts (their statics among them) with the linear model of each. A ModelError is the
// documented answer to bad input; any other exception escapes and is reported as a crash.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_input.h"
#include "model/model_error.h"
#include "model/model_loader.h"
#include "run/vehicle_layout.h"
#include "statespace/linear_model.h"
#include "statespace/state_space_model.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railsim;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const VehicleDescription vehicle = loadVehicleFromString(text, "fuzz.urdf");
    fuzz::require(!vehicle.bodies.empty());
    const VehicleLayout layout(vehicle, !vehicle.semi_active_dampers.empty());
    fuzz::require(layout.getChannelNames().size() > 1);
    const StateSpaceModel model(layout);
    fuzz::require(model.getA().allFinite());
  } catch (const ModelError&) {
  }
  for (Plane plane : {Plane::kLateral, Plane::k3d}) try {
      const VehicleDescription vehicle = loadVehicleFromString(text, "fuzz.urdf");
      const LinearModel linear{VehicleLayout(vehicle, false, plane)};
      fuzz::require(linear.calcA(30.0).allFinite());
    } catch (const ModelError&) {
    }
  return 0;
}
