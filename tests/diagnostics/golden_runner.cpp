// Runs chitin on one golden case and compares its diagnostics with the case's
// expectations. Usage: diagnostic_golden CHITIN CASE.chitin [check|run] [STDLIB]
//
// With `check` or `run` the case is one of tests/diagnostics/model/ (README.md):
// it runs as `chitin check --out OUT` or `chitin run --backend=interp --quiet
// --out OUT`, OUT a folder that does not exist, printed as "OUT"; both must give
// the case's diagnostics, and `check` must not create OUT (no side effects).
//
// The case runs in its own folder with NO_COLOR=1 and CHITIN_STDLIB=STDLIB
// (default ../../stdlib: the repository's stdlib, named the same on every
// machine), so positions in the main file print as "LINE:COL: ..." (the file
// name is stripped) and positions in other files as "inputs/other.chitin:LINE:COL: ...".
// Only the header line of each diagnostic and note is compared, not the quoted
// source and carets.
//
// Two modes (tests/diagnostics/README.md):
// - exact (`// expect: 3:25: error: ...`): the printed errors, warnings and
//   notes must equal the expected lines, in order;
// - loose, for the malformed-input corpus (tests/malformed/README.md):
//   `// expect-error-at: 3:7: SUBSTRING` (one per error; notes and warnings are
//   not compared) or `// expect: accepted (why)` (exit 0, no error).
// Either way the exit status must be 1 when an error is expected, else 0: an
// internal error (2), a crash, a signal or a run past 60 s always fails the case.
// `// command: run [OPTIONS]` runs `chitin run --backend=interp --quiet --out
// TMPDIR [OPTIONS]` instead of `chitin check` (for what only a run reports);
// OPTIONS may name another --backend;
// `// known-failure: WHY` turns the verdict around: the case passes while it
// still fails, and fails (so it is noticed) once chitin behaves as expected.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "runner_text.h"

namespace {

using runner_text::shellQuote;
using runner_text::startsWith;
using runner_text::trim;

// One loose expectation: an error whose header starts with `where: error: `
// and whose message contains `text`.
struct LooseError {
  std::string where;
  std::string text;
};

struct Case {
  std::vector<std::string> exact;  // `// expect:` lines
  std::vector<LooseError> loose;   // `// expect-error-at:` lines
  bool accepted = false;           // `// expect: accepted (...)`
  std::string args;
  std::string command = "check";
  std::string command_options;  // after the subcommand in `// command:`
  std::string known_failure;
  bool isLoose() const { return accepted || !loose.empty(); }
};

// Returns the text after `key` on the line, or false when the key is absent.
bool directive(const std::string& line, const std::string& key, std::string& value) {
  std::size_t at = line.find(key);
  if (at == std::string::npos) return false;
  value = trim(line.substr(at + key.size()));
  return true;
}

Case readCase(std::istream& in) {
  Case c;
  std::string value;
  for (std::string line; std::getline(in, line);) {
    if (directive(line, "// expect-error-at: ", value)) {
      if (!value.empty() && value.back() == ':') value += ' ';
      std::size_t colon = value.find(": ");
      c.loose.push_back(colon == std::string::npos ? LooseError{value, ""}
                                                   : LooseError{value.substr(0, colon), trim(value.substr(colon + 2))});
    } else if (directive(line, "// expect: ", value)) {
      if (startsWith(value, "accepted"))
        c.accepted = true;
      else
        c.exact.push_back(value);
    }
    if (directive(line, "// args: ", value)) c.args += " " + value;
    if (directive(line, "// command: ", value)) {
      const std::size_t space = value.find(' ');
      c.command = value.substr(0, space);
      c.command_options = space == std::string::npos ? "" : " " + trim(value.substr(space + 1));
    }
    if (directive(line, "// known-failure: ", value)) c.known_failure = value;
  }
  return c;
}

// The header lines of chitin's diagnostics (quoted source and carets dropped),
// with the main file's name stripped.
std::vector<std::string> diagnosticHeaders(const std::string& output, const std::string& file) {
  std::vector<std::string> headers;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == ' ') continue;
    if (line.find(": error: ") == std::string::npos && line.find(": warning: ") == std::string::npos &&
        line.find(": note: ") == std::string::npos)
      continue;
    if (startsWith(line, file + ":")) line = line.substr(file.size() + 1);
    headers.push_back(trim(line));
  }
  return headers;
}

// Every printed error matches one loose expectation and every expectation one
// error (order free).
bool looseMatch(const std::vector<LooseError>& expected, const std::vector<std::string>& headers) {
  std::vector<std::string> errors;
  for (const std::string& h : headers)
    if (h.find(": error: ") != std::string::npos) errors.push_back(h);
  if (errors.size() != expected.size()) return false;
  std::vector<bool> used(errors.size(), false);
  for (const LooseError& e : expected) {
    bool found = false;
    for (std::size_t i = 0; i < errors.size() && !found; ++i) {
      if (used[i] || !startsWith(errors[i], e.where + ": error: ")) continue;
      if (errors[i].find(e.text, e.where.size() + 9) == std::string::npos) continue;
      used[i] = found = true;
    }
    if (!found) return false;
  }
  return true;
}

// Generous: under a loaded 2-core CI a `source =` compile takes seconds; the
// limit is only there to turn a hang into a failure.
constexpr int kTimeoutSeconds = 60;

// Every occurrence of `from` in `s` replaced by `to`.
std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

std::string describeStatus(int status) {
  if (WIFEXITED(status) && WEXITSTATUS(status) == 124) return "timed out after " + std::to_string(kTimeoutSeconds) + " s";
  if (WIFEXITED(status)) return "exit " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return "signal " + std::to_string(WTERMSIG(status));
  return "status " + std::to_string(status);
}

void printExpectations(const Case& c) {
  for (const std::string& e : c.exact) std::cerr << "// expect: " << e << "\n";
  for (const LooseError& e : c.loose) std::cerr << "// expect-error-at: " << e.where << ": " << e.text << "\n";
  if (c.accepted) std::cerr << "// expect: accepted\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::string mode, stdlib = "../../stdlib";
  for (int i = 3; i < argc; ++i) (std::string(argv[i]) == "check" || std::string(argv[i]) == "run" ? mode : stdlib) = argv[i];
  if (argc < 3 || argc > 5) {
    std::cerr << "usage: diagnostic_golden CHITIN CASE.chitin [check|run] [STDLIB]\n";
    return 2;
  }
  const std::string chitin = argv[1];
  const std::string path = argv[2];
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);

  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << "cannot read " << path << "\n";
    return 2;
  }
  const Case c = readCase(in);
  if (c.isLoose() && !c.exact.empty()) {
    std::cerr << path << ": mixes `// expect:` diagnostics with the loose `expect-error-at`/`accepted` forms\n";
    return 2;
  }
  if (c.command != "check" && c.command != "run") {
    std::cerr << path << ": unknown `// command: " << c.command << "` (check or run)\n";
    return 2;
  }

  if (chdir(dir.c_str()) != 0) {
    std::cerr << "cannot enter " << dir << "\n";
    return 2;
  }
  const std::string command_name = mode.empty() ? c.command : mode;
  std::string out_dir;
  std::string command_args = " check";
  if (command_name == "run" || !mode.empty()) {
    std::string tmpl = (std::filesystem::temp_directory_path() / "chitin-golden-XXXXXX").string();
    if (mkdtemp(tmpl.data()) == nullptr) {
      std::cerr << "cannot make a temporary folder\n";
      return 2;
    }
    out_dir = tmpl + "/out";  // does not exist yet: check must not create it
    const bool own_backend = c.command_options.find("--backend") != std::string::npos;
    command_args = (command_name == "run" ? std::string(" run --quiet") + (own_backend ? "" : " --backend=interp")
                                          : std::string(" check")) +
                   " --out " + shellQuote(out_dir);
  }
  command_args += replaceAll(c.command_options, " --quiet", "");
  // chitin's own time limit, well inside CTest's: a hang shows as "timed out", and
  // a known failure that hangs still counts as failing.
  const std::string command = "NO_COLOR=1 CHITIN_STDLIB=" + shellQuote(stdlib) + " timeout " +
                              std::to_string(kTimeoutSeconds) + " " + shellQuote(chitin) + command_args + c.args + " " +
                              shellQuote(file) + " 2>&1 </dev/null";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    std::cerr << "cannot run " << command << "\n";
    return 2;
  }
  std::string output;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  const int status = pclose(pipe);
  // Paths chitin makes absolute (a `source =` file) print relative to the case's folder.
  output = replaceAll(output, std::filesystem::current_path().string() + "/", "");
  bool created = false;
  if (!out_dir.empty()) {
    output = replaceAll(output, out_dir, "OUT");
    created = command_name == "check" && std::filesystem::exists(out_dir);
    std::error_code ignored;
    std::filesystem::remove_all(std::filesystem::path(out_dir).parent_path(), ignored);
  }
  const int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  const std::vector<std::string> actual = diagnosticHeaders(output, file);

  bool expect_error = !c.loose.empty();
  for (const std::string& e : c.exact)
    if (e.find(": error: ") != std::string::npos || startsWith(e, "chitin: error:")) expect_error = true;
  const int expected_exit = expect_error ? 1 : 0;
  const bool diagnostics_ok = c.isLoose() ? looseMatch(c.loose, actual) : actual == c.exact;
  const bool ok = diagnostics_ok && exit_code == expected_exit && !created;
  if (created) std::cerr << "chitin check created its --out folder\n";

  if (!c.known_failure.empty()) {
    if (!ok) {
      std::cout << "expected failure (" << describeStatus(status) << "): known-failure: " << c.known_failure << "\n";
      return 0;
    }
    std::cerr << "case " << path << " is marked `known-failure: " << c.known_failure
              << "` but now behaves as expected: remove the known-failure line\n";
    return 1;
  }
  if (!ok) {
    std::cerr << "case " << path << " failed (" << describeStatus(status) << ", expected exit " << expected_exit << ")\n";
    std::cerr << "--- expected\n";
    printExpectations(c);
    std::cerr << "--- actual\n";
    for (const std::string& a : actual) std::cerr << "// expect: " << a << "\n";
    std::cerr << "--- full output\n" << output;
    return 1;
  }
  return 0;
}
