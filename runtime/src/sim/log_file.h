// The file layer under the CSV and MAT log writers (internal to sim/).
//
// LogFile: a regular file created for a log, written only through checked
// pwrite(2) calls at known offsets. A failed append is cut back (to its size
// before, or to the whole rows that made it), so the file always ends after
// a whole row; the error keeps the path and the OS reason.
//
// StreamingLogWriter: rows are formatted into a buffer of whole rows and
// written out when the buffer is full, on flush() and on close(), so a kill
// at any moment leaves whole rows only (a short write keeps the whole rows
// that reached the file and cuts the rest) and memory stays bounded whatever the
// run's length. After each write-out the format may update its header
// (commit()). A mutex guards buffer and file, so a watchdog thread may call
// flushCompleteRows() while the owner is still logging.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "chitin/sim/log_writer.h"

namespace chitin::sim {

class LogFile {
 public:
  /// Creates `path` (O_EXCL unless force). Refuses anything but a regular
  /// file: a symlink, a device, a FIFO or a folder at `path` is an error.
  LogFile(const std::string& path, bool force);
  ~LogFile();
  LogFile(const LogFile&) = delete;
  LogFile& operator=(const LogFile&) = delete;

  /// Writes at the end. On failure sets error() and returns false; without
  /// `written` the file is truncated back, with it the bytes that did reach
  /// the file are left for the caller to keep (truncateTo) and counted there.
  bool append(const void* data, std::size_t bytes, std::size_t* written = nullptr);
  /// Overwrites bytes inside the file (a header). False with error() on failure.
  bool writeAt(std::uint64_t offset, const void* data, std::size_t bytes);
  /// fsync and close; false with error() on failure. Idempotent.
  bool close();
  /// Cuts the file back to `size` bytes (undoing an append).
  void truncateTo(std::uint64_t size);
  /// Removes the file (used when its first write already failed).
  void discard();

  std::uint64_t size() const { return size_; }
  const std::string& error() const { return error_; }
  void setError(std::string message) { error_ = std::move(message); }

 private:
  bool fail(const char* what);
  std::string path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  std::string error_;
};

class StreamingLogWriter : public LogWriter {
 public:
  ~StreamingLogWriter() override;

  void writeRow(const double* values) override;
  void flush() override;
  bool flushCompleteRows() noexcept override;
  void close() override;
  bool failed() const override;
  const std::vector<LogColumn>& columns() const override { return columns_; }
  std::size_t rowCount() const override;
  const std::string& path() const override { return path_; }

 protected:
  /// `max_row_bytes`: the most formatRow() writes for one row.
  StreamingLogWriter(const std::string& path, const std::vector<LogColumn>& columns, bool force,
                     std::size_t max_row_bytes);
  /// Writes the format's opening bytes (a header); throws LogError on failure
  /// and removes the file. Call once from the derived constructor.
  void start(const std::vector<char>& prologue);
  /// Formats one row at `out` and returns its end. Must not allocate.
  virtual char* formatRow(const double* values, char* out) const = 0;
  /// Of `bytes` formatted rows at `data`, the bytes of the whole rows, their
  /// number in `rows` (what a short write keeps).
  virtual std::size_t wholeRowBytes(const char* data, std::size_t bytes, std::uint64_t& rows) const = 0;
  /// Called after rows were appended; `rows` is now the number in the file.
  virtual bool commit(LogFile&, std::uint64_t /*rows*/) { return true; }
  /// Most rows the format can hold, and what to do when a log reaches it.
  virtual std::uint64_t maxRows() const { return UINT64_MAX; }
  virtual std::string limitNote() const { return ""; }

 private:
  bool writeOut();  // mutex_ held
  void closeLocked();

  std::string path_;
  std::vector<LogColumn> columns_;
  LogFile file_;
  mutable std::timed_mutex mutex_;
  std::vector<char> buffer_;  // whole rows only (64 KiB + one row)
  std::size_t used_ = 0;      // bytes in buffer_
  std::size_t max_row_bytes_;
  std::uint64_t buffered_rows_ = 0;
  std::uint64_t file_rows_ = 0;
  std::atomic<bool> failed_{false};
  bool closed_ = false;
};

}  // namespace chitin::sim
