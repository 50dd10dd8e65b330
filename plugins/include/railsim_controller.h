/* railsim_controller.h: the one header a railsim controller plugin is built against.
 *
 * A controller is a shared library that exports the two functions RAILSIM_DEFINE_CONTROLLER
 * defines. railsim loads it (`--controller NAME` finds plugins/librailsim_NAME.so next to the
 * railsim executable; `--controller path/to/libmine.so` loads that file), checks the interface
 * version, then at every sample time asks it for the required force u_R of each semi-active damper
 * (thesis ch. 4: u_R becomes the intermediate current I_R through the damper's performance curve,
 * the current follows a first-order lag, and the damper applies a force that always dissipates).
 *
 * Units are SI. Vehicle frame: x forward, y to the left, z up; pitch positive nose-up, roll and
 * yaw right-handed about x and z, so a point at (dx, dy, dz) from a body's centre moves
 * vertically by z + dx * pitch + dy * roll and laterally by y + dx * yaw - dz * roll (small
 * angles). Elongations are positive in tension: dL = z_upper - z_lower. u_R is the force on the
 * damper's upper end, positive upwards; railsim uses its magnitude only (the damper decides the
 * sign: -sgn(dL') always).
 *
 * The motions a run's planes leave out are zero: in a vertical-plane run (railsim's default, the
 * thesis's model) every lateral field is 0; in a lateral-plane run the vertical ones are.
 * RailsimSample::plane says which planes the run has.
 *
 * The interface is plain C so that a plugin built by any compiler loads; C++ plugins may throw
 * from compute() (railsim reports it as a failed run), but returning non-zero with a message is
 * the portable way to fail. A plugin must not keep pointers into a sample after compute returns.
 */
#ifndef RAILSIM_CONTROLLER_H
#define RAILSIM_CONTROLLER_H

#include <stddef.h>

/* Raised whenever a struct below changes; railsim refuses a plugin built with another value. */
#define RAILSIM_CONTROLLER_INTERFACE_VERSION 2
/* Version 2 (railsim 2026-12) added the lateral motions of every body, the dampers' directions,
 * lateral offsets and sharing counts, the bending modes and the measured points; a plugin built
 * for version 1 is refused. */

#ifdef __cplusplus
extern "C" {
#endif

/* A free body (carbody, bogie frame) at a sample time. The accelerations, here and below, are
 * estimates from the sampled velocities (a second-order Butterworth low-pass and a backward
 * difference at the sample rate, thesis section 4.4), as a real controller would have them. */
typedef struct RailsimBodySample {
  double z_m, z_rate_m_s, z_acc_m_s2;
  double pitch_rad, pitch_rate_rad_s, pitch_acc_rad_s2;
  double y_m, y_rate_m_s, y_acc_m_s2; /* lateral displacement, + left */
  double roll_rad, roll_rate_rad_s, roll_acc_rad_s2;
  double yaw_rad, yaw_rate_rad_s, yaw_acc_rad_s2;
} RailsimBodySample;

/* RailsimDamperSample::direction: the damper acts vertically (the thesis's primary dampers) or
 * laterally (a secondary lateral damper: runs with the lateral plane only). Its elongation, rates
 * and its ends' velocities are along that direction. */
#define RAILSIM_DIRECTION_VERTICAL 0
#define RAILSIM_DIRECTION_LATERAL 1

/* A semi-active damper at a sample time. */
typedef struct RailsimDamperSample {
  int body;                     /* index into RailsimSample::bodies of its upper end's body */
  int direction;                /* RAILSIM_DIRECTION_* */
  double lever_arm_m;           /* x of the upper end from that body's centre, + forward */
  double lateral_offset_m;      /* y of the upper end from that body's centre, + left: 0 for a
                                   damper on the centre line, +-s for one on a side */
  int num_sharing;              /* the semi-active dampers of this direction whose upper end is
                                   on the same body (this one included): a law that shares a
                                   body's force among its dampers divides by it */
  double elongation_m;          /* dL, upper end minus lower end along the direction */
  double elongation_rate_m_s;   /* dL' */
  double elongation_acc_m_s2;   /* dL'', estimated */
  double upper_rate_m_s;        /* velocity of the upper end along the direction */
  double upper_acc_m_s2;        /* its acceleration, estimated */
  double lower_rate_m_s;        /* velocity of the lower end along the direction */
  double spring_stiffness_N_per_m; /* of the element's spring in that direction, in parallel */
  double min_force_N;           /* F_min at this |dL'| of the base curve (before K_PC) */
  double max_force_N;           /* F_max at this |dL'| of the base curve (before K_PC) */
} RailsimDamperSample;

/* A bending mode of a flexible body (the modal coordinate G_i of thesis eq. 3.2.9: the body's
 * vertical displacement at a point is its rigid motion plus sum_i Phi_i(x) G_i). */
typedef struct RailsimModeSample {
  int body; /* index into RailsimSample::bodies */
  int mode; /* 1 for the first bending mode */
  double q_m, q_rate_m_s, q_acc_m_s2;
} RailsimModeSample;

/* A point fixed to a body: each end of an element on a flexible body (the carbody's support
 * points, named "<element>.upper" or "<element>.lower") and each <rail:comfort_point> of the
 * model, in that order. Vertical and lateral displacement of the point, bending included. */
typedef struct RailsimPointSample {
  int body;                /* index into RailsimSample::bodies */
  double dx_m, dy_m, dz_m; /* its offset from the body's centre of mass */
  double z_m, z_rate_m_s, z_acc_m_s2;
  double y_m, y_rate_m_s, y_acc_m_s2;
} RailsimPointSample;

/* RailsimSample::plane */
#define RAILSIM_PLANE_VERTICAL 0
#define RAILSIM_PLANE_LATERAL 1
#define RAILSIM_PLANE_3D 2

typedef struct RailsimSample {
  double time_s;
  double sample_time_s;
  double kpc; /* the run's K_PC: railsim scales u_R, F_min and F_max by it after compute */
  int num_bodies;                     /* free bodies, in model-file order */
  const RailsimBodySample* bodies;
  const char* const* body_names;
  int num_dampers;                    /* semi-active dampers, in model-file order */
  const RailsimDamperSample* dampers;
  const char* const* damper_names;
  int plane;     /* RAILSIM_PLANE_* */
  int num_modes; /* every flexible body's modes, body by body */
  const RailsimModeSample* modes;
  const char* const* mode_names; /* "carbody.G1", ... */
  int num_points;
  const RailsimPointSample* points;
  const char* const* point_names;
} RailsimSample;

/* A parameter the controller accepts (`--param NAME=VALUE`), with its default. */
typedef struct RailsimParameter {
  const char* name;
  double default_value;
  const char* description; /* one line, with the unit */
} RailsimParameter;

typedef struct RailsimController {
  int interface_version; /* RAILSIM_CONTROLLER_INTERFACE_VERSION */
  const char* name;
  const char* description; /* one line */
  int num_parameters;
  const RailsimParameter* parameters;
  /* A new instance for one run. values[i] is parameters[i]'s value (default or given). Returns
   * NULL and writes a NUL-terminated message of at most error_size bytes when a value is not
   * acceptable (railsim reports it as bad input). */
  void* (*create)(const double* values, int num_bodies, int num_dampers, char* error,
                  size_t error_size);
  /* Writes u_R [N] of every damper into required_force_N (num_dampers entries, zeroed before the
   * call). Returns 0, or non-zero with a message (railsim stops the run). */
  int (*compute)(void* instance, const RailsimSample* sample, double* required_force_N,
                 char* error, size_t error_size);
  void (*destroy)(void* instance);
} RailsimController;

#ifdef __cplusplus
}
#define RAILSIM_EXTERN_C extern "C"
#else
#define RAILSIM_EXTERN_C
#endif

/* The two symbols railsim looks up: the version first, then the descriptor. */
#define RAILSIM_DEFINE_CONTROLLER(descriptor)                                                \
  RAILSIM_EXTERN_C __attribute__((visibility("default"))) int                                \
  railsim_controller_interface_version(void) {                                              \
    return RAILSIM_CONTROLLER_INTERFACE_VERSION;                                             \
  }                                                                                          \
  RAILSIM_EXTERN_C __attribute__((visibility("default"))) const RailsimController*          \
  railsim_controller(void) {                                                                 \
    return &(descriptor);                                                                    \
  }

#endif /* RAILSIM_CONTROLLER_H */
