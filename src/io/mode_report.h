// The modal-analysis tables: natural frequencies (like thesis Tables 3.6, 3.16) and mode shapes
// (amplitude and phase per free coordinate, like Tables 3.7, 3.17), as text or CSV.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "analysis/modal_analysis.h"
#include "statespace/state_space_model.h"

namespace railsim {

void writeModeTable(std::ostream& out, const std::vector<Mode>& modes,
                    const std::vector<Coordinate>& free_coordinates);

// One row per mode: eigenvalue, frequencies, damping ratios, then amplitude and phase columns.
std::string formatModeCsv(const std::vector<Mode>& modes,
                          const std::vector<Coordinate>& free_coordinates);

}  // namespace railsim
