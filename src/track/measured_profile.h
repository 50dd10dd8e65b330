// A measured vertical profile read from a CSV file: lines "distance_m,z_m" (a header line that does
// not start with a number is skipped), distances increasing at a uniform spacing. Slopes and
// curvatures come from central differences; the result is tabulated like a synthesized profile.
#pragma once

#include <string>

#include "track/track_profile.h"

namespace railsim {

// The ranges of a measured profile: heights (an irregularity, not a gradient), distances, and the
// spacing of the points.
inline constexpr double kMaxProfileHeight_m = 1.0;
inline constexpr double kMaxProfileDistance_m = 1e7;
inline constexpr double kMinProfileSpacing_m = 1e-3;

// Throws ModelError "<file>:<line>: ..." for a missing file, a line that is not two finite
// numbers or out of these ranges, distances that do not increase uniformly (within 1e-6 of the
// spacing), or fewer than three points.
TabulatedProfile loadMeasuredProfile(const std::string& path);

}  // namespace railsim
