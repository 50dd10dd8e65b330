// Configuration 1 with a vertical bump stop beside primary_11 (issue 20, item 2): clearance c,
// stiffness k, cubic stiffness k3, between bogie_1 at x = -1.25 m and wheelset_11.
#pragma once

#include <string>

#include "model/model_loader.h"
#include "model/number_text.h"
#include "support/test_paths.h"

namespace railsim::test {

struct BumpStopData {
  double clearance_m = 2e-3, stiffness_N_per_m = 5e6, cubic_stiffness_N_per_m3 = 1e12;
};

inline std::string makeBumpStopElement(const BumpStopData& b, const std::string& extra = "") {
  return "  <rail:bump_stop name=\"stop_11\" clearance=\"" + formatNumber(b.clearance_m) +
         "\" stiffness=\"" + formatNumber(b.stiffness_N_per_m) + "\" cubic_stiffness=\"" +
         formatNumber(b.cubic_stiffness_N_per_m3) + "\"" + extra +
         ">\n    <rail:upper link=\"bogie_1\" xyz=\"-1.25 0 0\"/><rail:lower "
         "link=\"wheelset_11\"/>\n  </rail:bump_stop>\n";
}

// config1.urdf's text with `element` before its closing </robot>.
inline std::string addToConfig1(const std::string& element) {
  std::string text = readText(sourcePath("models/config1.urdf"));
  text.insert(text.rfind("</robot>"), element);
  return text;
}

inline VehicleDescription loadConfig1WithStop(const BumpStopData& b) {
  return loadVehicleFromString(addToConfig1(makeBumpStopElement(b)), "stop.urdf");
}

}  // namespace railsim::test
