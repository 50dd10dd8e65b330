// The one place that knows every engine.
#include "run/engine.h"
#include "simbody/simbody_engine.h"
#include "statespace/state_space_engine.h"

namespace railsim {

std::unique_ptr<Engine> makeEngine(EngineKind kind, const VehicleLayout& layout) {
  if (kind == EngineKind::kSimbody) return std::make_unique<SimbodyEngine>(layout);
  return std::make_unique<StateSpaceEngine>(layout);
}

}  // namespace railsim
