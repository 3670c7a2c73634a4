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
 *   1.2  usvsim_controller_input gains, at its end, `model`: the coefficients of the vessel's
 *        3-DOF manoeuvring model (Fossen's M nu_dot + C(nu) nu + D(nu) nu = tau about the CG,
 *        the model `usvsim verify` compares the 6-DOF world with), flagged by USVSIM_IN_MODEL
 *        in input_flags. A model-based controller evaluates its known dynamics from them.
 *        The struct is appended at the end (usvsim_vessel_constants sits in the middle of the
 *        input and cannot grow without moving the fields after it).
 *   1.3  usvsim_controller_descriptor gains, at its end, the optional `copy_state` (NULL when
 *        the plugin cannot copy its state): the host's checkpoints (Simulation::state() and
 *        restore()) copy a controller's internal state through it. A host of 1.3 accepts the
 *        shorter descriptor of a 1.0-1.2 plugin (it then runs unchanged, but a checkpoint of a
 *        run with it cannot be restored: restore refuses, naming the plugin).
 *   1.4  usvsim_controller_descriptor gains, at its end, the optional `config_keys` (NULL: the
 *        plugin reports none): a table of the configuration keys the plugin reads, each with
 *        its default, kind, unit and one line of documentation, so that tools (`usvsim plugins
 *        --config NAME`, tools/tune.py) take a plugin's defaults from the plugin itself. A host
 *        of 1.4 accepts the shorter descriptor of a 1.0-1.3 plugin; it then has no table.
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
#define USVSIM_CONTROLLER_ABI_MINOR 4u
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

#define USVSIM_MAX_CF_STRIPS 64

/* ABI 1.2: the vessel's 3-DOF manoeuvring model (hydro/maneuvering3dof.hpp; Fossen 2021,
 * "Handbook of Marine Craft Hydrodynamics and Motion Control", 2nd ed., 6.6), about the CG,
 * on the velocity relative to the water (u_r, v_r, r) of the CG in B:
 *   M nu_dot = tau - C(nu_r) nu_r + d(nu_r)
 *   M        = [[m11, 0, 0], [0, m22, m23], [0, m23, m33]]
 *   C nu_r   = (-m r v_r - A22 v_r r - A23 r^2, m r u_r + A11 u_r r,
 *               munk_moment ? (A22 - A11) u_r v_r + A23 u_r r : 0)
 *              with m = vessel.mass, A11 = m11 - m, A22 = m22 - m, A23 = m23
 *   d        = (X_u u + X_uu |u| u,
 *               Y_v v + Y_r r + Y_vv |v| v + Y_rv |r| v + Y_vr |v| r + Y_rr |r| r
 *                 + |u| (Y_uv v + Y_ur r) - sum_i k_i |v + x_i r| (v + x_i r),
 *               N_v v + N_r r + N_vv |v| v + N_rv |r| v + N_vr |v| r + N_rr |r| r
 *                 + |u| (N_uv v + N_ur r) - sum_i k_i x_i |v + x_i r| (v + x_i r))
 *   with the cross-flow strips i < n_cf_strips: lever x_i = cf_lever[i] (m, strip centre
 *   ahead of the CG) and k_i = cf_k[i] = 1/2 rho Cd T_i dx_i (kg/m). */
typedef struct usvsim_maneuvering_model {
  uint32_t struct_size;
  uint32_t n_cf_strips;      /* valid entries of cf_lever[] / cf_k[] */
  double m11, m22, m23, m33; /* kg, kg, kg m, kg m^2: rigid body + added mass */
  double X_u, X_uu;          /* N s/m, N s^2/m^2 */
  double Y_v, Y_r, Y_vv, Y_rv, Y_vr, Y_rr, Y_uv, Y_ur; /* sway derivatives (SI) */
  double N_v, N_r, N_vv, N_rv, N_vr, N_rr, N_uv, N_ur; /* yaw derivatives (SI) */
  uint32_t munk_moment;                  /* 1: C holds the Munk moment (A22 - A11) u_r v_r */
  uint32_t reserved;                     /* 0 */
  double cf_lever[USVSIM_MAX_CF_STRIPS]; /* m */
  double cf_k[USVSIM_MAX_CF_STRIPS];     /* kg/m */
} usvsim_maneuvering_model;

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
  /* ABI 1.2 */
  usvsim_maneuvering_model model; /* valid when input_flags has USVSIM_IN_MODEL */
} usvsim_controller_input;

/* Input flags (ABI 1.1). */
#define USVSIM_IN_REALISED 1u /* fx/fy/mz_realised and thrust_realised[] are valid */
/* Input flags (ABI 1.2). */
#define USVSIM_IN_MODEL 2u /* model holds the vessel's 3-DOF manoeuvring model */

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

/* ABI 1.4: the kinds of a configuration key. */
#define USVSIM_KEY_NUMBER 0u /* a number */
#define USVSIM_KEY_FLAG 1u   /* true/false (1/0); default_value is 0 or 1 */

/* ABI 1.4: one configuration key of a plugin. */
typedef struct usvsim_config_key {
  const char* key;      /* as in the scenario's controller.config, a channel's keys flattened
                           to "channel.key", e.g. "heading.kp"; unique within the table */
  double default_value; /* the value the plugin uses when the config does not set the key */
  uint32_t kind;        /* USVSIM_KEY_* */
  uint32_t reserved;    /* 0 */
  const char* unit;     /* SI unit ("-" when dimensionless) */
  const char* doc;      /* one line */
} usvsim_config_key;

/* ABI 1.4: the table a plugin's config_keys() returns; static, valid while the library is
 * loaded. It lists the keys whose default is a constant, in the plugin's order; a key whose
 * default is derived at run time (from the controller period or the vessel constants) is
 * documented by the plugin but not listed. keys[i] lies at (const char*)keys + i * key_size:
 * a reader touches only the fields of usvsim_config_key that lie inside key_size. */
typedef struct usvsim_config_table {
  uint32_t struct_size; /* sizeof(usvsim_config_table) in the plugin */
  uint32_t key_size;    /* sizeof(usvsim_config_key) in the plugin: the stride of keys[] */
  uint32_t n_keys;      /* entries of keys[] */
  uint32_t reserved;    /* 0 */
  const usvsim_config_key* keys;
} usvsim_config_table;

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
  /* ABI 1.3, optional (NULL: not supported). Copies the complete internal state of `src` into
   * `dst`, two instances of this plugin created from the same config_yaml, so that dst's next
   * steps return exactly what src's would. */
  int (*copy_state)(void* dst, const void* src, char* err, size_t err_len);
  /* ABI 1.4, optional (NULL: no table). The plugin's configuration keys and their defaults
   * (usvsim_config_table); the host may call it without an instance, at any time. */
  const usvsim_config_table* (*config_keys)(void);
} usvsim_controller_descriptor;

/* The descriptor of ABI 1.0-1.2 (without copy_state): the shortest one a 1.4 host accepts. */
#define USVSIM_DESCRIPTOR_SIZE_1_0 offsetof(usvsim_controller_descriptor, copy_state)
/* The descriptor of ABI 1.3 (copy_state, without config_keys). */
#define USVSIM_DESCRIPTOR_SIZE_1_3 offsetof(usvsim_controller_descriptor, config_keys)

typedef const usvsim_controller_descriptor* (*usvsim_controller_get_fn)(uint32_t host_abi_version);

#ifdef __cplusplus
}
#endif

#endif /* USVSIM_CONTROLLER_ABI_H */
