// Nonlinear element kinds as registered laws (issue 20, item 2): a kind is one file that reads
// its attributes and gives its force law, plus one line in element_laws.cpp. The element acts
// along the Ground vertical between its two ends like the others (vehicle_description.h:
// dL = z_upper - z_lower from the reference configuration, positive in tension); the Simbody
// engine applies any law through one force element, and the linear models refuse it by name.
//
// Contract of a law: F(dL, dL') is the force on the upper end (up; the lower end gets the
// opposite); F = -dV/d(dL) + F_d with V the stored energy and F_d dL' <= 0 the dissipative part,
// so that the energy balance closes; F(0, 0) = 0 and V(0) = 0, since the reference configuration
// is the loaded equilibrium and a law carries nothing at rest (checked when the file is read).
#pragma once

#include <tinyxml2.h>

#include <memory>
#include <string>
#include <vector>

#include "model/xml_reader.h"

namespace railsim {

class ElementLaw {
 public:
  virtual ~ElementLaw() = default;
  // The kind's name for messages, e.g. "bump stop".
  virtual const char* getKindName() const = 0;
  // F_upper [N] at the elongation dL [m] and its rate dL' [m/s].
  virtual double calcForce(double elongation_m, double rate_m_s) const = 0;
  // The energy V(dL) [J] the element stores (0 at dL = 0).
  virtual double calcPotentialEnergy(double elongation_m) const = 0;
  // The power it dissipates, -F_d dL' >= 0 [W].
  virtual double calcDissipatedPower(double elongation_m, double rate_m_s) const = 0;
};

// One registered kind: the element <rail:TAG>, the attributes it takes besides name (checked for
// misspellings), and how to read them (throwing ModelError through `xml` on bad values).
struct ElementLawType {
  const char* tag;
  std::vector<std::string> attributes;
  std::shared_ptr<const ElementLaw> (*read)(const XmlReader& xml,
                                            const tinyxml2::XMLElement& element);
};

// Every registered kind (element_laws.cpp).
const std::vector<ElementLawType>& getElementLawTypes();

}  // namespace railsim
