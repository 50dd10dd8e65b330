// The study's tables as one list of columns (study/result_columns.h): a column added to that list
// in one place reaches the terminal's tables, the CSV, the MAT file made from it, the report's
// page and a sweep's MPI message and table; and the message refuses what is not one.
#include "study/result_columns.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/mat_file.h"
#include "model/model_loader.h"
#include "model/number_text.h"
#include "report/report_html.h"
#include "run/control_request.h"
#include "study/study_runner.h"
#include "study/study_tables.h"
#include "study/sweep_outcome.h"
#include "support/short_study.h"
#include "support/test_directory.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

class ResultColumnsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    StudyDescription study = test::makeShortStudy("ore-b176-low", {80, 120});
    ControlRequest request;
    request.controller = std::string(RAILSIM_PLUGIN_DIR) + "/librailsim_skyhook.so";
    study.runs.push_back({"SkyHook", request, 0, 0});
    StudyRunOptions options;
    vehicle_ = new VehicleDescription(loadVehicle(study.vehicle_path));
    results_ = new StudyResults(
        runStudy(study, *vehicle_, {std::nullopt, makeControlOptions(request)}, options));
  }
  static void TearDownTestSuite() {
    delete results_;
    delete vehicle_;
  }
  static const StudyResults& getResults() { return *results_; }

  // The shipped list with one more comfort column, the ratio of the Wb- to the Wk-weighted RMS,
  // summarised over the speeds: the only place this test declares it.
  static std::vector<ResultTable> makeTablesWithRatio() {
    std::vector<ResultTable> tables = makeResultTables(getResults());
    for (ResultTable& table : tables) {
      if (table.name != "comfort") continue;
      ResultColumn column;
      column.key = "wb_over_wk", column.label = "Wb/Wk", column.format = "%.5f";
      column.summary_key = "wb_over_wk";
      column.calc = [](const CellContext& c) {
        const ComfortSummary& s = c.getRun().comfort[c.item];
        return ResultCell{s.wb_rms_m_s2 / s.wk_rms_m_s2, std::nullopt};
      };
      table.columns.push_back(column);
    }
    return tables;
  }

  // The ratio at comfort point `point` of run `run`, speed `speed`.
  static double getRatio(size_t run, size_t speed, size_t point) {
    const ComfortSummary& s = getResults().runs[run][speed].comfort[point];
    return s.wb_rms_m_s2 / s.wk_rms_m_s2;
  }

 private:
  static VehicleDescription* vehicle_;
  static StudyResults* results_;
};

VehicleDescription* ResultColumnsTest::vehicle_ = nullptr;
StudyResults* ResultColumnsTest::results_ = nullptr;

TEST_F(ResultColumnsTest, AColumnAddedOnceIsInEveryOutput) {
  const std::vector<ResultTable> tables = makeTablesWithRatio();
  const StudyResults& results = getResults();
  ASSERT_GE(results.comfort_points.size(), 3u);
  const double ratio = getRatio(1, 1, 2);  // SkyHook at 120 km/h, the third point
  ASSERT_GT(ratio, 0.5);
  ASSERT_LT(ratio, 1.5);

  // 1. The terminal's tables: its header and its value, in its format.
  const std::string text = formatStudyTables(results, tables);
  EXPECT_NE(text.find(results.comfort_points[2].label + " Wb/Wk"), std::string::npos) << text;
  EXPECT_NE(text.find(formatNumber(ratio, "%.5f")), std::string::npos) << text;
  EXPECT_EQ(formatStudyTables(results).find("Wb/Wk"), std::string::npos);  // not in the default

  // 2. The CSV: comfort.csv's last column, one row per speed, run and point.
  std::string comfort;
  for (const auto& [name, csv] : formatStudyCsvFiles(results, tables))
    if (name == "comfort.csv") comfort = csv;
  ASSERT_FALSE(comfort.empty());
  EXPECT_NE(comfort.find(",sperling_wz,wb_over_wk\n"), std::string::npos) << comfort;
  const size_t points = results.comfort_points.size();
  const MatTable table = parseCsvTable(comfort, "comfort.csv");
  ASSERT_EQ(table.columns.back().name, "wb_over_wk");
  ASSERT_EQ(table.columns.back().values.size(), 2 * 2 * points);
  // Rows: speed, then run, then point.
  EXPECT_NEAR(table.columns.back().values[(1 * 2 + 1) * points + 2], ratio, 1e-9 * ratio);

  // 3. The MAT file made from that CSV.
  const fs::path dir = test::makeTestDirectory("ResultColumnsTest");
  const std::string mat = (dir / "comfort.mat").string();
  writeMatFileFromCsv(mat, comfort);
  const MatTable from_mat = readMatFile(mat);
  ASSERT_EQ(from_mat.columns.back().name, "wb_over_wk");
  EXPECT_TRUE(from_mat.columns.back().numeric);
  EXPECT_EQ(from_mat.columns.back().values, table.columns.back().values);

  // 4. The report's page.
  const std::string html = formatReportHtml(results, VehicleDescription(), {}, {}, tables);
  EXPECT_NE(html.find("<th>" + results.comfort_points[2].label + " Wb/Wk</th>"), std::string::npos);
  EXPECT_NE(html.find("<td>" + formatNumber(ratio, "%.5f") + "</td>"), std::string::npos);

  // 5. A sweep's MPI message and its table: the mean over the speeds, through the text.
  DesignOutcome design;
  design.values = {2.4e6};
  design.bogie_bounce_Hz = 6.5, design.bending_1_Hz = 8.4;
  design.runs = summarizeSweepRuns(results, tables);
  std::vector<DesignOutcome> received(2);
  deserializeDesigns(serializeDesign(1, design), received);
  const size_t cell = findSummaryCell(tables, "wb_over_wk_" + results.comfort_points[2].label);
  ASSERT_EQ(received[1].runs.size(), 2u);
  const double mean = 0.5 * (getRatio(1, 0, 2) + getRatio(1, 1, 2));
  ASSERT_TRUE(received[1].runs[1].summary[cell]);
  EXPECT_NEAR(*received[1].runs[1].summary[cell], mean, 1e-15 * mean);
  SweepDescription sweep;
  sweep.parameters.push_back({"primary_stiffness", {2.4e6}, 1});
  const std::string csv = formatSweepCsv(sweep, tables, {received[1]});
  const MatTable swept = parseCsvTable(csv, "sweep.csv");
  bool found = false;
  for (const MatColumn& c : swept.columns)
    if (c.name == "wb_over_wk_" + results.comfort_points[2].label) {
      found = true;
      EXPECT_NEAR(c.values.at(1), mean, 1e-9 * mean);  // the CSV has 10 digits
    }
  EXPECT_TRUE(found) << csv;
}

TEST_F(ResultColumnsTest, TheSweepsMessageIsExactAndRefusesWhatIsNotOne) {
  const std::vector<ResultTable> tables = makeResultTables(getResults());
  DesignOutcome design;
  design.values = {1.0 / 3.0, 2.4e6};
  design.runs = summarizeSweepRuns(getResults(), tables);
  // The passive run has no band against itself: "-" travels as none.
  const size_t band = findSummaryCell(tables, "band_peak_Hz");
  ASSERT_FALSE(design.runs[0].summary[band]);
  ASSERT_TRUE(design.runs[1].summary[band]);
  std::vector<DesignOutcome> received(1);
  const std::string text = serializeDesign(0, design);
  deserializeDesigns(text, received);
  EXPECT_EQ(received[0].values, design.values);  // 17 digits: exact
  ASSERT_EQ(received[0].runs.size(), design.runs.size());
  for (size_t r = 0; r < design.runs.size(); ++r) {
    EXPECT_EQ(received[0].runs[r].label, design.runs[r].label);
    EXPECT_EQ(received[0].runs[r].summary, design.runs[r].summary);
  }
  std::vector<DesignOutcome> designs(1);
  EXPECT_THROW(deserializeDesigns("design 3\n0\n", designs), std::logic_error);  // no slot
  EXPECT_THROW(deserializeDesigns("design 0\n1 x\n", designs), std::logic_error);
  EXPECT_THROW(deserializeDesigns(text.substr(0, text.size() / 2), designs), std::logic_error);
  EXPECT_THROW(findSummaryCell(tables, "no_such_cell"), std::logic_error);
}

// A row below (a variation %) in a table with several cells per item: one value per item, under
// its first cell.
TEST_F(ResultColumnsTest, ARowBelowHasOneValuePerItem) {
  std::vector<ResultTable> tables = makeResultTables(getResults());
  ResultTable& comfort = tables[2];
  ASSERT_EQ(comfort.name, "comfort");
  ResultColumn below;
  below.key = "wb_variation_below", below.label = "Wb variation", below.unit = "%";
  below.format = "%.3f", below.shown = ResultColumn::Shown::kRowBelow;
  below.calc = [](const CellContext& c) { return ResultCell{100.0 + c.item, std::nullopt}; };
  comfort.columns.push_back(below);
  const std::vector<ResultGrid> grids = layOutResultTable(comfort, getResults(), 0);
  ASSERT_EQ(grids.size(), 1u);
  const ResultGrid& grid = grids[0];
  ASSERT_EQ(grid.rows.size(), 3u);  // passive, SkyHook, SkyHook's row below
  const ResultGrid::Row& row = grid.rows[2];
  EXPECT_TRUE(row.below);
  EXPECT_EQ(row.label, "  Wb variation [%]");
  const size_t points = getResults().comfort_points.size();
  ASSERT_EQ(row.cells.size(), grid.headers.size());
  // Cells are column by column, item by item: the first column's cells carry the values.
  for (size_t k = 0; k < row.cells.size(); ++k)
    EXPECT_EQ(row.cells[k], k < points ? formatNumber(100.0 + k, "%.3f") : "") << k;
}

TEST_F(ResultColumnsTest, SummaryKeysAreTheSweepsColumns) {
  // The keys a sweep's figures and users' scripts read (docs: README, sweep.csv).
  const std::vector<ResultTable> tables = makeResultTables(getResults());
  for (const char* key :
       {"force_ratio", "mean_force_N", "support_acc_variation_percent", "acc_variation_percent_z_A",
        "acc_variation_percent_R", "wb_rms_m_s2_centre", "wb_variation_percent_centre",
        "sperling_wz_F", "band_peak_Hz", "band_peak_cut_percent", "band_low_Hz", "band_high_Hz"})
    EXPECT_NO_THROW(findSummaryCell(tables, key)) << key;
  // The force ratio is the thesis's: of the means over the speeds.
  const size_t ratio = findSummaryCell(tables, "force_ratio");
  const std::vector<SummaryCell> cells = listSummaryCells(tables);
  EXPECT_DOUBLE_EQ(*calcSummary(tables, cells[ratio], getResults(), 1),
                   calcForceRatio(getResults(), 1));
}

}  // namespace
}  // namespace railsim
