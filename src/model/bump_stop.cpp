// The vertical bump stop (issue 20, item 2), a registered element law (element_law.h):
//
//   <rail:bump_stop name="..." clearance="c" stiffness="k" cubic_stiffness="k3">
//     <rail:upper .../><rail:lower .../>
//   </rail:bump_stop>
//
// It closes once the element is compressed by more than its clearance c from the loaded
// equilibrium (dL < -c) and then pushes the ends apart progressively: with the penetration
// p = -dL - c > 0, F_upper = k p + k3 p^3 (up), stored energy k p^2/2 + k3 p^4/4; no force while
// open, nothing dissipated, nothing carried at rest (c > 0). A rebound stop, damping in the
// stop and a contact stiffness from a material are left out (our choice; none is in the thesis).
#include <memory>

#include "model/element_law.h"

namespace railsim {
namespace {

class BumpStop : public ElementLaw {
 public:
  BumpStop(double clearance_m, double stiffness_N_per_m, double cubic_stiffness_N_per_m3)
      : c_(clearance_m), k_(stiffness_N_per_m), k3_(cubic_stiffness_N_per_m3) {}
  const char* getKindName() const override { return "bump stop"; }
  double calcForce(double elongation_m, double) const override {
    const double p = calcPenetration(elongation_m);
    return k_ * p + k3_ * p * p * p;
  }
  double calcPotentialEnergy(double elongation_m) const override {
    const double p = calcPenetration(elongation_m);
    return 0.5 * k_ * p * p + 0.25 * k3_ * p * p * p * p;
  }
  double calcDissipatedPower(double, double) const override { return 0.0; }

 private:
  double calcPenetration(double elongation_m) const {
    const double p = -elongation_m - c_;
    return p > 0.0 ? p : 0.0;
  }
  double c_, k_, k3_;
};

std::shared_ptr<const ElementLaw> readBumpStop(const XmlReader& xml,
                                               const tinyxml2::XMLElement& element) {
  const double clearance = xml.requirePositive(element, "clearance");
  const double stiffness = xml.requirePositive(element, "stiffness");
  const double cubic = element.Attribute("cubic_stiffness") != nullptr
                           ? xml.requireNonNegative(element, "cubic_stiffness")
                           : 0.0;
  return std::make_shared<BumpStop>(clearance, stiffness, cubic);
}

}  // namespace

ElementLawType makeBumpStopType() {
  return {"bump_stop", {"clearance", "stiffness", "cubic_stiffness"}, &readBumpStop};
}

}  // namespace railsim
