// The thesis's tables (5.2-5.24) from a study's results: per speed, the RMS of displacement and
// acceleration of each quantity for every run with the variation % against the passive run,
// then the dampers' RMS force and its ratio to the passive damper's; a summary over the speeds;
// and for a [[run]] with a list of K_PC values, the sweep (force ratio and variation % against
// K_PC, section 5.1.1). As text for the terminal and as CSV files.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "study/result_columns.h"
#include "study/study_results.h"

namespace railsim {

// Variation % = 100 (rms_passive - rms_run) / rms_passive, as the thesis defines it (positive
// is better); numbers to four significant digits.
std::string formatStudyTables(const StudyResults& results);
std::string formatStudyTables(const StudyResults& results, const std::vector<ResultTable>& tables);

// The runs of each [[run]] entry with more than one K_PC value (a sweep), by entry.
std::map<int, std::vector<size_t>> findSweeps(const StudyResults& results);

// File name and contents of every CSV of the tables: rms.csv, forces.csv, bands.csv, sweep.csv
// (when the study has a sweep) and psd_<speed>.csv per speed.
std::vector<std::pair<std::string, std::string>> formatStudyCsvFiles(const StudyResults& results);
std::vector<std::pair<std::string, std::string>> formatStudyCsvFiles(
    const StudyResults& results, const std::vector<ResultTable>& tables);

}  // namespace railsim
