#include "usvsim/telemetry.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace usvsim {

namespace fs = std::filesystem;

namespace {

// The process's shared spool (set_telemetry_spool); taken by one writer at a time.
std::atomic<TelemetrySpool*> g_spool{nullptr};

std::string errno_text(int e) {
  return std::string(std::strerror(e)) + " (errno " + std::to_string(e) + ")";
}

// Writes all of `text` to fd; errno of the failure, or 0.
int write_fd(int fd, const std::string& text) {
  const char* p = text.data();
  size_t n = text.size();
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) return errno;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return 0;
}

// Writes `text` into `file` as it is (a device, a FIFO): open with O_TRUNC, write, close.
void write_in_place(const fs::path& file, const std::string& text) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + file.string() + ": " + errno_text(errno));
  if (const int e = write_fd(fd, text); e != 0) {
    ::close(fd);
    throw std::runtime_error("cannot write " + file.string() + ": " + errno_text(e));
  }
  if (::close(fd) != 0) {
    throw std::runtime_error("cannot close " + file.string() + ": " + errno_text(errno));
  }
}

}  // namespace

void write_file_checked(const fs::path& file, const std::string& text) {
  if (file.empty()) throw std::runtime_error("cannot write a file with an empty name");
  struct stat st {};
  const bool exists = ::lstat(file.c_str(), &st) == 0;
  if (exists && !S_ISREG(st.st_mode)) return write_in_place(file, text);
  // A temporary file beside it, renamed over it once complete.
  static std::atomic<unsigned> serial{0};
  const fs::path tmp =
      file.parent_path() / ("." + file.filename().string() + ".tmp." + std::to_string(::getpid()) +
                            "." + std::to_string(serial.fetch_add(1)));
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + file.string() + ": " + errno_text(errno));
  auto fail = [&](const char* what, int e) {
    ::unlink(tmp.c_str());
    throw std::runtime_error(std::string(what) + file.string() + ": " + errno_text(e));
  };
  if (exists) (void)::fchmod(fd, st.st_mode & 07777);  // the mode the file had
  if (const int e = write_fd(fd, text); e != 0) {
    ::close(fd);
    fail("cannot write ", e);
  }
  if (::close(fd) != 0) fail("cannot close ", errno);
  if (::rename(tmp.c_str(), file.c_str()) != 0) fail("cannot write ", errno);
}

void set_telemetry_spool(TelemetrySpool* spool) { g_spool.store(spool); }

bool recover_telemetry(TelemetrySpool& spool, const fs::path& file) noexcept {
  if (spool.in_use == 0) return false;
  const uint64_t base = spool.base, end = spool.end;
  spool.in_use = 0;
  if (base > end || end - base > TelemetrySpool::kCapacity) return false;  // overwritten
  const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return false;
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode)) {
    const char* p = spool.data;
    size_t n = static_cast<size_t>(end - base);
    auto off = static_cast<off_t>(base);
    while (n > 0) {
      const ssize_t w = ::pwrite(fd, p, n, off);
      if (w < 0 && errno == EINTR) continue;
      if (w <= 0) break;
      p += w;
      n -= static_cast<size_t>(w);
      off += w;
    }
    // Past `end` there can only be a row a dying writer was part-way through.
    if (n == 0 && ::ftruncate(fd, static_cast<off_t>(end)) != 0) {
      // the rows are in; a partial last line is cut by the caller's fallback, if at all
    }
  }
  ::close(fd);
  return true;
}

TelemetryWriter::~TelemetryWriter() { close_quietly(); }

void TelemetryWriter::write_all(const char* data, size_t n) {
  // A regular file is written at the spool's offsets (pwrite): a retried flush or a flush after
  // someone moved the file position writes each row once, where it belongs.
  const bool positioned = spool_ != nullptr;
  auto off = positioned ? static_cast<off_t>(spool_->base) : off_t{0};
  while (n > 0) {
    const ssize_t w = regular_ ? ::pwrite(fd_, data, n, off) : ::write(fd_, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write telemetry file " + file_.string() + ": " +
                               errno_text(errno));
    }
    data += w;
    n -= static_cast<size_t>(w);
    off += w;
  }
}

void TelemetryWriter::check_descriptor() {
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && st.st_dev == dev_ && st.st_ino == ino_) return;
  if (spool_ != nullptr) spool_->lost_descriptor = 1;
  lost_ = true;
  throw std::runtime_error("cannot write telemetry file " + file_.string() + ": descriptor " +
                           std::to_string(fd_) +
                           " was closed or reused by other code in this process (a plugin "
                           "closed the host's descriptors)");
}

std::string csv_field(const std::string& v) {
  if (v.find_first_of(",\"\r\n") == std::string::npos) return v;
  std::string q = "\"";
  for (const char c : v) {
    q += c;
    if (c == '"') q += '"';
  }
  return q + '"';
}

void TelemetryWriter::open(const fs::path& file, const std::vector<std::string>& columns) {
  close();
  file_ = file;
  lost_ = false;
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot write telemetry file " + file.string() + ": " +
                             errno_text(errno));
  }
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    const int e = errno;
    close_quietly();
    throw std::runtime_error("cannot write telemetry file " + file.string() + ": " + errno_text(e));
  }
  dev_ = st.st_dev;
  ino_ = st.st_ino;
  regular_ = S_ISREG(st.st_mode);
  n_ = columns.size();
  // A value takes at most 24 characters in %.9g ("-1.23456789e-308") plus a separator.
  line_.resize(n_ * 32 + 1);
  std::string header;
  for (size_t i = 0; i < n_; ++i) {
    header += csv_field(columns[i]);
    header += i + 1 < n_ ? ',' : '\n';
  }
  try {
    write_all(header.data(), header.size());
  } catch (...) {
    close_quietly();
    throw;
  }
  TelemetrySpool* shared = g_spool.load();
  shared_ = shared != nullptr && shared->in_use == 0;
  if (shared_) {
    spool_ = shared;
  } else {
    if (!own_) own_ = std::make_unique<TelemetrySpool>();
    spool_ = own_.get();
  }
  spool_->lost_descriptor = 0;
  spool_->base = header.size();
  spool_->end = header.size();
  std::atomic_signal_fence(std::memory_order_seq_cst);
  spool_->in_use = 1;
}

void TelemetryWriter::row(const double* values) {
  if (fd_ < 0) return;
  // std::to_chars with 9 significant digits: the same text as printf("%.9g") at a
  // fraction of the cost (telemetry formatting was ~15% of a calm open-loop run).
  char* line = line_.data();
  const size_t cap = line_.size();
  size_t pos = 0;
  for (size_t i = 0; i < n_; ++i) {
    const double v = values[i] == 0.0 ? 0.0 : values[i];  // no "-0"
    const auto r = std::to_chars(line + pos, line + cap, v, std::chars_format::general, 9);
    pos = static_cast<size_t>(r.ptr - line);
    line[pos++] = i + 1 < n_ ? ',' : '\n';
  }
  if (spool_->end - spool_->base + pos > TelemetrySpool::kCapacity) flush();
  const uint64_t end = spool_->end;
  std::memcpy(spool_->data + (end - spool_->base), line, pos);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  spool_->end = end + pos;  // the line is committed only now
}

void TelemetryWriter::flush() {
  if (fd_ < 0 || spool_ == nullptr) return;
  const uint64_t end = spool_->end;
  if (end == spool_->base) return;
  check_descriptor();
  write_all(spool_->data, static_cast<size_t>(end - spool_->base));  // on error the rows stay
  std::atomic_signal_fence(std::memory_order_seq_cst);
  spool_->base = end;
}

void TelemetryWriter::release() noexcept {
  if (spool_ == nullptr) return;
  // Rows that could not be written stay in a shared spool for the supervisor.
  if (!shared_ || spool_->end == spool_->base) spool_->in_use = 0;
  spool_ = nullptr;
  shared_ = false;
}

void TelemetryWriter::close() {
  if (fd_ < 0) return;
  try {
    flush();
    check_descriptor();  // never close a descriptor that is no longer ours
  } catch (...) {
    close_quietly();
    throw;
  }
  release();
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw std::runtime_error("cannot close telemetry file " + file_.string() + ": " +
                             errno_text(errno));
  }
}

void TelemetryWriter::close_quietly() noexcept {
  if (fd_ < 0) return;
  if (!lost_) {
    try {
      flush();
    } catch (...) {
    }
  }
  release();
  if (!lost_) ::close(fd_);
  fd_ = -1;
}

}  // namespace usvsim
