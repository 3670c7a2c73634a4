// The plugin listing (list_plugins): each library found on the search path is opened in a
// child process, so that a library that crashes, exits or hangs while loading fails its own entry.
#include "plugin_host_internal.hpp"
#include "usvsim/outside_text.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <system_error>

namespace usvsim {

namespace fs = std::filesystem;
using namespace plugin_detail;  // kPrefix, kSuffix, Library, open_library (internal header)

namespace {

void write_all(int fd, const std::string& msg) {
  for (size_t off = 0; off < msg.size();) {
    const ssize_t w = ::write(fd, msg.data() + off, msg.size() - off);
    if (w <= 0) break;
    off += static_cast<size_t>(w);
  }
}

// The probe's child: opens the library, sends "1\0ABI\0NAME\0DESCRIPTION" or "0\0ERROR" to fd.
[[noreturn]] void probe_child(const fs::path& p, int fd) {
  // The library dies of its own signal, so the parent names the real cause (a sanitizer's
  // handler, inherited from the parent, would turn a SIGSEGV into its own abort).
  for (int sig : {SIGSEGV, SIGBUS, SIGFPE, SIGILL}) std::signal(sig, SIG_DFL);
  std::string msg;
  try {
    Library lib;
    open_library(p, lib);
    msg = std::string("1") + '\0' + std::to_string(lib.desc->abi_version) + '\0' +
          (lib.desc->name != nullptr ? lib.desc->name : "") + '\0' +
          (lib.desc->description != nullptr ? lib.desc->description : "");
    write_all(fd, msg);  // before the library is closed (its destructors could crash too)
    ::_exit(0);
  } catch (const std::exception& e) {
    msg = std::string("0") + '\0' + e.what();
  }
  write_all(fd, msg);
  ::_exit(0);
}

// The child's reply (or how it ended without one) into info.
void read_probe_reply(const fs::path& p, const std::string& msg, bool timed_out, int status,
                      int timeout_ms, PluginInfo& info) {
  std::vector<std::string> parts;
  for (size_t a = 0; a <= msg.size();) {
    size_t b = msg.find('\0', a);
    if (b == std::string::npos) b = msg.size();
    parts.push_back(msg.substr(a, b - a));
    a = b + 1;
  }
  if (!msg.empty() && parts[0] == "1" && parts.size() == 4) {
    info.abi_version = static_cast<uint32_t>(std::strtoul(parts[1].c_str(), nullptr, 10));
    if (!parts[2].empty()) info.name = parts[2];
    info.description = clean_line(parts[3]);
    info.compatible = true;
  } else if (!msg.empty() && parts[0] == "0" && parts.size() >= 2) {
    info.error = clean_line(parts[1]);
  } else if (timed_out) {
    info.error = "'" + p.string() + "' did not finish loading within " +
                 std::to_string(timeout_ms / 1000) + " s (killed)";
  } else if (WIFSIGNALED(status)) {
    const char* abbrev = sigabbrev_np(WTERMSIG(status));
    info.error = "'" + p.string() + "' crashed while loading: " +
                 (abbrev != nullptr ? std::string("SIG") + abbrev
                                    : "signal " + std::to_string(WTERMSIG(status))) +
                 " in dlopen";
  } else {
    info.error = "'" + p.string() + "' ended the process while loading (exit status " +
                 std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")";
  }
}

// Opens the library in a child process (fork) and reads its descriptor there: a library whose
// constructor crashes, exits or hangs inside dlopen() fails its own entry, not the listing.
void probe_in_child(const fs::path& p, PluginInfo& info) {
  constexpr int kTimeoutMs = 10000;  // dlopen and a descriptor read take milliseconds
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) {
    info.error = std::string("cannot probe the library: pipe: ") + std::strerror(errno);
    return;
  }
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    info.error = std::string("cannot probe the library: fork: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return;
  }
  if (pid == 0) {
    ::close(fds[0]);
    probe_child(p, fds[1]);
  }
  ::close(fds[1]);
  std::string msg;
  bool timed_out = false;
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    const auto left = kTimeoutMs - std::chrono::duration_cast<std::chrono::milliseconds>(
                                       std::chrono::steady_clock::now() - t0)
                                       .count();
    if (left <= 0) {
      timed_out = true;
      break;
    }
    pollfd pfd{fds[0], POLLIN, 0};
    const int pr = ::poll(&pfd, 1, static_cast<int>(left));
    if (pr < 0 && errno == EINTR) continue;
    if (pr <= 0) {
      timed_out = pr == 0;
      break;
    }
    char buf[4096];
    const ssize_t r = ::read(fds[0], buf, sizeof(buf));
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) break;
    msg.append(buf, static_cast<size_t>(r));
  }
  ::close(fds[0]);
  if (timed_out) ::kill(pid, SIGKILL);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  read_probe_reply(p, msg, timed_out, status, kTimeoutMs, info);
}

}  // namespace

PluginInfo probe_plugin(const fs::path& library) {
  PluginInfo info;
  info.path = library;
  probe_in_child(library, info);
  return info;
}

std::vector<PluginInfo> list_plugins() {
  std::vector<PluginInfo> found;
  std::vector<std::string> seen_files;
  std::vector<fs::path> seen_dirs;
  for (const fs::path& dir : plugin_search_path()) {
    std::error_code ec;
    if (!fs::is_directory(dir, ec)) continue;
    const fs::path canon = fs::weakly_canonical(dir, ec);
    if (std::find(seen_dirs.begin(), seen_dirs.end(), canon) != seen_dirs.end()) continue;
    seen_dirs.push_back(canon);
    std::vector<fs::path> files;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
      const std::string fname = entry.path().filename().string();
      if (fname.size() > std::strlen(kPrefix) + std::strlen(kSuffix) &&
          fname.rfind(kPrefix, 0) == 0 &&
          fname.compare(fname.size() - std::strlen(kSuffix), std::strlen(kSuffix), kSuffix) == 0 &&
          entry.is_regular_file(ec)) {
        files.push_back(entry.path());
      }
    }
    std::sort(files.begin(), files.end());
    for (const fs::path& p : files) {
      PluginInfo info = probe_plugin(p);
      const std::string fname = p.filename().string();
      info.shadowed = std::find(seen_files.begin(), seen_files.end(), fname) != seen_files.end();
      seen_files.push_back(fname);
      // The descriptor's name when the probe read one, else the file's.
      if (info.name.empty()) {
        info.name = fname.substr(std::strlen(kPrefix),
                                 fname.size() - std::strlen(kPrefix) - std::strlen(kSuffix));
      }
      found.push_back(std::move(info));
    }
  }
  return found;
}

}  // namespace usvsim
