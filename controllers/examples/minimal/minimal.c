/*
 * A minimal usvsim controller plugin in plain C: proportional control of surge speed and
 * heading, no lateral-offset loop. It shows the whole ABI (controller_abi.h):
 *
 *  - export exactly one function, usvsim_controller_get(), returning a static descriptor
 *    with the ABI version and descriptor size this plugin was compiled with;
 *  - create() parses the configuration text (the scenario's controller.config map as
 *    YAML, "{}" when empty) and returns an instance, or NULL with a message;
 *  - step() reads the measured state and guidance references and writes generalized
 *    forces (flag USVSIM_OUT_FORCES; the host mixes them into thruster commands) plus named
 *    diagnostics; errors are return codes with a message, never a crash.
 *
 * Configuration (both optional): kp_u (N per m/s, default 150), kp_psi (N m per rad,
 * default 40), reported to the host by config_keys (ABI 1.4, minimal_keys below). This toy reader
 * accepts only the flat flow form "{kp_u: 150, kp_psi: 40}"; a C++ plugin would use
 * usvsim/blocks/config.hpp instead.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "usvsim/controller_abi.h"

typedef struct minimal_controller {
  double kp_u;   /* N/(m/s) */
  double kp_psi; /* N m/rad */
} minimal_controller;

static double wrap_angle(double a) {
  const double two_pi = 6.283185307179586;
  double w = fmod(a + 0.5 * two_pi, two_pi);
  if (w <= 0.0) w += two_pi;
  return w - 0.5 * two_pi; /* (-pi, pi] */
}

/* Reads "{key: number, ...}" into the two gains; anything else is an error. */
static int parse_config(const char* text, minimal_controller* c, char* err, size_t err_len) {
  const char* p = text;
  while (*p == ' ' || *p == '\n') ++p;
  if (*p == '\0') return 1;
  if (*p != '{') {
    snprintf(err, err_len, "minimal: expected a flow map like {kp_u: 150}, got '%s'", text);
    return 0;
  }
  ++p;
  for (;;) {
    char key[32];
    size_t n = 0;
    char* end = NULL;
    double v;
    while (*p == ' ' || *p == '\n' || *p == ',') ++p;
    if (*p == '}') return 1;
    while ((*p >= 'a' && *p <= 'z') || *p == '_' || (*p >= '0' && *p <= '9')) {
      if (n + 1 < sizeof(key)) key[n++] = *p;
      ++p;
    }
    key[n] = '\0';
    while (*p == ' ') ++p;
    if (n == 0 || *p != ':') {
      snprintf(err, err_len, "minimal: cannot read the configuration '%s'", text);
      return 0;
    }
    v = strtod(p + 1, &end);
    if (end == p + 1 || !isfinite(v) || v < 0.0) {
      snprintf(err, err_len, "minimal: key '%s' needs a finite number >= 0", key);
      return 0;
    }
    p = end;
    if (strcmp(key, "kp_u") == 0) {
      c->kp_u = v;
    } else if (strcmp(key, "kp_psi") == 0) {
      c->kp_psi = v;
    } else {
      snprintf(err, err_len, "minimal: unknown key '%s' (valid keys: kp_u, kp_psi)", key);
      return 0;
    }
  }
}

/* ABI 1.4: the configuration keys and their defaults, which create() also starts from. */
static const usvsim_config_key minimal_keys[] = {
    {"kp_u", 150.0, USVSIM_KEY_NUMBER, 0u, "N/(m/s)", "surge-speed proportional gain"},
    {"kp_psi", 40.0, USVSIM_KEY_NUMBER, 0u, "N m/rad", "heading proportional gain"}};
static const usvsim_config_table minimal_table = {
    (uint32_t)sizeof(usvsim_config_table), (uint32_t)sizeof(usvsim_config_key),
    (uint32_t)(sizeof(minimal_keys) / sizeof(minimal_keys[0])), 0u, minimal_keys};
static const usvsim_config_table* minimal_config_keys(void) { return &minimal_table; }

static void* minimal_create(const char* config_yaml, char* err, size_t err_len) {
  minimal_controller* c = (minimal_controller*)malloc(sizeof(minimal_controller));
  if (c == NULL) {
    snprintf(err, err_len, "minimal: out of memory");
    return NULL;
  }
  c->kp_u = minimal_keys[0].default_value;
  c->kp_psi = minimal_keys[1].default_value;
  if (!parse_config(config_yaml != NULL ? config_yaml : "{}", c, err, err_len)) {
    free(c);
    return NULL;
  }
  return c;
}

static void minimal_destroy(void* self) { free(self); }

/* ABI 1.3: the state is one plain struct, so a copy is an assignment (host checkpoints). */
static int minimal_copy_state(void* dst, const void* src, char* err, size_t err_len) {
  (void)err;
  (void)err_len;
  *(minimal_controller*)dst = *(const minimal_controller*)src;
  return USVSIM_OK;
}

static int minimal_reset(void* self, uint64_t seed, char* err, size_t err_len) {
  (void)self; /* stateless */
  (void)seed;
  (void)err;
  (void)err_len;
  return USVSIM_OK;
}

static int minimal_step(void* self, const usvsim_controller_input* in,
                        usvsim_controller_output* out, char* err, size_t err_len) {
  const minimal_controller* c = (const minimal_controller*)self;
  double e_psi;
  /* A reader touches only the fields inside the size the writer declared. */
  if (in->struct_size < sizeof(usvsim_controller_input) ||
      out->struct_size < sizeof(usvsim_controller_output)) {
    snprintf(err, err_len, "minimal: host structs are older than this plugin's ABI");
    return USVSIM_ERR_INPUT;
  }
  e_psi = wrap_angle(in->psi_ref - in->psi);
  out->flags = USVSIM_OUT_FORCES;
  out->fx = c->kp_u * (in->u_ref - in->u); /* N, forward */
  out->fy = 0.0;                           /* N, no lateral loop */
  out->mz = c->kp_psi * e_psi;             /* N m, + turns the bow to starboard */
  out->n_thrusters = 0;
  out->n_diagnostics = 1;
  snprintf(out->diag[0].name, USVSIM_DIAG_NAME_LEN, "heading.e");
  out->diag[0].value = e_psi;
  return USVSIM_OK;
}

static const usvsim_controller_descriptor minimal_descriptor = {
    USVSIM_CONTROLLER_ABI_VERSION,
    (uint32_t)sizeof(usvsim_controller_descriptor),
    "minimal",
    "example: proportional surge-speed and heading control (plain C)",
    minimal_create,
    minimal_destroy,
    minimal_reset,
    minimal_step,
    minimal_copy_state,
    minimal_config_keys};

USVSIM_PLUGIN_EXPORT const usvsim_controller_descriptor* usvsim_controller_get(
    uint32_t host_abi_version) {
  (void)host_abi_version; /* the host checks our version against its own */
  return &minimal_descriptor;
}
