// railsim report: the study's files plus every figure and index.html, in one directory; bad input
// and a failing run leave nothing, and no output replaces an input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli_runner.h"
#include "support/test_directory.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

class CliReportTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTestDirectory("cli_report"); }
  void TearDown() override { fs::remove_all(dir_); }

  std::string writeStudy(const std::string& name, const std::string& model,
                         const std::string& runs) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << "title = \"Report <test> & co\"\nvehicle = \"" << test::sourcePath(model)
                        << "\"\nspeeds_km_h = [90]\nduration_s = 7\nsettle_s = 4\n"
                           "psd_segment = 1024\n[track]\nspectrum = \"ore-b176-low\"\n"
                        << runs;
    return path.string();
  }
  test::RunResult run(const std::string& arguments) {
    return test::runRailsim(arguments, (dir_ / "capture").string());
  }

  fs::path dir_;
};

// A 3-D study's report adds the lateral figures: the passive vehicle's root locus and least
// damping (its critical speed marked: 269.4 km/h by stability, to 0.1 km/h), the carbody's lateral,
// roll and yaw accelerations and the comfort points' lateral PSDs per speed; and the lateral
// columns on the page.
TEST_F(CliReportTest, AThreeDimensionalStudyAddsTheLateralFigures) {
  const fs::path path = dir_ / "three.toml";
  std::ofstream(path) << "vehicle = \"" << test::sourcePath("models/config1_3d.urdf")
                      << "\"\nplane = \"3d\"\nspeeds_km_h = [160]\nduration_s = 7\n"
                         "settle_s = 1\npsd_segment = 1024\n[track]\nspectrum = \"ore-b176-low\"\n"
                         "[[run]]\nlabel = \"SkyHook\"\ncontroller = \"skyhook\"\n";
  const fs::path out = dir_ / "three";
  const test::RunResult r = run("report " + path.string() + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* file :
       {"lateral_stability.png", "lateral_stability.svg", "lateral_acc_160kmh.png",
        "psd_lateral_160kmh.svg", "psd_support_160kmh.png"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  const std::string page = test::readText((out / "index.html").string());
  EXPECT_NE(page.find("lateral_stability.png"), std::string::npos);
  EXPECT_NE(page.find("the critical speed 269."), std::string::npos);
  EXPECT_NE(page.find("<th>centre Wd</th>"), std::string::npos);
  EXPECT_NE(page.find("<th>psi_A</th>"), std::string::npos);
}

TEST_F(CliReportTest, WritesTheStudyFilesTheFiguresAndThePage) {
  const std::string study =
      writeStudy("r.toml", "models/config2.urdf",
                 "[[run]]\nlabel = \"ADD\"\ncontroller = \"add\"\nkpc = 150\n");
  const fs::path out = dir_ / "out";
  const test::RunResult r = run("report " + study + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("report: " + (out / "index.html").string()), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("variation [%]"), std::string::npos);  // the tables, as study prints them
  for (const char* file :
       {"tables.txt", "rms.csv", "history_add_90kmh.csv", "index.html", "mode_shapes.png",
        "mode_shapes.svg", "critical_velocity.png", "frf_90kmh.png", "frf_wavelength.svg",
        "airspring.png", "damper_curve_add.png", "damper_forces_add.svg", "bending_acc_90kmh.png",
        "psd_support_90kmh.png", "rms_90kmh.svg"})
    EXPECT_TRUE(fs::is_regular_file(out / file)) << file;
  const std::string page = test::readText((out / "index.html").string());
  EXPECT_NE(page.find("<h1>Report &lt;test&gt; &amp; co</h1>"), std::string::npos);
  EXPECT_NE(page.find("Nishimura air spring"), std::string::npos);
  size_t images = 0;
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_EQ(name.rfind(".railsim", 0), std::string::npos) << name;  // no staging left
    if (e.path().extension() == ".png") {
      ++images;
      EXPECT_NE(page.find("<img src=\"" + name + "\""), std::string::npos) << name;
      EXPECT_TRUE(fs::is_regular_file(fs::path(out / name).replace_extension(".svg"))) << name;
    }
  }
  // Config 2, one controlled run, one speed: modes, map, 1 + 1 responses, air spring, 2 damper
  // figures, 3 at the speed.
  EXPECT_EQ(images, 10u);
}

TEST_F(CliReportTest, DefaultDirectoryIsTheStudysStemWithReport) {
  writeStudy("mine.toml", "models/config1.urdf", "");
  const std::string command = "cd " + dir_.string() + " && " + RAILSIM_EXECUTABLE +
                              " report mine.toml >/dev/null 2>" + (dir_ / "err").string();
  ASSERT_EQ(std::system(command.c_str()), 0) << test::readText((dir_ / "err").string());
  const fs::path out = dir_ / "mine_report";
  EXPECT_TRUE(fs::is_regular_file(out / "index.html"));
  EXPECT_TRUE(fs::is_regular_file(out / "rms_90kmh.png"));
  EXPECT_FALSE(fs::exists(out / "damper_curve_passive.png"));  // passive only: no damper figures
}

TEST_F(CliReportTest, BadInputIsOneLineAndNothingWritten) {
  const fs::path out = dir_ / "out";
  const test::RunResult missing =
      run("report " + (dir_ / "none.toml").string() + " --out " + out.string());
  EXPECT_EQ(missing.status, 2);
  EXPECT_EQ(std::count(missing.err.begin(), missing.err.end(), '\n'), 1) << missing.err;
  EXPECT_FALSE(fs::exists(out));
  const test::RunResult usage = run("report");
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.err.find("report expects one STUDY_FILE"), std::string::npos) << usage.err;
  const std::string study = writeStudy("s.toml", "models/config1.urdf", "");
  const test::RunResult option = run("report " + study + " --out " + out.string() + " --csv x");
  EXPECT_EQ(option.status, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CliReportTest, AFailingRunLeavesNothingBehind) {
  const std::string plugin = std::string(RAILSIM_BROKEN_PLUGIN_DIR) + "/libbroken_misbehaving.so";
  const std::string study = writeStudy(
      "f.toml", "models/config1.urdf",
      "[[run]]\nlabel = \"bad\"\ncontroller = \"" + plugin + "\"\n[run.parameters]\nmode = 1\n");
  const fs::path out = dir_ / "new" / "out";
  const test::RunResult r = run("report " + study + " --out " + out.string());
  EXPECT_EQ(r.status, 3) << r.err;
  EXPECT_FALSE(fs::exists(dir_ / "new"));
}

TEST_F(CliReportTest, NeverReplacesAnInput) {
  // A study file called like the page, in the output directory.
  const std::string study = writeStudy("index.html", "models/config1.urdf", "");
  const std::string before = test::readText(study);
  const test::RunResult r = run("report " + study + " --out " + dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a result would replace the input"), std::string::npos) << r.err;
  EXPECT_EQ(test::readText(study), before);
  EXPECT_FALSE(fs::exists(dir_ / "mode_shapes.png"));
}

}  // namespace
}  // namespace railsim
