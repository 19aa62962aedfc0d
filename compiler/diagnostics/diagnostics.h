// User-facing diagnostics: errors and warnings about the user's files, each with
// a source position, rendered like GCC/clang:
//
//   hexapod.chitin:12:5: error: unknown property 'noiseamplitute' in INPUTVAR 'angle'
//      12 |     noiseamplitute = 0.1;
//         |     ^~~~~~~~~~~~~~
//   hexapod.chitin:12:5: note: did you mean 'noiseamplitude'?
#pragma once

#include <cstddef>
#include <iosfwd>
#include <string>
#include <unordered_map>
#include <vector>

#include "diagnostics/source_manager.h"

namespace chitin {

enum class Severity { Error, Warning, Note };

struct DiagnosticNote {
  SourceRange range;  // may be invalid: then the note has no position
  std::string message;
};

struct Diagnostic {
  Severity severity = Severity::Error;
  SourceRange range;  // may be invalid for errors not tied to a file (command line)
  std::string message;
  std::vector<DiagnosticNote> notes;
  /// How many of `notes`, at the front, are the engine's context (instantiation
  /// and include sites of the first instance reported).
  std::size_t context_notes = 0;
  /// The same diagnostic (severity, position, message) reported under other
  /// contexts, i.e. from other instantiations of a template, is kept once:
  /// the count of instances, and the context notes of the next few of them.
  std::size_t instances = 1;
  std::vector<std::vector<DiagnosticNote>> more_instances;

  Diagnostic& note(std::string message, SourceRange at = {}) {
    notes.push_back({at, std::move(message)});
    return *this;
  }
};

/// Collects diagnostics from every pass. After `max_errors` errors further ones
/// are counted but not stored, and rendering ends with a "too many errors" line.
/// A diagnostic repeated under another context (the same error in each
/// instance of a template) is counted, and stored once with "in N
/// instantiations" notes; the notes added to a repeat are dropped.
class DiagnosticEngine {
public:
  explicit DiagnosticEngine(const SourceManager& sources, std::size_t max_errors = 20)
      : sources_(&sources), max_errors_(max_errors) {}

  /// Adds an error; the returned reference takes notes (`.note("did you mean ...")`).
  /// Once the cap is reached it returns a scratch diagnostic that is dropped.
  /// `same_as`, when not empty, replaces the message in telling repeats apart:
  /// a message that names its template instance ("LINK 'bot.lf.a'") passes
  /// the message with the instance left out, so every instance's is the same.
  Diagnostic& error(SourceRange at, std::string message, const std::string& same_as = "");
  Diagnostic& warning(SourceRange at, std::string message, const std::string& same_as = "");

  /// Notes added to every diagnostic reported while this context is pushed,
  /// e.g. "in instantiation of template 'LEG' here". Innermost first when rendered.
  void pushContext(DiagnosticNote note) { context_.push_back(std::move(note)); }
  void popContext() { context_.pop_back(); }

  bool hasErrors() const { return error_count_ > 0; }
  std::size_t errorCount() const { return error_count_; }
  std::size_t warningCount() const { return warning_count_; }
  bool capReached() const { return distinct_errors_ >= max_errors_; }
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

  /// Renders all diagnostics in the order reported. `colour` adds ANSI colours.
  void render(std::ostream& out, bool colour) const;
  /// Renders one diagnostic (used by render and by tests).
  void renderOne(std::ostream& out, const Diagnostic& d, bool colour) const;

  const SourceManager& sources() const { return *sources_; }

private:
  Diagnostic& add(Severity severity, SourceRange at, std::string message, const std::string& same_as);

  const SourceManager* sources_;
  std::size_t max_errors_;
  std::size_t error_count_ = 0;
  std::size_t distinct_errors_ = 0;  // not counting repeats merged into an earlier one
  std::size_t warning_count_ = 0;
  std::vector<Diagnostic> diagnostics_;
  std::vector<DiagnosticNote> context_;
  /// Diagnostics reported under a context, by severity, position and message: index in diagnostics_.
  std::unordered_map<std::string, std::size_t> by_site_;
  Diagnostic scratch_;
};

/// Whether to colour output on this stream: only a TTY, and never with NO_COLOR set.
bool useColour(int fd);

}  // namespace chitin
