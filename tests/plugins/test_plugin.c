/* One source, five deliberately broken controller plugins and test_abi13 (see CMakeLists.txt). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "plugin_stubs.h"
#include "usvsim/controller_abi.h"

typedef struct {
  int thrust_mode;
} test_state;

static test_state g_state;

static void* test_create(const char* config_yaml, char* err, size_t err_len) {
#ifdef TEST_PLUGIN_CREATE_FAILS
  (void)g_state;
  snprintf(err, err_len, "test_create_fails: refusing to start (config was %s)", config_yaml);
  return NULL;
#else
  (void)err;
  (void)err_len;
  g_state.thrust_mode = strstr(config_yaml, "thrust") != NULL;
  return &g_state;
#endif
}

static int test_step(void* self, const usvsim_controller_input* in, usvsim_controller_output* out,
                     char* err, size_t err_len) {
  const test_state* s = (const test_state*)self;
  (void)err;
  (void)err_len;
  out->flags = USVSIM_OUT_FORCES;
  out->fx = 1.0;
  out->fy = 0.0;
  out->mz = 0.0;
#ifdef TEST_PLUGIN_NAN
  if (in->step_index >= 2) { /* fine for two ticks, then broken */
    if (s->thrust_mode) {
      out->flags = USVSIM_OUT_THRUSTERS;
      out->n_thrusters = 3;
      out->thrust[0] = 1.0;
      out->thrust[1] = INFINITY;
      out->thrust[2] = 0.0;
    } else {
      out->fy = NAN;
    }
  }
#else
  (void)in;
  (void)s;
#endif
  return USVSIM_OK;
}

static int test_copy_state(void* dst, const void* src, char* err, size_t err_len) {
  (void)err;
  (void)err_len;
  *(test_state*)dst = *(const test_state*)src;
  return USVSIM_OK;
}

#ifdef TEST_PLUGIN_ABI13
/* test_abi13 is a plugin of ABI 1.3: it declares 1.3 and the 1.3 descriptor size (ending with
 * copy_state). The word after it, where 1.4 put config_keys, is a trap: a host that read the
 * descriptor past its declared size would call it and abort. */
static const usvsim_config_table* test_trap(void) {
  fprintf(stderr, "test_abi13: the host read config_keys beyond the 1.3 descriptor\n");
  abort();
}
#endif

#ifdef TEST_PLUGIN_BADKEYS
/* A key table that lists one key twice. */
static const usvsim_config_key test_keys[] = {
    {"surge.kp", 1.0, USVSIM_KEY_NUMBER, 0u, "N/(m/s)", "gain"},
    {"surge.kp", 2.0, USVSIM_KEY_NUMBER, 0u, "N/(m/s)", "the same key again"}};
static const usvsim_config_table test_table = {
    (uint32_t)sizeof(usvsim_config_table), (uint32_t)sizeof(usvsim_config_key), 2u, 0u, test_keys};
static const usvsim_config_table* test_config_keys(void) { return &test_table; }
#endif

static const usvsim_controller_descriptor g_descriptor = {
#if defined(TEST_PLUGIN_ABI99)
    (99u << 16u) | 0u,
#elif defined(TEST_PLUGIN_ABI13)
    (1u << 16u) | 3u,
#else
    USVSIM_CONTROLLER_ABI_VERSION,
#endif
#if defined(TEST_PLUGIN_SHORT)
    16u,
#elif defined(TEST_PLUGIN_ABI13)
    (uint32_t)USVSIM_DESCRIPTOR_SIZE_1_3,
#else
    (uint32_t)sizeof(usvsim_controller_descriptor),
#endif
    TEST_PLUGIN_NAME,
    "deliberately broken plugin for the host tests",
    test_create,
    stub_destroy,
    stub_reset,
    test_step,
    test_copy_state,
#if defined(TEST_PLUGIN_ABI13)
    test_trap};
#elif defined(TEST_PLUGIN_BADKEYS)
    test_config_keys};
#else
    NULL};
#endif

STUB_EXPORT_DESCRIPTOR(g_descriptor)
