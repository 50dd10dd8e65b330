#include "report/report_html.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "analysis/spectrum.h"
#include "model/number_text.h"
#include "study/result_columns.h"

namespace railsim {
namespace {

// A table row: a header cell, then one cell per value.
void writeRow(std::ostream& out, const std::string& head, const std::vector<std::string>& cells,
              const char* cell_tag = "td") {
  out << "<tr><th>" << escapeHtml(head) << "</th>";
  for (const std::string& c : cells)
    out << "<" << cell_tag << ">" << escapeHtml(c) << "</" << cell_tag << ">";
  out << "</tr>\n";
}

void writeModes(std::ostream& out, const std::vector<Mode>& modes) {
  out << "<h2 id=\"modes\">Modes</h2>\n<table class=\"modes\">\n";
  writeRow(out, "#", {"mode", "f [Hz]", "omega_0 [rad/s]", "xi = -Re/Im", "xi = -Re/|lambda|"},
           "th");
  for (size_t m = 0; m < modes.size(); ++m) {
    const Mode& mode = modes[m];
    writeRow(
        out, std::to_string(m + 1),
        {mode.name,
         mode.oscillatory ? formatNumber(mode.damped_angular_frequency_rad_s / (2 * M_PI), "%.4f")
                          : "-",
         mode.oscillatory ? formatNumber(mode.damped_angular_frequency_rad_s, "%.4f") : "-",
         mode.oscillatory ? formatNumber(mode.damping_ratio_thesis, "%.4f") : "-",
         formatNumber(mode.damping_ratio, "%.4f")});
  }
  out << "</table>\n";
}

void writeGrid(std::ostream& out, const ResultGrid& grid) {
  writeRow(out, grid.title, grid.headers, "th");
  if (!grid.units.empty()) writeRow(out, "", grid.units, "th");
  for (const ResultGrid::Row& row : grid.rows) writeRow(out, row.label, row.cells);
}

// Per speed, every table of the study (result_columns.h) as the terminal shows it, then the
// summary over the speeds.
void writeTables(std::ostream& out, const StudyResults& results,
                 const std::vector<ResultTable>& tables) {
  const StudyDescription& study = results.study;
  out << "<h2 id=\"rms\">RMS after " << formatNumber(study.settle_s, "%g")
      << " s, and variation % = 100 (rms_P - rms_C) / rms_P</h2>\n";
  for (size_t s = 0; s < study.speeds_m_s.size(); ++s) {
    out << "<h3>" << formatNumber(study.speeds_m_s[s] * 3.6, "%g") << " km/h</h3>\n";
    out << "<table class=\"rms\">\n";
    for (const ResultTable& table : tables)
      for (const ResultGrid& grid : layOutResultTable(table, results, s)) writeGrid(out, grid);
    out << "</table>\n";
  }
  out << "<h3>Mean over the speeds</h3>\n<table class=\"summary\">\n";
  for (const ResultGrid& grid : layOutSummary(tables, results)) writeGrid(out, grid);
  out << "</table>\n";
}

}  // namespace

std::string escapeHtml(const std::string& text) {
  std::string escaped;
  for (char c : text) {
    switch (c) {
      case '&':
        escaped += "&amp;";
        break;
      case '<':
        escaped += "&lt;";
        break;
      case '>':
        escaped += "&gt;";
        break;
      case '"':
        escaped += "&quot;";
        break;
      case '\'':
        escaped += "&#39;";
        break;
      default:
        escaped += c;
    }
  }
  return escaped;
}

std::string formatReportHtml(const StudyResults& results, const VehicleDescription& vehicle,
                             const std::vector<Mode>& modes, const std::vector<Figure>& figures) {
  return formatReportHtml(results, vehicle, modes, figures, makeResultTables(results));
}

std::string formatReportHtml(const StudyResults& results, const VehicleDescription& vehicle,
                             const std::vector<Mode>& modes, const std::vector<Figure>& figures,
                             const std::vector<ResultTable>& tables) {
  const StudyDescription& study = results.study;
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << escapeHtml(study.title) << "</title>\n<style>\n"
      << "body { font-family: sans-serif; max-width: 1450px; margin: 1em auto; padding: 0 1em; }\n"
      << "table { border-collapse: collapse; margin: 0.5em 0 1.5em; }\n"
      << "th, td { border: 1px solid #bbb; padding: 2px 8px; text-align: right; }\n"
      << "th:first-child, table.modes td:nth-child(2) { text-align: left; }\n"
      << "figure { margin: 1.5em 0; } img { max-width: 100%; height: auto; }\n"
      << "figcaption { color: #333; }\n</style>\n</head>\n<body>\n";
  out << "<h1>" << escapeHtml(study.title) << "</h1>\n<p>Study file " << escapeHtml(study.path)
      << "; vehicle " << escapeHtml(vehicle.name) << " (" << escapeHtml(study.vehicle_path)
      << "); track " << escapeHtml(study.track.track) << "; " << study.runs.size() << " runs at ";
  for (size_t s = 0; s < study.speeds_m_s.size(); ++s)
    out << (s ? ", " : "") << formatNumber(study.speeds_m_s[s] * 3.6, "%g");
  out << " km/h, " << formatNumber(study.simulation.duration_s, "%g") << " s each, RMS after "
      << formatNumber(study.settle_s, "%g") << " s. Made by <code>railsim report</code>; the "
      << "tables' numbers are also in the rms and forces files (CSV or MAT) beside this page. "
      << "The modes and frequency responses are the state-space model's, whatever the runs' "
      << "engine.</p>\n";
  out << "<ul>\n<li><a href=\"#modes\">Modes</a></li>\n<li><a href=\"#rms\">RMS tables</a></li>\n";
  for (const Figure& f : figures)
    out << "<li><a href=\"#" << escapeHtml(f.name) << "\">" << escapeHtml(f.title) << "</a></li>\n";
  out << "</ul>\n";
  writeModes(out, modes);
  writeTables(out, results, tables);
  out << "<h2 id=\"figures\">Figures</h2>\n";
  for (const Figure& f : figures)
    out << "<figure id=\"" << escapeHtml(f.name) << "\">\n<img src=\"" << escapeHtml(f.name)
        << ".png\" width=\"" << f.width_px << "\" height=\"" << f.height_px << "\" alt=\""
        << escapeHtml(f.title) << "\">\n<figcaption>" << escapeHtml(f.caption) << " <a href=\""
        << escapeHtml(f.name) << ".svg\">SVG</a></figcaption>\n</figure>\n";
  out << "</body>\n</html>\n";
  return out.str();
}

}  // namespace railsim
