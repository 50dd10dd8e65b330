// Fuzz target: the time-history CSV reader (railsim psd and compare read what simulate wrote). An
// accepted history has one column per name, all of the same length, at least two samples.
#include <cstdint>

#include "fuzz_input.h"
#include "io/time_history_csv.h"
#include "model/model_error.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace railsim;
  static fuzz::InputFile file("history.csv");
  try {
    const TimeHistory history = readTimeHistoryCsv(file.write(data, size));
    fuzz::require(history.names.size() == history.columns.size());
    fuzz::require(history.getNumSamples() >= 2);
    for (const auto& column : history.columns)
      fuzz::require(column.size() == history.getNumSamples());
  } catch (const ModelError&) {
  }
  return 0;
}
