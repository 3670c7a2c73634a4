/* ABI 1.1 test plugin (it declares ABI 1.1 and reads only 1.1 fields, as a plugin built
 * before 1.2 would; a 1.2 host runs it unchanged): commands a slowly varying force demand (so that
 * the thrusters move through their lags and limits) and reports what the host says was realised:
 *   diag "flags", "n_realised", "fx_real", "fy_real", "mz_real", "thr0".."thr2".
 * Demand: fx = 120 + 80 sin(0.5 t) N, fy = 30 sin(0.8 t) N, mz = 25 cos(0.6 t) N m (beyond
 * the limits at times, so saturation is exercised). */
#include <math.h>
#include <stdio.h>

#include "plugin_stubs.h"
#include "usvsim/controller_abi.h"

static void add(usvsim_controller_output* out, const char* name, double v) {
  usvsim_diagnostic* d = &out->diag[out->n_diagnostics++];
  snprintf(d->name, USVSIM_DIAG_NAME_LEN, "%s", name);
  d->value = v;
}
static int r_step(void* self, const usvsim_controller_input* in, usvsim_controller_output* out,
                  char* err, size_t err_len) {
  (void)self;
  if (!USVSIM_HAS_FIELD(usvsim_controller_input, in, thrust_realised)) {
    snprintf(err, err_len, "host is older than ABI 1.1");
    return USVSIM_ERR_INPUT;
  }
  out->flags = USVSIM_OUT_FORCES;
  out->fx = 120.0 + 80.0 * sin(0.5 * in->t);
  out->fy = 30.0 * sin(0.8 * in->t);
  out->mz = 25.0 * cos(0.6 * in->t);
  out->n_diagnostics = 0;
  add(out, "flags", (double)in->input_flags);
  add(out, "n_realised", (double)in->n_realised);
  add(out, "fx_real", in->fx_realised);
  add(out, "fy_real", in->fy_realised);
  add(out, "mz_real", in->mz_realised);
  add(out, "thr0", in->thrust_realised[0]);
  add(out, "thr1", in->thrust_realised[1]);
  add(out, "thr2", in->thrust_realised[2]);
  return USVSIM_OK;
}

static const usvsim_controller_descriptor g_descriptor = {
    (1u << 16u) | 1u, /* ABI 1.1 */
    (uint32_t)sizeof(usvsim_controller_descriptor),
    "test_realised",
    "echoes the realised forces (ABI 1.1)",
    stub_create,
    stub_destroy,
    stub_reset,
    r_step,
    NULL,
    NULL};

STUB_EXPORT_DESCRIPTOR(g_descriptor)
