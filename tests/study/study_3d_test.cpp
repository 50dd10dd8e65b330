// Studies of the coupled 3-D vehicle (issue 20, item 6): the vertical rows of a 3-D study on
// straight, level lateral track are the vertical study's (the symmetric coach decouples), the
// lateral quantities and comfort appear with the lateral track, and the study file's plane keys
// are checked.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "model/model_loader.h"
#include "run/control_request.h"
#include "study/result_columns.h"
#include "study/study_runner.h"
#include "study/study_tables.h"
#include "study/sweep_outcome.h"
#include "support/short_study.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

StudyResults runConfig1(Plane plane, const std::string& lateral_track) {
  StudyDescription study = test::makeShortStudy("ore-b176-low", {130});
  study.vehicle_path = test::sourcePath("models/config1_3d.urdf");
  study.simulation.duration_s = 7.0;
  study.plane = plane;
  study.lateral_track = lateral_track;
  ControlRequest request;
  request.controller = std::string(RAILSIM_PLUGIN_DIR) + "/librailsim_skyhook.so";
  study.runs.push_back({"SkyHook", request, 0, 0});
  StudyRunOptions options;
  options.jobs = 2;
  return runStudy(study, loadVehicle(study.vehicle_path),
                  {std::nullopt, makeControlOptions(request)}, options);
}

size_t findQuantity(const StudyResults& r, const std::string& label) {
  for (size_t i = 0; i < r.quantities.size(); ++i)
    if (r.quantities[i].label == label) return i;
  ADD_FAILURE() << "no quantity " << label;
  return 0;
}

TEST(Study3dTest, OnStraightLevelLateralTrackTheVerticalRowsAreTheVerticalStudys) {
  const StudyResults vertical = runConfig1(Plane::kVertical, "none");
  const StudyResults three = runConfig1(Plane::k3d, "none");
  ASSERT_EQ(three.quantities.size(), vertical.quantities.size() + 3);  // y_A, phi_A, psi_A
  for (size_t r = 0; r < 2; ++r)
    for (const StudyQuantity& q : vertical.quantities) {
      const size_t v = findQuantity(vertical, q.label), t = findQuantity(three, q.label);
      const RunSummary &a = vertical.runs[r][0], &b = three.runs[r][0];
      EXPECT_NEAR(b.displacement_rms[t], a.displacement_rms[v], 1e-9 * a.displacement_rms[v])
          << q.label << " run " << r;
      EXPECT_NEAR(b.acceleration_rms[t], a.acceleration_rms[v], 1e-9 * a.acceleration_rms[v])
          << q.label << " run " << r;
    }
  // No lateral excitation: no lateral motion, and the vertical comfort is the vertical study's.
  for (const char* label : {"y_A", "phi_A", "psi_A"})
    EXPECT_LT(three.runs[1][0].displacement_rms[findQuantity(three, label)], 1e-9) << label;
  for (size_t p = 0; p < vertical.comfort_points.size(); ++p) {
    const ComfortSummary &a = vertical.runs[1][0].comfort[p], &b = three.runs[1][0].comfort[p];
    EXPECT_NEAR(b.wb_rms_m_s2, a.wb_rms_m_s2, 1e-9 * a.wb_rms_m_s2);
    EXPECT_LT(*b.wd_rms_m_s2, 1e-9);
    EXPECT_FALSE(a.wd_rms_m_s2);
  }
}

TEST(Study3dTest, TheLateralTrackGivesLateralQuantitiesAndComfort) {
  const StudyResults r = runConfig1(Plane::k3d, "ore-b176-low");
  const RunSummary& passive = r.runs[0][0];
  // ERRI B176 low at 130 km/h: millimetres of carbody sway.
  const double y = passive.displacement_rms[findQuantity(r, "y_A")];
  EXPECT_GT(y, 0.3);
  EXPECT_LT(y, 30.0);
  // The centre's lateral acceleration is y'' - dz phi'' at the supports' height (dz < 0 there):
  // it has both terms.
  const ComfortPoint& centre = r.comfort_points[1];
  ASSERT_EQ(centre.label, "centre");
  ASSERT_EQ(centre.lateral_terms.size(), 2u);
  EXPECT_EQ(centre.lateral_terms[0], std::make_pair(std::string("carbody.y.acc"), 1.0));
  EXPECT_EQ(centre.lateral_terms[1].first, "carbody.roll.acc");
  EXPECT_GT(centre.lateral_terms[1].second, 0.0);  // -dz with the supports below the centre
  for (const ComfortSummary& c : passive.comfort) {
    ASSERT_TRUE(c.wd_rms_m_s2);
    EXPECT_GT(*c.wd_rms_m_s2, 0.01);
    EXPECT_LT(*c.wd_rms_m_s2, 1.0);
    ASSERT_TRUE(c.sperling_wz_lateral);
    // One 5 s block after settling: the full index adds the lateral term to the vertical one.
    ASSERT_EQ(c.mean_comfort_full.blocks, 1);
    EXPECT_EQ(c.mean_comfort_full.a95_m_s2, c.mean_comfort.a95_m_s2);
    EXPECT_GT(c.mean_comfort_full.a95_lateral_m_s2, 0.0);
    EXPECT_NEAR(c.mean_comfort_full.index,
                6 * std::hypot(c.mean_comfort_full.a95_lateral_m_s2, c.mean_comfort.a95_m_s2),
                1e-12);
  }
  // The lateral dampers have no passive counterpart: "-" in the passive row, out of the mean.
  ASSERT_EQ(r.dampers.size(), 10u);
  EXPECT_EQ(r.dampers[9].passive, "");
  double vertical = 0.0;
  for (size_t d = 0; d < 8; ++d) vertical += r.runs[1][0].damper_force_rms[d] / 8;
  EXPECT_DOUBLE_EQ(calcMeanDamperForce(r.runs[1][0]), vertical);
  EXPECT_GT(r.runs[1][0].damper_force_rms[9], 10.0);
  // The tables show the lateral columns.
  const std::string text = formatStudyTables(r);
  for (const char* what : {"y_A", "phi_A", "psi_A", "centre Wd", "N_MV(y,z)", "Wz lateral",
                           "ride comfort, vertical and lateral"})
    EXPECT_NE(text.find(what), std::string::npos) << what;
  EXPECT_NO_THROW(findSummaryCell(makeResultTables(r), "wd_variation_percent_centre"));
}

}  // namespace
}  // namespace railsim
