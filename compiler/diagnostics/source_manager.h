// Owns the text of every file the compiler has read, so that diagnostics can
// quote source lines long after parsing, and gives each file a small id.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "parse/limits.h"

namespace chitin {

using FileId = std::uint32_t;
inline constexpr FileId kNoFile = 0xffffffffu;

/// A span of source text. Lines and columns are 1-based; `end_col` is one past
/// the last character (so a one-character token at column 5 has end_col 6).
/// Columns count bytes, as GCC and clang do.
struct SourceRange {
  FileId file = kNoFile;
  std::uint32_t line = 0;
  std::uint32_t col = 0;
  std::uint32_t end_line = 0;
  std::uint32_t end_col = 0;

  bool valid() const { return file != kNoFile && line > 0; }
  /// The smallest range covering both (same file assumed).
  SourceRange to(const SourceRange& last) const {
    SourceRange r = *this;
    r.end_line = last.end_line;
    r.end_col = last.end_col;
    return r;
  }
};

struct SourceFile {
  std::string path;                  // as the user wrote it / resolved path
  std::string text;                  // whole contents, bytes as read
  std::vector<std::size_t> line_starts;  // byte offset of each line start (nlines)

  /// Text of 1-based line `n` without its line terminator ("" when out of range).
  std::string_view line(std::uint32_t n) const;
};

class SourceManager {
public:
  /// Registers a file's text (already read) and returns its id.
  FileId add(std::string path, std::string text);
  /// Reads a file from disk; returns kNoFile and sets `error` when it cannot,
  /// when it is not a regular file (directory, FIFO, device: checked on the
  /// opened descriptor, before reading) or when it has more than `max_bytes`.
  FileId load(const std::string& path, std::string* error,
              std::size_t max_bytes = parse_limits::kMaxSourceBytes);

  const SourceFile& file(FileId id) const { return files_.at(id); }
  std::size_t size() const { return files_.size(); }

private:
  std::deque<SourceFile> files_;  // deque: references stay valid as files are added
};

}  // namespace chitin
