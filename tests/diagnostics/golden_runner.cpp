// Runs `chitin check` (or the case's `// command:`) on one golden case and compares its diagnostics with the
// case's `// expect:` lines. Usage: diagnostic_golden CHITIN CASE.chitin
//
// The case runs in its own folder with NO_COLOR=1 and CHITIN_STDLIB=../../stdlib
// (the repository's stdlib, named the same on every machine), so positions in the main
// file print as "LINE:COL: ..." (the file name is stripped) and positions in
// other files as "inputs/other.chitin:LINE:COL: ...". Only the header line of
// each diagnostic and note is compared, not the quoted source and carets.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

std::string trim(const std::string& s) {
  std::size_t b = s.find_first_not_of(" \t\r");
  std::size_t e = s.find_last_not_of(" \t\r");
  return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

std::string shellQuote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: diagnostic_golden CHITIN CASE.chitin\n";
    return 2;
  }
  const std::string chitin = argv[1];
  const std::string path = argv[2];
  const std::size_t slash = path.find_last_of('/');
  const std::string dir = slash == std::string::npos ? "." : path.substr(0, slash);
  const std::string file = slash == std::string::npos ? path : path.substr(slash + 1);

  std::ifstream in(path);
  if (!in) {
    std::cerr << "cannot read " << path << "\n";
    return 2;
  }
  std::vector<std::string> expected;
  std::string args;
  std::string subcommand = "check";
  for (std::string line; std::getline(in, line);) {
    std::size_t at = line.find("// expect: ");
    if (at != std::string::npos) expected.push_back(trim(line.substr(at + 11)));
    at = line.find("// args: ");
    if (at != std::string::npos) args += " " + trim(line.substr(at + 9));
    at = line.find("// command: ");
    if (at != std::string::npos) subcommand = trim(line.substr(at + 12));
  }

  if (chdir(dir.c_str()) != 0) {
    std::cerr << "cannot enter " << dir << "\n";
    return 2;
  }
  const std::string command = "NO_COLOR=1 CHITIN_STDLIB=../../stdlib " + shellQuote(chitin) + " " + subcommand + args + " " + shellQuote(file) + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) {
    std::cerr << "cannot run " << command << "\n";
    return 2;
  }
  std::string output;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  int status = pclose(pipe);
  int exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;

  std::vector<std::string> actual;
  std::istringstream lines(output);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line[0] == ' ') continue;  // quoted source and carets
    if (line.find(": error: ") == std::string::npos && line.find(": warning: ") == std::string::npos &&
        line.find(": note: ") == std::string::npos)
      continue;
    if (startsWith(line, file + ":")) line = line.substr(file.size() + 1);
    actual.push_back(trim(line));
  }

  bool expect_error = false;
  for (const std::string& e : expected)
    if (e.find(": error: ") != std::string::npos || startsWith(e, "chitin: error:")) expect_error = true;
  const int expected_exit = expect_error ? 1 : 0;

  bool ok = actual == expected && exit_code == expected_exit;
  if (!ok) {
    std::cerr << "case " << path << " failed (exit " << exit_code << ", expected " << expected_exit << ")\n";
    std::cerr << "--- expected\n";
    for (const std::string& e : expected) std::cerr << "// expect: " << e << "\n";
    std::cerr << "--- actual\n";
    for (const std::string& a : actual) std::cerr << "// expect: " << a << "\n";
    std::cerr << "--- full output\n" << output;
    return 1;
  }
  return 0;
}
