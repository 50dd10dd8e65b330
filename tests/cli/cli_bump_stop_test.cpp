// railsim simulate with a bump stop (issue 20, item 2): the Simbody engine runs it and records
// its force; the state-space engine refuses it in one line and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "io/mat_file.h"
#include "support/bump_stop_vehicle.h"
#include "support/cli_runner.h"
#include "support/test_directory.h"

namespace railsim {
namespace {

namespace fs = std::filesystem;

TEST(CliBumpStopTest, SimbodyRunsItTheStateSpaceEngineRefusesIt) {
  const fs::path dir = test::makeTestDirectory("cli_bump_stop");
  const fs::path model = dir / "stop.urdf", csv = dir / "run.csv";
  std::ofstream(model) << test::addToConfig1(test::makeBumpStopElement({}));
  const std::string common = "simulate " + model.string() +
                             " --track ore-b176-high --speed 200 --duration 1 --csv " +
                             csv.string();
  const test::RunResult refused = test::runRailsim(common, (dir / "capture").string());
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("stop.urdf:"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("element \"stop_11\": a bump stop is nonlinear"), std::string::npos)
      << refused.err;
  EXPECT_EQ(refused.err.find('\n'), refused.err.size() - 1) << refused.err;  // one line
  EXPECT_FALSE(fs::exists(csv));
  const test::RunResult ran =
      test::runRailsim(common + " --engine simbody", (dir / "capture").string());
  ASSERT_EQ(ran.status, 0) << ran.err;
  const MatTable table = parseCsvTable(test::readText(csv.string()), csv.string());
  double largest = 0.0, smallest = 0.0;
  bool found = false;
  for (const MatColumn& c : table.columns)
    if (c.name == "stop_11.force") {
      found = true;
      for (double f : c.values) largest = std::max(largest, f), smallest = std::min(smallest, f);
    }
  EXPECT_TRUE(found);
  EXPECT_GT(largest, 1e3);  // newtons: ERRI B176 high at 200 km/h closes its 2 mm
  // It only pushes: between the integrator's step ends its law is evaluated at the interpolated
  // elongation, never a cubic through the kink where it closes.
  EXPECT_EQ(smallest, 0.0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace railsim
