#include "study/study_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "model/number_text.h"
#include "study/result_columns.h"
#include "study/study_runner.h"

namespace railsim {
namespace {

constexpr int kLabelWidth = 26, kCellWidth = 11;

std::string formatCell(double value, const char* format = "%.4g") {
  return formatNumber(value, format);
}

std::string pad(const std::string& text, int width, bool left = false) {
  if (static_cast<int>(text.size()) >= width) return text + " ";
  const std::string space(width - text.size(), ' ');
  return left ? text + space : space + text;
}

// A grid as aligned text: each column as wide as its widest cell.
void printGrid(std::ostream& out, const ResultGrid& grid) {
  std::vector<int> width(grid.headers.size(), kCellWidth);
  const auto widen = [&](const std::vector<std::string>& cells) {
    for (size_t k = 0; k < cells.size() && k < width.size(); ++k)
      width[k] = std::max(width[k], static_cast<int>(cells[k].size()) + 2);
  };
  widen(grid.headers), widen(grid.units);
  for (const ResultGrid::Row& row : grid.rows) widen(row.cells);
  int label = kLabelWidth;
  for (const ResultGrid::Row& row : grid.rows)
    label = std::max(label, static_cast<int>(row.label.size()) + 1);
  const auto line = [&](const std::string& head, const std::vector<std::string>& cells) {
    std::string text = pad(head, label, true);
    for (size_t k = 0; k < cells.size(); ++k) text += pad(cells[k], width[k]);
    out << text.substr(0, text.find_last_not_of(' ') + 1) << "\n";
  };
  // A title wider than the rows' labels goes on a line of its own.
  if (static_cast<int>(grid.title.size()) >= label) out << grid.title << "\n";
  line(static_cast<int>(grid.title.size()) >= label ? "" : grid.title, grid.headers);
  if (!grid.units.empty()) line("", grid.units);
  for (const ResultGrid::Row& row : grid.rows) line(row.label, row.cells);
}

// The rows of a CSV file of `table`: per speed, run and item, its fields and every column.
std::string formatTableCsv(const ResultTable& table, const StudyResults& results) {
  std::ostringstream csv;
  csv << "speed_km_h,run";
  for (const std::string& key : table.field_keys) csv << "," << key;
  for (const ResultColumn& c : table.columns) csv << "," << c.key;
  csv << "\n";
  for (size_t s = 0; s < results.study.speeds_m_s.size(); ++s)
    for (size_t r = 0; r < results.runs.size(); ++r)
      for (size_t i = 0; i < table.items.size(); ++i) {
        csv << formatCell(results.study.speeds_m_s[s] * 3.6, "%.10g") << ","
            << results.study.runs[r].label;
        for (const std::string& field : table.items[i].fields) csv << "," << field;
        for (size_t c = 0; c < table.columns.size(); ++c)
          csv << "," << formatResultCell(calcResultCell(table, c, {results, r, s, i}), "%.10g");
        csv << "\n";
      }
  return csv.str();
}

}  // namespace

std::map<int, std::vector<size_t>> findSweeps(const StudyResults& results) {
  std::map<int, std::vector<size_t>> entries;
  for (size_t r = 1; r < results.study.runs.size(); ++r)
    entries[results.study.runs[r].entry].push_back(r);
  for (auto it = entries.begin(); it != entries.end();)
    it = it->second.size() > 1 ? std::next(it) : entries.erase(it);
  return entries;
}

std::string formatStudyTables(const StudyResults& results) {
  return formatStudyTables(results, makeResultTables(results));
}

std::string formatStudyTables(const StudyResults& results, const std::vector<ResultTable>& tables) {
  const StudyDescription& study = results.study;
  std::ostringstream out;
  for (size_t s = 0; s < study.speeds_m_s.size(); ++s) {
    out << study.title << ": " << formatCell(study.speeds_m_s[s] * 3.6, "%.1f")
        << " km/h, RMS over " << study.settle_s << "-" << study.simulation.duration_s << " s, "
        << getEngineName(study.engine) << " engine\n\n";
    for (const ResultTable& table : tables) {
      if (table.items.empty()) continue;
      for (const ResultGrid& grid : layOutResultTable(table, results, s)) printGrid(out, grid);
      out << "\n";
    }
  }
  out << study.title << ": mean over the speeds\n\n";
  for (const ResultGrid& grid : layOutSummary(tables, results)) {
    printGrid(out, grid);
    out << "\n";
  }
  for (const auto& [entry, sweep] : findSweeps(results)) {
    out << study.title << ": K_PC sweep of \"" << study.runs[sweep[0]].control->controller
        << "\", mean over the speeds\n\n";
    std::vector<std::string> kpc;
    for (size_t r : sweep) kpc.push_back("K_PC " + formatCell(study.runs[r].control->kpc));
    for (const ResultGrid& grid : layOutSummary(tables, results, sweep, kpc)) {
      printGrid(out, grid);
      out << "\n";
    }
  }
  return out.str();
}

std::vector<std::pair<std::string, std::string>> formatStudyCsvFiles(const StudyResults& results) {
  return formatStudyCsvFiles(results, makeResultTables(results));
}

std::vector<std::pair<std::string, std::string>> formatStudyCsvFiles(
    const StudyResults& results, const std::vector<ResultTable>& tables) {
  const StudyDescription& study = results.study;
  std::vector<std::pair<std::string, std::string>> files;
  for (const ResultTable& table : tables)
    if (!table.items.empty())
      files.emplace_back(table.name + ".csv", formatTableCsv(table, results));

  const auto sweeps = findSweeps(results);
  if (!sweeps.empty()) {
    const std::vector<SummaryCell> cells = listSummaryCells(tables);
    std::ostringstream sweep;
    sweep << "run,controller,kpc";
    for (const SummaryCell& cell : cells) sweep << "," << cell.key;
    sweep << "\n";
    for (const auto& [entry, runs] : sweeps)
      for (size_t r : runs) {
        sweep << study.runs[r].label << "," << study.runs[r].control->controller << ","
              << formatCell(study.runs[r].control->kpc, "%.10g");
        for (const SummaryCell& cell : cells)
          sweep << ","
                << formatResultCell({calcSummary(tables, cell, results, r), std::nullopt}, "%.10g");
        sweep << "\n";
      }
    files.emplace_back("sweep.csv", sweep.str());
  }

  for (size_t s = 0; s < study.speeds_m_s.size() && !results.runs[0][s].support_psd.empty(); ++s) {
    std::ostringstream psd;
    psd << "frequency_Hz";
    for (size_t r = 0; r < results.runs.size(); ++r)
      for (const StudyQuantity& q : results.quantities)
        if (q.support) psd << "," << getRunSlug(study.runs[r]) << "." << q.label << ".acc";
    psd << "\n";
    const Spectrum& first = results.runs[0][s].support_psd.at(0);
    for (size_t k = 0; k < first.frequency_Hz.size(); ++k) {
      psd << formatCell(first.frequency_Hz[k], "%.10g");
      for (size_t r = 0; r < results.runs.size(); ++r)
        for (const Spectrum& p : results.runs[r][s].support_psd)
          psd << "," << formatCell(p.psd[k], "%.10g");
      psd << "\n";
    }
    files.emplace_back("psd_" + getSpeedTag(study.speeds_m_s[s]) + ".csv", psd.str());
  }
  return files;
}

}  // namespace railsim
