// Reading a MAT log back with libmatio, an implementation independent of the
// writer (shared by tests/runtime and tests/backend).
#pragma once

#include <matio.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace chitin::test {

/// The `samples` matrix (ncolumns x nsamples) of a MAT log as rows, one per
/// sample; empty, with a test failure, when matio cannot read it.
inline std::vector<std::vector<double>> readMatRows(const std::string& path, std::size_t columns) {
  std::vector<std::vector<double>> rows;
  mat_t* file = Mat_Open(path.c_str(), MAT_ACC_RDONLY);
  if (file == nullptr) {
    ADD_FAILURE() << "matio cannot open " << path;
    return rows;
  }
  matvar_t* samples = Mat_VarRead(file, "samples");
  if (samples == nullptr || samples->class_type != MAT_C_DOUBLE || samples->rank != 2 ||
      samples->dims[0] != columns) {
    ADD_FAILURE() << "matio cannot read 'samples' (" << columns << " x n doubles) of " << path;
  } else {
    const auto* values = static_cast<const double*>(samples->data);
    for (std::size_t r = 0; r < samples->dims[1]; ++r)
      rows.emplace_back(values + r * columns, values + (r + 1) * columns);
  }
  if (samples != nullptr) Mat_VarFree(samples);
  Mat_Close(file);
  return rows;
}

}  // namespace chitin::test
