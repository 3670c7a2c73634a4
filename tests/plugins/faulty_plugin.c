/* One source, several controller plugins that fail the way real ones do: crash, abort,
 * exit, hang, return a NaN diagnostic, overrun their error buffer, crash while loading, and
 * undo the host's containment: crash after restoring the default SIGSEGV action, hang with
 * SIGTERM blocked, close every file descriptor of the process and carry on.
 * Each behaves as a plain surge/heading controller until t >= FAULT_T (so the run has
 * telemetry before the fault), then misbehaves. See tests/integration/faulty_plugins.cpp. */
#include <math.h>
#include <signal.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <unistd.h>

#include "plugin_stubs.h"
#include "usvsim/controller_abi.h"

/* The controller ticks every 0.05 s; the tick at t = 3 s is at 2.99999... in floating point. */
#define FAULT_T 2.99

/* A null pointer the compiler cannot see through (a literal null dereference is undefined
 * behaviour that GCC may delete or turn into a trap). */
static int* volatile g_null = 0;

#ifdef FAULT_CTOR
/* Runs inside dlopen(). */
__attribute__((constructor)) static void faulty_ctor(void) { *g_null = 1; }
#endif

static int faulty_step(void* self, const usvsim_controller_input* in, usvsim_controller_output* out,
                       char* err, size_t err_len) {
  (void)self;
  (void)err;
  (void)err_len;
  out->flags = USVSIM_OUT_FORCES;
  out->fx = 40.0 * (in->u_ref - in->u);
  out->fy = 0.0;
  {
    double e = in->psi_ref - in->psi;
    while (e > M_PI) e -= 2.0 * M_PI;
    while (e < -M_PI) e += 2.0 * M_PI;
    out->mz = 30.0 * e - 20.0 * in->r;
  }
  out->n_diagnostics = 1;
  strcpy(out->diag[0].name, "faulty.e");
  out->diag[0].value = in->xte;
  if (in->t < FAULT_T) return USVSIM_OK;
#if defined(FAULT_SEGV)
  *g_null = 1;
#elif defined(FAULT_ABORT)
  abort();
#elif defined(FAULT_EXIT0)
  exit(0);
#elif defined(FAULT_HANG)
  for (volatile unsigned long i = 0;; ++i) {
  }
#elif defined(FAULT_SEGV_DFL)
  signal(SIGSEGV, SIG_DFL);
  *g_null = 1;
#elif defined(FAULT_TERM_BLOCKED)
  {
    sigset_t term;
    sigemptyset(&term);
    sigaddset(&term, SIGTERM);
    sigprocmask(SIG_BLOCK, &term, NULL);
  }
  for (volatile unsigned long i = 0;; ++i) {
  }
#elif defined(FAULT_CLOSE_FDS)
  {
    static int closed = 0;
    if (!closed) {
      struct rlimit lim;
      const int n =
          getrlimit(RLIMIT_NOFILE, &lim) == 0 && lim.rlim_cur < 65536 ? (int)lim.rlim_cur : 65536;
      for (int fd = 0; fd < n; ++fd) close(fd);
      closed = 1;
    }
  }
#elif defined(FAULT_NAN_DIAG)
  out->diag[0].value = NAN;
#elif defined(FAULT_ERR_OVERRUN)
  /* 32 bytes past err_len: inside the host's canary. */
  memset(err, 'x', err_len + 32);
  return USVSIM_ERR_INTERNAL;
#elif defined(FAULT_ERR_OVERRUN_BIG)
  /* far past err_len: into the host's guard page. */
  memset(err, 'x', err_len + 8192);
  return USVSIM_ERR_INTERNAL;
#endif
  return USVSIM_OK;
}

static const usvsim_controller_descriptor g_descriptor = {
    USVSIM_CONTROLLER_ABI_VERSION,
    (uint32_t)sizeof(usvsim_controller_descriptor),
    FAULTY_NAME,
    "deliberately faulty plugin for the containment tests",
    stub_create,
    stub_destroy,
    stub_reset,
    faulty_step,
    NULL,
    NULL};

STUB_EXPORT_DESCRIPTOR(g_descriptor)
