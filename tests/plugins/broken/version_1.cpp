// A plugin as it was built against interface version 1 (before issue 20 added the lateral
// motions, the modes and the points to the sample): its structs are version 1's, declared here
// as that header declared them, so that it does not see today's header. railsim must refuse it
// by name, with the version it needs, before reading its descriptor.
#include <cstddef>

namespace {

struct BodySampleV1 {
  double z_m, z_rate_m_s, z_acc_m_s2;
  double pitch_rad, pitch_rate_rad_s, pitch_acc_rad_s2;
};
struct DamperSampleV1 {
  int body;
  double lever_arm_m, elongation_m, elongation_rate_m_s, elongation_acc_m_s2, upper_rate_m_s,
      upper_acc_m_s2, lower_rate_m_s, spring_stiffness_N_per_m, min_force_N, max_force_N;
};
struct SampleV1 {
  double time_s, sample_time_s, kpc;
  int num_bodies;
  const BodySampleV1* bodies;
  const char* const* body_names;
  int num_dampers;
  const DamperSampleV1* dampers;
  const char* const* damper_names;
};
struct ParameterV1 {
  const char* name;
  double default_value;
  const char* description;
};
struct ControllerV1 {
  int interface_version;
  const char* name;
  const char* description;
  int num_parameters;
  const ParameterV1* parameters;
  void* (*create)(const double*, int, int, char*, size_t);
  int (*compute)(void*, const SampleV1*, double*, char*, size_t);
  void (*destroy)(void*);
};

int instance = 0;
void* create(const double*, int, int, char*, size_t) {
  return &instance;
}
int compute(void*, const SampleV1* sample, double* force, char*, size_t) {
  for (int i = 0; i < sample->num_dampers; ++i)
    force[i] = -1e5 * sample->bodies[sample->dampers[i].body].z_rate_m_s;
  return 0;
}
void destroy(void*) {}

const ControllerV1 kDescriptor = {1,        "old_hook", "a version-1 sky-hook", 0, nullptr, &create,
                                  &compute, &destroy};

}  // namespace

extern "C" __attribute__((visibility("default"))) int railsim_controller_interface_version(void) {
  return 1;
}
extern "C" __attribute__((visibility("default"))) const void* railsim_controller(void) {
  return &kDescriptor;
}
