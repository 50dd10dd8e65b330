#include "study/sweep_outcome.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "model/number_text.h"

namespace railsim {
namespace {

void writeNumber(std::ostream& out, const std::optional<double>& value) {
  if (value && !std::isfinite(*value))
    throw std::logic_error("sweep: a design's result is not finite");
  out << ' ' << (value ? formatNumber(*value, "%.17g") : "-");
}

void writeNumbers(std::ostream& out, const std::vector<std::optional<double>>& values) {
  out << values.size();
  for (const std::optional<double>& v : values) writeNumber(out, v);
  out << '\n';
}

std::vector<std::optional<double>> readNumbers(std::istream& in) {
  size_t n = 0;
  if (!(in >> n) || n > 1000000) throw std::logic_error("sweep: a rank's results are malformed");
  std::vector<std::optional<double>> values(n);
  for (std::optional<double>& v : values) {
    std::string word;
    in >> word;
    if (word == "-") continue;
    size_t used = 0;
    try {
      v = std::stod(word, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != word.size())
      throw std::logic_error("sweep: a rank's results are malformed");
  }
  if (!in) throw std::logic_error("sweep: a rank's results are malformed");
  return values;
}

std::vector<double> readPresent(std::istream& in) {
  std::vector<double> values;
  for (const std::optional<double>& v : readNumbers(in)) {
    if (!v) throw std::logic_error("sweep: a rank's results are malformed");
    values.push_back(*v);
  }
  return values;
}

}  // namespace

std::vector<SweepRunOutcome> summarizeSweepRuns(const StudyResults& results,
                                                const std::vector<ResultTable>& tables) {
  const std::vector<SummaryCell> cells = listSummaryCells(tables);
  std::vector<SweepRunOutcome> runs;
  for (size_t r = 0; r < results.runs.size(); ++r) {
    SweepRunOutcome run{results.study.runs[r].label, {}};
    for (const SummaryCell& cell : cells)
      run.summary.push_back(calcSummary(tables, cell, results, r));
    runs.push_back(std::move(run));
  }
  return runs;
}

std::string serializeDesign(size_t d, const DesignOutcome& design) {
  std::ostringstream out;
  out << "design " << d << '\n';
  writeNumbers(out, std::vector<std::optional<double>>(design.values.begin(), design.values.end()));
  writeNumbers(out, {design.bogie_bounce_Hz, design.bending_1_Hz});
  writeNumbers(out, {design.critical_speed_km_h, design.hunting_Hz});
  out << design.runs.size() << '\n';
  for (const SweepRunOutcome& r : design.runs) {
    out << r.label.size() << ' ' << r.label << '\n';
    writeNumbers(out, r.summary);
  }
  return out.str();
}

void deserializeDesigns(const std::string& text, std::vector<DesignOutcome>& designs) {
  std::istringstream in(text);
  std::string word;
  size_t d = 0;
  while (in >> word >> d) {
    if (word != "design" || d >= designs.size())
      throw std::logic_error("sweep: a rank's results are malformed");
    DesignOutcome& design = designs[d];
    design.values = readPresent(in);
    const std::vector<double> f = readPresent(in);
    if (f.size() != 2) throw std::logic_error("sweep: a rank's results are malformed");
    design.bogie_bounce_Hz = f[0], design.bending_1_Hz = f[1];
    const std::vector<std::optional<double>> critical = readNumbers(in);
    if (critical.size() != 2) throw std::logic_error("sweep: a rank's results are malformed");
    design.critical_speed_km_h = critical[0], design.hunting_Hz = critical[1];
    size_t runs = 0;
    if (!(in >> runs) || runs > 100000)
      throw std::logic_error("sweep: a rank's results are malformed");
    design.runs.resize(runs);
    for (SweepRunOutcome& r : design.runs) {
      size_t length = 0;
      if (!(in >> length) || length > 100000)
        throw std::logic_error("sweep: a rank's results are malformed");
      in.get();  // the space
      r.label.resize(length);
      in.read(r.label.data(), static_cast<std::streamsize>(length));
      r.summary = readNumbers(in);
    }
  }
  if (!in.eof()) throw std::logic_error("sweep: a rank's results are malformed");
}

std::string formatSweepCsv(const SweepDescription& sweep, const std::vector<ResultTable>& tables,
                           const std::vector<DesignOutcome>& designs) {
  const std::vector<SummaryCell> cells = listSummaryCells(tables);
  std::ostringstream csv;
  csv << "design";
  for (const SweepParameter& p : sweep.parameters) csv << "," << p.name;
  csv << ",f_bogie_bounce_Hz,f_bending_1_Hz,bogie_bounce_to_bending_1,critical_speed_km_h,"
         "hunting_Hz,run";
  for (const SummaryCell& cell : cells) csv << "," << cell.key;
  csv << "\n";
  const auto cell = [](double v) { return formatNumber(v); };
  for (size_t d = 0; d < designs.size(); ++d) {
    const DesignOutcome& design = designs[d];
    for (const SweepRunOutcome& r : design.runs) {
      csv << d;
      for (double v : design.values) csv << "," << cell(v);
      // A mode the design does not have (one bogie, an overdamped one): "-".
      const auto frequency = [&](double f) { return f > 0 ? cell(f) : std::string("-"); };
      csv << "," << frequency(design.bogie_bounce_Hz) << "," << frequency(design.bending_1_Hz)
          << ","
          << (design.bending_1_Hz > 0 && design.bogie_bounce_Hz > 0
                  ? cell(design.bogie_bounce_Hz / design.bending_1_Hz)
                  : "-")
          << "," << (design.critical_speed_km_h ? cell(*design.critical_speed_km_h) : "-") << ","
          << (design.hunting_Hz ? cell(*design.hunting_Hz) : "-") << "," << r.label;
      for (size_t k = 0; k < cells.size(); ++k)
        csv << "," << (k < r.summary.size() && r.summary[k] ? cell(*r.summary[k]) : "-");
      csv << "\n";
    }
  }
  return csv.str();
}

size_t findSummaryCell(const std::vector<ResultTable>& tables, const std::string& key) {
  const std::vector<SummaryCell> cells = listSummaryCells(tables);
  for (size_t k = 0; k < cells.size(); ++k)
    if (cells[k].key == key) return k;
  throw std::logic_error("no summary cell " + key);
}

}  // namespace railsim
