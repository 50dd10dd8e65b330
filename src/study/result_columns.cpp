#include "study/result_columns.h"

#include <algorithm>

#include "analysis/spectrum.h"
#include "model/number_text.h"

namespace railsim {
namespace {

ResultCell number(double value) {
  return {value, {}};
}

ResultCell text(const std::string& value) {
  return {std::nullopt, value};
}

// rms.csv: per quantity, the displacement and the acceleration as two items.
ResultTable makeRmsTable(const StudyResults& results) {
  ResultTable table{"rms", "RMS", {"quantity", "channel", "kind", "unit"}, {}, {}};
  const std::vector<StudyQuantity>& q = results.quantities;
  for (const bool acceleration : {false, true})
    for (const StudyQuantity& quantity : q) {
      const std::string& unit = acceleration ? quantity.acceleration_unit : quantity.unit;
      table.items.push_back(
          {quantity.label,
           unit,
           acceleration ? "accelerations" : "displacements",
           {quantity.label, acceleration ? quantity.acceleration_channel : quantity.channel,
            acceleration ? "acceleration" : "displacement", unit}});
    }
  const size_t n = q.size();
  const auto rms = [n](const RunSummary& s, size_t item) {
    return item < n ? s.displacement_rms[item] : s.acceleration_rms[item - n];
  };
  ResultColumn value;
  value.key = "rms";
  value.calc = [rms](const CellContext& c) { return number(rms(c.getRun(), c.item)); };
  table.columns.push_back(value);
  ResultColumn variation;
  variation.key = "variation_percent", variation.label = "variation", variation.unit = "%";
  variation.format = "%.2f", variation.shown = ResultColumn::Shown::kRowBelow;
  variation.calc = [rms](const CellContext& c) {
    return number(calcVariationPercent(rms(c.getPassive(), c.item), rms(c.getRun(), c.item)));
  };
  variation.summary_key = "acc_variation_percent";
  variation.summary_applies = [n](size_t item) { return item >= n; };
  table.columns.push_back(variation);
  return table;
}

// forces.csv: per semi-active damper its force RMS (the passive run's is the damper it replaces),
// then their mean and the mean's ratio to the passive run's.
ResultTable makeForcesTable(const StudyResults& results) {
  ResultTable table{"forces", "damper force RMS [N]", {"damper"}, {}, {}};
  if (results.dampers.empty()) return table;
  for (const DamperChannels& d : results.dampers) table.items.push_back({d.name, "", "", {d.name}});
  const size_t mean = results.dampers.size();
  table.items.push_back({"mean", "", "", {"mean"}});
  const auto isMean = [mean](size_t item) { return item == mean; };
  ResultColumn channel;
  channel.key = "channel", channel.shown = ResultColumn::Shown::kFileOnly;
  channel.calc = [mean](const CellContext& c) {
    if (c.item == mean) return text("");
    const DamperChannels& d = c.results.dampers[c.item];
    if (c.run == 0 && d.passive.empty()) return ResultCell{};
    return text(c.run == 0 ? d.passive : d.controlled);
  };
  table.columns.push_back(channel);
  ResultColumn force;
  force.key = "rms_N";
  force.calc = [mean](const CellContext& c) {
    if (c.item == mean) return number(calcMeanDamperForce(c.getRun()));
    // A lateral damper has no passive counterpart recorded: "-" in the passive run.
    if (c.run == 0 && c.results.dampers[c.item].passive.empty()) return ResultCell{};
    return number(c.getRun().damper_force_rms[c.item]);
  };
  force.summary_key = "mean_force_N", force.summary_applies = isMean;
  force.summary_per_item = false;
  table.columns.push_back(force);
  ResultColumn ratio;
  ratio.key = "ratio", ratio.label = "ratio", ratio.format = "%.3f", ratio.applies = isMean;
  ratio.calc = [](const CellContext& c) {
    const double passive = calcMeanDamperForce(c.getPassive());
    return passive > 0.0 ? number(calcMeanDamperForce(c.getRun()) / passive) : ResultCell{};
  };
  // The thesis's force ratio is of the means over the speeds (3.13 for SkyHook on config 1).
  ratio.summary_key = "force_ratio", ratio.summary_per_item = false;
  ratio.summarize = [](const StudyResults& r, size_t run, size_t) -> std::optional<double> {
    const double ratio = calcForceRatio(r, run);
    return ratio > 0.0 ? std::optional<double>(ratio) : std::nullopt;
  };
  table.columns.push_back(ratio);
  return table;
}

// comfort.csv: per comfort point, EN 12299's weighted RMS and index, and Sperling's Wz.
ResultTable makeComfortTable(const StudyResults& results) {
  ResultTable table{"comfort", "ride comfort, vertical", {"point", "dx_m"}, {}, {}};
  for (const ComfortPoint& p : results.comfort_points)
    table.items.push_back({p.label, "", "", {p.label, formatNumber(p.dx_m, "%.10g")}});
  const auto comfortOf = [](const CellContext& c) -> const ComfortSummary& {
    return c.getRun().comfort[c.item];
  };
  const auto add = [&](const std::string& key, const std::string& label, const std::string& unit,
                       const char* format, ResultColumn::Shown shown,
                       std::function<ResultCell(const CellContext&)> calc,
                       const std::string& summary_key = "") {
    ResultColumn column;
    column.key = key, column.label = label, column.unit = unit, column.format = format;
    column.shown = shown, column.calc = std::move(calc), column.summary_key = summary_key;
    table.columns.push_back(std::move(column));
  };
  using Shown = ResultColumn::Shown;
  // EN 12299's index needs one whole 5 s block after the settling time: "-" otherwise.
  const auto index = [comfortOf](const CellContext& c, auto value) {
    const MeanComfort& m = comfortOf(c).mean_comfort;
    return m.blocks > 0 ? value(m) : ResultCell{};
  };
  add(
      "wb_rms_m_s2", "Wb", "m/s^2", "%.4g", Shown::kCell,
      [comfortOf](const CellContext& c) { return number(comfortOf(c).wb_rms_m_s2); },
      "wb_rms_m_s2");
  add("wk_rms_m_s2", "Wk", "m/s^2", "%.4g", Shown::kFileOnly,
      [comfortOf](const CellContext& c) { return number(comfortOf(c).wk_rms_m_s2); });
  add(
      "wb_variation_percent", "Wb variation", "%", "%.2f", Shown::kFileOnly,
      [](const CellContext& c) {
        return number(calcVariationPercent(c.getPassive().comfort[c.item].wb_rms_m_s2,
                                           c.getRun().comfort[c.item].wb_rms_m_s2));
      },
      "wb_variation_percent");
  add("a95_m_s2", "a95", "m/s^2", "%.4g", Shown::kFileOnly, [index](const CellContext& c) {
    return index(c, [](const MeanComfort& m) { return number(m.a95_m_s2); });
  });
  add("mean_comfort_index", "N_MV", "", "%.3f", Shown::kCell, [index](const CellContext& c) {
    return index(c, [](const MeanComfort& m) { return number(m.index); });
  });
  add("comfort_class", "class", "", "%.4g", Shown::kCell, [index](const CellContext& c) {
    return index(c, [](const MeanComfort& m) { return text(m.comfort_class); });
  });
  add("blocks", "blocks", "", "%.0f", Shown::kFileOnly,
      [comfortOf](const CellContext& c) { return number(comfortOf(c).mean_comfort.blocks); });
  // Sperling's Wz needs a record that covers its band (canCalcSperling): "-" otherwise.
  add(
      "sperling_wz", "Wz (" + getSperlingMethodName(results.study.sperling) + ")", "", "%.3f",
      Shown::kCell,
      [comfortOf](const CellContext& c) {
        const std::optional<double>& wz = comfortOf(c).sperling_wz;
        return wz ? number(*wz) : ResultCell{};
      },
      "sperling_wz");
  if (results.study.plane == Plane::kVertical) return table;
  // With the lateral plane: the lateral acceleration's, and the index with its lateral term.
  table.title = "ride comfort, vertical and lateral";
  const auto full = [comfortOf](const CellContext& c, auto value) {
    const MeanComfort& m = comfortOf(c).mean_comfort_full;
    return m.blocks > 0 ? value(m) : ResultCell{};
  };
  const auto optional = [](const std::optional<double>& v) {
    return v ? number(*v) : ResultCell{};
  };
  add(
      "wd_rms_m_s2", "Wd", "m/s^2", "%.4g", Shown::kCell,
      [comfortOf, optional](const CellContext& c) { return optional(comfortOf(c).wd_rms_m_s2); },
      "wd_rms_m_s2");
  add(
      "wd_variation_percent", "Wd variation", "%", "%.2f", Shown::kFileOnly,
      [](const CellContext& c) {
        return number(calcVariationPercent(*c.getPassive().comfort[c.item].wd_rms_m_s2,
                                           *c.getRun().comfort[c.item].wd_rms_m_s2));
      },
      "wd_variation_percent");
  add("a95_lateral_m_s2", "a95 lateral", "m/s^2", "%.4g", Shown::kFileOnly,
      [full](const CellContext& c) {
        return full(c, [](const MeanComfort& m) { return number(m.a95_lateral_m_s2); });
      });
  add(
      "mean_comfort_index_yz", "N_MV(y,z)", "", "%.3f", Shown::kCell,
      [full](const CellContext& c) {
        return full(c, [](const MeanComfort& m) { return number(m.index); });
      },
      "mean_comfort_index_yz");
  add("comfort_class_yz", "class(y,z)", "", "%.4g", Shown::kCell, [full](const CellContext& c) {
    return full(c, [](const MeanComfort& m) { return text(m.comfort_class); });
  });
  add(
      "sperling_wz_lateral", "Wz lateral", "", "%.3f", Shown::kCell,
      [comfortOf, optional](const CellContext& c) {
        return optional(comfortOf(c).sperling_wz_lateral);
      },
      "sperling_wz_lateral");
  return table;
}

// bands.csv: the support points' accelerations against the passive run's, from their PSDs.
ResultTable makeBandsTable(const StudyResults& results) {
  ResultTable table{"bands",
                    "support-point accelerations against passive (PSD: largest cut, band below)",
                    {},
                    {},
                    {}};
  bool supports = false;
  for (const StudyQuantity& q : results.quantities) supports = supports || q.support;
  if (!supports) return table;
  table.items.push_back({"", "", "", {}});
  ResultColumn mean;
  mean.key = "support_acc_variation_percent", mean.label = "acc. variation", mean.unit = "%";
  mean.format = "%.2f", mean.summary_key = mean.key;
  mean.calc = [](const CellContext& c) {
    const std::vector<StudyQuantity>& q = c.results.quantities;
    double sum = 0.0;
    int n = 0;
    for (size_t i = 0; i < q.size(); ++i)
      if (q[i].support)
        sum += calcVariationPercent(c.getPassive().acceleration_rms[i],
                                    c.getRun().acceleration_rms[i]),
            ++n;
    return number(sum / n);
  };
  table.columns.push_back(mean);
  // The band of a run against the passive one: none for the passive run itself.
  const auto band = [&](const std::string& key, const std::string& label, const char* format,
                        const std::string& summary_key, double EffectiveBand::*field) {
    ResultColumn column;
    column.key = key, column.label = label, column.format = format;
    column.unit = field == &EffectiveBand::reduction_percent ? "%" : "Hz";
    column.summary_key = summary_key;
    column.calc = [field](const CellContext& c) {
      if (c.run == 0) return ResultCell{};
      return number(findEffectiveBand(c.getPassive(), c.getRun()).*field);
    };
    table.columns.push_back(column);
  };
  band("largest_cut_percent", "largest cut", "%.0f", "band_peak_cut_percent",
       &EffectiveBand::reduction_percent);
  band("largest_cut_Hz", "at", "%.1f", "band_peak_Hz", &EffectiveBand::peak_Hz);
  band("below_passive_from_Hz", "below from", "%.1f", "band_low_Hz", &EffectiveBand::low_Hz);
  band("below_passive_to_Hz", "to", "%.1f", "band_high_Hz", &EffectiveBand::high_Hz);
  return table;
}

bool applies(const std::function<bool(size_t)>& predicate, size_t item) {
  return !predicate || predicate(item);
}

}  // namespace

std::vector<ResultTable> makeResultTables(const StudyResults& results) {
  return {makeRmsTable(results), makeForcesTable(results), makeComfortTable(results),
          makeBandsTable(results)};
}

ResultCell calcResultCell(const ResultTable& table, size_t column, const CellContext& context) {
  const ResultColumn& c = table.columns[column];
  if (!applies(c.applies, context.item)) return {};
  return c.calc(context);
}

std::vector<SummaryCell> listSummaryCells(const std::vector<ResultTable>& tables) {
  std::vector<SummaryCell> cells;
  for (size_t t = 0; t < tables.size(); ++t)
    for (size_t c = 0; c < tables[t].columns.size(); ++c) {
      const ResultColumn& column = tables[t].columns[c];
      if (column.summary_key.empty()) continue;
      std::vector<size_t> items;
      for (size_t i = 0; i < tables[t].items.size(); ++i)
        if (column.summary_applies ? column.summary_applies(i) : applies(column.applies, i))
          items.push_back(i);
      for (size_t i : items) {
        const std::string& label = tables[t].items[i].label;
        cells.push_back({t, c, i,
                         column.summary_per_item && !label.empty()
                             ? column.summary_key + "_" + label
                             : column.summary_key});
      }
    }
  return cells;
}

std::optional<double> calcSummary(const std::vector<ResultTable>& tables, const SummaryCell& cell,
                                  const StudyResults& results, size_t run) {
  const ResultTable& table = tables[cell.table];
  const ResultColumn& column = table.columns[cell.column];
  if (column.summarize) return column.summarize(results, run, cell.item);
  const size_t speeds = results.runs[run].size();
  if (speeds == 0) return std::nullopt;
  double sum = 0.0;
  for (size_t s = 0; s < speeds; ++s) {
    const ResultCell value = calcResultCell(table, cell.column, {results, run, s, cell.item});
    if (!value.number) return std::nullopt;
    sum += *value.number;
  }
  return sum / speeds;
}

std::string formatResultCell(const ResultCell& cell, const char* format) {
  if (cell.number) return formatNumber(*cell.number, format);
  return cell.text ? *cell.text : "-";
}

std::vector<ResultGrid> layOutResultTable(const ResultTable& table, const StudyResults& results,
                                          size_t speed) {
  std::vector<std::string> blocks;
  for (const ResultItem& item : table.items)
    if (std::find(blocks.begin(), blocks.end(), item.block) == blocks.end())
      blocks.push_back(item.block);
  std::vector<ResultGrid> grids;
  using Shown = ResultColumn::Shown;
  for (const std::string& block : blocks) {
    ResultGrid grid;
    grid.title = block.empty() ? table.title : block;
    std::vector<std::pair<size_t, size_t>> cells;  // column, item
    bool units = false;
    for (size_t c = 0; c < table.columns.size(); ++c) {
      const ResultColumn& column = table.columns[c];
      if (column.shown != Shown::kCell) continue;
      for (size_t i = 0; i < table.items.size(); ++i) {
        const ResultItem& item = table.items[i];
        if (item.block != block || !applies(column.applies, i)) continue;
        cells.emplace_back(c, i);
        const std::string& label = item.label;
        grid.headers.push_back(column.label.empty() ? label
                               : label.empty()      ? column.label
                                                    : label + " " + column.label);
        const std::string& unit = column.unit.empty() ? item.unit : column.unit;
        grid.units.push_back(unit.empty() ? "" : "[" + unit + "]");
        units = units || !unit.empty();
      }
    }
    if (!units) grid.units.clear();
    for (size_t r = 0; r < results.runs.size(); ++r) {
      ResultGrid::Row row{results.study.runs[r].label, {}, false};
      for (const auto& [c, i] : cells)
        row.cells.push_back(formatResultCell(calcResultCell(table, c, {results, r, speed, i}),
                                             table.columns[c].format));
      grid.rows.push_back(row);
      if (r == 0) continue;
      for (size_t c = 0; c < table.columns.size(); ++c) {
        const ResultColumn& column = table.columns[c];
        if (column.shown != Shown::kRowBelow) continue;
        ResultGrid::Row below{
            "  " + column.label + (column.unit.empty() ? "" : " [" + column.unit + "]"), {}, true};
        // Under the item's first cell; empty under its other columns' cells.
        for (size_t k = 0; k < cells.size(); ++k) {
          const size_t item = cells[k].second;
          bool first = true;
          for (size_t j = 0; j < k; ++j) first = first && cells[j].second != item;
          below.cells.push_back(
              first ? formatResultCell(calcResultCell(table, c, {results, r, speed, item}),
                                       column.format)
                    : "");
        }
        grid.rows.push_back(below);
      }
    }
    grids.push_back(std::move(grid));
  }
  return grids;
}

std::vector<ResultGrid> layOutSummary(const std::vector<ResultTable>& tables,
                                      const StudyResults& results) {
  std::vector<size_t> runs;
  std::vector<std::string> labels;
  for (size_t r = 0; r < results.runs.size(); ++r)
    runs.push_back(r), labels.push_back(results.study.runs[r].label);
  return layOutSummary(tables, results, runs, labels);
}

std::vector<ResultGrid> layOutSummary(const std::vector<ResultTable>& tables,
                                      const StudyResults& results, const std::vector<size_t>& runs,
                                      const std::vector<std::string>& labels) {
  const std::vector<SummaryCell> all = listSummaryCells(tables);
  std::vector<ResultGrid> grids;
  const auto addGrid = [&](const std::string& title, const std::vector<SummaryCell>& cells) {
    if (cells.empty()) return;
    ResultGrid grid;
    grid.title = title;
    for (const SummaryCell& cell : cells)
      grid.headers.push_back(tables[cell.table].columns[cell.column].summary_key == cell.key
                                 ? cell.key
                                 : tables[cell.table].items[cell.item].label);
    for (size_t k = 0; k < runs.size(); ++k) {
      ResultGrid::Row row{labels[k], {}, false};
      for (const SummaryCell& cell : cells) {
        const std::optional<double> value = calcSummary(tables, cell, results, runs[k]);
        row.cells.push_back(formatResultCell({value, std::nullopt},
                                             tables[cell.table].columns[cell.column].format));
      }
      grid.rows.push_back(row);
    }
    grids.push_back(std::move(grid));
  };
  for (size_t t = 0; t < tables.size(); ++t) {
    std::vector<SummaryCell> single;
    for (size_t c = 0; c < tables[t].columns.size(); ++c) {
      std::vector<SummaryCell> cells;
      for (const SummaryCell& cell : all)
        if (cell.table == t && cell.column == c) cells.push_back(cell);
      if (!tables[t].columns[c].summary_per_item ||
          (cells.size() == 1 && cells[0].key == tables[t].columns[c].summary_key))
        single.insert(single.end(), cells.begin(), cells.end());
      else
        addGrid(tables[t].title + ": " + tables[t].columns[c].summary_key, cells);
    }
    addGrid(tables[t].title, single);
  }
  return grids;
}

}  // namespace railsim
