#include "sine_generator.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <istream>
#include <limits>
#include <ostream>
#include <stdexcept>

namespace chitin::stdlib {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

bool parseNumber(const std::string& field, double& value) {
  const std::string f = trimmed(field);
  if (f.empty()) return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(f.c_str(), &end);
  return end == f.c_str() + f.size() && errno != ERANGE && std::isfinite(value);
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::string::size_type start = 0;
  while (true) {
    const auto comma = line.find(',', start);
    fields.push_back(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

// --- SineGenerator ---------------------------------------------------------

void SineGenerator::declare(Declarations& d) {
  d.parameter("amplitude", amplitude_, 1.0, "1", "amplitude of the sine");
  d.parameter("frequency", frequency_, 1.0, "Hz", "frequency");
  d.parameter("phase", phase_, 0.0, "rad", "phase at t = 0");
  d.parameter("offset", offset_, 0.0, "1", "constant added to the sine");
  d.output("y", y_, "1", "offset + amplitude sin(phi)");
  d.output("dy", dy_, "1/s", "time derivative of y");
}

void SineGenerator::init() {
  started_ = false;
  phi_ = 0;
  y_ = offset_;
  dy_ = 0;
}

void SineGenerator::step(double t, double period) {
  if (!started_) {
    phi_ = std::fmod(kTwoPi * frequency_ * t + phase_, kTwoPi);
    started_ = true;
  }
  y_ = offset_ + amplitude_ * std::sin(phi_);
  dy_ = kTwoPi * frequency_ * amplitude_ * std::cos(phi_);
  phi_ = std::fmod(phi_ + kTwoPi * frequency_ * period, kTwoPi);
}

void SineGenerator::saveState(std::ostream& out) const {
  out.precision(std::numeric_limits<double>::max_digits10);
  out << "SineGenerator 1 " << (started_ ? 1 : 0) << ' ' << phi_ << '\n';
}

void SineGenerator::loadState(std::istream& in) {
  std::string tag;
  int version = 0, started = 0;
  double phi = 0;
  if (!(in >> tag >> version >> started >> phi) || tag != "SineGenerator" || version != 1)
    throw std::runtime_error("SineGenerator: unreadable saved state");
  started_ = started != 0;
  phi_ = phi;
}

// --- CSV tables ------------------------------------------------------------

CsvTable readCsvTable(const std::string& path, std::size_t min_columns, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open " + what + " file '" + path + "'");
  CsvTable table;
  std::string line;
  int number = 0;
  bool first_content = true;
  while (std::getline(in, line)) {
    ++number;
    const std::string text = trimmed(line);
    if (text.empty() || text[0] == '#') continue;
    const std::vector<std::string> fields = splitFields(text);
    double value = 0;
    if (first_content) {
      first_content = false;
      if (!parseNumber(fields[0], value)) continue;  // a header line
    }
    std::vector<double> row;
    row.reserve(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      if (!parseNumber(fields[i], value))
        throw std::runtime_error(path + ":" + std::to_string(number) + ": field " + std::to_string(i + 1) + " ('" +
                                 trimmed(fields[i]) + "') is not a number");
      row.push_back(value);
    }
    if (row.size() < min_columns)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected at least " +
                               std::to_string(min_columns) + " columns, found " + std::to_string(row.size()));
    if (!table.rows.empty() && row.size() != table.rows.front().size())
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " + std::to_string(row.size()) +
                               " columns, but line " + std::to_string(table.lines.front()) + " has " +
                               std::to_string(table.rows.front().size()));
    table.rows.push_back(std::move(row));
    table.lines.push_back(number);
  }
  return table;
}

// --- TrajectoryPlayer ------------------------------------------------------

void TrajectoryPlayer::declare(Declarations& d) {
  d.fileParameter("file", file_, "CSV trajectory: time,value[,value...] (read at init)");
  d.parameter("column", column_, 1.0, "1", "value column to play (1 = first after time; read at init)");
  d.parameter("loop", loop_, 0.0, "1", "1: repeat the trajectory, 0: hold the last value");
  d.parameter("time_offset", time_offset_, 0.0, "s", "simulated time at which the file's time 0 plays");
  d.parameter("scale", scale_, 1.0, "1", "factor applied to the values");
  d.parameter("offset", offset_, 0.0, "1", "added after scaling");
  d.output("y", y_, "1", "interpolated value");
  d.output("dy", dy_, "1/s", "slope of the current segment");
}

void TrajectoryPlayer::init() {
  if (file_.empty()) throw std::runtime_error("TrajectoryPlayer: no trajectory file set");
  const double c = std::round(column_);
  if (c < 1 || c != column_) throw std::invalid_argument("TrajectoryPlayer: column must be a whole number >= 1");
  const auto column = static_cast<std::size_t>(c);
  const CsvTable table = readCsvTable(file_, 2, "trajectory");
  if (table.rows.size() < 2)
    throw std::runtime_error(file_ + ": a trajectory needs at least 2 rows, found " +
                             std::to_string(table.rows.size()));
  if (table.rows.front().size() <= column)
    throw std::runtime_error(file_ + ":" + std::to_string(table.lines.front()) + ": no value column " +
                             std::to_string(column) + " (the file has " +
                             std::to_string(table.rows.front().size() - 1) + ")");
  times_.clear();
  values_.clear();
  for (std::size_t i = 0; i < table.rows.size(); ++i) {
    const double time = table.rows[i][0];
    if (i > 0 && !(time > times_.back()))
      throw std::runtime_error(file_ + ":" + std::to_string(table.lines[i]) + ": time " + std::to_string(time) +
                               " does not increase (previous row has " + std::to_string(times_.back()) + ")");
    times_.push_back(time);
    values_.push_back(table.rows[i][column]);
  }
  y_ = offset_ + scale_ * values_.front();
  dy_ = 0;
}

void TrajectoryPlayer::step(double t, double /*period*/) {
  if (times_.empty()) return;  // init() failed or was not called
  const double t0 = times_.front(), t1 = times_.back();
  double tau = t - time_offset_;
  if (loop_ != 0 && tau > t0) {
    tau = t0 + std::fmod(tau - t0, t1 - t0);
  }
  if (tau <= t0) {
    y_ = offset_ + scale_ * values_.front();
    dy_ = 0;
    return;
  }
  if (tau >= t1) {
    y_ = offset_ + scale_ * values_.back();
    dy_ = 0;
    return;
  }
  // times_[k] <= tau < times_[k + 1]
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), tau) - times_.begin()) - 1;
  const double slope = (values_[k + 1] - values_[k]) / (times_[k + 1] - times_[k]);
  y_ = offset_ + scale_ * (values_[k] + slope * (tau - times_[k]));
  dy_ = scale_ * slope;
}

}  // namespace chitin::stdlib
