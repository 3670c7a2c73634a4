/*
 * usvsim controller plugin ABI (plain C).
 *
 * A controller is a shared library that exports exactly one symbol:
 *
 *   const usvsim_controller_descriptor* usvsim_controller_get(uint32_t host_abi_version);
 *
 * The host calls it once after dlopen(RTLD_NOW | RTLD_LOCAL). The descriptor tells the
 * host the ABI version the plugin was built for and the size of the descriptor struct;
 * the host refuses a plugin whose major version differs from its own or whose
 * descriptor is shorter than the host expects. Every struct passed across the boundary
 * starts with its own size (uint32_t struct_size) so that minor versions can append
 * fields: a reader only touches fields that lie inside the size the writer declared.
 *
 * Version history (minor versions append fields; a 1.0 plugin runs unchanged on a 1.1 host):
 *   1.0  first release.
 *   1.1  usvsim_vessel_constants gains x_cg and the added masses A11, A22, A66 (for a
 *        control gain b0 from the geometry); usvsim_controller_input gains the realised
 *        generalised force and thrusts (what the thrusters actually delivered, after the
 *        mixer, the delay compensator, saturation and the thruster lag). Test for a field
 *        with USVSIM_HAS_FIELD before reading it: the host that filled the struct may be
 *        older than the plugin. The documented point of inertia_zz and mz is the CG (1.0
 *        said "reference point" but the host has always passed the CG value, the point
 *        the mixer's x_BT and y_ST and the hull's yaw equation use).
 *
 * Errors cross the boundary as return codes plus a message written into a caller-owned
 * buffer, never as C++ exceptions.
 *
 * Frames and units (SI throughout): world frame N is North-East-Down, body frame B is
 * Forward-Starboard-Down with its origin at the vessel reference point (midship, design
 * waterline). Angles in radians, heading psi clockwise from north, in (-pi, pi].
 * Cross-track error is positive when the vessel is to starboard of the path direction.
 */
#ifndef USVSIM_CONTROLLER_ABI_H
#define USVSIM_CONTROLLER_ABI_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

#define USVSIM_CONTROLLER_ABI_MAJOR 1u
#define USVSIM_CONTROLLER_ABI_MINOR 1u
#define USVSIM_CONTROLLER_ABI_VERSION \
  ((USVSIM_CONTROLLER_ABI_MAJOR << 16u) | USVSIM_CONTROLLER_ABI_MINOR)
#define USVSIM_ABI_MAJOR_OF(v) (((v) >> 16u) & 0xffffu)
#define USVSIM_ABI_MINOR_OF(v) ((v)&0xffffu)

/* True when the struct *p (which starts with its struct_size) contains `field`. */
#define USVSIM_HAS_FIELD(type, p, field) \
  ((p)->struct_size >= offsetof(type, field) + sizeof(((const type*)0)->field))

#define USVSIM_CONTROLLER_ENTRY "usvsim_controller_get"

#if defined(_WIN32)
#define USVSIM_PLUGIN_EXPORT __declspec(dllexport)
#else
#define USVSIM_PLUGIN_EXPORT __attribute__((visibility("default")))
#endif

/* Return codes of create/reset/step. */
typedef enum usvsim_status {
  USVSIM_OK = 0,
  USVSIM_ERR_CONFIG = 1,  /* bad or unknown configuration key/value */
  USVSIM_ERR_INPUT = 2,   /* input struct too short or inconsistent */
  USVSIM_ERR_INTERNAL = 3 /* anything else; message says what */
} usvsim_status;

#define USVSIM_MAX_THRUSTERS 8
#define USVSIM_MAX_DIAGNOSTICS 16
#define USVSIM_DIAG_NAME_LEN 32

/* Constants of the vessel and its actuators, from the vessel asset. */
typedef struct usvsim_vessel_constants {
  uint32_t struct_size;
  uint32_t n_thrusters;
  double mass;             /* kg, rigid-body mass */
  double inertia_zz;       /* kg m^2, rigid body, about the z axis through the CG */
  double length;           /* m, overall */
  double x_bow_thruster;   /* m, x_BT: longitudinal distance CG -> bow thruster (positive fwd) */
  double y_stern_thruster; /* m, y_ST: lateral distance CG -> each stern thruster (positive) */
  double alpha_stern;      /* rad, toe-in angle of the stern thrusters */
  double thrust_max[USVSIM_MAX_THRUSTERS]; /* N, forward limit per thruster */
  double thrust_min[USVSIM_MAX_THRUSTERS]; /* N, reverse limit per thruster (negative) */
  /* ABI 1.1 */
  double x_cg;              /* m, CG ahead of the reference point (x in B) */
  double added_mass_surge;  /* kg, A11 = -X_udot */
  double added_mass_sway;   /* kg, A22 = -Y_vdot */
  double added_inertia_yaw; /* kg m^2, A66 = -N_rdot, about the CG */
} usvsim_vessel_constants;

/* What the host hands the controller every controller period. The pose and velocity
 * are measurements (sensor noise included), never the true state. */
typedef struct usvsim_controller_input {
  uint32_t struct_size;
  uint32_t step_index; /* controller ticks since reset */
  double t;            /* s, simulation time */
  double period;       /* s, controller period */
  /* measured pose in N and velocity in B */
  double x_N, y_N; /* m */
  double psi;      /* rad, heading */
  double u, v, r;  /* m/s, m/s, rad/s: surge, sway, yaw rate */
  /* guidance references */
  double psi_ref;        /* rad, heading setpoint from the guidance law */
  double u_ref;          /* m/s, surge speed setpoint (reduced in corners) */
  double lateral_ref;    /* m, lateral-offset setpoint (0 for path following) */
  double xte;            /* m, signed cross-track error, + to starboard of the path */
  double path_heading;   /* rad, heading of the path tangent at the closest point */
  double path_curvature; /* 1/m, signed, + for a right (clockwise) turn */
  double along_track;    /* m, progress along the path */
  double path_length;    /* m, total path length */
  usvsim_vessel_constants vessel;
  /* ABI 1.1. The realised generalised force: the thrusters' actual thrusts at the start of
   * this tick (the end of the previous controller period: after the mixer, the delay
   * compensator, saturation and the first-order lag), recomposed with the true thruster
   * positions and directions: fx = sum T_i dx_i, fy = sum T_i dy_i,
   * mz = sum (x_i T_i dy_i - y_i T_i dx_i) with (x_i, y_i) the thruster's position from
   * the CG (about the CG, FRD). */
  uint32_t input_flags; /* USVSIM_IN_*: which of the fields below are valid */
  uint32_t n_realised;  /* entries of thrust_realised[] that are valid */
  double fx_realised;   /* N, surge force in B */
  double fy_realised;   /* N, sway force in B */
  double mz_realised;   /* N m, yaw moment about the CG */
  double thrust_realised[USVSIM_MAX_THRUSTERS]; /* N, actual thrust per thruster */
} usvsim_controller_input;

/* Input flags (ABI 1.1). */
#define USVSIM_IN_REALISED 1u /* fx/fy/mz_realised and thrust_realised[] are valid */

typedef struct usvsim_diagnostic {
  char name[USVSIM_DIAG_NAME_LEN]; /* NUL-terminated, e.g. "heading.z3" */
  double value;
} usvsim_diagnostic;

/* Output flags. */
#define USVSIM_OUT_FORCES 1u    /* fx, fy, mz are valid: the host mixes them */
#define USVSIM_OUT_THRUSTERS 2u /* thrust[] is valid: the host bypasses the mixer */

typedef struct usvsim_controller_output {
  uint32_t struct_size;
  uint32_t flags;         /* USVSIM_OUT_* */
  double fx;              /* N, surge force demand in B */
  double fy;              /* N, sway force demand in B (already projected to the body) */
  double mz;              /* N m, yaw moment demand about the z axis through the CG */
  uint32_t n_thrusters;   /* entries of thrust[] that are valid */
  uint32_t n_diagnostics; /* entries of diag[] that are valid */
  double thrust[USVSIM_MAX_THRUSTERS]; /* N, direct thruster commands */
  usvsim_diagnostic diag[USVSIM_MAX_DIAGNOSTICS];
} usvsim_controller_output;

typedef struct usvsim_controller_descriptor {
  uint32_t abi_version;    /* USVSIM_CONTROLLER_ABI_VERSION the plugin was built with */
  uint32_t struct_size;    /* sizeof(usvsim_controller_descriptor) in the plugin */
  const char* name;        /* short name, e.g. "adrc" */
  const char* description; /* one line */
  /* config_yaml: the scenario's controller.config map as YAML text ("{}" when empty).
   * Returns an instance or NULL with a message in err. */
  void* (*create)(const char* config_yaml, char* err, size_t err_len);
  void (*destroy)(void* self);
  /* Clears all internal state; seed is the scenario's controller stream. */
  int (*reset)(void* self, uint64_t seed, char* err, size_t err_len);
  int (*step)(void* self, const usvsim_controller_input* in, usvsim_controller_output* out,
              char* err, size_t err_len);
} usvsim_controller_descriptor;

typedef const usvsim_controller_descriptor* (*usvsim_controller_get_fn)(uint32_t host_abi_version);

#ifdef __cplusplus
}
#endif

#endif /* USVSIM_CONTROLLER_ABI_H */
