// The names a study's runs and speeds give their files and labels: shared by the study reader
// (which refuses two runs or speeds that would share a file), the runner, the tables and
// `railsim simulate`.
#pragma once

#include <string>

#include "study/study_description.h"

namespace railsim {

// "history_<run slug>_<speed>.csv"; see getRunSlug and getSpeedTag.
std::string getHistoryFileName(const StudyRun& run, double speed_m_s);
// The label in lower case with every run of other characters than [a-z0-9.] as one '_'.
std::string getRunSlug(const StudyRun& run);
// "80kmh", "80.5kmh": the speed in km/h to 0.1 km/h.
std::string getSpeedTag(double speed_m_s);

}  // namespace railsim
