// The one exception a model file raises: a single line naming file, line, element and what was
// expected, for example
//   models/bad.urdf:12: <rail:spring_damper name="p11">: attribute 'stiffness' must be > 0, got
//   "-5"
#pragma once

#include <stdexcept>
#include <string>

namespace railsim {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace railsim
