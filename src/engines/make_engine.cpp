// The one place that knows every engine.
#include <stdexcept>
#include <string>

#include "run/engine.h"
#include "simbody/simbody_engine.h"
#include "statespace/linear_model_engine.h"
#include "statespace/state_space_engine.h"

namespace railsim {

std::unique_ptr<Engine> makeEngine(EngineKind kind, const VehicleLayout& layout) {
  switch (kind) {
    case EngineKind::kSimbody:  // one vehicle for every plane
      return std::make_unique<SimbodyEngine>(layout);
    case EngineKind::kStateSpace:
      // The vertical plane is the thesis's model with its controlled simulator; the others are
      // the one linear model's, passive.
      if (layout.getPlane() == Plane::kVertical) return std::make_unique<StateSpaceEngine>(layout);
      return std::make_unique<LinearModelEngine>(layout);
  }
  throw std::logic_error("an engine kind without an engine");
}

}  // namespace railsim
