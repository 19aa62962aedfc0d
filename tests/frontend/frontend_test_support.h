// Helpers shared by the front-end tests of the schema and the semantic passes:
// hand-built AST pieces (so a pass can be tested without the parser) and a
// runner that takes chitin source text through the whole front end.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "diagnostics/source_manager.h"
#include "passes/pipeline.h"

namespace chitin::testing {

// ---- hand-built AST ---------------------------------------------------------

inline SourceRange at(std::uint32_t line, std::uint32_t col = 1, std::uint32_t len = 1) {
  return SourceRange{0, line, col, line, col + len};
}

inline Value num(double v, Dimension d = {}, bool bare = false) {
  Value out = Value::makeNumber(v, d);
  out.bare = bare;
  return out;
}
inline Value bare(double v) { return num(v, {}, true); }
inline Value str(std::string s) { return Value::makeString(std::move(s)); }
inline Value ref(const std::string& dotted) {
  Value v;
  v.kind = Value::Kind::Reference;
  std::size_t start = 0;
  for (;;) {
    std::size_t dot = dotted.find('.', start);
    v.mutablePath().push_back(dotted.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return v;
}
inline Value tuple(std::vector<Value> elements, std::vector<std::string> names = {}) {
  names.resize(elements.size());
  return Value::makeTuple(std::move(elements), std::move(names));
}

inline ast::Statement prop(const std::string& name, Value v, std::uint32_t line = 1) {
  ast::Statement st;
  st.kind = ast::Statement::Kind::Property;
  st.name = name;
  st.range = at(line);
  st.name_range = at(line, 1, static_cast<std::uint32_t>(name.size()));
  v.range = at(line, 10);
  st.evaluated = std::move(v);
  return st;
}

inline ast::Statement block(const std::string& kind, const std::string& name, std::vector<ast::Statement> body,
                            std::uint32_t line = 1) {
  ast::Statement st;
  st.kind = ast::Statement::Kind::Block;
  st.keyword = kind;
  st.keyword_range = at(line, 1, static_cast<std::uint32_t>(kind.size()));
  st.name = name;
  st.name_range = at(line, static_cast<std::uint32_t>(kind.size()) + 2, static_cast<std::uint32_t>(name.size()));
  st.range = st.keyword_range;
  st.body = std::move(body);
  return st;
}

/// A file of many empty lines, so hand-built ranges render.
struct HandBuilt {
  SourceManager sources;
  FileId file = sources.add("hand.chitin", std::string(200, '\n'));
  DiagnosticEngine diags{sources, 100};
  ast::File ast;
  Namespace names;

  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags.diagnostics()) out.push_back(d.message);
    return out;
  }
};

// ---- whole front end on text ------------------------------------------------

struct FrontEndRun {
  std::unique_ptr<SourceManager> sources = std::make_unique<SourceManager>();
  std::unique_ptr<DiagnosticEngine> diags = std::make_unique<DiagnosticEngine>(*sources, 100);
  std::unique_ptr<CheckedDescription> result;

  std::vector<std::string> messages() const {
    std::vector<std::string> out;
    for (const Diagnostic& d : diags->diagnostics()) out.push_back(d.message);
    return out;
  }
  /// Every diagnostic rendered without colour (for failure messages).
  std::string rendered() const;
  bool clean() const { return result && result->complete && !diags->hasErrors() && diags->warningCount() == 0; }
};

inline std::string FrontEndRun::rendered() const {
  std::string out;
  for (const Diagnostic& d : diags->diagnostics()) {
    out += std::to_string(d.range.line) + ":" + std::to_string(d.range.col) + ": " + d.message + "\n";
    for (const DiagnosticNote& n : d.notes) out += "  note: " + n.message + "\n";
  }
  return out;
}

inline FrontEndRun runText(const std::string& text, FrontEndOptions options = {}) {
  FrontEndRun run;
  FileId id = run.sources->add("test.chitin", text);
  run.result = runFrontEnd(id, options, *run.sources, *run.diags);
  return run;
}

inline FrontEndRun runPath(const std::string& path, FrontEndOptions options = {}) {
  FrontEndRun run;
  run.result = runFrontEnd(path, options, *run.sources, *run.diags);
  return run;
}

}  // namespace chitin::testing
