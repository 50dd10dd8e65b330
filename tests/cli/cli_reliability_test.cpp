// Hostile but realistic input (issue 10): each case ends in one line, a non-zero exit status, no
// NaN, and no file lost or replaced.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include "support/cli_runner.h"
#include "support/test_directory.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

class CliReliabilityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::makeTestDirectory("cli_reliability");
    model_ = (dir_ / "model.urdf").string();
    fs::copy_file(test::sourcePath("models/config1.urdf"), model_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  test::RunResult run(const std::string& arguments) {
    return test::runRailsim(arguments, (dir_ / "capture").string());
  }
  // Exit status `status`, one line on stderr (before any usage text) containing `expected`,
  // no NaN or infinity printed.
  void expectRefused(const std::string& arguments, int status, const std::string& expected) {
    const test::RunResult r = run(arguments);
    EXPECT_EQ(r.status, status) << arguments << "\n" << r.err;
    const std::string first = r.err.substr(0, r.err.find('\n'));
    EXPECT_NE(first.find(expected), std::string::npos) << arguments << "\n" << r.err;
    EXPECT_FALSE(std::regex_search(r.out, std::regex("\\b(nan|inf)\\b", std::regex::icase)))
        << arguments << "\n"
        << r.out;
  }

  fs::path dir_;
  std::string model_;
};

TEST_F(CliReliabilityTest, AnOutputNeverReplacesAnInputADeviceALinkOrAReadOnlyFile) {
  const std::string before = test::readText(model_);
  expectRefused("simulate " + model_ + " --duration 1 --csv " + model_, 2,
                "is an input of this run");
  EXPECT_EQ(test::readText(model_), before);
  const std::string history = (dir_ / "run.csv").string();
  ASSERT_EQ(run("simulate " + model_ + " --duration 1 --csv " + history).status, 0);
  const std::string recorded = test::readText(history);
  expectRefused("psd " + history + " --segment 256 --csv " + history, 2, "is an input of this run");
  EXPECT_EQ(test::readText(history), recorded);
  expectRefused("simulate " + model_ + " --duration 1 --csv /dev/null", 2, "is not a regular file");
  fs::create_symlink(dir_ / "elsewhere.csv", dir_ / "link.csv");
  expectRefused("simulate " + model_ + " --duration 1 --csv " + (dir_ / "link.csv").string(), 2,
                "is a symbolic link");
  const fs::path read_only = dir_ / "read_only.csv";
  std::ofstream(read_only) << "keep me\n";
  ::chmod(read_only.c_str(), 0444);
  expectRefused("simulate " + model_ + " --duration 1 --csv " + read_only.string(), 2,
                "is read-only");
  EXPECT_EQ(test::readText(read_only.string()), "keep me\n");
  // Two speeds that would share a file are refused before anything runs or is written.
  expectRefused(
      "simulate " + model_ + " --duration 1 --speed 80,80.02 --csv " + (dir_ / "x.csv").string(), 2,
      "would share");
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << e.path();
}

TEST_F(CliReliabilityTest, RunsThatWouldNotFitOrMakeNoSenseAreRefusedBeforeAllocating) {
  for (const char* engine : {"statespace", "simbody"}) {
    const std::string base = "simulate " + model_ + " --engine " + engine;
    // Past the options' ranges, then within them but past the budgets.
    expectRefused(base + " --duration 1e300", 2, "--duration expects a positive number up to");
    expectRefused(base + " --accuracy 1 --duration 0.1", 2, "--accuracy expects a positive");
    expectRefused(base + " --dt 1e-300", 2, "GiB allowed");
    expectRefused(base + " --duration 1e6", 2, "GiB allowed");
    expectRefused(base + " --dt 0.9 --duration 0.5", 2, "longer than the duration");
    expectRefused(base + " --accuracy 1e-15 --duration 0.1", 2, "accuracy must be in");
  }
  expectRefused("simulate " + model_ + " --speed 1e300 --duration 0.1", 2, "--speed expects");
  expectRefused("simulate " + model_ + " --track ore-b176-low --band 0.001,150", 2,
                "needs a profile of 200000000 points");
  expectRefused("profile --track ore-b176-low --band 0.001,150 --csv " + (dir_ / "p.csv").string(),
                2, "needs a profile");
  expectRefused("spectra --band 1e-300,1e300", 2, "--band expects positive numbers up to 100000");
  expectRefused("spectra --band 1e-5,1e5", 2, "needs a profile");
  EXPECT_FALSE(fs::exists(dir_ / "p.csv"));
}

TEST_F(CliReliabilityTest, AMeasuredProfileShorterThanTheRunIsRefused) {
  const fs::path profile = dir_ / "short.csv";
  {
    std::ofstream out(profile);
    out << "distance_m,z_m\n";
    for (int k = 0; k <= 4000; ++k) out << 0.05 * k << "," << 1e-3 * std::sin(0.05 * k) << "\n";
  }
  expectRefused(
      "simulate " + model_ + " --track " + profile.string() + " --speed 100 --duration 10", 2,
      "ends at 200 m, but the front wheelset reaches");
  EXPECT_EQ(run("simulate " + model_ + " --track " + profile.string() + " --speed 10 --duration 1")
                .status,
            0);
}

TEST_F(CliReliabilityTest, ModelsThatAreNotModels) {
  expectRefused("modes " + dir_.string(), 2, "is a directory, expected a model file");
  // Without any suspension every mode is a free drift: no damping ratio to print, and no NaN.
  std::string text = test::readText(model_);
  text = std::regex_replace(text, std::regex("<rail:spring_damper [^]*?</rail:spring_damper>"), "");
  text = std::regex_replace(text, std::regex("<rail:semi_active_damper [^>]*/>"), "");
  const std::string bare = (dir_ / "bare.urdf").string();
  std::ofstream(bare) << text;
  expectRefused("validate " + bare, 2, "too slowly for a steady-state comparison");
  const test::RunResult r = run("modes " + bare);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::regex_search(r.out, std::regex("\\b(nan|inf)\\b", std::regex::icase))) << r.out;
}

TEST_F(CliReliabilityTest, AModelOfThousandsOfNestedLinksIsRefusedNotAStackOverflow) {
  std::string links, joints;
  for (int i = 0; i < 5000; ++i) {
    links += "<link name=\"x" + std::to_string(i) + "\"/>\n";
    joints += "<joint name=\"j" + std::to_string(i) + "\" type=\"floating\"><parent link=\"" +
              (i == 0 ? std::string("carbody") : "x" + std::to_string(i - 1)) +
              "\"/><child link=\"x" + std::to_string(i) + "\"/></joint>\n";
  }
  std::string text = test::readText(model_);
  text.replace(text.find("</robot>"), 8, links + joints + "</robot>");
  const std::string chain = (dir_ / "chain.urdf").string();
  std::ofstream(chain) << text;
  expectRefused("modes " + chain, 2, "more than 1000 links");
}

TEST_F(CliReliabilityTest, ATooStiffModelStopsTheSimbodyRunWithItsStiffestElement) {
  std::string text = test::readText(model_);
  // The stiffest element the model range allows, on a light bogie: about 160 kHz.
  text = std::regex_replace(text, std::regex("stiffness=\"2400000\""), "stiffness=\"1e12\"");
  text = std::regex_replace(text, std::regex("<mass value=\"3000\"/>"), "<mass value=\"1\"/>");
  const std::string stiff = (dir_ / "stiff.urdf").string();
  std::ofstream(stiff) << text;
  expectRefused("simulate " + stiff + " --engine simbody --duration 0.1", 3,
                "too stiff for it at this accuracy (the stiffest element is primary_11");
}

}  // namespace
// Every numeric option has a range; lists refuse empty items; an option is given once and a
// value never starts with "--" (a forgotten value would take the next option as a file name).
TEST_F(CliReliabilityTest, OptionsOutOfRangeOrMalformedAreRefused) {
  const std::string m = model_;
  const std::string a = test::sourcePath("models/config2.urdf");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"frf " + m + " --wavelength 1e-300", "--wavelength expects a number from 0.01 to 100000"},
      {"frf " + m + " --speed 2000", "--speed expects a positive number up to 1000"},
      {"frf " + m + " --speed 100 --fmax 1e300", "--fmax expects a positive number up to 10000"},
      {"airspring " + a + " --damping-factors 1e300", "--damping-factors expects positive"},
      {"simulate " + m + " --track harmonic --amplitude 1e300", "--amplitude expects a positive"},
      {"simulate " + m + " --track step --ramp 1e-300", "--ramp expects a number from 0.001"},
      {"simulate " + m + " --track-scale 1e300 --track fra-class-6", "--track-scale expects"},
      {"simulate " + m + " --controller skyhook --param gain_z=1e300", "--param expects NAME="},
      {"simulate " + m + " --speed 100,", "--speed expects positive numbers up to 1000"},
      {"simulate " + m + " --speed 1,,2", "--speed expects positive numbers"},
      {"simulate " + m + " --speed 0x64", "--speed expects positive numbers"},
      {"simulate " + m + " --speed 100 --speed 120", "option --speed is given twice"},
      {"simulate " + m + " --csv --duration", "option --csv needs a value"},
      {"calibrate kpc " + test::sourcePath("studies/section_5_1.toml") +
           " --run SkyHook --ratio 1e-300",
       "--ratio expects a number from 0.01 to 100"},
  };
  for (const auto& [arguments, expected] : cases) expectRefused(arguments, 2, expected);
  EXPECT_FALSE(fs::exists(dir_ / "--duration"));
}

// An output that cannot be written is refused before the run.
TEST_F(CliReliabilityTest, AnUnwritableOutputIsRefusedBeforeTheRun) {
  expectRefused("simulate " + model_ + " --csv ''", 2, "an empty file name");
  expectRefused("simulate " + model_ + " --csv " + (dir_ / "missing" / "run.csv").string(), 2,
                "missing does not exist");
}

// psd and compare read what simulate writes; anything else is refused with its file and line.
TEST_F(CliReliabilityTest, BrokenTimeHistoriesAreRefused) {
  const std::string history = (dir_ / "run.csv").string();
  ASSERT_EQ(run("simulate " + model_ + " --duration 0.5 --csv " + history).status, 0);
  expectRefused("psd " + history + " --channels '' --csv " + (dir_ / "psd.csv").string(), 2,
                "--channels expects channel names");
  expectRefused("psd " + history + " --channels carbody.z,,bogie_1.z", 2, "--channels expects");
  const auto mutated = [&](const std::string& name, int line, const std::string& text) {
    std::ifstream in(history);
    std::string all, row;
    for (int n = 1; std::getline(in, row); ++n) all += (n == line ? text : row) + "\n";
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << all;
    return path;
  };
  std::ifstream in(history);
  std::string header, first;
  std::getline(in, header), std::getline(in, first);
  const std::string rest = first.substr(first.find(','));
  expectRefused("psd " + mutated("nan.csv", 3, "0.001" + rest.substr(0, rest.rfind(',')) + ",nan"),
                2, "nan.csv:3: expected");
  expectRefused("psd " + mutated("jump.csv", 4, "0.5" + rest), 2,
                "jump.csv:4: time_s must increase at the uniform step");
  expectRefused("psd " + dir_.string(), 2, "is a directory, expected a time-history CSV file");
  const std::string shorter = (dir_ / "short.csv").string();
  ASSERT_EQ(run("simulate " + model_ + " --duration 0.4 --csv " + shorter).status, 0);
  expectRefused("compare " + history + " " + shorter, 2, "compare runs of the same duration");
}

// A run past its wall-time budget stops with the time it reached, exit status 3, no file.
TEST_F(CliReliabilityTest, ARunPastItsWallBudgetStops) {
  const std::string csv = (dir_ / "run.csv").string();
  for (const char* engine : {"statespace", "simbody"})
    expectRefused("simulate " + model_ + " --engine " + engine +
                      " --duration 2000 --max-wall 0.3 --csv " + csv,
                  3, "exceeded its wall-time budget of 0.3 s at t = ");
  expectRefused("simulate " + model_ + " --controller skyhook --duration 2000 --max-wall 0.3", 3,
                "exceeded its wall-time budget");
  EXPECT_FALSE(fs::exists(csv));
}

}  // namespace railsim
