// Runs every shell command shown in README.md and docs/*.md, so that examples
// cannot rot. Usage: doc_commands CHITIN SOURCE_DIR
//
// A command is a line of a ```sh (or ```bash) block, or a line of a plain ```
// block that starts with `chitin WORD` or `build/chitin WORD`, WORD a
// subcommand or option (so chitin's output, "chitin run: ...", is no command).
// Lines ending in '\' continue on the next; a trailing `# comment` is dropped.
// Each runs with `sh -c`, in the order the files show them, in one fresh
// temporary folder that links `examples/` and `stdlib/` from the source tree:
// `chitin` and `build/chitin` become the CHITIN under test and every `/tmp/`
// becomes the temporary folder, so outputs never leave it. The JIT cache is
// the folder's own (CHITIN_CACHE_DIR).
//
// A command must exit 0, or with the status an HTML comment right before its
// block gives: `<!-- test: exit 1 -->`. The tables below list the commands that
// cannot run here (with why) and those that fail today because of a known bug:
// a known failure must still fail, and every table entry must match a command,
// so a fixed bug or a changed doc is noticed.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "runner_text.h"

namespace fs = std::filesystem;

namespace {

using runner_text::shellQuote;
using runner_text::startsWith;
using runner_text::trim;

// A command is matched by the file that shows it and the start of its text.
struct Listed {
  const char* file;
  const char* prefix;
  const char* reason;
};

const Listed kExcluded[] = {
    {"README.md", "scripts/quickstart demo", "installs packages with apt-get and rebuilds chitin"},
    {"README.md", "scripts/quickstart test", "installs packages, rebuilds and runs the whole suite and the fuzzer"},
    {"README.md", "build/bench/", "benchmarks: minutes each, not built in every configuration, timing is not a test"},
    {"docs/backends.md", "chitin build examples/hexapod/hexapod.chitin -o hexapod [",
     "a synopsis ([--set P=V].. stands for options); README.md runs the real `chitin build`"},
    {"docs/backends.md", "./hexapod --duration 2",
     "needs the executable of the synopsis line above; README.md runs a built executable"},
    {"docs/language.md", "chitin check myrobot.chitin", "myrobot.chitin stands for the reader's own file"},
    {"docs/model-compiler.md", "chitin run FILE", "a synopsis (FILE, T, PATH=VALUE stand for arguments)"},
};

// Commands that fail today because of a known bug: none at the moment (add
// {file, prefix, why} here rather than deleting a documented command).
const std::vector<Listed> kKnownFailures;

struct Command {
  std::string file;
  int line = 0;
  std::string text;
  int expected_exit = 0;
};


// The line without a trailing `# comment` (a '#' outside quotes, after a blank).
std::string withoutComment(const std::string& line) {
  char quote = 0;
  for (std::size_t i = 0; i < line.size(); ++i) {
    char c = line[i];
    if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '\'' || c == '"') {
      quote = c;
    } else if (c == '#' && (i == 0 || line[i - 1] == ' ' || line[i - 1] == '\t')) {
      return trim(line.substr(0, i));
    }
  }
  return trim(line);
}

bool isChitinCommand(const std::string& line) {
  static const std::regex command("^(build/)?chitin [a-z-][a-z-]*( |$)");
  return std::regex_search(line, command);
}

// `<!-- test: exit N -->` on the last non-blank line before a fence.
int expectedExit(const std::vector<std::string>& lines, std::size_t fence) {
  static const std::regex marker("<!--\\s*test:\\s*exit\\s+([0-9]+)\\s*-->");
  for (std::size_t i = fence; i-- > 0;) {
    if (trim(lines[i]).empty()) continue;
    std::smatch m;
    return std::regex_search(lines[i], m, marker) ? std::stoi(m[1]) : 0;
  }
  return 0;
}

void extractBlock(const std::string& file, const std::vector<std::string>& lines, std::size_t open, std::size_t close,
                  bool shell, std::vector<Command>& out) {
  const int exit_code = expectedExit(lines, open);
  for (std::size_t i = open + 1; i < close; ++i) {
    std::string text = trim(lines[i]);
    if (text.empty() || text[0] == '#') continue;
    if (!shell && !isChitinCommand(text)) continue;
    const int first = static_cast<int>(i) + 1;
    while (!text.empty() && text.back() == '\\' && i + 1 < close) {
      text.pop_back();
      text = trim(text) + " " + trim(lines[++i]);
    }
    out.push_back({file, first, withoutComment(text), exit_code});
  }
}

std::vector<Command> extractCommands(const fs::path& source, const std::string& file) {
  std::ifstream in(source / file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<Command> commands;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::string fence = trim(lines[i]);
    if (!startsWith(fence, "```")) continue;
    std::size_t close = i + 1;
    while (close < lines.size() && !startsWith(trim(lines[close]), "```")) ++close;
    const std::string lang = trim(fence.substr(3));
    bool shell = lang == "sh" || lang == "bash" || lang == "shell";
    if (shell || lang.empty()) extractBlock(file, lines, i, close, shell, commands);
    i = close;
  }
  return commands;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The command as it runs here: chitin under test, /tmp/ inside the scratch folder.
std::string localCommand(const std::string& text, const std::string& chitin, const std::string& scratch) {
  // /tmp/ first: the build (so chitin's own path) may itself lie under /tmp.
  std::string s = replaceAll(text, "/tmp/", scratch + "/");
  if (startsWith(s, "build/chitin ")) s = shellQuote(chitin) + s.substr(12);
  else if (startsWith(s, "chitin ")) s = shellQuote(chitin) + s.substr(6);
  return s;
}

const Listed* find(const Command& c, const Listed* begin, const Listed* end, std::vector<bool>& used) {
  for (const Listed* l = begin; l != end; ++l) {
    if (c.file == l->file && startsWith(c.text, l->prefix)) {
      used[l - begin] = true;
      return l;
    }
  }
  return nullptr;
}

// Runs `command` with sh in `dir`; returns its exit status (-1: killed) and output.
int runShell(const std::string& command, const std::string& dir, std::string& output) {
  const std::string line = "cd " + shellQuote(dir) + " && timeout 300 sh -c " + shellQuote(command) + " 2>&1 </dev/null";
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) return -1;
  char buffer[4096];
  while (std::size_t n = fread(buffer, 1, sizeof buffer, pipe)) output.append(buffer, n);
  int status = pclose(pipe);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: doc_commands CHITIN SOURCE_DIR\n";
    return 2;
  }
  const std::string chitin = fs::absolute(argv[1]).string();
  const fs::path source = fs::absolute(argv[2]);

  std::vector<std::string> files = {"README.md"};
  std::vector<std::string> docs;
  for (const fs::directory_entry& e : fs::directory_iterator(source / "docs"))
    if (e.path().extension() == ".md") docs.push_back("docs/" + e.path().filename().string());
  std::sort(docs.begin(), docs.end());
  files.insert(files.end(), docs.begin(), docs.end());

  std::string scratch = (fs::temp_directory_path() / "chitin-doc-commands-XXXXXX").string();
  if (mkdtemp(scratch.data()) == nullptr) {
    std::cerr << "cannot make a temporary folder\n";
    return 2;
  }
  fs::create_directory_symlink(source / "examples", fs::path(scratch) / "examples");
  fs::create_directory_symlink(source / "stdlib", fs::path(scratch) / "stdlib");
  setenv("CHITIN_CACHE_DIR", (scratch + "/jit-cache").c_str(), 1);
  setenv("NO_COLOR", "1", 1);

  std::vector<bool> excluded_used(std::size(kExcluded)), known_used(kKnownFailures.size());
  int failures = 0, ran = 0;
  for (const std::string& file : files) {
    for (const Command& c : extractCommands(source, file)) {
      const std::string where = c.file + ":" + std::to_string(c.line) + ": ";
      if (const Listed* x = find(c, std::begin(kExcluded), std::end(kExcluded), excluded_used)) {
        std::cout << where << "excluded (" << x->reason << "): " << c.text << "\n";
        continue;
      }
      const Listed* known = find(c, kKnownFailures.data(), kKnownFailures.data() + kKnownFailures.size(), known_used);
      std::string output;
      const int status = runShell(localCommand(c.text, chitin, scratch), scratch, output);
      ++ran;
      const bool ok = status == c.expected_exit;
      if (known != nullptr && !ok) {
        std::cout << where << "known failure (exit " << status << "; " << known->reason << "): " << c.text << "\n";
      } else if (known != nullptr) {
        std::cout << where << "FAILED: listed as a known failure (" << known->reason
                  << ") but now exits " << status << " as expected; remove it from kKnownFailures: " << c.text << "\n";
        ++failures;
      } else if (ok) {
        std::cout << where << "ok: " << c.text << "\n";
      } else {
        std::cout << where << "FAILED (exit " << status << ", expected " << c.expected_exit << "): " << c.text << "\n"
                  << output << "\n";
        ++failures;
      }
    }
  }
  for (std::size_t i = 0; i < std::size(kExcluded); ++i) {
    if (excluded_used[i]) continue;
    std::cout << "FAILED: exclusion matches no command: " << kExcluded[i].file << ": " << kExcluded[i].prefix << "\n";
    ++failures;
  }
  for (std::size_t i = 0; i < kKnownFailures.size(); ++i) {
    if (known_used[i]) continue;
    std::cout << "FAILED: known failure matches no command: " << kKnownFailures[i].file << ": "
              << kKnownFailures[i].prefix << "\n";
    ++failures;
  }
  std::error_code ignored;
  fs::remove_all(scratch, ignored);
  std::cout << ran << " commands run, " << failures << " failures\n";
  return failures == 0 ? 0 : 1;
}
