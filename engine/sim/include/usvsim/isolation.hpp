// Containment of runs: runs execute in worker processes (forks of this process, `jobs` at a
// time, each running one run after another as a worker thread would, so the fork is paid
// once per worker), so that a controller plugin that crashes (SIGSEGV, abort), calls exit()
// or never returns costs only its own run; the dead worker is replaced. The parent keeps a
// pair of pipes per worker (run index out, result back) (bitwise: the same RunResult
// a run in this process would give) and a small block of shared memory where the child keeps
// its simulation time, through PluginCallMarker whether it is inside a plugin call, and its
// telemetry spool (telemetry.hpp); a wall-clock watchdog kills a child that runs past its
// timeout (SIGTERM, then SIGKILL a second later). A run that ends abnormally becomes a failed
// RunResult whose reason names the plugin, the signal and the time ("plugin adrc: SIGSEGV in
// step at t = 60.02 s", "timeout after 30 s at t = 12.00 s", "plugin x closed the host's
// descriptors"), and its summary.json says why.
//
// The telemetry rows are safe whatever the plugin does to the child's signal handling or
// descriptors: the rows not yet in telemetry.csv are in the shared spool, and the parent, which
// no plugin code runs in, writes them into the file after every run (then cuts it back to
// complete lines). A crash loses no committed row; the row path makes no syscall. The
// alternative, the plugin alone in a process of its own, would cost a round trip between
// processes on every controller tick.
//
// The parent is single-threaded while children are forked (run_isolated starts no threads),
// so fork() is safe. SIGINT/SIGTERM during run_isolated stop it: no new run starts, the
// running children are killed and their runs marked interrupted.
#pragma once

#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "usvsim/simulation.hpp"

namespace usvsim {

struct IsolatedRun {
  // Runs in the child. Must update *sim_time with the simulation time before each step
  // (run_probed() does), so that the parent can say when a failure happened.
  std::function<RunResult(volatile double* sim_time)> body;
  // The run's output folder (telemetry.csv, summary.json) for the parent to finalise after
  // an abnormal end; empty: nothing to finalise.
  std::filesystem::path out_dir;
  bool telemetry = true;  // whether telemetry.csv is expected in out_dir
  // Filled into a failed result when the child dies (scenario and controller names).
  std::string scenario, controller;
};

struct IsolationOptions {
  unsigned jobs = 1;       // children at a time (>= 1)
  double timeout_s = 0.0;  // wall-clock limit per run; 0: none
  // Called in the parent as each run ends (in completion order), e.g. for progress.
  std::function<void(size_t index, const RunResult& result)> on_done;
};

struct IsolatedResult {
  RunResult result;
  bool interrupted = false;  // never finished: SIGINT/SIGTERM stopped the batch
  bool died = false;         // its process ended (crash, exit, timeout) without giving a result
};

// Runs every job in its own child process, at most options.jobs at a time; results by index.
std::vector<IsolatedResult> run_isolated(const std::vector<IsolatedRun>& runs,
                                         const IsolationOptions& options);

// True when the last run_isolated was stopped by SIGINT/SIGTERM.
bool isolation_interrupted();

// One run of a model in this process, like usvsim::run(), storing the simulation time into
// *sim_time before each step.
RunResult run_probed(std::shared_ptr<const Model> model, const RunOptions& options,
                     volatile double* sim_time);

// After an abnormal end: cuts `file` back to its last complete line (a no-op when it ends
// with '\n' or does not exist).
void truncate_to_last_line(const std::filesystem::path& file);

}  // namespace usvsim
