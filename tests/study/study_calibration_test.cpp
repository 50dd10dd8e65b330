// The fits of what the thesis does not state: the track level recovered exactly from passive rows
// made at a known level, the right band ranked first, and the track-fit file's errors.
#include "study/study_calibration.h"

#include <gtest/gtest.h>

#include <fstream>

#include "model/model_error.h"
#include "model/model_loader.h"
#include "study/study_runner.h"
#include "support/short_study.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

StudyDescription makeStudy() {
  StudyDescription study = test::makeShortStudy("fra-class-6", {80, 200});
  study.track.longest_wavelength_m = 200.0;
  study.histories = HistoryOutput::kNone;
  return study;
}

TEST(TrackFit, RecoversTheLevelOfRowsMadeAtAKnownLevelAndRanksTheirBandFirst) {
  StudyDescription truth = makeStudy();
  truth.track.scale = 1.7;
  const StudyResults rows =
      runStudy(truth, loadVehicle(truth.vehicle_path), {std::nullopt}, StudyRunOptions{});
  TrackFitRequest request;
  request.path = "fit";
  request.studies = {makeStudy()};
  request.spectra = {"fra-class-6"};
  request.shortest_m = {1.0};
  request.longest_m = {100.0, 200.0};
  for (size_t s = 0; s < truth.speeds_m_s.size(); ++s) {
    PassiveReference reference;
    reference.speed_m_s = truth.speeds_m_s[s];
    for (const StudyQuantity& q : rows.quantities) reference.labels.push_back(q.label);
    reference.displacement = rows.runs[0][s].displacement_rms;
    reference.acceleration = rows.runs[0][s].acceleration_rms;
    reference.acceleration[0] = 0.0;  // a cell left out
    request.references.push_back(reference);
  }
  const std::vector<TrackFitCandidate> fit = fitTrack(request, 2, nullptr);
  ASSERT_EQ(fit.size(), 2u);
  EXPECT_EQ(fit[0].track.longest_wavelength_m, 200.0);
  EXPECT_NEAR(fit[0].track.scale, 1.7, 1e-12);
  EXPECT_LT(fit[0].residual, 1e-12);
  EXPECT_GT(fit[1].residual, 1e-3);
  EXPECT_NEAR(fit[0].displacement[1][4], rows.runs[0][1].displacement_rms[4], 1e-12);
}

TEST(TrackFit, BadFileNamesLineAndKey) {
  const std::string path = ::testing::TempDir() + "bad_track_fit.toml";
  const struct {
    std::string text, expected;
  } cases[] = {
      {"spectra = [\"bumpy\"]\n", ":1: spectra: expected one of"},
      {"spectra = [\"fra-class-6\"]\nshortest_m = []\n", ":2: shortest_m: expected a non-empty"},
      {"spectra = [\"fra-class-6\"]\nshortest_m = [1]\nlongest_m = [100]\ncolumns = [\"z_A\"]\n",
       ":1: vehicle: missing"},
      {"spectra = [\"fra-class-6\"]\nshortest_m = [1]\nlongest_m = [100]\ncolumns = [\"z_A\"]\n"
       "[[vehicle]]\nstudy = \"" +
           test::sourcePath("studies/section_5_1.toml") +
           "\"\n[[vehicle.speed]]\nspeed_km_h = 99\ndisplacement = [1]\nacceleration = [1]\n",
       ":8: vehicle.speed.speed_km_h: the study"},
      {"colour = 1\n", ":1: colour: unknown key"},
  };
  for (const auto& c : cases) {
    std::ofstream(path) << c.text;
    try {
      loadTrackFit(path);
      ADD_FAILURE() << c.text;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(path + c.expected), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace railsim
