// The registered element laws (element_law.h): a new nonlinear kind is its own file and one line
// here.
#include "model/element_law.h"

namespace railsim {

ElementLawType makeBumpStopType();  // bump_stop.cpp

const std::vector<ElementLawType>& getElementLawTypes() {
  static const std::vector<ElementLawType> types = {
      makeBumpStopType(),
  };
  return types;
}

}  // namespace railsim
