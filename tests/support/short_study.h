// A short study the study tests share: configuration 1, 4 s runs settled after 1 s, 512-sample
// PSD segments, the passive run only; callers add runs and change what they test.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/study_description.h"
#include "support/test_paths.h"

namespace railsim::test {

inline StudyDescription makeShortStudy(const std::string& track,
                                       const std::vector<double>& speeds_km_h) {
  StudyDescription study;
  study.path = "test";
  study.title = "test";
  study.vehicle_path = sourcePath("models/config1.urdf");
  for (double v : speeds_km_h) study.speeds_m_s.push_back(v / 3.6);
  study.simulation.duration_s = 4.0;
  study.settle_s = 1.0;
  study.psd_segment = 512;
  study.track.track = track;
  study.runs.push_back({"Passive", std::nullopt, -1, 0});
  return study;
}

}  // namespace railsim::test
