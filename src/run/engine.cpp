// The engines' names; makeEngine, which knows every engine, lives in engines/make_engine.cpp.
#include "run/engine.h"

#include <stdexcept>

namespace railsim {

EngineKind parseEngineKind(const std::string& name) {
  if (name == "statespace") return EngineKind::kStateSpace;
  if (name == "simbody") return EngineKind::kSimbody;
  throw std::invalid_argument("--engine expects statespace or simbody, got \"" + name + "\"");
}

const char* getEngineName(EngineKind kind) {
  return kind == EngineKind::kSimbody ? "simbody" : "statespace";
}

}  // namespace railsim
