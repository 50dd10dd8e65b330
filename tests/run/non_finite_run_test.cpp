// Fault injection: a track input that turns NaN part-way through drives the state non-finite. Both
// engines stop with SimulationError naming the time and a channel, never return the history.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/model_loader.h"
#include "run/engine.h"
#include "support/controlled_run.h"
#include "support/test_paths.h"

namespace railsim {
namespace {

// 1 mm at 2 Hz on every wheelset, NaN from 0.1 s on.
class FaultyExcitation : public WheelsetExcitation {
 public:
  WheelsetMotion calcMotion(int, double t) const override {
    if (t >= 0.1) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {nan, nan, nan};
    }
    const double w = 2 * M_PI * 2.0;
    return {1e-3 * std::sin(w * t), 1e-3 * w * std::cos(w * t), -1e-3 * w * w * std::sin(w * t)};
  }
};

TEST(NonFiniteRun, BothEnginesStopNamingTheTimeAndTheChannel) {
  const VehicleDescription vehicle = loadVehicle(test::sourcePath("models/config1.urdf"));
  const FaultyExcitation track;
  SimulationOptions options;
  options.duration_s = 0.3;
  const ControlOptions control = test::makeControl("skyhook");
  for (EngineKind kind : {EngineKind::kStateSpace, EngineKind::kSimbody})
    for (bool controlled : {false, true}) {
      const VehicleLayout layout(vehicle, controlled);
      try {
        makeEngine(kind, layout)->simulate(track, options, controlled ? &control : nullptr);
        ADD_FAILURE() << getEngineName(kind) << (controlled ? " controlled" : " passive")
                      << ": no error";
      } catch (const SimulationError& e) {
        EXPECT_THAT(e.what(),
                    ::testing::MatchesRegex(".*t = 0\\.1[0-9]* s.*(nan|not finite|non-finite).*"))
            << getEngineName(kind) << ": " << e.what();
      } catch (const std::exception& e) {
        // The controller may be the first to see the NaN measurement: its own one-line error.
        EXPECT_TRUE(controlled) << getEngineName(kind) << ": " << e.what();
        EXPECT_THAT(e.what(), ::testing::HasSubstr("0.1")) << e.what();
      }
    }
}

}  // namespace
}  // namespace railsim
