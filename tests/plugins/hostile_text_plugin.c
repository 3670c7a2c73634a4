/* A controller plugin whose step fails at t >= 2 s with an error text built to break the
 * outputs it reaches: line breaks, a Markdown heading and table, terminal colour escapes, a
 * carriage return, a comma and quotes, a byte that is not UTF-8 and a C1 control.
 * See tests/integration/bench_failed_runs.cpp. */
#include <math.h>
#include <stdio.h>

#include "plugin_stubs.h"
#include "usvsim/controller_abi.h"

static int hostile_step(void* self, const usvsim_controller_input* in,
                        usvsim_controller_output* out, char* err, size_t err_len) {
  (void)self;
  out->flags = USVSIM_OUT_FORCES;
  out->fx = 40.0 * (in->u_ref - in->u);
  out->fy = 0.0;
  out->mz = 30.0 * (in->psi_ref - in->psi) - 20.0 * in->r;
  out->n_diagnostics = 0;
  if (in->t < 1.99) return USVSIM_OK;
  snprintf(err, err_len,
           "gain out of range\n## INJECTED HEADING\n| a | b |\n|---|---|\n"
           "\x1b[31mred text\x1b[0m\rcarriage, comma \"quoted\" \xff \xc2\x85 end");
  return USVSIM_ERR_INPUT;
}

static const usvsim_controller_descriptor g_descriptor = {
    USVSIM_CONTROLLER_ABI_VERSION,
    (uint32_t)sizeof(usvsim_controller_descriptor),
    "hostile_text",
    "fails with an error text full of output structure",
    stub_create,
    stub_destroy,
    stub_reset,
    hostile_step,
    NULL,
    NULL};

STUB_EXPORT_DESCRIPTOR(g_descriptor)
