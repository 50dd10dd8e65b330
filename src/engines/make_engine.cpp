// The one place that knows every engine.
#include <stdexcept>
#include <string>

#include "run/engine.h"
#include "run/lateral_engine.h"
#include "simbody/lateral_simbody.h"
#include "simbody/simbody_engine.h"
#include "statespace/lateral_engine.h"
#include "statespace/state_space_engine.h"

namespace railsim {

std::unique_ptr<Engine> makeEngine(EngineKind kind, const VehicleLayout& layout) {
  // The lateral plane and 3d have their linear model (statespace/linear_model.h) but no engine
  // behind this interface yet (issue 20).
  if (layout.getPlane() != Plane::kVertical)
    throw std::invalid_argument(std::string("the engines run the vertical plane only, not ") +
                                getPlaneName(layout.getPlane()));
  if (kind == EngineKind::kSimbody) return std::make_unique<SimbodyEngine>(layout);
  return std::make_unique<StateSpaceEngine>(layout);
}

std::unique_ptr<LateralEngine> makeLateralEngine(EngineKind kind, const LateralLayout& layout) {
  if (kind == EngineKind::kSimbody) return std::make_unique<LateralSimbodyEngine>(layout);
  return std::make_unique<LateralStateSpaceEngine>(layout);
}

}  // namespace railsim
