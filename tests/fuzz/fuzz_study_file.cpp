// Fuzz target: the study-file reader (toml++ and our typed keys). An accepted study has the
// passive run first, at least one speed, and a duration that holds its settling time.
#include <cstdint>

#include "fuzz_input.h"
#include "model/model_error.h"
#include "study/study_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railsim;
  static fuzz::InputFile file("study.toml");
  try {
    const StudyDescription study = loadStudy(file.write(data, size));
    fuzz::require(!study.runs.empty() && !study.runs[0].control);
    fuzz::require(!study.speeds_m_s.empty());
    fuzz::require(study.settle_s < study.simulation.duration_s);
  } catch (const ModelError&) {
  }
  return 0;
}
