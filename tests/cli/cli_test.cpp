// The railsim executable: the modes command's table and CSV, and bad input ending in one line on
// standard error, exit status 2 and no output file.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/time_history_csv.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"
#include "support/test_paths.h"
#include "track/measured_profile.h"
#include "track/track_spectrum.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

using test::RunResult;

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTestDirectory("cli"); }
  void TearDown() override { fs::remove_all(dir_); }

  RunResult run(const std::string& arguments) {
    return test::runRailsim(arguments, (dir_ / "capture").string());
  }

  std::string writeModel(const std::string& from, const std::string& to) {
    std::string text = test::readText(test::sourcePath("models/config1.urdf"));
    text.replace(text.find(from), from.size(), to);
    const std::string path = (dir_ / "bad.urdf").string();
    FILE* f = std::fopen(path.c_str(), "w");
    std::fputs(text.c_str(), f);
    std::fclose(f);
    return path;
  }

  fs::path dir_;
};

TEST_F(CliTest, ModesPrintsTheTables) {
  const RunResult r = run(test::sourcePath("models/config1.urdf").insert(0, "modes "));
  EXPECT_EQ(r.status, 0) << r.err;
  for (const char* part :
       {"carbody bounce", "carbody pitch", "in-phase bogie bounce", "counter-phase bogie bounce",
        "bogie pitch", "bending 1", "bending 2", "0.8065", "Mode shapes", "carbody.G2"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
}

TEST_F(CliTest, ModesWritesCsv) {
  const std::string csv = (dir_ / "modes.csv").string();
  const RunResult r = run("modes " + test::sourcePath("models/config2.urdf") + " --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = test::readText(csv);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 11);  // header and 10 modes
  EXPECT_EQ(text.rfind("mode,name,eigenvalue_re_per_s", 0), 0u);
  EXPECT_NE(text.find("\"bogie pitch (bogie_1)\""), std::string::npos);
}

TEST_F(CliTest, ModeCountOption) {
  const RunResult r = run("modes " + test::sourcePath("models/config1.urdf") + " --modes 4");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("bending 4"), std::string::npos);
  EXPECT_EQ(run("modes " + test::sourcePath("models/config1.urdf") + " --modes 0").status, 2);
}

TEST_F(CliTest, SimulateWritesTheChannels) {
  const std::string csv = (dir_ / "run.csv").string();
  for (const char* engine : {"statespace", "simbody"}) {
    const RunResult r = run("simulate " + test::sourcePath("models/config1.urdf") + " --engine " +
                            engine + " --track step --height 0.005 --duration 0.5 --csv " + csv);
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string text = test::readText(csv);
    EXPECT_EQ(text.rfind("time_s,wheelset_11.z,", 0), 0u) << engine;
    EXPECT_NE(text.find("secondary_2.upper.acc,"), std::string::npos);
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 502) << engine;  // header, 0..0.5 s
    EXPECT_NE(r.out.find("carbody.z"), std::string::npos);
  }
}

TEST_F(CliTest, RandomTrackIsTheSameForEverySpeedAndRun) {
  const std::string model = test::sourcePath("models/config1.urdf");
  const std::string both = (dir_ / "both.csv").string(), one = (dir_ / "one.csv").string();
  const std::string common = " --track ore-b176-high --seed 5 --duration 1 --csv ";
  ASSERT_EQ(run("simulate " + model + " --speed 80,130" + common + both).status, 0);
  ASSERT_EQ(run("simulate " + model + " --speed 130" + common + one).status, 0);
  const std::string at_130 = test::readText((dir_ / "both_130kmh.csv").string());
  EXPECT_FALSE(at_130.empty());
  EXPECT_EQ(at_130, test::readText(one));
  EXPECT_NE(test::readText((dir_ / "both_80kmh.csv").string()), at_130);
}

TEST_F(CliTest, FraClassesAreTrackInputs) {
  const std::string model = test::sourcePath("models/config1.urdf");
  const std::string csv = (dir_ / "fra.csv").string();
  const RunResult r = run("simulate " + model + " --track fra-class-4 --duration 0.2 --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(test::readText(csv), "");
  const RunResult bad = run("simulate " + model + " --track fra-class-0");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("fra-class-1, fra-class-2"), std::string::npos) << bad.err;
}

TEST_F(CliTest, LeadInStartsTheRunAtRestOnLevelTrack) {
  // Without a lead-in the random profile is already away from zero under the wheels at t = 0, and
  // the primary springs start deflected; with one every wheelset starts on level track.
  const std::string model = test::sourcePath("models/config1.urdf");
  const std::string plain = (dir_ / "plain.csv").string(), faded = (dir_ / "faded.csv").string();
  const std::string common = " --track fra-class-4 --speed 100 --duration 0.5 --csv ";
  ASSERT_EQ(run("simulate " + model + common + plain).status, 0);
  ASSERT_EQ(run("simulate " + model + common + faded + " --lead-in 50").status, 0);
  const std::string first_plain = test::readText(plain).substr(0, 2000);
  const std::string first_faded = test::readText(faded).substr(0, 2000);
  // Second line: the sample at t = 0, starting with the wheelsets' heights.
  const auto first_sample = [](const std::string& text) {
    const size_t start = text.find('\n') + 1;
    return text.substr(start, text.find('\n', start) - start);
  };
  EXPECT_EQ(first_sample(first_faded).find_first_not_of("0,."), std::string::npos)
      << first_sample(first_faded);
  EXPECT_NE(first_sample(first_plain).find_first_not_of("0,."), std::string::npos);
  EXPECT_EQ(run("simulate " + model + " --track fra-class-4 --lead-in 0").status, 2);
  EXPECT_EQ(run("simulate " + model + " --track step --lead-in 10").status, 2);
}

TEST_F(CliTest, ProfileWritesTheTrackThatSimulateUses) {
  // The exported random track, read back as a measured profile, is the synthesized one: heights at
  // the nodes to the digits written, slopes to the central differences' error at the 1 m cut-off.
  const std::string csv = (dir_ / "track.csv").string();
  const RunResult r = run("profile --track fra-class-6 --seed 3 --length 500 --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("10001 points from 0 to 500 m"), std::string::npos) << r.out;
  const TabulatedProfile measured = loadMeasuredProfile(csv);
  ProfileSynthesis synthesis;
  synthesis.seed = 3;
  synthesis.length_m = 10000.0;  // the CLI's period for the default band
  const std::shared_ptr<const TrackProfile> track =
      makeRandomTrack(findTrackSpectrum("fra-class-6"), synthesis);
  double worst_z = 0.0, worst_slope = 0.0, max_slope = 0.0;
  for (long k = 20; k < 9980; k += 7) {  // at the nodes written, away from the one-sided ends
    const double s = 0.05 * k;
    worst_z = std::max(worst_z, std::abs(measured.calcAt(s).z_m - track->calcAt(s).z_m));
    worst_slope =
        std::max(worst_slope, std::abs(measured.calcAt(s).slope - track->calcAt(s).slope));
    max_slope = std::max(max_slope, std::abs(track->calcAt(s).slope));
  }
  EXPECT_LT(worst_z, 1e-15);  // 17 digits of a few mm, and s = 0.05 k rounded
  EXPECT_LT(worst_slope, 0.02 * max_slope);
  EXPECT_EQ(run("profile --track fra-class-6").status, 2);  // no --csv
  const RunResult file = run("profile --track bogus.csv --csv " + csv);
  EXPECT_EQ(file.status, 2);
  EXPECT_NE(file.err.find("not a file"), std::string::npos) << file.err;
  EXPECT_EQ(run("profile --track fra-class-6 --length 1 --spacing 1e-9 --csv " + csv).status, 2);

  // Fed back as a measured profile, the file gives the named run again: the vehicle starts at
  // the same place, and only the file's finite-difference slopes differ from the exact ones.
  const std::string model = test::sourcePath("models/config1.urdf");
  const std::string named = (dir_ / "named.csv").string(), from_file = (dir_ / "file.csv").string();
  ASSERT_EQ(
      run("simulate " + model + " --track fra-class-6 --seed 3 --duration 2 --csv " + named).status,
      0);
  ASSERT_EQ(
      run("simulate " + model + " --track " + csv + " --duration 2 --csv " + from_file).status, 0);
  const TimeHistory a = readTimeHistoryCsv(named), b = readTimeHistoryCsv(from_file);
  ASSERT_EQ(a.names, b.names);
  for (const char* channel : {"wheelset_11.z", "carbody.z", "carbody.z.acc", "bogie_1.z.acc"}) {
    const std::vector<double>& x = a.columns[a.findChannel(channel)];
    const std::vector<double>& y = b.columns[b.findChannel(channel)];
    double peak = 0.0, worst = 0.0;
    for (size_t k = 0; k < x.size(); ++k) {
      peak = std::max(peak, std::abs(x[k]));
      worst = std::max(worst, std::abs(x[k] - y[k]));
    }
    EXPECT_LT(worst, 1e-3 * peak) << channel;
  }
}

TEST_F(CliTest, SpectraListsEveryNamedSpectrumWithItsRms) {
  const std::string csv = (dir_ / "spectra.csv").string();
  const RunResult r = run("spectra --band 2,100 --csv " + csv);
  ASSERT_EQ(r.status, 0) << r.err;
  for (const TrackSpectrum& spectrum : getTrackSpectra())
    EXPECT_NE(r.out.find("\n" + spectrum.name + " "), std::string::npos) << spectrum.name;
  const std::string text = test::readText(csv);
  EXPECT_EQ(text.rfind("wavelength_m,omega_rad_m,S_ore-b176-low,", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 201);
  EXPECT_EQ(run("spectra extra").status, 2);
  EXPECT_EQ(run("spectra --seed 2.5").status, 2);
  const RunResult band = run("spectra --band 5,1");
  EXPECT_EQ(band.status, 2);
  EXPECT_NE(band.err.find("SHORTEST < LONGEST, e.g. 1,150, got \"5,1\""), std::string::npos)
      << band.err;
}

TEST_F(CliTest, FrequencyCommandsWriteCsv) {
  const std::string csv = (dir_ / "f.csv").string();
  ASSERT_EQ(run("frf " + test::sourcePath("models/config1.urdf") +
                " --wavelength 10.86 --points 50 --csv " + csv)
                .status,
            0);
  std::string text = test::readText(csv);
  EXPECT_EQ(text.rfind("frequency_Hz,speed_km_h,wavelength_m,amplitude_bogie_1.z", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 51);
  const RunResult critical = run("critical " + test::sourcePath("models/config1.urdf"));
  ASSERT_EQ(critical.status, 0) << critical.err;
  // 2a = 19 m; carbody bounce at 0.8065 Hz is excited at 0.8065 * 19 * 3.6 = 55.16 km/h there.
  EXPECT_NE(critical.out.find("              19          55.162"), std::string::npos)
      << critical.out;
  EXPECT_NE(critical.out.find("<- 2a"), std::string::npos);
  ASSERT_EQ(run("critical " + test::sourcePath("models/config2.urdf") + " --csv " + csv).status, 0);
  EXPECT_EQ(test::readText(csv).rfind("wavelength_m,\"carbody bounce", 0), 0u);
  ASSERT_EQ(run("airspring " + test::sourcePath("models/config2.urdf") + " --csv " + csv).status,
            0);
  EXPECT_EQ(test::readText(csv).rfind("frequency_Hz,abs_H_c0.5,", 0), 0u);
}

TEST_F(CliTest, PsdAndCompareReadARun) {
  const std::string run_csv = (dir_ / "run.csv").string(), psd = (dir_ / "psd.csv").string();
  ASSERT_EQ(run("simulate " + test::sourcePath("models/config1.urdf") +
                " --track harmonic --wavelength 10.86 --duration 4 --csv " + run_csv)
                .status,
            0);
  const RunResult r = run("psd " + run_csv +
                          " --channels carbody.z --settle 1 --segment 1000 --window rectangular "
                          "--csv " +
                          psd);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("carbody.z"), std::string::npos);
  const std::string text = test::readText(psd);
  EXPECT_EQ(text.rfind("frequency_Hz,psd_carbody.z\n", 0), 0u);
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 502);  // header and 501 bins
  const RunResult same = run("compare " + run_csv + " " + run_csv + " --channels carbody.z");
  ASSERT_EQ(same.status, 0) << same.err;
  EXPECT_NE(same.out.find(" 0\n"), std::string::npos);  // no variation against itself
  // Against a controlled run: the channels both have, the dampers' own left out.
  const std::string controlled_csv = (dir_ / "controlled.csv").string();
  ASSERT_EQ(run("simulate " + test::sourcePath("models/config1.urdf") +
                " --track harmonic --wavelength 10.86 --duration 4 --controller skyhook --csv " +
                controlled_csv)
                .status,
            0);
  const RunResult both = run("compare " + run_csv + " " + controlled_csv + " --settle 1");
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_NE(both.out.find("carbody.G1.acc"), std::string::npos);
  EXPECT_EQ(both.out.find("primary_11.damper_force"), std::string::npos);
  EXPECT_EQ(both.out.find("damper_11.u_F"), std::string::npos);
  EXPECT_EQ(run("compare " + run_csv + " " + controlled_csv + " --channels damper_11.u_F").status,
            2);
  EXPECT_EQ(run("compare " + run_csv + " " + controlled_csv + " --channels primary_11.damper_force")
                .status,
            2);
  EXPECT_EQ(run("psd " + run_csv + " --channels nowhere").status, 2);
  EXPECT_EQ(run("psd " + run_csv + " --segment 100000").status, 2);
  EXPECT_EQ(run("psd " + psd).status, 2);  // not a time history
}

TEST_F(CliTest, UsageErrors) {
  EXPECT_EQ(run("").status, 2);
  EXPECT_EQ(run("fly").status, 2);
  EXPECT_EQ(run("modes").status, 2);
  EXPECT_EQ(run("modes a.urdf --bogus 1").status, 2);
  const std::string model = test::sourcePath("models/config1.urdf");
  EXPECT_EQ(run("modes " + model + " --engine ode45").status, 2);
  EXPECT_EQ(run("simulate " + model + " --track square").status, 2);
  EXPECT_EQ(run("simulate " + model + " --speed -5").status, 2);
  EXPECT_EQ(run("simulate " + model + " --speed 80,,130").status, 2);
  EXPECT_EQ(run("simulate " + model + " --track ore-b176-low --band 150,1").status, 2);
  EXPECT_EQ(run("validate").status, 2);
  EXPECT_EQ(run("frf " + model).status, 2);  // needs --speed or --wavelength
  EXPECT_EQ(run("frf " + model + " --speed 100 --fmin 30 --fmax 1").status, 2);
  EXPECT_EQ(run("airspring " + model).status, 2);  // config 1 has no air spring
  EXPECT_EQ(run("--help").status, 0);
}

// Each bad model: exit 2, one line on stderr naming the file and line, nothing on stdout, no CSV.
class CliBadInput : public CliTest,
                    public ::testing::WithParamInterface<std::pair<std::string, std::string>> {};

TEST_P(CliBadInput, OneLineExitTwoNoOutput) {
  const std::string model = writeModel(GetParam().first, GetParam().second);
  const std::string csv = (dir_ / "modes.csv").string();
  const RunResult r = run("modes " + model + " --csv " + csv);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.err.rfind(model + ":", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(fs::exists(csv));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(std::make_pair("</rail:spring_damper>", "</rail:spring>"),
                      std::make_pair("stiffness=\"2400000\"", "stiffness=\"x\""),
                      std::make_pair("damping=\"5000\"", "damping=\"nan\""),
                      std::make_pair("<mass value=\"3000\"/>", "<mass value=\"-1\"/>"),
                      std::make_pair("iyy=\"2200\"", "iyy=\"0\""),
                      std::make_pair("length=\"24.5\"", "length=\"0\""),
                      std::make_pair("damping=\"40000\"", "damping=\"-3\""),
                      std::make_pair("</robot>", "<rail:bogie/></robot>"),
                      std::make_pair("lower link=\"wheelset_11\"", "lower link=\"nowhere\""),
                      std::make_pair("child link=\"wheelset_11\"", "child link=\"nowhere\""),
                      std::make_pair("name=\"primary_12\"", "name=\"primary_11\"")));

TEST_F(CliTest, MissingModelFile) {
  const RunResult r = run("modes /nonexistent/model.urdf");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err,
            "/nonexistent/model.urdf:0: cannot open the model file: No such file or "
            "directory\n");
}

}  // namespace
}  // namespace railsim
