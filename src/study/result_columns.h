// A study's results as data: every table a study writes is declared once, here, as items (a
// quantity, a damper, a comfort point) and columns (label, unit, format and how a cell is computed
// from a run's summary). The terminal's tables and the CSV files (study_tables.h), the report's
// page (report/report_html.h), the MAT files (made from the CSV) and a sweep's table and its
// message between MPI ranks (sweep_outcome.h) are all rendered from that one list, so that a new
// column is added in makeResultTables and nowhere else.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "study/study_results.h"

namespace railsim {

// One cell: a number, a text (a comfort class, a channel name), or neither: "-" (the quantity does
// not exist for this run, e.g. EN 12299's index of a record shorter than one block).
struct ResultCell {
  std::optional<double> number;
  std::optional<std::string> text;
};

// Where a cell is computed: run `run` (0 is the passive run) at speed `speed`, item `item`.
struct CellContext {
  const StudyResults& results;
  size_t run = 0, speed = 0, item = 0;
  const RunSummary& getRun() const { return results.runs[run][speed]; }
  const RunSummary& getPassive() const { return results.runs[0][speed]; }
};

// A row key of a table: what the column values are of.
struct ResultItem {
  std::string label;                // text and HTML headers, the sweep's key suffix: "z_A", "R"
  std::string unit;                 // for a column without its own unit: "mm"
  std::string block;                // the terminal groups a table's items by it: "displacements"
  std::vector<std::string> fields;  // the CSV's key fields, one per ResultTable::field_keys
};

struct ResultColumn {
  std::string key;    // CSV header and MAT variable: "rms", "wb_rms_m_s2"
  std::string label;  // terminal and HTML header after the item's label; empty: the item's alone
  std::string unit;   // empty: the item's unit
  const char* format = "%.4g";  // terminal and HTML; the CSV has 10 significant digits
  // The terminal and the page: a cell per item in the table's row of a run, a row of its own
  // below each controlled run (a variation %), or only in the files.
  enum class Shown { kCell, kRowBelow, kFileOnly } shown = Shown::kCell;
  std::function<bool(size_t item)> applies;  // empty: every item; elsewhere "-"
  std::function<ResultCell(const CellContext&)> calc;
  // Over the speeds, one number per run: the study's summary, its K_PC sweep, a sweep's table and
  // its MPI message. Empty summary_key: not summarised. summarize empty: the mean over the
  // speeds of calc's number (none when a speed has none).
  std::string summary_key;                           // "acc_variation_percent"
  std::function<bool(size_t item)> summary_applies;  // empty: as applies
  std::function<std::optional<double>(const StudyResults&, size_t run, size_t item)> summarize;
  bool summary_per_item = true;  // the key gets "_<item label>" (an item with a label)
};

struct ResultTable {
  std::string name;                     // the CSV file's stem: "rms" writes rms.csv
  std::string title;                    // the terminal's and the page's heading
  std::vector<std::string> field_keys;  // CSV headers of the items' fields: "quantity", "channel"
  std::vector<ResultItem> items;        // a table without items is not written
  std::vector<ResultColumn> columns;
};

// Every table of a study with these quantities, dampers and comfort points (results.runs is not
// read: the list is the same before and after the runs). Tables: rms (each quantity's
// displacement and acceleration RMS, variation %), forces (each damper's force RMS, their mean and
// the mean's ratio to the passive run's), comfort (per comfort point: Wb, Wk, a95, N_MV, class,
// Sperling's Wz), bands (the support points' acceleration variation and where their PSD is below
// the passive run's).
std::vector<ResultTable> makeResultTables(const StudyResults& results);

// The cell of column `column` of `table` for an item; "-" where the column does not apply.
ResultCell calcResultCell(const ResultTable& table, size_t column, const CellContext& context);

// One number per run over the speeds: column `column`, item `item` of table `table`; its key is
// the column's summary_key, with "_<item label>" when summary_per_item and the item has a label.
struct SummaryCell {
  size_t table = 0, column = 0, item = 0;
  std::string key;
};
std::vector<SummaryCell> listSummaryCells(const std::vector<ResultTable>& tables);
std::optional<double> calcSummary(const std::vector<ResultTable>& tables, const SummaryCell& cell,
                                  const StudyResults& results, size_t run);

// A cell as text: its text, its number in `format`, or "-".
std::string formatResultCell(const ResultCell& cell, const char* format);

// What the terminal and the page show of a table: a grid of text cells, one per block of items.
// A row below a run (a variation %) has `below` set; the passive run has none.
struct ResultGrid {
  std::string title;
  std::vector<std::string> headers, units;  // per cell; units empty when no cell has one
  struct Row {
    std::string label;
    std::vector<std::string> cells;
    bool below = false;
  };
  std::vector<Row> rows;
};
// Table `table` at speed `speed`: every run, its cells (kCell columns, column by column, item by
// item), then its rows below.
std::vector<ResultGrid> layOutResultTable(const ResultTable& table, const StudyResults& results,
                                          size_t speed);
// Over the speeds, for the runs `runs` (labelled by `labels`): per table, its single-item
// summaries in one grid and every column that summarises several items in a grid of its own.
std::vector<ResultGrid> layOutSummary(const std::vector<ResultTable>& tables,
                                      const StudyResults& results, const std::vector<size_t>& runs,
                                      const std::vector<std::string>& labels);
// The same for every run, labelled as in the study.
std::vector<ResultGrid> layOutSummary(const std::vector<ResultTable>& tables,
                                      const StudyResults& results);

}  // namespace railsim
