// Telemetry CSV: one header row with units in brackets, one row per sample, written as the
// run goes. Rows are formatted into a spool that only ever holds complete lines and is
// written with write(2) when full, so the file always ends on a line boundary. Every write and
// the close are checked: an I/O error throws naming the file and errno.
//
// A run in a supervised child process (usvsim/isolation.hpp) keeps its spool in memory shared
// with the supervisor (set_telemetry_spool): whatever ends the child (a fatal signal whose
// handler a plugin replaced, SIGKILL after a blocked SIGTERM, exit(), closed descriptors), the
// rows recorded up to then are still in that memory, and the supervisor writes them into the
// file (recover_telemetry). The row path is the same either way: no syscall, no allocation.
#pragma once

#include <csignal>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace usvsim {

// Writes `text` to `file` and closes it, checking every write and the close; throws
// std::runtime_error naming the file and errno on failure. A regular file (or a new one) is
// written to a temporary file in the same folder and renamed over `file`, so that a failed
// write (ENOSPC) leaves the previous content, or no file, never a truncated one. Anything else
// (a symbolic link, a device, a FIFO) is written through in place, as open(2) finds it.
void write_file_checked(const std::filesystem::path& file, const std::string& text);

// A text field of a CSV row (RFC 4180): quoted, with quotes doubled, when it holds a comma, a
// quote or a line break; as it is otherwise. Used for every name written to a CSV file (case,
// controller and diagnostic names, telemetry column headers).
std::string csv_field(const std::string& v);

// The rows of a TelemetryWriter not yet in its file, and where in the file they go. Rows are
// committed by advancing `end` (one aligned 64-bit store) after their bytes are in `data`; a
// flush writes data[0, end - base) at file offset `base` and then sets base = end. So at any
// instant the file holds every committed row once bytes [base, end) are written at `base` and
// the file is cut at `end`, which is what recover_telemetry does.
struct TelemetrySpool {
  static constexpr size_t kCapacity = size_t{1} << 16;
  volatile sig_atomic_t in_use;           // a writer holds it
  volatile sig_atomic_t lost_descriptor;  // its writer found the file descriptor closed/replaced
  volatile uint64_t base;                 // file offset of data[0]
  volatile uint64_t end;                  // file offset after the last committed row
  char data[kCapacity];
};

// The spool the next TelemetryWriter::open() of this process uses, when no other writer holds
// it (later writers use a private one); null: every writer uses a private one. For a supervised
// child, which passes memory shared with its supervisor.
void set_telemetry_spool(TelemetrySpool* spool);

// For the supervisor, once the process that held `spool` is gone (or between its runs): when a
// writer still held it, writes its committed rows into `file` at their offset and cuts the file
// after them (a file that is not a regular file is left as it is). Then frees the spool. Returns
// false when there was nothing to recover or the spool is inconsistent (then the caller can
// still cut the file back to its last complete line). Never throws.
bool recover_telemetry(TelemetrySpool& spool, const std::filesystem::path& file) noexcept;

class TelemetryWriter {
 public:
  TelemetryWriter() = default;
  TelemetryWriter(const TelemetryWriter&) = delete;
  TelemetryWriter& operator=(const TelemetryWriter&) = delete;
  ~TelemetryWriter();

  // Opens the file and writes the header ("name[unit]" columns, each through csv_field).
  // Throws on I/O failure.
  void open(const std::filesystem::path& file, const std::vector<std::string>& columns);
  [[nodiscard]] bool is_open() const { return fd_ >= 0; }
  [[nodiscard]] size_t columns() const { return n_; }
  // Appends one row; `values` must have columns() entries. %.9g keeps the telemetry
  // faithful to double precision where it matters (positions to < 1 um at 1 km).
  // Throws on a write error. Does not allocate.
  void row(const double* values);
  // Writes the spooled rows. Throws on a write error, or when the file's descriptor was
  // closed or now refers to another file (a plugin closed the host's descriptors); the rows
  // then stay in the spool for the supervisor.
  void flush();
  // Flushes and closes; throws on a write or close error (the destructor closes silently).
  void close();

 private:
  void write_all(const char* data, size_t n);  // throws with the file name and errno
  void check_descriptor();                     // throws when fd_ is no longer the file
  void release() noexcept;                     // gives the spool back, when it is empty
  void close_quietly() noexcept;

  int fd_ = -1;
  std::filesystem::path file_;
  size_t n_ = 0;
  TelemetrySpool* spool_ = nullptr;      // shared_ or own_
  std::unique_ptr<TelemetrySpool> own_;  // the private spool, when the shared one is taken
  bool shared_ = false;                  // spool_ is the process's shared spool
  uint64_t dev_ = 0, ino_ = 0;           // the file fd_ was opened on
  bool regular_ = false;                 // a regular file: written with pwrite at offsets
  bool lost_ = false;                    // fd_ was closed or reused by other code
  std::vector<char> line_;               // one row being formatted
};

}  // namespace usvsim
