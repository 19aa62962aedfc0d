// SineGenerator and TrajectoryPlayer: open-loop reference signals.
//
// SineGenerator
//   y(t)   = offset + amplitude sin(phi(t))
//   dy(t)  = 2 pi frequency amplitude cos(phi(t))
//   phi(0) = 2 pi frequency t0 + phase        (t0: time of the first invocation)
//   phi   += 2 pi frequency period            after every invocation
// The phase is integrated, not recomputed from t, so a frequency changed while
// running (by --set, a panel or another controller) changes the pitch without
// a jump in y. With a constant frequency phi = 2 pi frequency t + phase.
// Parameters: amplitude [1] = 1, frequency [Hz] = 1, phase [rad] = 0, offset [1] = 0.
// Outputs: y [1], dy [1/s]. Saved state: phi.
//
// TrajectoryPlayer: plays back a CSV trajectory with linear interpolation.
//   tau = t - time_offset; with loop = 1: tau = t_0 + ((tau - t_0) mod (t_last - t_0))
//   y   = offset + scale (v_k + (v_{k+1} - v_k) (tau - t_k) / (t_{k+1} - t_k)),  t_k <= tau < t_{k+1}
//   before t_0 y holds v_0, after t_last v_last (unless loop); dy is the segment's slope (0 when holding).
// The file (the stub's `file = "walk.csv";`, relative to the description file,
// or setFile() from C++) is read in init(), never in step():
//   # comment lines and blank lines are skipped; an optional header line first
//   time,value[,value...]          times in s, strictly increasing, >= 2 rows
// `column` (1-based, counted after the time column) picks the value column, so
// one file can hold the trajectories of several joints. Errors name the file
// and the line ("walk.csv:7: ...").
// Parameters: column [1] = 1, loop [1] = 0, time_offset [s] = 0, scale [1] = 1, offset [1] = 0.
// Outputs: y [1], dy [1/s]. No saved state (the output is a function of t).
#pragma once

#include <string>
#include <vector>

#include "chitin/controller.h"

namespace chitin::stdlib {

class SineGenerator : public Controller {
 public:
  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;
  void saveState(std::ostream& out) const override;
  void loadState(std::istream& in) override;

 private:
  double amplitude_ = 1, frequency_ = 1, phase_ = 0, offset_ = 0;
  double y_ = 0, dy_ = 0;
  double phi_ = 0;
  bool started_ = false;
};

/// A numeric CSV table: rows of doubles, every row with the same number of
/// columns (at least `min_columns`). Skips blank lines and lines starting with
/// '#'; the first remaining line is a header if its first field is not a
/// number. Throws std::runtime_error "<path>:<line>: <what>" on bad content and
/// "cannot open <what> file '<path>'" if the file cannot be read. Shared by
/// TrajectoryPlayer and CTRNN.
struct CsvTable {
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // the 1-based line number of each row
};
CsvTable readCsvTable(const std::string& path, std::size_t min_columns, const std::string& what);

class TrajectoryPlayer : public Controller {
 public:
  /// The CSV file to play (read by the next init()).
  void setFile(std::string path) { file_ = std::move(path); }
  const std::string& file() const { return file_; }

  void declare(Declarations& d) override;
  void init() override;
  void step(double t, double period) override;

 private:
  std::string file_;
  double column_ = 1, loop_ = 0, time_offset_ = 0, scale_ = 1, offset_ = 0;
  double y_ = 0, dy_ = 0;
  std::vector<double> times_, values_;  // filled by init()
};

}  // namespace chitin::stdlib
