// MATLAB v5 logs through libmatio. The file holds three variables:
//   data     nsamples x ncolumns double, column 0 = time
//   columns  1 x ncolumns cell of char: the column names
//   units    1 x ncolumns cell of char: their units
// v5 files cannot grow in place, so rows are kept in memory and each flush
// rewrites the file through "<path>.partial" and an atomic rename.
#include <matio.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "chitin/sim/log_writer.h"

namespace chitin::sim {

std::FILE* createLogFile(const std::string& path, bool force);  // csv_log_writer.cpp

namespace {

// Owns a matvar_t and frees it (cells free their elements).
struct MatVar {
  matvar_t* var = nullptr;
  explicit MatVar(matvar_t* v) : var(v) {}
  ~MatVar() {
    if (var) Mat_VarFree(var);
  }
  MatVar(const MatVar&) = delete;
  MatVar& operator=(const MatVar&) = delete;
};

matvar_t* makeString(const std::string& text) {
  size_t dims[2] = {1, text.size()};
  // matio copies the characters (no MAT_F_DONT_COPY_DATA).
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(text.data()), 0);
}

matvar_t* makeStringCell(const char* name, const std::vector<std::string>& texts) {
  std::vector<matvar_t*> cells;
  for (const std::string& t : texts) cells.push_back(makeString(t));
  size_t dims[2] = {1, texts.size()};
  // The cell takes ownership of the element variables; matio copies the pointer array.
  return Mat_VarCreate(name, MAT_C_CELL, MAT_T_CELL, 2, dims, cells.data(), 0);
}

class MatLogWriter final : public LogWriter {
 public:
  MatLogWriter(const std::string& path, std::vector<LogColumn> columns, bool force)
      : path_(path), columns_(std::move(columns)) {
    std::fclose(createLogFile(path, force));  // claims the name exclusively
    writeFile();
  }
  ~MatLogWriter() override {
    try {
      close();
    } catch (...) {
      // A destructor must not throw; close() explicitly to see the error.
    }
  }

  void writeRow(const double* values) override {
    if (closed_) return;
    rows_.insert(rows_.end(), values, values + columns_.size());
    ++row_count_;
  }
  void flush() override {
    if (!closed_ && written_rows_ != row_count_) writeFile();
  }
  void close() override {
    if (closed_) return;
    flush();
    closed_ = true;
  }
  void reserveRows(std::size_t rows) override { rows_.reserve(rows * columns_.size()); }
  const std::vector<LogColumn>& columns() const override { return columns_; }
  std::size_t rowCount() const override { return row_count_; }
  const std::string& path() const override { return path_; }

 private:
  void writeFile() {
    const std::size_t ncol = columns_.size();
    // rows_ is row-major; MATLAB matrices are column-major.
    std::vector<double> column_major(row_count_ * ncol);
    for (std::size_t r = 0; r < row_count_; ++r)
      for (std::size_t c = 0; c < ncol; ++c) column_major[c * row_count_ + r] = rows_[r * ncol + c];
    std::vector<std::string> names, units;
    for (const LogColumn& c : columns_) {
      names.push_back(c.name);
      units.push_back(c.unit);
    }

    const std::string partial = path_ + ".partial";
    mat_t* file = Mat_CreateVer(partial.c_str(), "chitin simulation log", MAT_FT_MAT5);
    if (!file) throw LogError("cannot write log file '" + partial + "'");
    size_t dims[2] = {row_count_, ncol};
    MatVar data(Mat_VarCreate("data", MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column_major.data(), 0));
    MatVar column_names(makeStringCell("columns", names));
    MatVar column_units(makeStringCell("units", units));
    bool ok = data.var && column_names.var && column_units.var;
    ok = ok && Mat_VarWrite(file, data.var, MAT_COMPRESSION_NONE) == 0;
    ok = ok && Mat_VarWrite(file, column_names.var, MAT_COMPRESSION_NONE) == 0;
    ok = ok && Mat_VarWrite(file, column_units.var, MAT_COMPRESSION_NONE) == 0;
    ok = Mat_Close(file) == 0 && ok;
    if (!ok || std::rename(partial.c_str(), path_.c_str()) != 0) {
      std::remove(partial.c_str());
      throw LogError("cannot write log file '" + path_ + "': " + std::strerror(errno));
    }
    written_rows_ = row_count_;
  }

  std::string path_;
  std::vector<LogColumn> columns_;
  std::vector<double> rows_;  // row-major samples (nrows * ncolumns)
  std::size_t row_count_ = 0;
  std::size_t written_rows_ = static_cast<std::size_t>(-1);
  bool closed_ = false;
};

}  // namespace

std::unique_ptr<LogWriter> openMatLog(const std::string& path, std::vector<LogColumn> columns, bool force) {
  return std::make_unique<MatLogWriter>(path, std::move(columns), force);
}

}  // namespace chitin::sim
