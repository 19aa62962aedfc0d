// Log files: a table of samples, one row per sample, first column time.
//
// Column names are the dotted feature paths; a vec3 feature becomes three
// columns `path.x`, `path.y`, `path.z`, a quaternion four: `path.w` ... `path.z`.
//
// Files are created exclusively: an existing file is an error (LogError)
// unless `force` is set. Rows are written without allocating (buffers are
// reserved when the writer is opened or by reserveRows()); flush() and
// close() may allocate and are called by Simulation between ticks.
#pragma once

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace chitin::sim {

class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LogColumn {
  std::string name;  // e.g. "time", "robot.leg.Joint_Angle", "robot.base.Body_Position.x"
  std::string unit;  // e.g. "s", "rad", "m"
};

enum class LogFormat {
  Csv,  // text: header `time [s],path [unit],...` then one line per sample, %.17g round-trip
  Mat,  // MATLAB v5 .mat: `data` (nsamples x ncolumns double), `columns` and `units` (1 x ncolumns cell of char)
};

/// Csv for ".csv", Mat for ".mat" (case-insensitive); otherwise throws LogError.
LogFormat logFormatFromPath(const std::string& path);

class LogWriter {
 public:
  virtual ~LogWriter() = default;
  /// Appends one row of columns().size() values. Must not allocate when the
  /// rows were reserved.
  virtual void writeRow(const double* values) = 0;
  /// Makes everything written so far durable on disk.
  virtual void flush() = 0;
  /// Final flush; further writes are ignored. Called by the destructor too.
  virtual void close() = 0;
  /// Room for this many rows in total without reallocation (MAT keeps rows in memory).
  virtual void reserveRows(std::size_t rows) = 0;
  virtual const std::vector<LogColumn>& columns() const = 0;
  virtual std::size_t rowCount() const = 0;
  virtual const std::string& path() const = 0;
};

/// Creates `path` (exclusively unless force) and writes the header.
std::unique_ptr<LogWriter> openCsvLog(const std::string& path, std::vector<LogColumn> columns, bool force);
/// Creates `path` (exclusively unless force) and writes an empty table so the
/// file is valid at once. Every flush rewrites the whole file through a
/// temporary next to it and renames it over, so a crash mid-flush leaves the
/// previous complete version.
std::unique_ptr<LogWriter> openMatLog(const std::string& path, std::vector<LogColumn> columns, bool force);
std::unique_ptr<LogWriter> openLog(LogFormat format, const std::string& path, std::vector<LogColumn> columns,
                                   bool force);

}  // namespace chitin::sim
