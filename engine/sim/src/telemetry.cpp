#include "usvsim/telemetry.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace usvsim {

namespace {

// Open writers, for flush_all_from_signal(). A fixed table of lock-free atomics: readable
// from a signal handler. More writers than slots are simply not flushed from a signal.
constexpr int kSlots = 64;
std::atomic<TelemetryWriter*> g_writers[kSlots];

constexpr size_t kBufferSize = size_t{1} << 16;

std::string errno_text(int e) {
  return std::string(std::strerror(e)) + " (errno " + std::to_string(e) + ")";
}

}  // namespace

void write_file_checked(const std::filesystem::path& file, const std::string& text) {
  if (file.empty()) throw std::runtime_error("cannot write a file with an empty name");
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw std::runtime_error("cannot write " + file.string() + ": " + errno_text(errno));
  const char* p = text.data();
  size_t n = text.size();
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w < 0) {
      const int e = errno;
      ::close(fd);
      throw std::runtime_error("cannot write " + file.string() + ": " + errno_text(e));
    }
    p += w;
    n -= static_cast<size_t>(w);
  }
  if (::close(fd) != 0) {
    throw std::runtime_error("cannot close " + file.string() + ": " + errno_text(errno));
  }
}

TelemetryWriter::~TelemetryWriter() { close_quietly(); }

void TelemetryWriter::write_all(const char* data, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd_, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error("cannot write telemetry file " + file_.string() + ": " +
                               errno_text(errno));
    }
    data += w;
    n -= static_cast<size_t>(w);
  }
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

void TelemetryWriter::open(const std::filesystem::path& file,
                           const std::vector<std::string>& columns) {
  close();
  file_ = file;
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) {
    throw std::runtime_error("cannot write telemetry file " + file.string() + ": " +
                             errno_text(errno));
  }
  n_ = columns.size();
  buffer_.resize(kBufferSize);
  // A value takes at most 24 characters in %.9g ("-1.23456789e-308") plus a separator.
  line_.resize(n_ * 32 + 1);
  used_ = 0;
  std::string header;
  for (size_t i = 0; i < n_; ++i) {
    header += csv_field(columns[i]);
    header += i + 1 < n_ ? ',' : '\n';
  }
  write_all(header.data(), header.size());
  for (int i = 0; i < kSlots; ++i) {
    TelemetryWriter* expected = nullptr;
    if (g_writers[i].compare_exchange_strong(expected, this)) {
      slot_ = i;
      break;
    }
  }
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
  if (used_ + pos > buffer_.size()) flush();
  std::memcpy(buffer_.data() + used_, line, pos);
  std::atomic_signal_fence(std::memory_order_seq_cst);
  used_ = used_ + pos;  // the line is committed only now
}

void TelemetryWriter::flush() {
  if (fd_ < 0 || used_ == 0) return;
  flushing_ = 1;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  try {
    write_all(buffer_.data(), used_);
  } catch (...) {
    used_ = 0;
    flushing_ = 0;
    throw;
  }
  used_ = 0;
  std::atomic_signal_fence(std::memory_order_seq_cst);
  flushing_ = 0;
}

void TelemetryWriter::close() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (...) {
    close_quietly();
    throw;
  }
  if (slot_ >= 0) g_writers[slot_].store(nullptr);
  slot_ = -1;
  const int fd = fd_;
  fd_ = -1;
  if (::close(fd) != 0) {
    throw std::runtime_error("cannot close telemetry file " + file_.string() + ": " +
                             errno_text(errno));
  }
}

void TelemetryWriter::close_quietly() noexcept {
  if (fd_ < 0) return;
  if (slot_ >= 0) g_writers[slot_].store(nullptr);
  slot_ = -1;
  if (used_ > 0 && !flushing_) {
    try {
      write_all(buffer_.data(), used_);
    } catch (...) {
    }
    used_ = 0;
  }
  ::close(fd_);
  fd_ = -1;
}

void TelemetryWriter::flush_all_from_signal() noexcept {
  for (auto& slot : g_writers) {
    TelemetryWriter* w = slot.load();
    if (w == nullptr || w->fd_ < 0 || w->flushing_) continue;
    w->flushing_ = 1;
    const char* p = w->buffer_.data();
    size_t n = w->used_;
    while (n > 0) {
      const ssize_t k = ::write(w->fd_, p, n);
      if (k < 0 && errno == EINTR) continue;
      if (k <= 0) break;
      p += k;
      n -= static_cast<size_t>(k);
    }
    w->used_ = 0;
    w->flushing_ = 0;
  }
}

}  // namespace usvsim
