// Fuzz target: the measured-profile CSV reader. An accepted profile must be usable as it is:
// finite heights, slopes and curvatures over the distances it covers.
#include <cmath>
#include <cstdint>

#include "fuzz_input.h"
#include "model/model_error.h"
#include "track/measured_profile.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railsim;
  static fuzz::InputFile file("profile.csv");
  try {
    const TabulatedProfile profile = loadMeasuredProfile(file.write(data, size));
    fuzz::require(profile.getEnd() > profile.getStart());
    for (double f : {0.0, 0.37, 0.5, 1.0}) {
      const ProfilePoint p =
          profile.calcAt(profile.getStart() + f * (profile.getEnd() - profile.getStart()));
      fuzz::require(std::isfinite(p.z_m) && std::isfinite(p.slope) &&
                    std::isfinite(p.curvature_per_m));
    }
  } catch (const ModelError&) {
  }
  return 0;
}
