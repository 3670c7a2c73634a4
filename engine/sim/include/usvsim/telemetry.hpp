// Telemetry CSV: one header row with units in brackets, one row per sample, written as the
// run goes. Rows are formatted into a buffer that only ever holds complete lines and is
// written with write(2) when full, so the file always ends on a line boundary; a run that
// fails keeps every row recorded up to the failure (in a supervised child process,
// flush_all_from_signal() writes the buffered rows when the child crashes or is stopped).
// Every write and the close are checked: an I/O error throws naming the file and errno.
#pragma once

#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

namespace usvsim {

// Writes `text` to `file` (created or truncated) and closes it, checking every write and the
// close; throws std::runtime_error naming the file and errno on failure.
void write_file_checked(const std::filesystem::path& file, const std::string& text);

// A text field of a CSV row (RFC 4180): quoted, with quotes doubled, when it holds a comma, a
// quote or a line break; as it is otherwise. Used for every name written to a CSV file (case,
// controller and diagnostic names, telemetry column headers).
std::string csv_field(const std::string& v);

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
  // Writes the buffered rows. Throws on a write error.
  void flush();
  // Flushes and closes; throws on a write or close error (the destructor closes silently).
  void close();

  // Async-signal-safe: writes the buffered complete rows of every open writer of this
  // process (for a crash handler or atexit in a supervised child). Never throws.
  static void flush_all_from_signal() noexcept;

 private:
  void write_all(const char* data, size_t n);  // throws with the file name and errno
  void close_quietly() noexcept;

  int fd_ = -1;
  std::filesystem::path file_;
  size_t n_ = 0;
  std::vector<char> buffer_;  // complete lines only
  std::vector<char> line_;    // one row being formatted
  volatile size_t used_ = 0;  // bytes of buffer_ holding complete lines
  volatile sig_atomic_t flushing_ = 0;
  int slot_ = -1;  // index in the signal-flush registry
};

}  // namespace usvsim
