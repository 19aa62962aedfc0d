// Shared helpers of the backend tests: running chitin and built executables
// without a shell, in-process runs with either backend, and CSV comparison.
#pragma once

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "backend/jit_backend.h"
#include "backend/run_experiment.h"
#include "model/compile_model.h"
#include "model_test_support.h"

extern char** environ;

namespace chitin::backend::test {

namespace fs = std::filesystem;

inline std::string chitinBinary() { return std::string(CHITIN_BINARY_DIR) + "/chitin"; }
inline std::string examplesDir() { return CHITIN_EXAMPLES_DIR; }
inline std::string dataDir() { return CHITIN_BACKEND_TEST_DATA; }
/// Controller sources shared with tests/jit.
inline std::string controllerDataDir() { return CHITIN_CONTROLLER_TEST_DATA; }

/// A fresh, empty folder under the build tree (paths with a space: they must work).
inline std::string freshDir(const std::string& name) {
  fs::path dir = fs::path(CHITIN_BINARY_DIR) / "tests" / "backend" / "work dir" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

struct Result {
  int status = -1;
  std::string output;  // stdout and stderr
};

/// Runs argv (argv[0] searched on PATH) with extra environment entries ("NAME=VALUE"
/// replaces NAME); no shell.
inline Result runProgram(const std::vector<std::string>& argv, const std::vector<std::string>& env_overrides = {}) {
  Result r;
  char name[] = "/tmp/chitin_backend_test_XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0) return r;
  std::vector<std::string> env;
  for (char** e = environ; *e != nullptr; ++e) {
    std::string entry = *e;
    bool replaced = false;
    for (const std::string& o : env_overrides)
      replaced = replaced || entry.compare(0, o.find('=') + 1, o, 0, o.find('=') + 1) == 0;
    if (!replaced) env.push_back(entry);
  }
  env.insert(env.end(), env_overrides.begin(), env_overrides.end());
  std::vector<char*> envp, args;
  for (std::string& e : env) envp.push_back(e.data());
  envp.push_back(nullptr);
  std::vector<std::string> argv_copy = argv;
  for (std::string& a : argv_copy) args.push_back(a.data());
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, fd, STDOUT_FILENO);
  posix_spawn_file_actions_adddup2(&actions, fd, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, args[0], &actions, nullptr, args.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  if (rc == 0) {
    int raw = 0;
    ::waitpid(pid, &raw, 0);
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  }
  ::close(fd);
  std::ifstream in(name);
  std::ostringstream s;
  s << in.rdbuf();
  r.output = s.str();
  ::unlink(name);
  return r;
}

/// `chitin ARGS...`.
inline Result chitin(std::vector<std::string> args, const std::vector<std::string>& env = {}) {
  args.insert(args.begin(), chitinBinary());
  return runProgram(args, env);
}

/// Front end and model compiler in this process, logs into `out`; null with
/// the messages in `error` when something fails.
inline std::unique_ptr<model::CompiledExperiment> compileInProcess(const std::string& file, model::CompileOptions options,
                                                                   const std::vector<std::string>& sets,
                                                                   std::string& error) {
  SourceManager sources;
  DiagnosticEngine diags(sources);
  std::ostringstream messages;
  // As runExperiment: the --set values first, a const among them for the front end.
  if (!parseSets(sets, sources, diags, options)) {
    diags.render(messages, false);
    error = "--set: " + messages.str();
    return nullptr;
  }
  const std::map<std::string, ConstOverride> consts = takeConstOverrides(options);
  FrontEndOptions front_end;
  front_end.const_overrides = &consts;
  auto description = runFrontEnd(file, front_end, sources, diags);
  if (!description || diags.hasErrors()) {
    diags.render(messages, false);
    error = "front end: " + messages.str();
    return nullptr;
  }
  auto compiled = model::compileModel(*description, diags, options);
  if (!compiled) {
    diags.render(messages, false);
    error = "model compiler: " + messages.str();
  }
  return compiled;
}

/// Runs `file` in this process for `duration` with the interpreter or the JIT
/// backend, logs into `out`. Returns "" or what went wrong.
inline std::string runInProcess(const std::string& file, const std::string& out, long seed, bool jit,
                                const std::vector<std::string>& sets = {}, double duration = 1.0) {
  model::CompileOptions options;
  options.duration = duration;
  options.seed = seed;
  options.output_dir = out;
  options.force = true;
  std::string error;
  auto compiled = compileInProcess(file, options, sets, error);
  if (!compiled) return error;
  std::ostringstream messages;
  JitInstall install;
  if (jit) {
    if (installJitDynamics(*compiled, codegen::CodegenOptions{}, install, messages) != 0) return messages.str();
    if (compiled->model.compiled_dynamics == nullptr) return "the JIT installed no dynamics";
  } else if (compiled->model.compiled_dynamics != nullptr) {
    return "the interpreter run has compiled dynamics";
  }
  auto simulation = model::makeSimulation(*compiled);
  const sim::RunSummary summary = simulation->run();
  simulation->finish();
  if (summary.diverged) return "diverged";
  return "";
}

using model::test::Table;
/// A CSV log with its header cells as written (units included).
inline Table readCsv(const std::string& path) { return model::test::readCsv(path, /*keep_units=*/true); }

/// Every log file (CSV) in `dir`, by file name.
inline std::vector<std::string> logFiles(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".csv") out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

/// Compares two logs column by column: |a - b| <= tol * max(|a|, |b|, peak |column|).
/// Returns "" or the first difference; `max_difference` gets the largest
/// difference relative to that scale.
inline std::string compareTables(const Table& a, const Table& b, double tol, double* max_difference = nullptr) {
  if (a.columns != b.columns) return "different columns";
  if (a.rows.size() != b.rows.size())
    return "different row counts: " + std::to_string(a.rows.size()) + " vs " + std::to_string(b.rows.size());
  if (a.rows.empty()) return "no rows";
  double worst = 0;
  std::string first;
  for (std::size_t c = 0; c < a.columns.size(); ++c) {
    double peak = 0;
    for (const auto& row : a.rows)
      if (c < row.size()) peak = std::max(peak, std::abs(row[c]));
    for (std::size_t r = 0; r < a.rows.size(); ++r) {
      if (c >= a.rows[r].size() || c >= b.rows[r].size()) return "short row " + std::to_string(r);
      const double x = a.rows[r][c], y = b.rows[r][c];
      const double scale = std::max({std::abs(x), std::abs(y), peak});
      const double d = scale > 0 ? std::abs(x - y) / scale : std::abs(x - y);
      if (!(d <= tol) && first.empty()) {
        std::ostringstream s;
        s.precision(17);
        s << "column '" << a.columns[c] << "' row " << r << ": " << x << " vs " << y << " (relative " << d << ")";
        first = s.str();
      }
      if (d > worst || std::isnan(d)) worst = std::isnan(d) ? INFINITY : d;
    }
  }
  if (max_difference != nullptr) *max_difference = worst;
  return first;
}

/// Compares every log of two output folders.
inline std::string compareFolders(const std::string& a, const std::string& b, double tol = 1e-9) {
  const std::vector<std::string> files = logFiles(a);
  if (files.empty()) return "no logs in '" + a + "'";
  if (files != logFiles(b)) return "different log files in '" + a + "' and '" + b + "'";
  for (const std::string& f : files) {
    const std::string d = compareTables(readCsv(a + "/" + f), readCsv(b + "/" + f), tol);
    if (!d.empty()) return f + ": " + d;
  }
  return "";
}

}  // namespace chitin::backend::test
