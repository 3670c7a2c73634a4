// Range checks of CLI values, one set of messages for every command ("run: --duration must be
// a finite number of seconds > 0 (got inf)"). Each prints its message to stderr and returns
// false when the value is refused; the command then exits 2 (bad input).
#pragma once

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace usvsim::cli {

// The longest simulated time a run may cover: the bound of a scenario's simulation.duration.
inline constexpr double kMaxSimulatedSeconds = 86400.0;

// A simulated duration (--duration of run, bench and render, --video-duration): in
// (0, kMaxSimulatedSeconds], as simulation.duration is.
inline bool check_seconds_positive(const char* cmd, const char* opt, double v) {
  if (std::isfinite(v) && v > 0.0 && v <= kMaxSimulatedSeconds) return true;
  std::fprintf(stderr, "%s: %s must be a finite number of seconds in (0, %g] (got %g)\n", cmd, opt,
               kMaxSimulatedSeconds, v);
  return false;
}

inline bool check_seconds_non_negative(const char* cmd, const char* opt, double v) {
  if (std::isfinite(v) && v >= 0.0) return true;
  std::fprintf(stderr, "%s: %s must be a finite number of seconds >= 0 (got %g)\n", cmd, opt, v);
  return false;
}

// A positive finite quantity in `unit` ("m", "m/s").
inline bool check_positive(const char* cmd, const char* opt, double v, const char* unit) {
  if (std::isfinite(v) && v > 0.0) return true;
  std::fprintf(stderr, "%s: %s must be a finite number of %s > 0 (got %g)\n", cmd, opt, unit, v);
  return false;
}

inline bool check_number_in(const char* cmd, const char* opt, double v, double lo, double hi,
                            const char* unit) {
  if (std::isfinite(v) && v >= lo && v <= hi) return true;
  std::fprintf(stderr, "%s: %s must be a finite number in [%g, %g] (%s) (got %g)\n", cmd, opt, lo,
               hi, unit, v);
  return false;
}

inline bool check_integer_in(const char* cmd, const char* opt, int64_t v, int64_t lo, int64_t hi) {
  if (v >= lo && v <= hi) return true;
  std::fprintf(stderr, "%s: %s must be an integer in [%lld, %lld] (got %lld)\n", cmd, opt,
               static_cast<long long>(lo), static_cast<long long>(hi), static_cast<long long>(v));
  return false;
}

inline bool check_integer_at_least(const char* cmd, const char* opt, int64_t v, int64_t lo) {
  if (v >= lo) return true;
  std::fprintf(stderr, "%s: %s must be an integer >= %lld (got %lld)\n", cmd, opt,
               static_cast<long long>(lo), static_cast<long long>(v));
  return false;
}

inline bool check_seed(const char* cmd, int64_t v) {
  if (v >= 0) return true;
  std::fprintf(stderr, "%s: --seed must be an integer >= 0 (got %lld)\n", cmd,
               static_cast<long long>(v));
  return false;
}

// The text of --seed, checked before CLI11 converts it (its conversion saturates an integer
// beyond 2^63 - 1 and takes 1e23 through a float): decimal digits only, at most 2^63 - 1.
// Attach with ->check(seed_text()); a refused value is a usage error (exit 2).
inline CLI::Validator seed_text() {
  return CLI::Validator(
      [](std::string& s) -> std::string {
        constexpr auto kMax = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
        std::uint64_t v = 0;
        bool ok = !s.empty() && s.size() <= 19;
        for (const char c : s) {
          if (!ok) break;
          if (c < '0' || c > '9')
            ok = false;
          else
            v = 10 * v + static_cast<std::uint64_t>(c - '0');
        }
        if (ok && v <= kMax) return {};
        return "must be an integer in [0, 9223372036854775807] (got '" + s + "')";
      },
      "INT in [0, 2^63-1]");
}

inline bool check_not_empty(const char* cmd, const char* opt, const std::string& v) {
  if (!v.empty()) return true;
  std::fprintf(stderr, "%s: %s must not be empty\n", cmd, opt);
  return false;
}

// Flushes standard output. When what was printed could not be written (now or by an earlier
// printf: a full disk, a closed descriptor), prints "usvsim CMD: error: cannot write standard
// output: REASON" (once a process) and returns false; the command then exits 1, the code of
// every output error. `error`: the errno of a failed write the caller saw, if any.
inline bool flush_stdout(const std::string& cmd, int error = 0) {
  static bool reported = false;
  errno = 0;
  const bool ok = std::fflush(stdout) == 0 && std::ferror(stdout) == 0 && error == 0;
  if (ok) return true;
  const int e = error != 0 ? error : errno;
  if (!reported) {
    std::fprintf(stderr, "usvsim%s%s: error: cannot write standard output: %s\n",
                 cmd.empty() ? "" : " ", cmd.c_str(), e != 0 ? std::strerror(e) : "write error");
  }
  reported = true;
  return false;
}

}  // namespace usvsim::cli
