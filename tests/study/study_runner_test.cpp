// The study runner: the same results whatever the number of workers, the passive run as the
// reference, and the tables' numbers traceable to the runs' channels.
#include "study/study_runner.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "analysis/spectrum.h"
#include "io/time_history_csv.h"
#include "model/model_loader.h"
#include "study/study_tables.h"
#include "support/short_study.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

class StudyRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    study_ = test::makeShortStudy("ore-b176-low", {80, 160});
    for (double kpc : {0.5, 1.0}) {
      ControlRequest request;
      request.controller = std::string(RAILSIM_PLUGIN_DIR) + "/librailsim_skyhook.so";
      request.kpc = kpc;
      study_.runs.push_back({"SkyHook K_PC " + std::to_string(kpc), request, 0, 1});
    }
    vehicle_ = loadVehicle(study_.vehicle_path);
    controls_.emplace_back();
    for (size_t r = 1; r < study_.runs.size(); ++r)
      controls_.push_back(makeControlOptions(*study_.runs[r].control));
  }

  StudyResults run(int jobs, const std::string& history_dir = "") const {
    StudyRunOptions options;
    options.jobs = jobs;
    options.history_dir = history_dir;
    return runStudy(study_, vehicle_, controls_, options);
  }

  StudyDescription study_;
  VehicleDescription vehicle_;
  std::vector<std::optional<ControlOptions>> controls_;
};

TEST_F(StudyRunnerTest, OneAndTwoWorkersGiveIdenticalResultsAndFiles) {
  const fs::path one = fs::path(::testing::TempDir()) / "study_jobs1";
  const fs::path two = fs::path(::testing::TempDir()) / "study_jobs2";
  for (const fs::path& d : {one, two}) {
    fs::remove_all(d);
    fs::create_directories(d);
  }
  const StudyResults a = run(1, one.string()), b = run(2, two.string());
  ASSERT_EQ(a.runs.size(), 3u);
  for (size_t r = 0; r < a.runs.size(); ++r)
    for (size_t s = 0; s < a.runs[r].size(); ++s) {
      EXPECT_EQ(a.runs[r][s].displacement_rms, b.runs[r][s].displacement_rms);
      EXPECT_EQ(a.runs[r][s].acceleration_rms, b.runs[r][s].acceleration_rms);
      EXPECT_EQ(a.runs[r][s].damper_force_rms, b.runs[r][s].damper_force_rms);
      for (size_t p = 0; p < a.runs[r][s].support_psd.size(); ++p)
        EXPECT_EQ(a.runs[r][s].support_psd[p].psd, b.runs[r][s].support_psd[p].psd);
    }
  EXPECT_EQ(formatStudyTables(a), formatStudyTables(b));
  EXPECT_EQ(formatStudyCsvFiles(a), formatStudyCsvFiles(b));
  size_t files = 0;
  for (const fs::directory_entry& e : fs::directory_iterator(one)) {
    ++files;
    EXPECT_EQ(test::readText(e.path().string()),
              test::readText((two / e.path().filename()).string()))
        << e.path();
  }
  EXPECT_EQ(files, 6u);  // one history per run and speed
}

TEST_F(StudyRunnerTest, TablesHoldTheRunsRmsAfterSettlingAndTheVariationAgainstPassive) {
  const fs::path dir = fs::path(::testing::TempDir()) / "study_tables";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const StudyResults results = run(2, dir.string());
  ASSERT_EQ(results.quantities.size(), 6u);  // z_A, theta_A, G_1, G_2, R, F
  EXPECT_EQ(results.quantities[0].label, "z_A");
  EXPECT_EQ(results.quantities[4].label, "R");
  EXPECT_EQ(results.quantities[4].channel, "secondary_1.upper.z");  // x = -9.5 m: the rear
  // The passive R cell recomputed from the run's history file (10 significant digits).
  const TimeHistory h =
      readTimeHistoryCsv((dir / getHistoryFileName(study_.runs[0], study_.speeds_m_s[0])).string());
  const int r = h.findChannel("secondary_1.upper.z");
  ASSERT_GT(r, 0);
  size_t first = 0;
  while (h.columns[0][first] < study_.settle_s - 1e-9) ++first;
  EXPECT_NEAR(1000.0 * calcRms(h.columns[r], first), results.runs[0][0].displacement_rms[4],
              1e-8 * results.runs[0][0].displacement_rms[4]);
  const RunSummary& passive = results.runs[0][0];
  const RunSummary& controlled = results.runs[2][0];
  for (size_t q = 0; q < results.quantities.size(); ++q) {
    EXPECT_GT(passive.displacement_rms[q], 0.0);
    EXPECT_GT(passive.acceleration_rms[q], 0.0);
    EXPECT_NE(passive.acceleration_rms[q], controlled.acceleration_rms[q]);
  }
  // The force ratio is the controlled runs' mean u_F RMS over the passive damper's, over speeds.
  double passive_force = 0.0, controlled_force = 0.0;
  for (size_t s = 0; s < 2; ++s) {
    passive_force += calcMeanDamperForce(results.runs[0][s]);
    controlled_force += calcMeanDamperForce(results.runs[2][s]);
  }
  EXPECT_NEAR(calcForceRatio(results, 2), controlled_force / passive_force, 1e-12);
  EXPECT_GT(calcForceRatio(results, 2), calcForceRatio(results, 1));  // more K_PC, more force
  const std::string tables = formatStudyTables(results);
  EXPECT_NE(tables.find("variation [%]"), std::string::npos);
  EXPECT_NE(tables.find("K_PC sweep"), std::string::npos);
  EXPECT_EQ(tables.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace railsim

namespace railsim {
namespace {

// A controlled PSD at half the passive one over bins 10-20: the 5-bin averages put the largest
// cut (50 %) first at bin 12 and the ratio below 1 from bin 8 to bin 22.
TEST(EffectiveBand, FindsTheLargestCutAndTheBandAroundIt) {
  RunSummary passive, controlled;
  Spectrum p;
  for (int k = 0; k < 100; ++k) {
    p.frequency_Hz.push_back(0.25 * k);
    p.psd.push_back(1.0);
  }
  Spectrum c = p;
  for (int k = 10; k <= 20; ++k) c.psd[k] = 0.5;
  passive.support_psd = {p, p};
  controlled.support_psd = {c, c};
  const EffectiveBand band = findEffectiveBand(passive, controlled);
  EXPECT_DOUBLE_EQ(band.peak_Hz, 0.25 * 12);
  EXPECT_NEAR(band.reduction_percent, 50.0, 1e-12);
  EXPECT_DOUBLE_EQ(band.low_Hz, 0.25 * 8);
  EXPECT_DOUBLE_EQ(band.high_Hz, 0.25 * 22);
  EXPECT_EQ(findEffectiveBand(passive, passive).reduction_percent, 0.0);
}

}  // namespace
}  // namespace railsim
