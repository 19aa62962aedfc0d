#include "diagnostics/source_manager.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstring>

namespace chitin {

std::string_view SourceFile::line(std::uint32_t n) const {
  if (n == 0 || n > line_starts.size()) return {};
  std::size_t begin = line_starts[n - 1];
  std::size_t end = n < line_starts.size() ? line_starts[n] : text.size();
  while (end > begin && (text[end - 1] == '\n' || text[end - 1] == '\r')) --end;
  return std::string_view(text).substr(begin, end - begin);
}

FileId SourceManager::add(std::string path, std::string text) {
  SourceFile f;
  f.path = std::move(path);
  f.text = std::move(text);
  f.line_starts.push_back(0);
  for (std::size_t i = 0; i < f.text.size(); ++i)
    if (f.text[i] == '\n' && i + 1 < f.text.size()) f.line_starts.push_back(i + 1);
  files_.push_back(std::move(f));
  return static_cast<FileId>(files_.size() - 1);
}

namespace {

/// What a non-regular file is, for the message.
const char* kindOf(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

std::string mebibytes(std::size_t bytes) { return std::to_string(bytes / (1024 * 1024)) + " MiB"; }

}  // namespace

FileId SourceManager::load(const std::string& path, std::string* error, std::size_t max_bytes) {
  auto fail = [&](const std::string& message) {
    if (error) *error = message;
    return kNoFile;
  };
  // O_NONBLOCK: opening a FIFO does not wait for a writer. A symlink is
  // followed (a description may be one); what it reaches must be regular.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return fail("cannot open file '" + path + "': " + std::strerror(errno));
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) return fail("cannot read file '" + path + "': " + std::strerror(errno));
  if (!S_ISREG(st.st_mode))
    return fail("'" + path + "' is " + kindOf(st.st_mode) + ", not a description file");
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    return fail("'" + path + "' is too large (" + mebibytes(static_cast<std::size_t>(st.st_size)) +
                "; chitin reads files of at most " + mebibytes(max_bytes) + ")");
  // The read is bounded too: the file may grow after fstat.
  std::string text;
  text.resize(static_cast<std::size_t>(st.st_size));
  std::size_t have = 0;
  for (;;) {
    if (have == text.size()) {
      if (text.size() > max_bytes)
        return fail("'" + path + "' is too large (it grew while being read; chitin reads files of at most " +
                    mebibytes(max_bytes) + ")");
      text.resize(std::min(max_bytes + 1, text.size() + 65536));
    }
    const ssize_t n = ::read(fd, text.data() + have, text.size() - have);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) return fail("cannot read file '" + path + "': " + std::strerror(errno));
    if (n == 0) break;
    have += static_cast<std::size_t>(n);
  }
  text.resize(have);
  return add(path, std::move(text));
}

}  // namespace chitin
