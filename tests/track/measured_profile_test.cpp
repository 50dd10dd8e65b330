// Measured profiles from CSV: values, derivatives and one-line errors with the line number.
#include "track/measured_profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "model/model_error.h"

namespace railsim {
namespace {

class MeasuredProfileTest : public ::testing::Test {
 protected:
  std::string write(const std::string& text) {
    const std::string path = (std::filesystem::temp_directory_path() /
                              ("railsim_profile_" + std::to_string(::getpid()) + ".csv"))
                                 .string();
    std::ofstream(path) << text;
    paths_.push_back(path);
    return path;
  }
  void TearDown() override {
    for (const std::string& p : paths_) std::remove(p.c_str());
  }
  std::string errorOf(const std::string& text) {
    try {
      loadMeasuredProfile(write(text));
    } catch (const ModelError& e) {
      return e.what();
    }
    return "no error";
  }
  std::vector<std::string> paths_;
};

TEST_F(MeasuredProfileTest, ReproducesASampledSine) {
  std::ostringstream csv;
  csv << "distance_m,z_m\n";
  for (int k = 0; k <= 400; ++k)
    csv << 0.05 * k << "," << 1e-3 * std::sin(2 * M_PI * 0.05 * k / 4.0) << "\n";
  const TabulatedProfile p = loadMeasuredProfile(write(csv.str()));
  for (double s : {1.0, 7.33, 15.9}) {
    const double k = 2 * M_PI / 4.0;
    EXPECT_NEAR(p.calcAt(s).z_m, 1e-3 * std::sin(k * s), 1e-8);
    EXPECT_NEAR(p.calcAt(s).slope, 1e-3 * k * std::cos(k * s), 2e-6);  // central differences
  }
  EXPECT_DOUBLE_EQ(p.getStart(), 0.0);
}

TEST_F(MeasuredProfileTest, ErrorsNameTheLine) {
  EXPECT_NE(errorOf("0,0\n0.1,0.001\n0.25,0\n").find(":3: distances must increase at a uniform"),
            std::string::npos);
  EXPECT_NE(errorOf("s,z\n0,0\n0.1,abc\n").find(":3: expected \"distance_m,z_m\""),
            std::string::npos);
  EXPECT_NE(errorOf("0,0\n0.1,0\n").find(":0: a profile needs at least three points"),
            std::string::npos);
  EXPECT_THROW(loadMeasuredProfile("/nonexistent/profile.csv"), ModelError);
}

}  // namespace
}  // namespace railsim
