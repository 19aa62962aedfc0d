#include "log_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace chitin::sim {
namespace {

const char* kindOf(mode_t mode) {
  if (S_ISLNK(mode)) return "a symbolic link";
  if (S_ISDIR(mode)) return "a folder";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

[[noreturn]] void refuse(const std::string& path, mode_t mode) {
  throw LogError("log file '" + path + "' is " + kindOf(mode) +
                 "; logs are written to regular files only (remove it or choose another file name)");
}

}  // namespace

LogFile::LogFile(const std::string& path, bool force) : path_(path) {
  struct stat st {};
  if (::lstat(path.c_str(), &st) == 0) {
    if (!S_ISREG(st.st_mode)) refuse(path, st.st_mode);
    if (!force) throw LogError("log file '" + path + "' already exists; not overwriting it (use --force)");
  }
  // O_NOFOLLOW and the fstat below close the window between lstat and open;
  // O_NONBLOCK keeps a FIFO swapped in meanwhile from blocking the open.
  const int flags = O_WRONLY | O_CREAT | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK | (force ? O_TRUNC : O_EXCL);
  fd_ = ::open(path.c_str(), flags, 0644);
  if (fd_ < 0) {
    if (errno == EEXIST)
      throw LogError("log file '" + path + "' already exists; not overwriting it (use --force)");
    if (errno == ELOOP) refuse(path, S_IFLNK);
    throw LogError("cannot create log file '" + path + "': " + std::strerror(errno));
  }
  if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd_);
    fd_ = -1;
    refuse(path, st.st_mode);
  }
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
}

LogFile::~LogFile() {
  if (fd_ >= 0) ::close(fd_);
}

bool LogFile::fail(const char* what) {
  error_ = std::string(what) + " log file '" + path_ + "': " + std::strerror(errno);
  return false;
}

bool LogFile::append(const void* data, std::size_t bytes, std::size_t* written) {
  if (written != nullptr) *written = 0;
  if (fd_ < 0) {
    errno = EBADF;
    return fail("cannot write");
  }
  const char* p = static_cast<const char*>(data);
  std::uint64_t at = size_;
  while (bytes > 0) {
    const ssize_t n = ::pwrite(fd_, p, bytes, static_cast<off_t>(at));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      fail("cannot write");
      if (written != nullptr) {
        *written = static_cast<std::size_t>(at - size_);  // the caller keeps what it can
      } else {
        truncateTo(size_);
      }
      return false;
    }
    p += n;
    bytes -= static_cast<std::size_t>(n);
    at += static_cast<std::uint64_t>(n);
  }
  size_ = at;
  return true;
}

bool LogFile::writeAt(std::uint64_t offset, const void* data, std::size_t bytes) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::pwrite(fd_, p, bytes, static_cast<off_t>(offset));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      if (n == 0) errno = EIO;
      return fail("cannot write");
    }
    p += n;
    bytes -= static_cast<std::size_t>(n);
    offset += static_cast<std::uint64_t>(n);
  }
  return true;
}

void LogFile::truncateTo(std::uint64_t size) {
  if (fd_ >= 0 && ::ftruncate(fd_, static_cast<off_t>(size)) == 0) size_ = size;
}

bool LogFile::close() {
  if (fd_ < 0) return true;
  const bool synced = ::fsync(fd_) == 0 || errno == EINVAL;  // EINVAL: a file system without fsync
  const int sync_error = errno;
  const bool closed = ::close(fd_) == 0;
  fd_ = -1;
  if (!synced) errno = sync_error;
  if (!synced || !closed) return fail("cannot finish");
  return true;
}

void LogFile::discard() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  ::unlink(path_.c_str());
}

// ---- StreamingLogWriter ----

StreamingLogWriter::StreamingLogWriter(const std::string& path, const std::vector<LogColumn>& columns, bool force,
                                       std::size_t max_row_bytes)
    : path_(path), columns_(columns), file_(path, force), max_row_bytes_(max_row_bytes) {
  buffer_.resize((std::size_t{1} << 16) + max_row_bytes);
}

StreamingLogWriter::~StreamingLogWriter() {
  try {
    close();
  } catch (...) {
    // A destructor must not throw; close() explicitly to see the error.
  }
}

void StreamingLogWriter::start(const std::vector<char>& prologue) {
  if (file_.append(prologue.data(), prologue.size())) return;
  const std::string error = file_.error();
  file_.discard();
  closed_ = true;
  throw LogError(error);
}

void StreamingLogWriter::writeRow(const double* values) {
  std::lock_guard<std::timed_mutex> lock(mutex_);
  if (failed_ || closed_) return;
  if (file_rows_ + buffered_rows_ >= maxRows()) {
    if (!writeOut()) return;
    file_.setError("log file '" + path_ + "' is full after " + std::to_string(file_rows_) + " rows: " + limitNote());
    failed_ = true;
    return;
  }
  if (buffer_.size() - used_ < max_row_bytes_ && !writeOut()) return;
  used_ = static_cast<std::size_t>(formatRow(values, buffer_.data() + used_) - buffer_.data());
  ++buffered_rows_;
}

bool StreamingLogWriter::writeOut() {
  if (failed_) return false;
  if (used_ == 0) return true;
  const std::uint64_t before = file_.size();
  std::size_t written = 0;
  bool ok = file_.append(buffer_.data(), used_, &written);
  std::uint64_t rows = buffered_rows_;
  if (!ok) {
    // A short write (the disk filled up) keeps the whole rows that made it.
    file_.truncateTo(before + wholeRowBytes(buffer_.data(), written, rows));
  }
  if (rows > 0) {
    const std::string write_error = file_.error();
    if (commit(file_, file_rows_ + rows)) {
      file_rows_ += rows;
      file_.setError(write_error);
    } else {
      file_.truncateTo(before);  // the header still describes the rows before
      ok = false;
    }
  }
  if (!ok) {
    failed_ = true;
    file_.setError(file_.error() + " (" + std::to_string(file_rows_) + " rows written before it)");
  }
  buffered_rows_ = 0;
  used_ = 0;
  return ok;
}

void StreamingLogWriter::flush() {
  std::lock_guard<std::timed_mutex> lock(mutex_);
  if (!writeOut()) throw LogError(file_.error());
}

bool StreamingLogWriter::flushCompleteRows() noexcept {
  try {
    std::unique_lock<std::timed_mutex> lock(mutex_, std::chrono::milliseconds(200));
    return lock.owns_lock() && writeOut();
  } catch (...) {
    return false;
  }
}

void StreamingLogWriter::close() {
  std::lock_guard<std::timed_mutex> lock(mutex_);
  if (closed_) {
    if (failed_) throw LogError(file_.error());
    return;
  }
  closed_ = true;
  const bool written = writeOut();
  const bool finished = file_.close();
  if (finished && !written) throw LogError(file_.error());
  if (!finished) {
    failed_ = true;
    throw LogError(file_.error());
  }
}

bool StreamingLogWriter::failed() const { return failed_.load(std::memory_order_relaxed); }

std::size_t StreamingLogWriter::rowCount() const {
  std::lock_guard<std::timed_mutex> lock(mutex_);
  return static_cast<std::size_t>(file_rows_ + buffered_rows_);
}

}  // namespace chitin::sim
