// railsim stability: the shipped Manchester vehicle's root locus and critical speed on both
// engines, agreeing; its CSV; bad input in one line with nothing written.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "io/mat_file.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

class CliStabilityTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::makeTestDirectory("cli_stability"); }
  void TearDown() override { fs::remove_all(dir_); }
  test::RunResult run(const std::string& arguments) {
    return test::runRailsim(arguments, (dir_ / "capture").string());
  }
  // The number after `label` in `text`.
  static double findNumber(const std::string& text, const std::string& label) {
    const size_t at = text.find(label);
    if (at == std::string::npos) return std::nan("");
    return std::stod(text.substr(at + label.size()));
  }
  fs::path dir_;
  const std::string model_ = test::sourcePath("models/manchester_benchmark_1.urdf");
};

TEST_F(CliStabilityTest, BothEnginesGiveTheSameCriticalSpeed) {
  const fs::path csv = dir_ / "locus.csv";
  const test::RunResult a = run("stability " + model_ + " --csv " + csv.string());
  const test::RunResult b = run("stability " + model_ + " --engine simbody");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  const double va = findNumber(a.out, "critical speed: "),
               vb = findNumber(b.out, "critical speed: ");
  const double fa = findNumber(a.out, "km/h, hunting at "),
               fb = findNumber(b.out, "km/h, hunting at ");
  EXPECT_GT(va, 100.0) << a.out;
  EXPECT_LT(va, 400.0) << a.out;
  EXPECT_NEAR(va, vb, 0.11);  // both bisect to 0.1 km/h on eigenvalues equal to 1e-6
  EXPECT_NEAR(fa, fb, 1e-3);
  EXPECT_NE(a.out.find("least stable oscillatory mode (largest real part) at each speed"),
            std::string::npos);
  // The root locus: every oscillatory mode at every speed, 40 speeds from 10 to 400 km/h.
  const MatTable table = parseCsvTable(test::readText(csv.string()), csv.string());
  ASSERT_EQ(table.columns.size(), 6u);
  EXPECT_EQ(table.columns[0].name, "speed_km_h");
  EXPECT_EQ(table.columns[0].values.front(), 10.0);
  EXPECT_EQ(table.columns[0].values.back(), 400.0);
  EXPECT_EQ(a.out.find("nan"), std::string::npos);
}

// --plane 3d: the coupled vehicle. The Manchester vehicle is symmetric about its centre plane,
// so its critical speed is the lateral plane's, with the vertical plane's coordinates beside it;
// with its carbody's centre of mass off the centre plane the lateral plane alone refuses it.
TEST_F(CliStabilityTest, ThreeDimensionalVehicleHasTheLateralPlanesCriticalSpeedWhenSymmetric) {
  const test::RunResult lateral = run("stability " + model_ + " --speeds 200:320:13");
  const test::RunResult both = run("stability " + model_ + " --plane 3d --speeds 200:320:13");
  ASSERT_EQ(lateral.status, 0) << lateral.err;
  ASSERT_EQ(both.status, 0) << both.err;
  EXPECT_EQ(findNumber(both.out, "critical speed: "), findNumber(lateral.out, "critical speed: "));
  EXPECT_NE(both.out.find("3d (vertical and lateral planes coupled), state-space model "
                          "(hand-assembled), 23 coordinates"),
            std::string::npos)
      << both.out;

  std::string text = test::readText(model_);
  const std::string com = "<origin xyz=\"0 0 2.0\"/><mass value=\"32000\"/>";
  const size_t at = text.find(com);
  ASSERT_NE(at, std::string::npos);
  text.replace(at, com.size(), "<origin xyz=\"0 0.1 2.0\"/><mass value=\"32000\"/>");
  const fs::path off = dir_ / "off_centre.urdf";
  std::ofstream(off) << text;
  const test::RunResult refused = run("stability " + off.string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("centre of mass is at y = 0.1 m, expected 0 (railsim stability --plane 3d takes it)"),
            std::string::npos)
      << refused.err;
  const test::RunResult coupled = run("stability " + off.string() + " --plane 3d");
  EXPECT_EQ(coupled.status, 0) << coupled.err;
  EXPECT_EQ(coupled.out.find("nan"), std::string::npos);
}

// ERRI B176's lateral spectra, both levels, closed form beside the synthesized track.
TEST_F(CliStabilityTest, SpectraPrintTheLateralLevels) {
  const test::RunResult r = run("spectra --plane lateral");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ore-b176-low"), std::string::npos) << r.out;
  EXPECT_NEAR(findNumber(r.out, "2.119e-07"), 2.077, 1e-3) << r.out;  // alignment rms, mm
  EXPECT_EQ(run("spectra --plane sideways").status, 2);
}

// The weight's roll terms lower the carbody's sway (docs/validation.md: 0.517 to 0.477 Hz at
// low speed), on both engines alike, and leave the bogies' critical speed where it was.
TEST_F(CliStabilityTest, TheWeightTermsLowerTheSwayNotTheCriticalSpeed) {
  const std::string speeds = " --speeds 100:300:3";
  const test::RunResult with = run("stability " + model_ + speeds);
  const test::RunResult without = run("stability " + model_ + speeds + " --weight-terms none");
  const test::RunResult simbody = run("stability " + model_ + speeds + " --engine simbody");
  for (const test::RunResult* r : {&with, &without, &simbody}) ASSERT_EQ(r->status, 0) << r->err;
  EXPECT_NE(with.out.find("weight terms: roll"), std::string::npos) << with.out;
  const double sway = findNumber(with.out, "         100.0"),
               sway_without = findNumber(without.out, "         100.0");
  EXPECT_NEAR(sway, 0.477, 0.0005) << with.out;
  EXPECT_NEAR(sway_without, 0.517, 0.0005) << without.out;
  EXPECT_EQ(findNumber(simbody.out, "         100.0"), sway) << simbody.out;
  EXPECT_EQ(findNumber(with.out, "critical speed: "), findNumber(without.out, "critical speed: "));
}

// stability --plane 3d on the Simbody engine: its 3-D vehicle linearised gives the linear
// model's least stable mode at every speed and its critical speed.
TEST_F(CliStabilityTest, ThreeDimensionalVehicleOnBothEngines) {
  const std::string common = "stability " + model_ + " --plane 3d --speeds 100:300:3";
  const test::RunResult linear = run(common);
  const test::RunResult simbody = run(common + " --engine simbody");
  for (const test::RunResult* r : {&linear, &simbody}) ASSERT_EQ(r->status, 0) << r->err;
  EXPECT_NE(simbody.out.find("3d (vertical and lateral planes coupled), Simbody"),
            std::string::npos)
      << simbody.out;
  for (const char* row : {"         100.0", "         200.0", "         300.0"})
    EXPECT_EQ(findNumber(simbody.out, row), findNumber(linear.out, row)) << row;
  EXPECT_NEAR(findNumber(simbody.out, "critical speed: "), 275.8, 0.05) << simbody.out;
  EXPECT_EQ(findNumber(simbody.out, "critical speed: "),
            findNumber(linear.out, "critical speed: "));
}

// simulate --plane 3d: on a symmetric vehicle the state-space engine's 3-D run has the vertical
// plane's run in its vertical channels (the same --track and --seed) and, with --lateral-track
// none, no lateral motion; the Simbody engine runs it too, with the same channels; bad input is
// one line and writes nothing.
TEST_F(CliStabilityTest, SimulateRunsTheCoupledVehicle) {
  const fs::path both = dir_ / "both.csv", vertical = dir_ / "vertical.csv",
                 simbody = dir_ / "simbody.csv";
  const std::string track = " --speed 120 --duration 0.5 --track ore-b176-low --seed 7";
  const test::RunResult r3 = run("simulate " + model_ + " --plane 3d --lateral-track none" + track +
                                 " --csv " + both.string());
  const test::RunResult rv = run("simulate " + model_ + track + " --csv " + vertical.string());
  const test::RunResult rs = run("simulate " + model_ + " --plane 3d --engine simbody" + track +
                                 " --csv " + simbody.string());
  for (const test::RunResult* r : {&r3, &rv, &rs}) ASSERT_EQ(r->status, 0) << r->err;
  EXPECT_NE(r3.out.find("lateral_track=none"), std::string::npos) << r3.out;
  const MatTable t3 = parseCsvTable(test::readText(both.string()), both.string());
  const MatTable tv = parseCsvTable(test::readText(vertical.string()), vertical.string());
  const MatTable ts = parseCsvTable(test::readText(simbody.string()), simbody.string());
  ASSERT_EQ(t3.columns.size(), ts.columns.size());
  for (size_t c = 0; c < t3.columns.size(); ++c) EXPECT_EQ(t3.columns[c].name, ts.columns[c].name);
  std::map<std::string, const std::vector<double>*> in_vertical;
  for (const auto& column : tv.columns) in_vertical[column.name] = &column.values;
  int shared = 0;
  for (const auto& column : t3.columns) {
    double peak = 0.0, worst = 0.0;
    const auto found = in_vertical.find(column.name);
    for (size_t k = 0; k < column.values.size(); ++k) {
      const double expected = found == in_vertical.end() ? 0.0 : (*found->second)[k];
      peak = std::max(peak, std::abs(expected));
      worst = std::max(worst, std::abs(column.values[k] - expected));
    }
    shared += found != in_vertical.end();
    EXPECT_LE(worst, 1e-9 * peak + 1e-300) << column.name;  // the CSV's 10 digits
  }
  EXPECT_EQ(shared, static_cast<int>(tv.columns.size()));
  for (const auto& [args, message] : std::vector<std::pair<std::string, std::string>>{
           {" --plane 3d --lateral-track bumpy", "--lateral-track: "},
           {" --plane 3d --controller skyhook", "no <rail:semi_active_damper>"},
           {" --plane 3d --engine simbody --controller skyhook", "no <rail:semi_active_damper>"},
           {" --plane 3d --substeps 4", "--substeps: an option of controlled runs"},
           {" --plane lateral --lateral-track none", "--lateral-track: not an option"},
           {" --lateral-track none", "--lateral-track: an option of --plane 3d"},
           {" --plane 2d", "--plane: "}}) {
    const fs::path never = dir_ / "never3d.csv";
    const test::RunResult r = run("simulate " + model_ + args + " --csv " + never.string());
    EXPECT_EQ(r.status, 2) << args;
    // The first line says what is wrong (the usage follows).
    EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(message), std::string::npos)
        << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(never)) << args;
  }
  const test::RunResult config1 =
      run("simulate " + test::sourcePath("models/config1.urdf") + " --plane 3d");
  EXPECT_EQ(config1.status, 2);
  EXPECT_NE(config1.err.find("config1.urdf:8: <link name=\"wheelset_11\">"), std::string::npos)
      << config1.err;
}

// simulate --plane 3d --controller on both engines: the 3-D coach's 8 semi-active dampers, each
// with its channels and the controller's settings in the CSV's notes.
TEST_F(CliStabilityTest, SimulateRunsTheControlledCoupledVehicle) {
  for (const std::string engine : {"statespace", "simbody"}) {
    const fs::path csv = dir_ / (engine + ".csv");
    const test::RunResult r = run(
        "simulate " + test::sourcePath("models/config1_3d.urdf") + " --plane 3d --engine " +
        engine + " --controller skyhook --speed 230 --track ore-b176-low --duration 0.3 --csv " +
        csv.string());
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string text = test::readText(csv.string());
    for (const char* part : {"# controller=skyhook\n", "# plane=3d\n", "# param.gain_roll=50000\n",
                             ",damper_22_right.u_F,", ",carbody.roll,", ",wheelset_22.alignment"})
      EXPECT_NE(text.find(part), std::string::npos) << part;
    const MatTable table = parseCsvTable(text, csv.string());
    int found = 0;
    for (const auto& column : table.columns)
      if (column.name == "damper_11_left.I") {
        ++found;
        EXPECT_GT(*std::max_element(column.values.begin(), column.values.end()), 0.1);
      }
    EXPECT_EQ(found, 1) << engine;
  }
}

// validate --plane: a plane the model cannot take is its one-line model error with nothing on
// stdout; an unknown plane is a usage error.
TEST_F(CliStabilityTest, ValidateRefusesAPlaneTheModelCannotTake) {
  const test::RunResult vertical_only =
      run("validate " + test::sourcePath("models/config1.urdf") + " --plane 3d");
  EXPECT_EQ(vertical_only.status, 2);
  EXPECT_EQ(vertical_only.out, "");
  EXPECT_NE(vertical_only.err.find("config1.urdf:8: <link name=\"wheelset_11\">: a wheelset of "
                                   "the lateral model needs its contact"),
            std::string::npos)
      << vertical_only.err;
  for (const char* plane : {" --plane 3d", ""}) {  // no semi-active damper: refused before output
    const test::RunResult none = run("validate " + model_ + plane + " --controller skyhook");
    EXPECT_EQ(none.status, 2) << plane;
    EXPECT_EQ(none.out, "") << plane;
    EXPECT_NE(none.err.find("has no <rail:semi_active_damper> to control"), std::string::npos)
        << none.err;
  }
  const test::RunResult unknown = run("validate " + model_ + " --plane 2d");
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("--plane: unknown plane \"2d\""), std::string::npos) << unknown.err;
}

// simulate --plane lateral: the lateral channels in the CSV, the same track from the same seed on
// both engines; a vertical-only file and a controller refused.
TEST_F(CliStabilityTest, SimulateRecordsTheLateralChannels) {
  const fs::path a = dir_ / "a.csv", b = dir_ / "b.csv";
  const std::string common = "simulate " + model_ + " --plane lateral --speed 120 --duration 0.5";
  const test::RunResult ra = run(common + " --csv " + a.string());
  const test::RunResult rb = run(common + " --engine simbody --accuracy 1e-8 --csv " + b.string());
  ASSERT_EQ(ra.status, 0) << ra.err;
  ASSERT_EQ(rb.status, 0) << rb.err;
  const MatTable ta = parseCsvTable(test::readText(a.string()), a.string());
  const MatTable tb = parseCsvTable(test::readText(b.string()), b.string());
  ASSERT_EQ(ta.columns.size(), 1u + 2 * 17 + 2 * 4);
  EXPECT_EQ(ta.columns[1].name, "wheelset_11.cross_level");  // the inputs, then the coordinates
  EXPECT_EQ(ta.columns[5].name, "wheelset_11.y");
  EXPECT_EQ(ta.columns.back().name, "wheelset_22.alignment");
  ASSERT_EQ(ta.columns.size(), tb.columns.size());
  for (size_t c = 1; c < ta.columns.size(); ++c) {
    double peak = 0.0, worst = 0.0;
    for (size_t k = 0; k < ta.columns[c].values.size(); ++k) {
      peak = std::max(peak, std::abs(ta.columns[c].values[k]));
      worst = std::max(worst, std::abs(ta.columns[c].values[k] - tb.columns[c].values[k]));
    }
    EXPECT_LT(worst, 1e-3 * peak) << ta.columns[c].name;  // the CSV's 10 digits and the runs
  }
  const test::RunResult vertical =
      run("simulate " + test::sourcePath("models/config1.urdf") + " --plane lateral");
  EXPECT_EQ(vertical.status, 2);
  EXPECT_NE(vertical.err.find("needs its contact"), std::string::npos) << vertical.err;
  // Far above the critical speed the motion grows until it overflows: an error, not inf or nan.
  const fs::path never = dir_ / "never.csv";
  const test::RunResult diverged = run("simulate " + model_ +
                                       " --plane lateral --speed 400 --duration 200 --dt 0.01 "
                                       "--csv " +
                                       never.string());
  EXPECT_EQ(diverged.status, 3) << diverged.out;
  EXPECT_EQ(diverged.out.find("nan"), std::string::npos);
  EXPECT_EQ(diverged.out.find("inf"), std::string::npos);
  EXPECT_FALSE(fs::exists(never));
  const test::RunResult lead_in = run(common + " --lead-in 50");
  EXPECT_EQ(lead_in.status, 2);
  EXPECT_NE(lead_in.err.find("--lead-in: not an option of the lateral plane"), std::string::npos)
      << lead_in.err;
  const test::RunResult control = run(common + " --controller skyhook");
  EXPECT_EQ(control.status, 2);
  EXPECT_NE(control.err.find("has no <rail:semi_active_damper> to control"), std::string::npos)
      << control.err;
}

TEST_F(CliStabilityTest, BadInputIsOneLineAndWritesNothing) {
  const fs::path csv = dir_ / "never.csv";
  const struct {
    std::string arguments, message;
  } cases[] = {
      {"stability " + model_ + " --speeds 300:100:5", "--speeds: expected V1:V2:N"},
      {"stability " + model_ + " --speeds 10:400:1", "--speeds: expected V1:V2:N"},
      {"stability " + model_ + " --speeds 10:abc:5", "--speeds: expected V1:V2:N"},
      {"stability " + test::sourcePath("models/config1.urdf"),
       "config1.urdf:8: <link name=\"wheelset_11\">: a wheelset of the lateral model needs its "
       "contact"},
      {"stability " + (dir_ / "missing.urdf").string(), "cannot open the model file"},
      {"stability " + model_ + " --engine matlab", "matlab"},
      {"stability " + model_ + " --speeds 1e-9:1e-8:2", "--speeds: expected V1:V2:N"},
      {"stability " + model_ + " --speeds 1:1.05:3", "--speeds: expected V1:V2:N"},
      {"stability " + model_ + " --plane vertical", "--plane: expected lateral or 3d"},
      {"stability " + model_ + " --plane 3D", "--plane: expected lateral or 3d"},
      {"stability " + test::sourcePath("models/config1.urdf") + " --plane 3d",
       "config1.urdf:8: <link name=\"wheelset_11\">: a wheelset of the lateral model needs its "
       "contact"},
      {"stability " + model_ + " --weight-terms pitch",
       "--weight-terms: weight terms \"pitch\": expected none, roll or all"},
      {"simulate " + test::sourcePath("models/config1.urdf") + " --weight-terms none",
       "--weight-terms: the vertical plane's engines are the thesis's model"},
  };
  for (const auto& c : cases) {
    const test::RunResult r = run(c.arguments + " --csv " + csv.string());
    EXPECT_EQ(r.status, 2) << c.arguments;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.arguments << "\n" << r.err;
    EXPECT_FALSE(fs::exists(csv)) << c.arguments;
  }
}

// railsim modes --plane 3d: the symmetric coach's 3-D modes hold its vertical modes (the planes
// decouple) and its lateral ones at that speed; both engines give the same eigenvalues; a
// vertical-only option is refused.
TEST_F(CliStabilityTest, ModesOfEveryPlane) {
  const std::string coach = test::sourcePath("models/config1_3d.urdf");
  const fs::path vertical = dir_ / "vertical.csv", three = dir_ / "three.csv",
                 simbody = dir_ / "simbody.csv", lateral = dir_ / "lateral.csv";
  ASSERT_EQ(run("modes " + coach + " --csv " + vertical.string()).status, 0);
  const test::RunResult r =
      run("modes " + coach + " --plane 3d --speed 200 --csv " + three.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3d (vertical and lateral planes coupled), state-space model, at 200 km/h"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("carbody roll"), std::string::npos) << r.out;
  ASSERT_EQ(
      run("modes " + coach + " --plane 3d --speed 200 --engine simbody --csv " + simbody.string())
          .status,
      0);
  ASSERT_EQ(run("modes " + coach + " --plane lateral --speed 200 --csv " + lateral.string()).status,
            0);
  const auto eigenvalues = [](const fs::path& path) {
    const MatTable t = parseCsvTable(test::readText(path.string()), path.string());
    std::vector<std::complex<double>> values;
    for (size_t k = 0; k < t.columns[2].values.size(); ++k)
      values.emplace_back(t.columns[2].values[k], t.columns[3].values[k]);
    return values;
  };
  const auto contains = [](const std::vector<std::complex<double>>& in, std::complex<double> v,
                           double tolerance) {
    for (const std::complex<double>& w : in)
      if (std::abs(w - v) <= tolerance * std::abs(v)) return true;
    return false;
  };
  const auto v = eigenvalues(vertical), t = eigenvalues(three), b = eigenvalues(simbody),
             l = eigenvalues(lateral);
  EXPECT_EQ(t.size(), v.size() + l.size());
  for (const auto& value : v) EXPECT_TRUE(contains(t, value, 1e-9)) << value;
  for (const auto& value : l) EXPECT_TRUE(contains(t, value, 1e-9)) << value;
  ASSERT_EQ(b.size(), t.size());
  for (const auto& value : t) EXPECT_TRUE(contains(b, value, 1e-6)) << value;
  // Bad options: exit status 2, the message naming the option.
  const test::RunResult speed = run("modes " + coach + " --speed 200");
  EXPECT_EQ(speed.status, 2);
  EXPECT_NE(speed.err.find("--speed: an option of --plane lateral and 3d"), std::string::npos)
      << speed.err;
  const test::RunResult plane = run("modes " + coach + " --plane sideways");
  EXPECT_EQ(plane.status, 2);
  EXPECT_NE(plane.err.find("--plane: "), std::string::npos) << plane.err;
}

// railsim frf --plane 3d: the lateral channels on the alignment; options of the wrong plane in one
// line.
TEST_F(CliStabilityTest, FrequencyResponseInThreeDimensions) {
  const std::string coach = test::sourcePath("models/config1_3d.urdf");
  const test::RunResult r = run("frf " + coach + " --plane 3d --input alignment --speed 160");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("3d, alignment input, response per metre"), std::string::npos) << r.out;
  // The carbody's lateral mode (0.36 Hz) amplifies the alignment about 2.4 times.
  const double peak = findNumber(r.out, "carbody.y");
  EXPECT_GT(peak, 1.5);
  EXPECT_LT(peak, 4.0);
  for (const char* bad : {" --input alignment --speed 160", " --plane lateral --speed 160",
                          " --plane 3d --input sideways --speed 160"}) {
    const test::RunResult e = run("frf " + coach + bad);
    EXPECT_EQ(e.status, 2) << bad;
    EXPECT_EQ(e.err.rfind("railsim: --", 0), 0u) << e.err;
  }
}

}  // namespace
}  // namespace railsim
