// CSV logs: a header line `time [s],path [unit],...`, then one line per
// sample. Numbers use std::to_chars (shortest round-trip form), which neither
// allocates nor depends on the locale.
#include <fcntl.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>

#include "chitin/sim/log_writer.h"

namespace chitin::sim {

std::FILE* createLogFile(const std::string& path, bool force);  // shared with mat_log_writer.cpp

std::FILE* createLogFile(const std::string& path, bool force) {
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | (force ? O_TRUNC : O_EXCL);
  const int fd = ::open(path.c_str(), flags, 0644);
  if (fd < 0) {
    if (errno == EEXIST)
      throw LogError("log file '" + path + "' already exists; not overwriting it (use --force)");
    throw LogError("cannot create log file '" + path + "': " + std::strerror(errno));
  }
  std::FILE* file = ::fdopen(fd, "w");
  if (!file) {
    ::close(fd);
    throw LogError("cannot open log file '" + path + "': " + std::strerror(errno));
  }
  return file;
}

namespace {

constexpr std::size_t kCharsPerNumber = 32;  // to_chars of a double needs at most 24

class CsvLogWriter final : public LogWriter {
 public:
  CsvLogWriter(const std::string& path, std::vector<LogColumn> columns, bool force)
      : path_(path), columns_(std::move(columns)) {
    file_ = createLogFile(path, force);
    stdio_buffer_.resize(1 << 16);
    std::setvbuf(file_, stdio_buffer_.data(), _IOFBF, stdio_buffer_.size());  // so writes never allocate
    line_.resize(columns_.size() * kCharsPerNumber + 2);
    std::string header;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i) header += ',';
      header += columns_[i].name;
      if (!columns_[i].unit.empty()) header += " [" + columns_[i].unit + "]";
    }
    header += '\n';
    std::fwrite(header.data(), 1, header.size(), file_);
    flush();
  }
  ~CsvLogWriter() override { close(); }

  void writeRow(const double* values) override {
    if (!file_) return;
    char* p = line_.data();
    char* const end = line_.data() + line_.size();
    for (std::size_t i = 0; i < columns_.size(); ++i) {
      if (i) *p++ = ',';
      p = std::to_chars(p, end, values[i]).ptr;
    }
    *p++ = '\n';
    std::fwrite(line_.data(), 1, static_cast<std::size_t>(p - line_.data()), file_);
    ++rows_;
  }
  void flush() override {
    if (file_ && std::fflush(file_) != 0) throw LogError("cannot write log file '" + path_ + "'");
  }
  void close() override {
    if (!file_) return;
    std::fclose(file_);
    file_ = nullptr;
  }
  void reserveRows(std::size_t) override {}
  const std::vector<LogColumn>& columns() const override { return columns_; }
  std::size_t rowCount() const override { return rows_; }
  const std::string& path() const override { return path_; }

 private:
  std::string path_;
  std::vector<LogColumn> columns_;
  std::FILE* file_ = nullptr;
  std::vector<char> stdio_buffer_;  // handed to setvbuf; outlives file_
  std::vector<char> line_;          // one formatted row (ncolumns * 32)
  std::size_t rows_ = 0;
};

}  // namespace

std::unique_ptr<LogWriter> openCsvLog(const std::string& path, std::vector<LogColumn> columns, bool force) {
  return std::make_unique<CsvLogWriter>(path, std::move(columns), force);
}

LogFormat logFormatFromPath(const std::string& path) {
  auto endsWith = [&](const char* suffix) {
    const std::size_t n = std::strlen(suffix);
    if (path.size() < n) return false;
    for (std::size_t i = 0; i < n; ++i)
      if (std::tolower(static_cast<unsigned char>(path[path.size() - n + i])) != suffix[i]) return false;
    return true;
  };
  if (endsWith(".csv")) return LogFormat::Csv;
  if (endsWith(".mat")) return LogFormat::Mat;
  throw LogError("log file '" + path + "': unknown format (use .csv or .mat)");
}

std::unique_ptr<LogWriter> openLog(LogFormat format, const std::string& path, std::vector<LogColumn> columns,
                                   bool force) {
  return format == LogFormat::Csv ? openCsvLog(path, std::move(columns), force)
                                  : openMatLog(path, std::move(columns), force);
}

}  // namespace chitin::sim
