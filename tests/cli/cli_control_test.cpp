// railsim simulate with a controller: the per-damper channels and the recorded settings on both
// engines, the passive default unchanged, and each kind of bad control input or failing plugin
// ending in one line naming it, exit status 2 (bad input) or 3 (a run that failed) and no file.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "io/time_history_csv.h"
#include "model/number_text.h"
#include "railsim_controller.h"
#include "run/control_request.h"
#include "support/cli_runner.h"
#include "support/controlled_run.h"
#include "support/test_directory.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

using test::RunResult;

const char* const kDampers[] = {"damper_11", "damper_12", "damper_21", "damper_22"};
const char* const kDamperChannels[] = {".u_R", ".I_R", ".I", ".u_F", ".rate"};

class CliControlTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::makeTestDirectory("cli_control");
    model_ = test::sourcePath("models/config1.urdf");
    csv_ = (dir_ / "run.csv").string();
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The captured output lives beside the run's directory, so that the directory holds only what
  // railsim wrote.
  RunResult run(const std::string& arguments) { return test::runRailsim(arguments, dir_.string()); }

  // simulate config 1 for 0.5 s on a random track, writing csv_, with `extra` options.
  RunResult simulate(const std::string& extra) {
    return run("simulate " + model_ + " --track ore-b176-low --speed 130 --duration 0.5 --csv " +
               csv_ + " " + extra);
  }

  // What railsim left in the run's directory.
  std::vector<std::string> listFiles() const {
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(dir_))
      files.push_back(entry.path().filename().string());
    return files;
  }

  // Failed with `status`, one line on standard error containing every part, nothing written.
  void expectFailure(const RunResult& r, int status, std::initializer_list<std::string> parts,
                     bool one_line = true) {
    EXPECT_EQ(r.status, status) << r.err;
    if (one_line) {
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    }
    const std::string first = r.err.substr(0, r.err.find('\n'));
    for (const std::string& part : parts)
      EXPECT_NE(first.find(part), std::string::npos) << "missing \"" << part << "\" in " << first;
    EXPECT_EQ(r.out.find("wrote"), std::string::npos) << r.out;
    EXPECT_TRUE(listFiles().empty()) << "left behind: " << listFiles().front();
  }

  std::string misbehaving() const {
    return std::string(RAILSIM_BROKEN_PLUGIN_DIR) + "/libbroken_misbehaving.so";
  }

  fs::path dir_;
  std::string model_, csv_;
};

TEST_F(CliControlTest, SkyHookWritesTheDamperChannelsAndItsSettingsOnBothEngines) {
  for (const char* engine : {"statespace", "simbody"}) {
    const RunResult r = simulate(std::string("--controller skyhook --engine ") + engine);
    ASSERT_EQ(r.status, 0) << engine << ": " << r.err;
    EXPECT_NE(r.out.find("controller=skyhook"), std::string::npos) << r.out;
    const std::string text = test::readText(csv_);
    // The notes come first, as "# " lines, then the header.
    EXPECT_EQ(text.rfind("# ", 0), 0u) << engine;
    const size_t header = text.find("\ntime_s,");
    ASSERT_NE(header, std::string::npos) << engine;
    const std::string notes = text.substr(0, header + 1);
    for (const char* note : {"# controller=skyhook\n", "# param.gain_z=300000\n",
                             "# param.gain_pitch=50000\n", "# kpc=1\n", "# sample_time_s=0.001\n"})
      EXPECT_NE(notes.find(note), std::string::npos) << engine << ": " << note << " in\n" << notes;
    EXPECT_NE(notes.find(std::string("# engine=") + engine + "\n"), std::string::npos) << notes;
    for (size_t at = 0; at < notes.size(); at = notes.find('\n', at) + 1)
      EXPECT_EQ(notes.compare(at, 2, "# "), 0) << notes.substr(at);

    const TimeHistory history = readTimeHistoryCsv(csv_);
    EXPECT_EQ(history.getNumSamples(), 501u) << engine;
    EXPECT_NE(std::find(history.notes.begin(), history.notes.end(), "controller=skyhook"),
              history.notes.end());
    ASSERT_GE(history.findChannel("carbody.z"), 0);  // today's channels are still there
    // The replaced primary dampers have no passive damper force; the secondaries keep theirs.
    EXPECT_LT(history.findChannel("primary_11.damper_force"), 0) << engine;
    EXPECT_GE(history.findChannel("secondary_1.damper_force"), 0) << engine;
    for (const char* damper : kDampers) {
      for (const char* channel : kDamperChannels)
        EXPECT_GE(history.findChannel(std::string(damper) + channel), 0)
            << engine << ": " << damper << channel;
      const std::vector<double>& force =
          history.columns[history.findChannel(std::string(damper) + ".u_F")];
      const std::vector<double>& rate =
          history.columns[history.findChannel(std::string(damper) + ".rate")];
      const std::vector<double>& current =
          history.columns[history.findChannel(std::string(damper) + ".I")];
      double peak = 0.0;
      for (size_t k = 0; k < force.size(); ++k) {
        EXPECT_LE(force[k] * rate[k], 0.0) << engine << " " << damper << " sample " << k;
        EXPECT_GE(current[k], 0.0);
        EXPECT_LE(current[k], 1.0);
        peak = std::max(peak, std::abs(force[k]));
      }
      EXPECT_GT(peak, 0.0) << engine << " " << damper;  // the dampers did work
    }

    // railsim psd still reads it, past the notes.
    const RunResult psd = run("psd " + csv_ + " --channels carbody.z,damper_11.u_F --segment 256");
    EXPECT_EQ(psd.status, 0) << psd.err;
    EXPECT_NE(psd.out.find("damper_11.u_F"), std::string::npos) << psd.out;
  }
}

TEST_F(CliControlTest, PassiveIsTheDefaultAndHasNoSemiActiveDamperChannels) {
  const std::string explicit_csv = (dir_ / "passive.csv").string();
  ASSERT_EQ(simulate("").status, 0);
  const RunResult r = run("simulate " + model_ +
                          " --track ore-b176-low --speed 130 --duration 0.5 --controller passive "
                          "--csv " +
                          explicit_csv);
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = test::readText(csv_);
  EXPECT_EQ(text, test::readText(explicit_csv));
  EXPECT_EQ(text.rfind("time_s,wheelset_11.z,", 0), 0u);  // no notes
  const std::string header = text.substr(0, text.find('\n'));
  for (const char* damper : kDampers) EXPECT_EQ(header.find(damper), std::string::npos) << header;
  EXPECT_NE(header.find("primary_11.force"), std::string::npos) << header;
  // The passive damper's own force instead, after the element forces.
  EXPECT_NE(header.find(",secondary_2.force,primary_11.damper_force,"), std::string::npos)
      << header;
  EXPECT_EQ(r.out.find("controller="), std::string::npos) << r.out;
}

TEST_F(CliControlTest, UserControllerByPath) {
  const RunResult r =
      simulate(std::string("--controller ") + RAILSIM_USER_CONTROLLER + " --param gain=200000");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = test::readText(csv_);
  EXPECT_NE(text.find("# controller_file=" + std::string(RAILSIM_USER_CONTROLLER) + "\n"),
            std::string::npos);
  EXPECT_NE(text.find("# param.gain=200000\n"), std::string::npos);
  EXPECT_NE(text.find(",damper_22.rate"), std::string::npos);
}

// The example law on the carbody's first bending mode: with g_z = 0 its force comes from the
// mode's rate alone (interface version 2's modes), so it asks something only because it sees the
// bending; on a rigid carbody it fails the run with its own message.
TEST_F(CliControlTest, ModalHookExampleSeesTheBending) {
  const RunResult r = simulate(std::string("--controller ") + RAILSIM_MODAL_HOOK +
                               " --param gain_z=0 --param gain_mode=1e6");
  ASSERT_EQ(r.status, 0) << r.err;
  const TimeHistory run = readTimeHistoryCsv(csv_);
  const std::vector<double>& u_r = test::column(run, "damper_11.u_R");
  EXPECT_GT(std::count_if(u_r.begin(), u_r.end(), [](double u) { return u != 0.0; }), 50)
      << "u_R from the bending mode's rate alone";

  std::string rigid = test::readText(model_);
  const size_t from = rigid.find("  <rail:flexible_body");
  const std::string end_tag = "</rail:flexible_body>\n";
  rigid.erase(from, rigid.find(end_tag) + end_tag.size() - from);
  model_ = test::makeTestDirectory("cli_control_rigid") / "rigid.urdf";
  std::ofstream(model_) << rigid;
  fs::remove(csv_);
  expectFailure(simulate(std::string("--controller ") + RAILSIM_MODAL_HOOK), 3,
                {"controller \"modal_hook\"", "no bending mode"});
  fs::remove_all(fs::path(model_).parent_path());
}

TEST_F(CliControlTest, MissingPluginIsNamed) {
  expectFailure(
      simulate("--controller skyhok"), 2,
      {"railsim: ", "controller \"skyhok\"", "librailsim_skyhok.so", "no such file", "skyhook"});
  expectFailure(simulate("--controller /nonexistent/libmine.so"), 2,
                {"/nonexistent/libmine.so", "no such file"});
}

TEST_F(CliControlTest, WrongInterfaceVersionNamesBothVersions) {
  const std::string path = std::string(RAILSIM_BROKEN_PLUGIN_DIR) + "/libbroken_wrong_version.so";
  const int version = RAILSIM_CONTROLLER_INTERFACE_VERSION;
  expectFailure(simulate("--controller " + path), 2,
                {path, "built for controller interface version " + std::to_string(version + 41),
                 "needs version " + std::to_string(version)});
}

TEST_F(CliControlTest, UnknownParameter) {
  expectFailure(simulate("--controller skyhook --param gain_x=1"), 2,
                {"controller \"skyhook\"", "unknown parameter \"gain_x\"", "gain_z"});
}

TEST_F(CliControlTest, ControlOptionsNeedAController) {
  for (const char* option :
       {"--kpc 2", "--sample-time 0.002", "--param gain_z=1", "--tau 0.01", "--accel-filter 50"}) {
    for (const char* controller : {"", "--controller passive "}) {
      const std::string name = std::string(option).substr(0, std::string(option).find(' '));
      expectFailure(simulate(controller + std::string(option)), 2,
                    {"railsim: " + name + " needs a --controller other than passive"},
                    /*one_line=*/false);  // a usage error, followed by the usage
    }
  }
}

TEST_F(CliControlTest, SampleTimeMustBeAWholeMultipleOfTheOutputInterval) {
  expectFailure(
      simulate("--controller skyhook --sample-time 0.0015 --dt 0.001"), 2,
      {"railsim: option --sample-time: expected a whole multiple of the output interval (0.001 s), "
       "got 0.0015"});
  expectFailure(simulate("--controller skyhook --sample-time 0.0005 --dt 0.001"), 2,
                {"railsim: option --sample-time: expected a whole multiple", "got 0.0005"});
  // 2 ms on a 1 ms record is fine.
  EXPECT_EQ(simulate("--controller skyhook --sample-time 0.002 --dt 0.001").status, 0);
}

// Every control option of the one table (run/control_request.h): a value past either end of its
// range is one line naming the flag and the range; the ends themselves pass the parsing.
TEST_F(CliControlTest, EachControlOptionIsCheckedAgainstItsRangeByItsFlag) {
  for (const ControlOptionSpec& spec : kControlOptionSpecs) {
    const std::string range = std::string(spec.min_closed ? "[" : "(") + formatNumber(spec.min) +
                              ", " + formatNumber(spec.max) + "]";
    for (const double bad : {spec.min_closed ? spec.min * 0.5 : spec.min, spec.max * 2})
      expectFailure(
          simulate(std::string("--controller skyhook ") + spec.flag + " " + formatNumber(bad)), 2,
          {std::string("railsim: option ") + spec.flag + " expects a number in " + range});
  }
}

TEST_F(CliControlTest, AccelerationFilterMustBeBelowHalfTheSampleRate) {
  for (const char* engine : {"statespace", "simbody"})
    expectFailure(simulate(std::string("--controller add --accel-filter 600 --engine ") + engine),
                  2,
                  {"railsim: option --accel-filter: expected a cut-off below half the sample rate "
                   "(500 Hz), got 600"});
  expectFailure(simulate("--controller add --accel-filter 500"), 2, {"got 500"});
}

// A lag below 0.1 ms is refused on both engines; one faster than the state-space engine's step is
// not resolved there: bad input, with the ways out, while Simbody's error control takes it.
TEST_F(CliControlTest, TimeConstantsTooShortAreRefused) {
  for (const char* engine : {"statespace", "simbody"})
    expectFailure(simulate(std::string("--controller skyhook --tau 1e-5 --engine ") + engine), 2,
                  {"railsim: option --tau expects a number in [0.0001, 100], got \"1e-5\""});
  expectFailure(simulate("--controller skyhook --tau 2e-4 --substeps 1"), 2,
                {"railsim: the current's time constant 0.0002 s", "step 0.001 s", "--substeps"});
  EXPECT_EQ(simulate("--controller skyhook --tau 2e-4 --engine simbody").status, 0);
}

TEST_F(CliControlTest, PluginFailingDuringTheRunEndsTheRunWithStatusThree) {
  const struct {
    int mode;
    const char* what;
  } kCases[] = {{1, "threw: sensor bus timeout"},
                {2, "threw an unknown exception"},
                {3, "non-finite force (nan) for damper \"damper_12\""},
                {4, "returned error 7: actuator saturated"},
                {5, "non-finite force (inf) for damper \"damper_11\""}};
  for (const char* engine : {"statespace", "simbody"})
    for (const auto& c : kCases) {
      SCOPED_TRACE(std::string(engine) + " mode " + std::to_string(c.mode));
      expectFailure(
          simulate("--controller " + misbehaving() + " --param mode=" + std::to_string(c.mode) +
                   " --engine " + engine),
          3, {"railsim: controller \"misbehaving\"", misbehaving(), "failed at t = ", c.what});
    }
}

TEST_F(CliControlTest, PluginRefusingItsParametersIsBadInput) {
  expectFailure(simulate("--controller " + misbehaving() + " --param mode=-1"), 2,
                {"controller \"misbehaving\"", "mode must not be negative"});
  expectFailure(simulate("--controller " + misbehaving() + " --param mode=6"), 2,
                {"controller \"misbehaving\"", "no licence for this controller"});
  // mode 0 works.
  EXPECT_EQ(simulate("--controller " + misbehaving() + " --param mode=0").status, 0);
}

TEST_F(CliControlTest, ValidateRejectsTheSameBadControllers) {
  expectFailure(run("validate " + model_ + " --controller skyhok"), 2, {"skyhok", "no such file"});
  expectFailure(run("validate " + model_ + " --controller skyhook --param gain_x=1"), 2,
                {"unknown parameter \"gain_x\""});
}

}  // namespace
}  // namespace railsim
