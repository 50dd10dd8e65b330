// railsim sweep: one CSV row per design and run with the designs' frequencies, the benefit's
// figure, and bad input in one line with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "io/mat_file.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

const MatColumn& findColumn(const MatTable& table, const std::string& name) {
  for (const MatColumn& c : table.columns)
    if (c.name == name) return c;
  throw std::runtime_error("no column " + name);
}

class CliSweepTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::makeTestDirectory("cli_sweep");
    std::ofstream(dir_ / "base.toml")
        << "vehicle = \"" << test::sourcePath("models/config1.urdf")
        << "\"\nspeeds_km_h = [100, 160]\nduration_s = 7\nsettle_s = 1\npsd_segment = 512\n"
           "[track]\nspectrum = \"ore-b176-low\"\n[[run]]\nlabel = \"SkyHook\"\n"
           "controller = \"skyhook\"\nkpc = 0.8\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string writeSweep(const std::string& name, const std::string& parameters) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << "study = \"base.toml\"\n" << parameters;
    return path.string();
  }
  test::RunResult run(const std::string& arguments) {
    return test::runRailsim(arguments, (dir_ / "capture").string());
  }
  fs::path dir_;
};

TEST_F(CliSweepTest, OneRowPerDesignAndRunWithItsFrequencies) {
  const std::string sweep = writeSweep(
      "s.toml", "[[parameter]]\nname = \"primary_stiffness\"\nvalues = [2.4e6, 9.6e6]\n");
  const fs::path out = dir_ / "out";
  const test::RunResult r = run("sweep " + sweep + " --out " + out.string() + " --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 designs x 2 runs x 2 speeds"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_regular_file(out / "sweep_benefit.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "sweep_benefit.svg"));
  const std::string csv_path = (out / "sweep.csv").string();
  const MatTable table = parseCsvTable(test::readText(csv_path), csv_path);
  const auto column = [&](const std::string& name) -> const MatColumn& {
    return findColumn(table, name);
  };
  ASSERT_EQ(column("design").values, (std::vector<double>{0, 0, 1, 1}));
  EXPECT_EQ(column("run").text,
            (std::vector<std::string>{"Passive", "SkyHook", "Passive", "SkyHook"}));
  EXPECT_EQ(column("primary_stiffness").values[2], 9.6e6);
  // Config 1's in-phase bogie bounce (6.58 Hz, Table 3.6) rises with the primary stiffness;
  // the first bending mode stays near 8.4 Hz.
  EXPECT_NEAR(column("f_bogie_bounce_Hz").values[0], 6.579, 1e-3);
  EXPECT_GT(column("f_bogie_bounce_Hz").values[2], 11.0);
  EXPECT_NEAR(column("f_bending_1_Hz").values[0], 8.397, 1e-3);
  // The passive rows vary nothing; the controlled ones did something.
  EXPECT_EQ(column("support_acc_variation_percent").values[0], 0.0);
  EXPECT_NE(column("support_acc_variation_percent").values[1], 0.0);
  EXPECT_GT(column("force_ratio").values[1], 1.0);
  EXPECT_EQ(test::readText(csv_path).find("nan"), std::string::npos);
  // --formats mat: the same table as a MAT file instead.
  const fs::path mat = dir_ / "mat";
  ASSERT_EQ(run("sweep " + sweep + " --out " + mat.string() + " --formats mat").status, 0);
  EXPECT_FALSE(fs::exists(mat / "sweep.csv"));
  const MatTable from_mat = readMatFile((mat / "sweep.mat").string());
  ASSERT_EQ(from_mat.columns.size(), table.columns.size());
  for (size_t c = 0; c < table.columns.size(); ++c) {
    EXPECT_EQ(from_mat.columns[c].name, table.columns[c].name);
    EXPECT_EQ(from_mat.columns[c].text, table.columns[c].text);
    EXPECT_EQ(from_mat.columns[c].values, table.columns[c].values);  // both from one text
  }
}

TEST_F(CliSweepTest, TwoParametersGiveAGridAndItsHeatMaps) {
  const std::string sweep =
      writeSweep("grid.toml",
                 "[[parameter]]\nname = \"primary_stiffness\"\nvalues = [9.6e6, 2.4e6]\n"
                 "[[parameter]]\nname = \"bending_frequency_1\"\nfrom = 7\nto = 10\nsteps = 3\n");
  const fs::path out = dir_ / "grid";
  const test::RunResult r = run("sweep " + sweep + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("6 designs x 2 runs"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::is_regular_file(out / "sweep_heat.png"));
  EXPECT_TRUE(fs::is_regular_file(out / "sweep_heat.svg"));
  const std::string csv = test::readText((out / "sweep.csv").string());
  // Design 4: the second stiffness (first parameter slowest) and the middle frequency.
  EXPECT_NE(csv.find("\n4,2400000,8.5,"), std::string::npos) << csv;
  // A repeated value makes no grid to draw: the sweep still runs, without heat maps.
  const std::string repeated =
      writeSweep("repeat.toml",
                 "[[parameter]]\nname = \"primary_stiffness\"\nvalues = [2.4e6, 2.4e6]\n"
                 "[[parameter]]\nname = \"bogie_mass\"\nvalues = [2500, 3000]\n");
  const test::RunResult again = run("sweep " + repeated + " --out " + (dir_ / "rep").string());
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(dir_ / "rep" / "sweep_heat.png"));
}

// A 3-D base study and a lateral design parameter: each design's linear critical speed, the
// shipped conicity's the one `railsim stability --plane 3d` prints (269.4 km/h, docs), a higher
// conicity's lower; the lateral columns of the study's summary are in sweep.csv.
TEST_F(CliSweepTest, LateralParametersAndTheCriticalSpeedPerDesign) {
  std::ofstream(dir_ / "base.toml")
      << "vehicle = \"" << test::sourcePath("models/config1_3d.urdf")
      << "\"\nplane = \"3d\"\nspeeds_km_h = [160]\nduration_s = 4\nsettle_s = 1\n"
         "psd_segment = 512\n[track]\nspectrum = \"ore-b176-low\"\n[[run]]\nlabel = \"SkyHook\"\n"
         "controller = \"skyhook\"\n";
  const std::string sweep =
      writeSweep("lateral.toml", "[[parameter]]\nname = \"conicity\"\nvalues = [0.15, 0.3]\n");
  const fs::path out = dir_ / "lateral";
  const test::RunResult r = run("sweep " + sweep + " --out " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string csv_path = (out / "sweep.csv").string();
  const MatTable table = parseCsvTable(test::readText(csv_path), csv_path);
  const auto column = [&](const std::string& name) -> const MatColumn& {
    return findColumn(table, name);
  };
  const std::vector<double>& critical = column("critical_speed_km_h").values;
  ASSERT_EQ(critical.size(), 4u);
  EXPECT_NEAR(critical[0], 269.4, 0.11);
  EXPECT_LT(critical[2], critical[0] - 20.0);
  EXPECT_GT(column("hunting_Hz").values[0], 0.5);
  EXPECT_EQ(column("wd_variation_percent_centre").values[0], 0.0);  // the passive row
  EXPECT_NE(column("wd_variation_percent_centre").values[1], 0.0);
  // A lateral parameter on a vehicle without lateral data: one line with the sweep file's line.
  std::ofstream(dir_ / "base.toml")
      << "vehicle = \"" << test::sourcePath("models/config1.urdf")
      << "\"\nspeeds_km_h = [100]\nduration_s = 4\nsettle_s = 1\n[track]\n"
         "spectrum = \"ore-b176-low\"\n";
  const test::RunResult bad = run("sweep " + sweep + " --out " + (dir_ / "bad").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find(":2: parameter conicity: the vehicle has no wheelset with lateral data"),
            std::string::npos)
      << bad.err;
}

TEST_F(CliSweepTest, BadValuesAreOneLineWithTheSweepFilesLineAndNothingWritten) {
  const std::string sweep =
      writeSweep("bad.toml", "[[parameter]]\nname = \"bogie_mass\"\nvalues = [3000, -1]\n");
  const fs::path out = dir_ / "out";
  const test::RunResult r = run("sweep " + sweep + " --out " + out.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err.rfind(sweep + ":2: parameter bogie_mass: expected a value in (0, 1e+12] kg, got "
                                "-1",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const test::RunResult usage = run("sweep");
  EXPECT_EQ(usage.status, 2);
  EXPECT_NE(usage.err.find("sweep expects one SWEEP_FILE"), std::string::npos);
}

TEST_F(CliSweepTest, NeverReplacesAnInput) {
  const std::string sweep =
      writeSweep("sweep.csv", "[[parameter]]\nname = \"bogie_mass\"\nvalues = [3000]\n");
  const std::string before = test::readText(sweep);
  const test::RunResult r = run("sweep " + sweep + " --out " + dir_.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("a result would replace the input"), std::string::npos) << r.err;
  EXPECT_EQ(test::readText(sweep), before);
}

}  // namespace
}  // namespace railsim
