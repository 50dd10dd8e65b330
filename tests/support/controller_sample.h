// A controller sample for tests: a carbody and one bogie with its rear and front primary dampers,
// all at rest until a test sets the motion it needs.
#pragma once

#include <vector>

#include "railsim_controller.h"

namespace railsim::test {

struct ControllerSampleBuilder {
  static constexpr int kCarbody = 0, kBogie = 1, kRear = 0, kFront = 1;
  static constexpr double kLeverArm_m = 1.25;  // the thesis's b

  ControllerSampleBuilder() {
    bodies.resize(2);
    dampers.resize(2);
    for (int i : {kRear, kFront}) {
      dampers[i].body = kBogie;
      dampers[i].lever_arm_m = i == kRear ? -kLeverArm_m : kLeverArm_m;
      dampers[i].spring_stiffness_N_per_m = 2.4e6;
      dampers[i].num_sharing = 2;
      dampers[i].min_force_N = 1e3;
      dampers[i].max_force_N = 2e4;
    }
  }

  RailsimBodySample& bogie() { return bodies[kBogie]; }
  RailsimDamperSample& rear() { return dampers[kRear]; }
  RailsimDamperSample& front() { return dampers[kFront]; }

  // Valid while this builder lives and its vectors are not resized.
  RailsimSample get() const {
    RailsimSample sample{};
    sample.time_s = time_s;
    sample.sample_time_s = 1e-3;
    sample.kpc = 1.0;
    sample.num_bodies = static_cast<int>(bodies.size());
    sample.bodies = bodies.data();
    sample.body_names = body_names;
    sample.num_dampers = static_cast<int>(dampers.size());
    sample.dampers = dampers.data();
    sample.damper_names = damper_names;
    return sample;
  }

  double time_s = 0.0;
  std::vector<RailsimBodySample> bodies;
  std::vector<RailsimDamperSample> dampers;
  const char* const body_names[2] = {"carbody", "bogie_1"};
  const char* const damper_names[2] = {"primary_11", "primary_12"};
};

}  // namespace railsim::test
