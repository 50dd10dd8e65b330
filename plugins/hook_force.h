// What the built-in control laws share: the SkyHook force of thesis eq. 4.3.1, the motion their
// switching conditions test, parameter checks, and the boilerplate that turns a law into a
// plugin. Built against railsim_controller.h alone, like any user's plugin.
//
// A law is a struct with kName, kDescription, kParameters (a RailsimParameter array), check() and
// calcForce(), see LawPlugin; HookLaw supplies kParameters and check() to the eq. 4.3.1 laws.
// `values` are in kParameters' order; check() writes a message and returns false to refuse them.
#pragma once

#include <cmath>
#include <cstdarg>
#include <cstddef>
#include <cstdio>
#include <new>

#include "railsim_controller.h"

namespace railsim_plugins {

__attribute__((format(printf, 3, 4))) inline void writeError(char* error, size_t error_size,
                                                             const char* format, ...) {
  if (error == nullptr || error_size == 0) return;
  va_list arguments;
  va_start(arguments, format);
  std::vsnprintf(error, error_size, format, arguments);
  va_end(arguments);
}

// The parameters of the hook laws, in this order at the start of their kParameters.
constexpr RailsimParameter kGainZ = {"gain_z", 300000.0, "G_z, bounce sky-hook gain [N s/m]"};
constexpr RailsimParameter kGainPitch = {"gain_pitch", 50000.0,
                                         "G_theta, pitch sky-hook gain [N s/m]"};
constexpr RailsimParameter kReference = {
    "reference", 0.0,
    "motion tested by the condition: 0 the bogie's bounce, 1 the damper's upper end [-]"};
// Our choice (the thesis's model has no roll): the pitch gain's value, so that a bogie's roll and
// pitch are held alike per metre of lever; it acts only on dampers off the centre line.
constexpr RailsimParameter kGainRoll = {
    "gain_roll", 50000.0, "G_phi, roll sky-hook gain, for dampers off the centre line [N s/m]"};
// A lateral damper's (a secondary lateral damper's) sky-hook on the body at its upper end (the
// carbody): our choice, about the passive lateral dampers' total of the 3-D coach (2 x 32 kN s/m).
constexpr RailsimParameter kGainLateral = {
    "gain_lateral", 60000.0, "G_y, lateral sky-hook gain, for lateral dampers [N s/m]"};
constexpr RailsimParameter kGainYaw = {"gain_yaw", 60000.0,
                                       "G_psi, yaw sky-hook gain, for lateral dampers [N s/m]"};
enum HookParameter {
  kGainZIndex = 0,
  kGainPitchIndex = 1,
  kReferenceIndex = 2,
  kGainRollIndex = 3,
  kGainLateralIndex = 4,
  kGainYawIndex = 5,
};

inline bool checkNonNegative(const char* name, double value, char* error, size_t error_size) {
  if (std::isfinite(value) && value >= 0.0) return true;
  writeError(error, error_size, "%s must be finite and not negative, got %g", name, value);
  return false;
}

inline bool checkReference(double value, char* error, size_t error_size) {
  if (value == 0.0 || value == 1.0) return true;
  writeError(error, error_size,
             "reference must be 0 (the bogie's bounce) or 1 (the damper's upper end), got %g",
             value);
  return false;
}

// gain_z, gain_pitch, reference, gain_roll, gain_lateral and gain_yaw from kGainZIndex on.
inline bool checkHookParameters(const double* values, char* error, size_t error_size) {
  return checkNonNegative("gain_z", values[kGainZIndex], error, error_size) &&
         checkNonNegative("gain_pitch", values[kGainPitchIndex], error, error_size) &&
         checkReference(values[kReferenceIndex], error, error_size) &&
         checkNonNegative("gain_roll", values[kGainRollIndex], error, error_size) &&
         checkNonNegative("gain_lateral", values[kGainLateralIndex], error, error_size) &&
         checkNonNegative("gain_yaw", values[kGainYawIndex], error, error_size);
}

// The thesis leaves x_i of its conditions undefined: reference 0 is the bogie's own bounce (the
// literal reading of "the bogie's velocity"), 1 the vertical motion of the damper's upper end,
// which also carries the bogie's pitch at the damper. A lateral damper tests its upper body's
// lateral motion, or its upper end's. [m/s], [m/s^2]
inline bool isLateral(const RailsimDamperSample& damper) {
  return damper.direction == RAILSIM_DIRECTION_LATERAL;
}
inline double getTestedRate(double reference, const RailsimSample& sample,
                            const RailsimDamperSample& damper) {
  const RailsimBodySample& body = sample.bodies[damper.body];
  if (reference != 0.0) return damper.upper_rate_m_s;
  return isLateral(damper) ? body.y_rate_m_s : body.z_rate_m_s;
}
inline double getTestedAcceleration(double reference, const RailsimSample& sample,
                                    const RailsimDamperSample& damper) {
  const RailsimBodySample& body = sample.bodies[damper.body];
  if (reference != 0.0) return damper.upper_acc_m_s2;
  return isLateral(damper) ? body.y_acc_m_s2 : body.z_acc_m_s2;
}

// Thesis eq. 4.3.1: u_R = -1/2 (G_z zdot_B + x G_theta thetadot_B) [N], x the damper's signed
// lever arm (the thesis's +-b: + for the front damper of a bogie). Half, because the two dampers
// of a bogie share its bounce force. With dampers on both sides (issue 20) n dampers share it and
// each adds the roll term of its side y (+ left):
//   u_R = -1/n (G_z zdot_B + x G_theta thetadot_B + y G_phi phidot_B),
// which is eq. 4.3.1 for the thesis's two dampers, and for four at (+-b, +-s) asks each side half
// of what the centre damper asked: the bogie's bounce force and pitch moment are the thesis's,
// and its roll moment is -s^2 G_phi phidot_B. A lateral damper (issue 20: a secondary lateral
// damper, its upper end on the carbody) is the same sky-hook across the track,
//   u_R = -1/n (G_y ydot_B + x G_psi psidot_B),
// n the lateral dampers on that body, x the damper's lever arm: the carbody's lateral force and
// yaw moment.
inline double calcHookForce(const double* values, const RailsimSample& sample,
                            const RailsimDamperSample& damper) {
  const RailsimBodySample& bogie = sample.bodies[damper.body];
  if (isLateral(damper))
    return -(1.0 / damper.num_sharing) *
           (values[kGainLateralIndex] * bogie.y_rate_m_s +
            damper.lever_arm_m * values[kGainYawIndex] * bogie.yaw_rate_rad_s);
  return -(1.0 / damper.num_sharing) *
         (values[kGainZIndex] * bogie.z_rate_m_s +
          damper.lever_arm_m * values[kGainPitchIndex] * bogie.pitch_rate_rad_s +
          damper.lateral_offset_m * values[kGainRollIndex] * bogie.roll_rate_rad_s);
}

// What the laws that apply eq. 4.3.1's force share (skyhook, add, sh_add): a law derives from it
// and adds kName, kDescription and calcForce.
struct HookLaw {
  static constexpr RailsimParameter kParameters[] = {kGainZ,    kGainPitch,   kReference,
                                                     kGainRoll, kGainLateral, kGainYaw};

  static bool check(const double* values, char* error, size_t error_size) {
    return checkHookParameters(values, error, error_size);
  }
  // Eq. 4.3.1's force where tested * dL' > 0, else 0. A zero product (at rest, or a reversal
  // exactly at the sample) asks nothing: the thesis's conditions are strict.
  static double calcSwitchedForce(double tested, const double* values, const RailsimSample& sample,
                                  const RailsimDamperSample& damper) {
    return tested * damper.elongation_rate_m_s > 0.0 ? calcHookForce(values, sample, damper) : 0.0;
  }
};

// The C entry points of one law. Instances hold only the parameter values: the laws keep no
// state between samples (railsim estimates the accelerations).
template <class Law>
struct LawPlugin {
  static constexpr int kNumParameters =
      static_cast<int>(sizeof(Law::kParameters) / sizeof(Law::kParameters[0]));
  struct Instance {
    double values[kNumParameters];
  };

  static void* create(const double* values, int /*num_bodies*/, int /*num_dampers*/, char* error,
                      size_t error_size) {
    if (!Law::check(values, error, error_size)) return nullptr;
    Instance* instance = new (std::nothrow) Instance;
    if (instance == nullptr) {
      writeError(error, error_size, "out of memory");
      return nullptr;
    }
    for (int i = 0; i < kNumParameters; ++i) instance->values[i] = values[i];
    return instance;
  }

  static int compute(void* instance, const RailsimSample* sample, double* required_force_N,
                     char* error, size_t error_size) {
    const double* values = static_cast<const Instance*>(instance)->values;
    for (int i = 0; i < sample->num_dampers; ++i) {
      const RailsimDamperSample& damper = sample->dampers[i];
      if (damper.body < 0 || damper.body >= sample->num_bodies) {
        writeError(error, error_size, "damper %d: body index %d out of range (%d bodies)", i,
                   damper.body, sample->num_bodies);
        return 1;
      }
      if (damper.num_sharing < 1 || damper.num_sharing > sample->num_dampers) {
        writeError(error, error_size, "damper %d: %d dampers share its body (%d dampers)", i,
                   damper.num_sharing, sample->num_dampers);
        return 1;
      }
      required_force_N[i] = Law::calcForce(values, *sample, damper);
    }
    return 0;
  }

  static void destroy(void* instance) { delete static_cast<Instance*>(instance); }

  static constexpr RailsimController kDescriptor = {RAILSIM_CONTROLLER_INTERFACE_VERSION,
                                                    Law::kName,
                                                    Law::kDescription,
                                                    kNumParameters,
                                                    Law::kParameters,
                                                    &create,
                                                    &compute,
                                                    &destroy};
};

}  // namespace railsim_plugins
