// MATLAB v5 logs, written directly (the format is the "MAT-File Format"
// document of MathWorks, level 5). The file holds, in this order:
//   columns  1 x ncolumns cell of char: the column names
//   units    1 x ncolumns cell of char: their units
//   layout   char: a sentence describing the layout below
//   samples  ncolumns x nsamples double: one column per sample, row 1 = time
// `samples` is the last variable and is stored sample after sample (MATLAB
// matrices are column-major), so new rows are appended at the end of the
// file; after each append the three sizes in its 64-byte header (element
// bytes, dims, data bytes) are updated by one pwrite that never crosses a
// page (the layout text is padded so it does not). The file is thus a valid
// MAT file after every write-out, with memory bounded by the row buffer.
#include <cstring>

#include "log_file.h"

namespace chitin::sim {
namespace {

// Data types and array classes of the MAT v5 format.
constexpr std::uint32_t miINT8 = 1, miINT32 = 5, miUINT32 = 6, miDOUBLE = 9, miMATRIX = 14, miUTF8 = 16;
constexpr std::uint32_t mxCELL_CLASS = 1, mxCHAR_CLASS = 4, mxDOUBLE_CLASS = 6;
constexpr std::size_t kSamplesHeaderBytes = 64;
constexpr std::size_t kPage = 4096;
// MATLAB loads v5/v7 variables of up to 2^31 bytes.
constexpr std::uint64_t kMaxElementBytes = 0x7fffffffu;

void put32(std::vector<char>& out, std::uint32_t v) {
  char bytes[4];
  std::memcpy(bytes, &v, 4);  // native order; the header's "IM" marker says which
  out.insert(out.end(), bytes, bytes + 4);
}

void pad8(std::vector<char>& out) { out.resize((out.size() + 7) / 8 * 8, '\0'); }

void putBytes(std::vector<char>& out, std::uint32_t type, const std::string& bytes) {
  put32(out, type);
  put32(out, static_cast<std::uint32_t>(bytes.size()));
  out.insert(out.end(), bytes.begin(), bytes.end());
  pad8(out);
}

// A miMATRIX element: array flags, 2-d dims, name, then `contents`.
std::vector<char> matrix(std::uint32_t array_class, std::uint32_t rows, std::uint32_t cols, const std::string& name,
                         const std::vector<char>& contents) {
  std::vector<char> body;
  put32(body, miUINT32);
  put32(body, 8);
  put32(body, array_class);
  put32(body, 0);
  put32(body, miINT32);
  put32(body, 8);
  put32(body, rows);
  put32(body, cols);
  putBytes(body, miINT8, name);
  body.insert(body.end(), contents.begin(), contents.end());
  std::vector<char> element;
  put32(element, miMATRIX);
  put32(element, static_cast<std::uint32_t>(body.size()));
  element.insert(element.end(), body.begin(), body.end());
  return element;
}

std::uint32_t characters(const std::string& utf8) {
  std::uint32_t n = 0;
  for (unsigned char c : utf8) n += (c & 0xC0) != 0x80;
  return n;
}

std::vector<char> charArray(const std::string& name, const std::string& text) {
  std::vector<char> data;
  putBytes(data, miUTF8, text);
  return matrix(mxCHAR_CLASS, 1, characters(text), name, data);
}

std::vector<char> stringCell(const std::string& name, const std::vector<std::string>& texts) {
  std::vector<char> cells;
  for (const std::string& t : texts) {
    const std::vector<char> cell = charArray("", t);
    cells.insert(cells.end(), cell.begin(), cell.end());
  }
  return matrix(mxCELL_CLASS, 1, static_cast<std::uint32_t>(texts.size()), name, cells);
}

std::vector<char> fileHeader() {
  std::string text = "MATLAB 5.0 MAT-file, written by chitin (simulation log)";
  text.resize(116, ' ');
  std::vector<char> header(text.begin(), text.end());
  header.resize(124, '\0');  // no subsystem data
  const std::uint16_t version = 0x0100, endian = ('M' << 8) | 'I';
  header.resize(128);
  std::memcpy(header.data() + 124, &version, 2);
  std::memcpy(header.data() + 126, &endian, 2);
  return header;
}

class MatLogWriter final : public StreamingLogWriter {
 public:
  MatLogWriter(const std::string& path, const std::vector<LogColumn>& columns, bool force)
      : StreamingLogWriter(path, columns, force, columns.size() * sizeof(double)) {
    std::vector<std::string> names, units;
    for (const LogColumn& c : columns) {
      names.push_back(c.name);
      units.push_back(c.unit);
    }
    std::vector<char> prologue = fileHeader();
    for (const std::vector<char>& element : {stringCell("columns", names), stringCell("units", units)})
      prologue.insert(prologue.end(), element.begin(), element.end());
    std::string layout = "samples(:, k) is sample k; row i of samples is columns{i}, in units{i}; samples' is the table";
    const std::size_t layout_bytes = charArray("layout", layout).size();
    const std::size_t end = prologue.size() + layout_bytes;  // where `samples` starts
    if (end % kPage > kPage - kSamplesHeaderBytes) layout.append(kPage - end % kPage, ' ');
    const std::vector<char> layout_element = charArray("layout", layout);
    prologue.insert(prologue.end(), layout_element.begin(), layout_element.end());
    samples_at_ = prologue.size();
    prologue.resize(prologue.size() + kSamplesHeaderBytes);
    samplesHeader(0, prologue.data() + samples_at_);
    start(prologue);
  }

 private:
  char* formatRow(const double* values, char* out) const override {
    const std::size_t bytes = columns().size() * sizeof(double);
    std::memcpy(out, values, bytes);
    return out + bytes;
  }

  std::size_t wholeRowBytes(const char*, std::size_t bytes, std::uint64_t& rows) const override {
    const std::size_t row_bytes = columns().size() * sizeof(double);
    rows = bytes / row_bytes;
    return static_cast<std::size_t>(rows) * row_bytes;
  }

  bool commit(LogFile& file, std::uint64_t rows) override {
    char header[kSamplesHeaderBytes];
    samplesHeader(rows, header);
    return file.writeAt(samples_at_, header, sizeof header);
  }

  std::uint64_t maxRows() const override {
    return (kMaxElementBytes - (kSamplesHeaderBytes - 8)) / (columns().size() * sizeof(double));
  }
  std::string limitNote() const override {
    return "a MAT v5 variable holds at most 2 GiB; log fewer signals or a longer interval, or write CSV";
  }

  // The `samples` element's header for `rows` samples (see the file comment);
  // runs inside a tick when the row buffer fills, so it does not allocate.
  void samplesHeader(std::uint64_t rows, char* out) const {
    const auto data_bytes = static_cast<std::uint32_t>(rows * columns().size() * sizeof(double));
    const std::uint32_t words[14] = {miMATRIX, static_cast<std::uint32_t>(kSamplesHeaderBytes - 8) + data_bytes,
                                     miUINT32, 8, mxDOUBLE_CLASS, 0,
                                     miINT32, 8, static_cast<std::uint32_t>(columns().size()),
                                     static_cast<std::uint32_t>(rows),
                                     miINT8, 7, 0, 0};
    std::memcpy(out, words, sizeof words);
    std::memcpy(out + 48, "samples", 7);  // the name, padded to 8 bytes by the zero words
    const std::uint32_t real[2] = {miDOUBLE, data_bytes};
    std::memcpy(out + 56, real, sizeof real);
  }

  std::size_t samples_at_ = 0;  // file offset of the `samples` element
};

}  // namespace

std::unique_ptr<LogWriter> openMatLog(const std::string& path, std::vector<LogColumn> columns, bool force) {
  return std::make_unique<MatLogWriter>(path, columns, force);
}

}  // namespace chitin::sim
