/* A controller plugin built against ABI 1.0, as one compiled before 1.1 was released: its
 * structs are a frozen copy of the 1.0 header (the current controller_abi.h is not
 * included), so it proves that a 1.1 host still loads and drives a 1.0 plugin. It echoes a
 * few input fields from all over the 1.0 layout into its output, so the test can check that
 * it read them at their 1.0 offsets:
 *   fx = vessel.mass, fy = u_ref, mz = vessel.thrust_max[2] + path_length,
 *   diag "in_size" = the input's struct_size, "vessel_size" = the vessel's. */
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

#if defined(_WIN32)
#define EXPORT __declspec(dllexport)
#else
#define EXPORT __attribute__((visibility("default")))
#endif

#define V10_MAX_THRUSTERS 8
#define V10_MAX_DIAGNOSTICS 16
#define V10_DIAG_NAME_LEN 32

typedef struct {
  uint32_t struct_size;
  uint32_t n_thrusters;
  double mass, inertia_zz, length, x_bow_thruster, y_stern_thruster, alpha_stern;
  double thrust_max[V10_MAX_THRUSTERS];
  double thrust_min[V10_MAX_THRUSTERS];
} v10_vessel_constants;

typedef struct {
  uint32_t struct_size;
  uint32_t step_index;
  double t, period, x_N, y_N, psi, u, v, r;
  double psi_ref, u_ref, lateral_ref, xte, path_heading, path_curvature, along_track, path_length;
  v10_vessel_constants vessel;
} v10_input;

typedef struct {
  char name[V10_DIAG_NAME_LEN];
  double value;
} v10_diagnostic;

typedef struct {
  uint32_t struct_size;
  uint32_t flags;
  double fx, fy, mz;
  uint32_t n_thrusters;
  uint32_t n_diagnostics;
  double thrust[V10_MAX_THRUSTERS];
  v10_diagnostic diag[V10_MAX_DIAGNOSTICS];
} v10_output;

typedef struct {
  uint32_t abi_version;
  uint32_t struct_size;
  const char* name;
  const char* description;
  void* (*create)(const char* config_yaml, char* err, size_t err_len);
  void (*destroy)(void* self);
  int (*reset)(void* self, uint64_t seed, char* err, size_t err_len);
  int (*step)(void* self, const v10_input* in, v10_output* out, char* err, size_t err_len);
} v10_descriptor;

static int g_instance;

static void* v10_create(const char* config_yaml, char* err, size_t err_len) {
  (void)config_yaml;
  (void)err;
  (void)err_len;
  return &g_instance;
}
static void v10_destroy(void* self) { (void)self; }
static int v10_reset(void* self, uint64_t seed, char* err, size_t err_len) {
  (void)self;
  (void)seed;
  (void)err;
  (void)err_len;
  return 0;
}
static int v10_step(void* self, const v10_input* in, v10_output* out, char* err, size_t err_len) {
  (void)self;
  /* The 1.0 checks: the host's structs must be at least as long as ours. */
  if (in->struct_size < sizeof(v10_input) ||
      in->vessel.struct_size < sizeof(v10_vessel_constants) ||
      out->struct_size < sizeof(v10_output)) {
    snprintf(err, err_len, "short struct");
    return 2;
  }
  out->flags = 1u; /* forces */
  out->fx = in->vessel.mass;
  out->fy = in->u_ref;
  out->mz = in->vessel.thrust_max[2] + in->path_length;
  out->n_diagnostics = 2;
  snprintf(out->diag[0].name, V10_DIAG_NAME_LEN, "in_size");
  out->diag[0].value = (double)in->struct_size;
  snprintf(out->diag[1].name, V10_DIAG_NAME_LEN, "vessel_size");
  out->diag[1].value = (double)in->vessel.struct_size;
  return 0;
}

static const v10_descriptor g_descriptor = {(1u << 16u) | 0u, (uint32_t)sizeof(v10_descriptor),
                                            "test_abi10",     "a plugin built for ABI 1.0",
                                            v10_create,       v10_destroy,
                                            v10_reset,        v10_step};

EXPORT const v10_descriptor* usvsim_controller_get(uint32_t host_abi_version) {
  (void)host_abi_version;
  return &g_descriptor;
}
