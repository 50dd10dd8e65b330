// The study-file reader: what a good file gives, and one line with file, line and key for each
// kind of bad file.
#include "study/study_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "model/model_error.h"
#include "model/number_text.h"
#include "run/control_request.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

class StudyFileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    std::ofstream(path_) << text;
    return path_;
  }
  void TearDown() override { std::remove(path_.c_str()); }

  // The message of loading `text`, which must fail.
  std::string loadError(const std::string& text) {
    try {
      loadStudy(write(text));
    } catch (const ModelError& e) {
      return e.what();
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return "";
  }

  std::string head() const {
    return "vehicle = \"" + test::sourcePath("models/config1.urdf") +
           "\"\nspeeds_km_h = [80, 130]\nduration_s = 10\n";
  }
  const std::string track_ = "[track]\nspectrum = \"ore-b176-low\"\n";
  // One file per test and process: ctest runs the cases side by side, and one case's TearDown
  // must not remove another's file.
  std::string path_ = ::testing::TempDir() + "study_file_test_" +
                      ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                      std::to_string(::getpid()) + ".toml";
};

TEST_F(StudyFileTest, ReadsEveryKeyAndExpandsAKpcList) {
  const StudyDescription study = loadStudy(
      write("title = \"T\"\n" + head() +
            "settle_s = 2\nengine = \"simbody\"\noutput_interval_s = 0.002\nhistories = \"all\"\n"
            "sperling = \"spectral\"\n[track]\nspectrum = \"ore-b176-high\"\nseed = 7\nband_m = "
            "[2, 100]\nscale = 1.5\n"
            "[[run]]\nlabel = \"SH\"\ncontroller = \"skyhook\"\nkpc = [0.5, 1]\n"
            "[run.parameters]\ngain_z = 1e5\n"
            "[[run]]\ncontroller = \"add\"\n"));
  EXPECT_EQ(study.title, "T");
  ASSERT_EQ(study.speeds_m_s.size(), 2u);
  EXPECT_DOUBLE_EQ(study.speeds_m_s[1], 130 / 3.6);
  EXPECT_EQ(study.engine, EngineKind::kSimbody);
  EXPECT_EQ(study.simulation.duration_s, 10.0);
  EXPECT_EQ(study.simulation.output_interval_s, 0.002);
  EXPECT_EQ(study.settle_s, 2.0);
  EXPECT_EQ(study.histories, HistoryOutput::kAll);
  EXPECT_EQ(study.sperling, SperlingMethod::kSpectral);
  EXPECT_EQ(study.track.track, "ore-b176-high");
  EXPECT_EQ(study.track.seed, 7u);
  EXPECT_EQ(study.track.shortest_wavelength_m, 2.0);
  EXPECT_EQ(study.track.longest_wavelength_m, 100.0);
  EXPECT_EQ(study.track.scale, 1.5);
  ASSERT_EQ(study.runs.size(), 4u);  // passive, SH at two K_PC, add
  EXPECT_FALSE(study.runs[0].control.has_value());
  EXPECT_EQ(study.runs[1].label, "SH K_PC 0.5");
  EXPECT_EQ(study.runs[2].control->kpc, 1.0);
  EXPECT_EQ(study.runs[2].control->parameters.at("gain_z"), 1e5);
  EXPECT_EQ(study.runs[1].entry, study.runs[2].entry);
  EXPECT_EQ(study.runs[3].label, "add");
  EXPECT_EQ(study.runs[3].control->controller, "add");
}

TEST_F(StudyFileTest, PathsAreRelativeToTheStudyFile) {
  const std::string path = test::sourcePath("studies/section_5_1.toml");
  const StudyDescription study = loadStudy(path);
  EXPECT_TRUE(std::filesystem::exists(study.vehicle_path)) << study.vehicle_path;
}

TEST_F(StudyFileTest, MissingFileAndDirectory) {
  EXPECT_THROW(loadStudy("/nonexistent/study.toml"), ModelError);
  try {
    loadStudy(::testing::TempDir());
    FAIL();
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
}

TEST_F(StudyFileTest, EachBadFileNamesItsLineAndKey) {
  const std::string runs = "[[run]]\ncontroller = \"skyhook\"\n";
  const struct {
    std::string text, expected;
  } cases[] = {
      {head() + "x = [1\n", ":4: "},  // TOML syntax error
      {head() + "colour = 3\n" + track_, ":4: colour: unknown key"},
      {"vehicle = \"x.urdf\"\nspeeds_km_h = \"fast\"\n" + track_,
       ":2: speeds_km_h: expected a number"},
      {"vehicle = \"x.urdf\"\nspeeds_km_h = [80, -5]\n" + track_,
       ":2: speeds_km_h: expected numbers in (0, 1000]"},
      {"vehicle = \"x.urdf\"\nspeeds_km_h = []\n" + track_, "speeds_km_h: expected at least one"},
      {"vehicle = \"x.urdf\"\nspeeds_km_h = [80, 80.01]\n" + track_,
       "speeds_km_h: two speeds are the same to 0.1 km/h"},
      {"speeds_km_h = [80]\n" + track_, ":1: vehicle: missing"},
      {head(), "track: missing"},
      {head() + "duration_s = 0\n" + track_, "duration_s"},
      {head() + "settle_s = 10\n" + track_, "settle_s"},
      {head() + "engine = \"matlab\"\n" + track_, ":4: engine:"},
      {head() + "histories = \"some\"\n" + track_, "histories: expected none, table or all"},
      {head() + "psd_segment = 100000\n" + track_, "psd_segment: is longer"},
      {head() + "sperling = \"filter\"\n" + track_,
       ":4: sperling: expected weighted or spectral, got \"filter\""},
      {head() + "[track]\nspectrum = \"bumpy\"\n", ":5: track.spectrum: expected one of"},
      {head() + "[track]\nseed = 1\n", "track.spectrum: give either spectrum"},
      {head() + "[track]\nspectrum = \"ore-b176-low\"\nfile = \"a.csv\"\n", "give either"},
      {head() + "[track]\nfile = \"a.csv\"\nseed = 2\n",
       "track.seed: is for a spectrum, not a measured file"},
      {head() + "[track]\nspectrum = \"ore-b176-low\"\nband_m = [100, 2]\n", ":6: track.band_m:"},
      {head() + "[track]\nspectrum = \"ore-b176-low\"\nscale = -1\n", ":6: track.scale:"},
      {head() + track_ + "[[run]]\nkpc = 1\n", ":6: run.controller: missing"},
      {head() + track_ + "[[run]]\ncontroller = \"passive\"\n",
       ":7: run.controller: the passive run is always made"},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\nkpc = 2000\n",
       ":8: run.kpc: expected numbers in (0, 1000]"},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\ngain = 1\n", ":8: run.gain: unknown"},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\n[run.parameters]\ngain_z = \"big\"\n",
       ":9: run.parameters.gain_z: expected a number"},
      {head() + track_ + runs + runs, "names the same files as another run"},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\nlabel = \"a,b\"\n",
       "commas and quotes are not allowed"},
      {head() + "run = 3\n" + track_, ":4: run: expected [[run]] tables"},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\nsample_time_s = 0.0015\n",
       ":8: run.sample_time_s: expected a whole multiple of the output interval (0.001 s), got "
       "0.0015"},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\nacceleration_filter_Hz = 600\n",
       ":8: run.acceleration_filter_Hz: expected a cut-off below half the sample rate (500 Hz), "
       "got 600"},
      {head() + "plane = \"lateral\"\n" + track_,
       ":4: plane: expected vertical or 3d (a study of the lateral plane alone is not there yet"},
      {head() + "lateral_track = \"ore-b176-low\"\n" + track_,
       ":4: lateral_track: is for plane = \"3d\""},
      {head() + "plane = \"3d\"\nlateral_track = \"rough\"\n" + track_, ":5: lateral_track: "},
      {head() + "plane = \"3d\"\nweight_terms = \"some\"\n" + track_, ":5: weight_terms: "},
      {head() + track_ + "[[run]]\ncontroller = \"skyhook\"\ntime_constant_s = 1e-6\n",
       ":8: run.time_constant_s: expected a number in [0.0001, 100]"},
  };
  // Every control option of the one table (run/control_request.h), past its largest value: one
  // line with the study file's line and key and the option's largest value.
  for (const ControlOptionSpec& spec : kControlOptionSpecs) {
    const std::string message = loadError(head() + track_ + "[[run]]\ncontroller = \"skyhook\"\n" +
                                          spec.key + " = " + formatNumber(spec.max * 2) + "\n");
    EXPECT_NE(message.find(std::string(":8: run.") + spec.key + ": expected "), std::string::npos)
        << message;
    EXPECT_NE(message.find(formatNumber(spec.max) + "]"), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
  for (const auto& c : cases) {
    const std::string message = loadError(c.text);
    EXPECT_EQ(message.rfind(path_ + ":", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos)
        << "expected \"" << c.expected << "\" in \"" << message << "\" for:\n"
        << c.text;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace railsim
