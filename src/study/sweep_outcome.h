// What one design of a sweep gives (study/sweep_file.h): its parameter values, two natural
// frequencies and, per run, the study's summary over the speeds (result_columns.h's summary
// cells, in their order). Plain numbers, so that an MPI rank can send its designs to the root as
// text and the root writes what one process would; the message and sweep.csv are both laid out
// from the result tables' summary cells, so a summarised column reaches them without code here.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "study/result_columns.h"
#include "study/sweep_file.h"

namespace railsim {

struct SweepRunOutcome {
  std::string label;
  std::vector<std::optional<double>> summary;  // per listSummaryCells(tables); none: "-"
};

struct DesignOutcome {
  std::vector<double> values;                        // per sweep parameter
  double bogie_bounce_Hz = 0.0, bending_1_Hz = 0.0;  // 0: the vehicle has no such mode
  // The passive design's linear critical speed and hunting frequency (a vehicle with lateral
  // data); none: no lateral data, or stable over the whole scan, or unstable from its start.
  std::optional<double> critical_speed_km_h, hunting_Hz;
  std::vector<SweepRunOutcome> runs;
};

// Every run of `results` summarised by `tables`' summary cells.
std::vector<SweepRunOutcome> summarizeSweepRuns(const StudyResults& results,
                                                const std::vector<ResultTable>& tables);

// Design d as text (numbers with 17 digits, exact; labels with their length; "-" for none), and
// every design of a text of such designs into its slot of `designs`. Throws std::logic_error for
// a non-finite number and for a text that is not such designs.
std::string serializeDesign(size_t d, const DesignOutcome& design);
void deserializeDesigns(const std::string& text, std::vector<DesignOutcome>& designs);

// sweep.csv: one row per design and run: the parameters, the two frequencies and their ratio,
// the critical speed and hunting frequency, the run and its summary cells ("-" where a design has
// none).
std::string formatSweepCsv(const SweepDescription& sweep, const std::vector<ResultTable>& tables,
                           const std::vector<DesignOutcome>& designs);

// The index of the summary cell `key` of `tables`; throws std::logic_error when there is none.
size_t findSummaryCell(const std::vector<ResultTable>& tables, const std::string& key);

}  // namespace railsim
