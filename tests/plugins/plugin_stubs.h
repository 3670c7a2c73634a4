/* Shared by the C test plugins (test_plugin.c, test_plugin_realised.c, faulty_plugin.c): the
 * create, destroy and reset of a controller with one static instance and nothing to reset,
 * and the export of its descriptor.
 * test_plugin_abi10.c keeps its own: it is built against a frozen copy of the ABI 1.0 structs. */
#ifndef USVSIM_TESTS_PLUGIN_STUBS_H
#define USVSIM_TESTS_PLUGIN_STUBS_H

#include <stddef.h>
#include <stdint.h>

#include "usvsim/controller_abi.h"

/* Ignores its configuration; always succeeds. */
static inline void* stub_create(const char* config_yaml, char* err, size_t err_len) {
  (void)config_yaml;
  (void)err;
  (void)err_len;
  static int instance;
  return &instance;
}

static inline void stub_destroy(void* self) { (void)self; }

static inline int stub_reset(void* self, uint64_t seed, char* err, size_t err_len) {
  (void)self;
  (void)seed;
  (void)err;
  (void)err_len;
  return USVSIM_OK;
}

/* Exports usvsim_controller_get, giving &DESC to any host (written without a trailing ';'). */
#define STUB_EXPORT_DESCRIPTOR(DESC)                                              \
  USVSIM_PLUGIN_EXPORT const usvsim_controller_descriptor* usvsim_controller_get( \
      uint32_t host_abi_version) {                                                \
    (void)host_abi_version;                                                       \
    return &(DESC);                                                               \
  }

#endif
