#include "usvsim/isolation.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/mman.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include "result_wire.hpp"
#include "usvsim/plugin_host.hpp"
#include "usvsim/telemetry.hpp"

namespace usvsim {

namespace {

// Shared between the parent and one child (MAP_SHARED, one per worker).
struct ChildSlot {
  PluginCallMarker marker;
  volatile double t;
  volatile uintptr_t fault_addr;
  volatile sig_atomic_t faulted;
  volatile sig_atomic_t lost_descriptor;  // the child found its result pipe closed or reused
  TelemetrySpool spool;                   // the run's telemetry rows not yet in the file
};

volatile sig_atomic_t g_interrupt = 0;
bool g_was_interrupted = false;
ChildSlot* g_child_slot = nullptr;  // in a child: its slot
constexpr int kChildTimeoutExit = 124;
constexpr int kChildLostPipeExit = 3;

void on_interrupt(int) { g_interrupt = 1; }

// Child: a fatal signal. Records the fault address, then dies of the same signal (default
// action), so the parent sees the real cause. The telemetry rows need nothing here: they are
// in the shared spool, which the parent writes out whatever ends the child.
void on_fatal(int sig, siginfo_t* info, void*) {
  if (g_child_slot != nullptr && info != nullptr) {
    g_child_slot->fault_addr = reinterpret_cast<uintptr_t>(info->si_addr);
    g_child_slot->faulted = 1;
  }
  std::signal(sig, SIG_DFL);
  std::raise(sig);  // blocked until the handler returns; a hardware fault simply re-faults
}

// Child: the watchdog's SIGTERM.
void on_child_term(int) { _exit(kChildTimeoutExit); }

char g_altstack[1 << 16];

void child_setup(ChildSlot* slot) {
  g_child_slot = slot;
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the batch
  setpgid(0, 0);                     // the parent decides what a terminal Ctrl-C does
  stack_t ss{};
  ss.ss_sp = g_altstack;
  ss.ss_size = sizeof(g_altstack);
  sigaltstack(&ss, nullptr);  // a stack overflow in a plugin still reaches on_fatal
  struct sigaction sa {};
  sa.sa_sigaction = on_fatal;
  sa.sa_flags = SA_SIGINFO | SA_ONSTACK;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL, SIGABRT, SIGTRAP, SIGSYS})
    sigaction(sig, &sa, nullptr);
  struct sigaction st {};
  st.sa_handler = on_child_term;
  sigemptyset(&st.sa_mask);
  sigaction(SIGTERM, &st, nullptr);
  signal(SIGINT, SIG_IGN);
  signal(SIGPIPE, SIG_DFL);
  set_plugin_call_marker(&slot->marker);
  set_telemetry_spool(&slot->spool);
}

bool write_fully(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

std::string signal_name(int sig) {
  const char* abbrev = sigabbrev_np(sig);
  return abbrev != nullptr ? std::string("SIG") + abbrev : "signal " + std::to_string(sig);
}

std::string at_time(const ChildSlot& slot) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "at t = %.2f s", static_cast<double>(slot.t));
  return buf;
}

std::string cstr(const char* p, size_t n) { return std::string(p, strnlen(p, n)); }

// "plugin NAME (CALL)" when the child was inside a plugin call, else "".
std::string in_plugin(const ChildSlot& slot) {
  if (!slot.marker.active) return "";
  return "plugin " + cstr(slot.marker.plugin, sizeof(slot.marker.plugin)) + ": ";
}
std::string plugin_call(const ChildSlot& slot) {
  return cstr(slot.marker.call, sizeof(slot.marker.call));
}

// "plugin NAME " of the last plugin the child called into, else "the run ".
std::string last_plugin(const ChildSlot& slot) {
  const std::string name = cstr(slot.marker.plugin, sizeof(slot.marker.plugin));
  return name.empty() ? "the run " : "plugin " + name + " ";
}

// Why a child that gave no result ended.
std::string death_reason(const ChildSlot& slot, int status) {
  std::string why;
  if (slot.lost_descriptor || slot.spool.lost_descriptor) {
    // Its result pipe or telemetry file descriptor was closed under it: only a plugin runs
    // code in the child that the host does not.
    why = last_plugin(slot) + "closed the host's descriptors (found " + at_time(slot) + ")";
  } else if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    if (slot.marker.active) {
      why = in_plugin(slot) + signal_name(sig) + " in " + plugin_call(slot) + " " + at_time(slot);
      const uintptr_t a = slot.fault_addr;
      if (slot.faulted && sig == SIGSEGV && a >= slot.marker.guard_lo && a < slot.marker.guard_hi &&
          slot.marker.guard_hi > slot.marker.guard_lo) {
        why += " (wrote past the end of its error buffer, err_len = " +
               std::to_string(kPluginErrorBufferSize) + " bytes)";
      }
    } else {
      why = "run process killed by " + signal_name(sig) + " " + at_time(slot);
    }
  } else if (WIFEXITED(status)) {
    const int code = WEXITSTATUS(status);
    if (slot.marker.active) {
      why = in_plugin(slot) + "called exit(" + std::to_string(code) + ") in " + plugin_call(slot) +
            " " + at_time(slot);
    } else {
      why = "run process exited with status " + std::to_string(code) + " without a result " +
            at_time(slot);
    }
  } else {
    why = "run process ended abnormally " + at_time(slot);
  }
  return why;
}

// After a run: the telemetry rows left in the worker's spool (by a child that died, or by a
// close that failed) go into the run's telemetry.csv. After an abnormal end (`cut`) the file is
// then cut back to complete lines, in case no spool held its rows.
void keep_telemetry(const IsolatedRun& run, ChildSlot& slot, bool cut) {
  if (run.out_dir.empty() || !run.telemetry) {
    slot.spool.in_use = 0;
    return;
  }
  const std::filesystem::path file = run.out_dir / "telemetry.csv";
  if (!recover_telemetry(slot.spool, file) && cut) truncate_to_last_line(file);
}

// After an abnormal end: the telemetry, and a summary.json that says why.
void finalise(const IsolatedRun& run, ChildSlot& slot, const RunResult& r) {
  keep_telemetry(run, slot, true);
  if (run.out_dir.empty()) return;
  try {
    std::filesystem::create_directories(run.out_dir);
    write_summary_json(r, run.out_dir / "summary.json");
  } catch (const std::exception&) {
  }
}

// Child: whether `fd` still is the pipe it was (same inode); a plugin may have closed it, or
// closed it and opened something else on the same number.
bool same_pipe(int fd, ino_t ino) {
  struct stat st {};
  return ::fstat(fd, &st) == 0 && S_ISFIFO(st.st_mode) && st.st_ino == ino;
}

}  // namespace

void truncate_to_last_line(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDWR | O_CLOEXEC);
  if (fd < 0) return;
  off_t end = lseek(fd, 0, SEEK_END);
  char buf[4096];
  off_t keep = 0;
  while (end > 0) {
    const off_t start = std::max<off_t>(0, end - static_cast<off_t>(sizeof(buf)));
    const ssize_t n = pread(fd, buf, static_cast<size_t>(end - start), start);
    if (n <= 0) break;
    const void* nl = memrchr(buf, '\n', static_cast<size_t>(n));
    if (nl != nullptr) {
      keep = start + (static_cast<const char*>(nl) - buf) + 1;
      break;
    }
    end = start;
  }
  if (ftruncate(fd, keep) != 0) {
    // nothing better to do: the reason in summary.json still says what happened
  }
  ::close(fd);
}

RunResult run_probed(std::shared_ptr<const Model> model, const RunOptions& options,
                     volatile double* sim_time) {
  return run(std::move(model), options, sim_time);
}

bool isolation_interrupted() { return g_was_interrupted; }

namespace {

using Clock = std::chrono::steady_clock;

// One worker process of the pool (see WorkerPool).
struct Worker {
  pid_t pid = -1;
  int to = -1, from = -1;  // run indices to the worker; framed results back
  std::string data;
  bool busy = false, timed_out = false, killed = false;
  size_t index = 0;
  Clock::time_point deadline = Clock::time_point::max(), kill_at = Clock::time_point::max();
};

// A worker process: reads run indices from `in`, runs each and writes its framed result
// (index, length, payload) to `out`; exits when `in` is closed.
[[noreturn]] void worker_main(const std::vector<IsolatedRun>& runs, ChildSlot& slot, int in,
                              int out) {
  struct stat st {};
  const ino_t out_ino = ::fstat(out, &st) == 0 ? st.st_ino : 0;
  for (;;) {
    uint64_t i = 0;
    size_t got = 0;
    while (got < sizeof(i)) {
      const ssize_t k = ::read(in, reinterpret_cast<char*>(&i) + got, sizeof(i) - got);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) _exit(0);  // no more runs
      got += static_cast<size_t>(k);
    }
    slot.t = 0.0;
    slot.faulted = 0;
    slot.marker.active = 0;
    RunResult r;
    try {
      r = runs[i].body(&slot.t);
    } catch (const std::exception& e) {
      r.failed = true;
      r.failure_reason = e.what();
    } catch (...) {
      r.failed = true;
      r.failure_reason = "unknown exception";
    }
    const std::string payload = result_wire::encode(r);
    std::string msg;
    result_wire::put_u64(msg, i);
    result_wire::put_u64(msg, payload.size());
    msg += payload;
    if (!same_pipe(out, out_ino)) {
      slot.lost_descriptor = 1;
      _exit(kChildLostPipeExit);
    }
    if (!write_fully(out, msg.data(), msg.size())) _exit(kChildLostPipeExit);
  }
}

// A pool of `jobs` worker processes, each running one run after another (as a worker
// thread would: the cost of a fork is paid once per worker, not per run). A worker that
// dies takes only its current run with it and is replaced.
class WorkerPool {
 public:
  WorkerPool(const std::vector<IsolatedRun>& runs, const IsolationOptions& options,
             ChildSlot* slots, unsigned jobs, std::vector<IsolatedResult>& results)
      : runs_(runs),
        options_(options),
        slots_(slots),
        results_(results),
        workers_(jobs),
        timeout_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(options.timeout_s))) {}

  // Runs everything (or until interrupted), then closes the workers' inputs and reaps them.
  void run() {
    for (;;) {
      hand_out();
      bool any_busy = false;
      for (const auto& wk : workers_) any_busy = any_busy || wk.busy;
      if (!any_busy && (next_ >= runs_.size() || g_interrupt)) break;
      if (g_interrupt) {
        for (auto& wk : workers_) {
          if (wk.pid > 0 && !wk.killed) kill(wk.pid, SIGKILL);
          wk.killed = true;
        }
      }
      wait_for_event();
      for (size_t w = 0; w < workers_.size(); ++w) read_results(w);
      check_deadlines();
      reap_exited();
    }
    reap_all();
  }

  // How many runs were handed out (or failed to start).
  size_t started() const { return next_; }

 private:
  void done(size_t i, RunResult r) {
    results_[i].result = std::move(r);
    if (options_.on_done) options_.on_done(i, results_[i].result);
  }

  void fail_now(size_t i, const std::string& why) {
    RunResult r;
    r.failed = true;
    r.failure_reason = why;
    done(i, r);
  }

  // Starts worker `w`; false (errno set) when a pipe or the fork failed.
  bool spawn(size_t w) {
    int to[2], from[2];
    if (pipe2(to, O_CLOEXEC) != 0) return false;
    if (pipe2(from, O_CLOEXEC) != 0) {
      ::close(to[0]);
      ::close(to[1]);
      return false;
    }
    std::memset(&slots_[w], 0, sizeof(ChildSlot));
    const pid_t pid = fork();
    if (pid < 0) {
      for (int fd : {to[0], to[1], from[0], from[1]}) ::close(fd);
      return false;
    }
    if (pid == 0) {
      for (const auto& o : workers_) {  // the other workers' pipes are not ours
        if (o.to >= 0) ::close(o.to);
        if (o.from >= 0) ::close(o.from);
      }
      ::close(to[1]);
      ::close(from[0]);
      child_setup(&slots_[w]);
      worker_main(runs_, slots_[w], to[0], from[1]);
    }
    ::close(to[0]);
    ::close(from[1]);
    Worker& wk = workers_[w];
    wk = Worker{};
    wk.pid = pid;
    wk.to = to[1];
    wk.from = from[0];
    return true;
  }

  // Hands out runs to idle workers (starting workers as needed).
  void hand_out() {
    for (size_t w = 0; w < workers_.size() && !g_interrupt; ++w) {
      Worker& wk = workers_[w];
      if (wk.busy || next_ >= runs_.size()) continue;
      if (wk.pid < 0 && !spawn(w)) {
        fail_now(next_++, std::string("cannot start a run process: ") + std::strerror(errno));
        continue;
      }
      const uint64_t i = next_++;
      if (!write_fully(wk.to, reinterpret_cast<const char*>(&i), sizeof(i))) {
        fail_now(i, "cannot hand the run to its process");
        continue;
      }
      wk.busy = true;
      wk.index = i;
      wk.timed_out = false;
      wk.deadline = options_.timeout_s > 0.0 ? Clock::now() + timeout_ : Clock::time_point::max();
    }
  }

  // Waits for a result, an exit or a deadline.
  void wait_for_event() {
    std::vector<pollfd> pfds;
    auto wake = Clock::time_point::max();
    for (const auto& wk : workers_) {
      if (wk.pid < 0) continue;
      if (wk.from >= 0) pfds.push_back({wk.from, POLLIN, 0});
      if (wk.busy) wake = std::min(wake, wk.timed_out ? wk.kill_at : wk.deadline);
    }
    int wait_ms = g_interrupt ? 5 : 1000;
    if (wake != Clock::time_point::max()) {
      const auto ms =
          std::chrono::duration_cast<std::chrono::milliseconds>(wake - Clock::now()).count();
      wait_ms = static_cast<int>(std::clamp<int64_t>(ms + 1, 0, wait_ms));
    }
    poll(pfds.data(), pfds.size(), wait_ms);
  }

  // Reads what the worker has written and takes its complete messages: index, length, payload.
  void read_results(size_t w) {
    Worker& wk = workers_[w];
    if (wk.pid < 0 || wk.from < 0) return;
    char buf[4096];
    for (;;) {
      pollfd p{wk.from, POLLIN, 0};
      if (poll(&p, 1, 0) <= 0) break;
      const ssize_t k = ::read(wk.from, buf, sizeof(buf));
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) {
        ::close(wk.from);
        wk.from = -1;
        break;
      }
      wk.data.append(buf, static_cast<size_t>(k));
    }
    while (wk.data.size() >= 16) {
      uint64_t i = 0, len = 0;
      std::memcpy(&i, wk.data.data(), 8);
      std::memcpy(&len, wk.data.data() + 8, 8);
      if (wk.data.size() - 16 < len) break;
      const std::string payload = wk.data.substr(16, len);
      wk.data.erase(0, 16 + len);
      if (!wk.busy || i != wk.index || wk.timed_out) continue;
      wk.busy = false;
      RunResult r;
      try {
        r = result_wire::decode(payload);
        // Rows a failed close left behind (the run's result then says why).
        keep_telemetry(runs_[i], slots_[w], false);
      } catch (const std::exception&) {
        r = RunResult{};
        r.failed = true;
        r.failure_reason = "garbled result from the run process";
        finalise(runs_[i], slots_[w], r);
      }
      done(i, std::move(r));
    }
  }

  // A run past its deadline: SIGTERM (the child exits), and SIGKILL a second later for a child
  // whose plugin blocks or ignores SIGTERM; its telemetry rows are in the spool either way.
  void check_deadlines() {
    const auto now = Clock::now();
    for (auto& wk : workers_) {
      if (!wk.busy || wk.pid < 0) continue;
      if (!wk.timed_out && now >= wk.deadline) {
        wk.timed_out = true;
        kill(wk.pid, SIGTERM);
        wk.kill_at = now + std::chrono::seconds(1);
      } else if (wk.timed_out && !wk.killed && now >= wk.kill_at) {
        kill(wk.pid, SIGKILL);
        wk.killed = true;
      }
    }
  }

  // Workers that have exited: their current run failed (or was interrupted).
  void reap_exited() {
    for (size_t w = 0; w < workers_.size(); ++w) {
      Worker& wk = workers_[w];
      if (wk.pid < 0) continue;
      int status = 0;
      if (waitpid(wk.pid, &status, WNOHANG) != wk.pid) continue;
      if (wk.to >= 0) ::close(wk.to);
      if (wk.from >= 0) ::close(wk.from);
      if (wk.busy) fail_exited(w, status);
      wk = Worker{};
    }
  }

  // The run of worker `w`, which ended (exit status `status`) without giving its result.
  void fail_exited(size_t w, int status) {
    const Worker& wk = workers_[w];
    const ChildSlot& slot = slots_[w];
    const size_t i = wk.index;
    RunResult r;
    r.scenario = runs_[i].scenario;
    r.controller = runs_[i].controller;
    r.failed = true;
    r.sim_time_s = slot.t;
    if (g_interrupt && !wk.timed_out) {
      results_[i].interrupted = true;
      r.failure_reason = "interrupted " + at_time(slot);
    } else if (wk.timed_out) {
      char buf[64];
      std::snprintf(buf, sizeof(buf), "timeout after %g s ", options_.timeout_s);
      r.failure_reason = buf + at_time(slot);
      if (slot.marker.active) {
        r.failure_reason += " (in plugin " + cstr(slot.marker.plugin, sizeof(slot.marker.plugin)) +
                            " " + plugin_call(slot) + ")";
      }
      if (WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL && wk.killed) {
        r.failure_reason += ", SIGTERM blocked or ignored: killed by SIGKILL";
      }
    } else {
      r.failure_reason = death_reason(slot, status);
    }
    finalise(runs_[i], slots_[w], r);
    results_[i].died = !results_[i].interrupted;
    if (results_[i].interrupted) {
      results_[i].result = r;
    } else {
      done(i, std::move(r));
    }
  }

  // No more runs: close the workers' inputs, so they exit, and reap them.
  void reap_all() {
    for (auto& wk : workers_) {
      if (wk.pid < 0) continue;
      if (wk.to >= 0) ::close(wk.to);
      if (wk.from >= 0) ::close(wk.from);
      if (g_interrupt) kill(wk.pid, SIGKILL);
      int status = 0;
      while (waitpid(wk.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
  }

  const std::vector<IsolatedRun>& runs_;
  const IsolationOptions& options_;
  ChildSlot* slots_;
  std::vector<IsolatedResult>& results_;
  std::vector<Worker> workers_;
  const Clock::duration timeout_;
  size_t next_ = 0;
};

}  // namespace

std::vector<IsolatedResult> run_isolated(const std::vector<IsolatedRun>& runs,
                                         const IsolationOptions& options) {
  const size_t n = runs.size();
  std::vector<IsolatedResult> results(n);
  g_interrupt = 0;
  g_was_interrupted = false;
  if (n == 0) return results;
  const unsigned jobs = static_cast<unsigned>(std::min<size_t>(std::max(1u, options.jobs), n));
  const size_t bytes = sizeof(ChildSlot) * jobs;
  void* mem = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) throw std::runtime_error(std::string("mmap: ") + std::strerror(errno));
  auto* slots = static_cast<ChildSlot*>(mem);
  std::memset(mem, 0, bytes);

  struct sigaction sa {
  }, old_int{}, old_term{};
  sa.sa_handler = on_interrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, &old_int);
  sigaction(SIGTERM, &sa, &old_term);
  std::fflush(nullptr);  // nothing buffered in stdio is written twice

  WorkerPool pool(runs, options, slots, jobs, results);
  pool.run();
  if (g_interrupt) {
    g_was_interrupted = true;
    for (size_t i = 0; i < n; ++i) {
      if (i >= pool.started()) {
        results[i].interrupted = true;
        results[i].result.failed = true;
        results[i].result.failure_reason = "interrupted before it started";
      }
    }
  }
  sigaction(SIGINT, &old_int, nullptr);
  sigaction(SIGTERM, &old_term, nullptr);
  munmap(mem, bytes);
  return results;
}

}  // namespace usvsim
