#include "diagnostics/diagnostics.h"

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <ostream>

namespace chitin {
namespace {

const char* kReset = "\033[0m";
const char* kBold = "\033[1m";

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "error";
}

const char* severityColour(Severity s) {
  switch (s) {
    case Severity::Error: return "\033[1;31m";
    case Severity::Warning: return "\033[1;35m";
    case Severity::Note: return "\033[1;36m";
  }
  return "";
}

// Makes a source line safe to print: tabs stay (so carets line up), other
// control bytes and NULs become '?'. Bytes >= 0x80 pass through unchanged.
std::string printable(std::string_view line) {
  std::string out(line);
  for (char& c : out) {
    unsigned char u = static_cast<unsigned char>(c);
    if ((u < 0x20 && c != '\t') || u == 0x7f) c = '?';
  }
  return out;
}

constexpr std::size_t kMaxQuotedLine = 300;
// A diagnostic repeated in many instantiations names this many of them.
constexpr std::size_t kShownInstances = 3;

}  // namespace

Diagnostic& DiagnosticEngine::add(Severity severity, SourceRange at, std::string message, const std::string& same_as) {
  if (severity == Severity::Error) ++error_count_;
  if (severity == Severity::Warning) ++warning_count_;
  std::string key;
  if (!context_.empty()) {
    key = std::to_string(static_cast<int>(severity)) + ':' + std::to_string(at.file) + ':' + std::to_string(at.line) +
          ':' + std::to_string(at.col) + ':' + std::to_string(at.end_line) + ':' + std::to_string(at.end_col) + ':' +
          (same_as.empty() ? message : same_as);
    auto it = by_site_.find(key);
    if (it != by_site_.end()) {
      Diagnostic& first = diagnostics_[it->second];
      ++first.instances;
      if (first.more_instances.size() + 1 < kShownInstances)
        first.more_instances.emplace_back(context_.rbegin(), context_.rend());
      scratch_ = Diagnostic{};
      return scratch_;
    }
  }
  if (severity == Severity::Error && ++distinct_errors_ > max_errors_) {
    scratch_ = Diagnostic{};
    return scratch_;
  }
  Diagnostic d;
  d.severity = severity;
  d.range = at;
  d.message = std::move(message);
  if (!key.empty()) by_site_.emplace(std::move(key), diagnostics_.size());
  diagnostics_.push_back(std::move(d));
  Diagnostic& stored = diagnostics_.back();
  for (auto it = context_.rbegin(); it != context_.rend(); ++it) stored.notes.push_back(*it);
  stored.context_notes = context_.size();
  return stored;
}

Diagnostic& DiagnosticEngine::error(SourceRange at, std::string message, const std::string& same_as) {
  return add(Severity::Error, at, std::move(message), same_as);
}

Diagnostic& DiagnosticEngine::warning(SourceRange at, std::string message, const std::string& same_as) {
  return add(Severity::Warning, at, std::move(message), same_as);
}

static void renderHeader(std::ostream& out, const SourceManager& sources, const SourceRange& r,
                         Severity s, const std::string& message, bool colour) {
  if (colour) out << kBold;
  if (r.valid() && r.file < sources.size()) {
    out << sources.file(r.file).path << ':' << r.line << ':' << r.col << ": ";
  } else {
    out << "chitin: ";
  }
  if (colour) out << severityColour(s);
  out << severityName(s) << ": ";
  if (colour) out << kReset << kBold;
  out << message;
  if (colour) out << kReset;
  out << '\n';
}

static void renderSnippet(std::ostream& out, const SourceManager& sources, const SourceRange& r,
                          bool colour) {
  if (!r.valid() || r.file >= sources.size()) return;
  const SourceFile& f = sources.file(r.file);
  std::string_view text = f.line(r.line);
  if (text.size() > kMaxQuotedLine) return;  // minified or binary input: position is enough
  std::string line = printable(text);
  std::string number = std::to_string(r.line);
  std::string gutter(number.size(), ' ');
  out << ' ' << number << " | " << line << '\n';
  out << ' ' << gutter << " | ";
  std::size_t start = r.col > 0 ? r.col - 1 : 0;
  std::size_t end = (r.end_line == r.line && r.end_col > r.col) ? r.end_col - 1 : start + 1;
  if (r.end_line > r.line) end = line.size();
  if (start > line.size()) start = line.size();
  if (end > line.size()) end = std::max(line.size(), start + 1);
  std::string marker;
  for (std::size_t i = 0; i < start; ++i) marker += (line[i] == '\t') ? '\t' : ' ';
  if (colour) marker += "\033[1;32m";
  marker += '^';
  for (std::size_t i = start + 1; i < end; ++i) marker += '~';
  if (colour) marker += kReset;
  out << marker << '\n';
}

void DiagnosticEngine::renderOne(std::ostream& out, const Diagnostic& d, bool colour) const {
  renderHeader(out, *sources_, d.range, d.severity, d.message, colour);
  renderSnippet(out, *sources_, d.range, colour);
  auto note = [&](const DiagnosticNote& n) {
    SourceRange at = n.range.valid() ? n.range : d.range;
    renderHeader(out, *sources_, at, Severity::Note, n.message, colour);
    if (n.range.valid()) renderSnippet(out, *sources_, n.range, colour);
  };
  if (d.instances <= 1) {
    for (const DiagnosticNote& n : d.notes) note(n);
    return;
  }
  // Its own notes, then where it was instantiated: the first few sites.
  const std::size_t context = std::min(d.context_notes, d.notes.size());
  for (std::size_t i = context; i < d.notes.size(); ++i) note(d.notes[i]);
  std::string heading = "in " + std::to_string(d.instances) + " instantiations";
  if (d.instances > kShownInstances) heading += ", the first " + std::to_string(kShownInstances);
  note({SourceRange{}, heading + ":"});
  for (std::size_t i = 0; i < context; ++i) note(d.notes[i]);
  for (const std::vector<DiagnosticNote>& instance : d.more_instances)
    for (const DiagnosticNote& n : instance) note(n);
}

void DiagnosticEngine::render(std::ostream& out, bool colour) const {
  for (const Diagnostic& d : diagnostics_) renderOne(out, d, colour);
  if (distinct_errors_ > max_errors_) {
    renderHeader(out, *sources_, SourceRange{}, Severity::Note,
                 "too many errors (" + std::to_string(error_count_) + "); only the first " +
                     std::to_string(max_errors_) + " are shown",
                 colour);
  }
}

bool useColour(int fd) {
  const char* no_colour = std::getenv("NO_COLOR");
  if (no_colour != nullptr && no_colour[0] != '\0') return false;
  return isatty(fd) != 0;
}

}  // namespace chitin
