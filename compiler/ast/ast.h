// chitin's own syntax tree. The parser (compiler/parse/) builds it from ANTLR's
// parse tree; no ANTLR type appears here or anywhere outside compiler/parse/.
//
// Nodes are plain values (copyable), so template instantiation can copy a
// template body and bind its parameters without aliasing the original. Parts
// that few nodes have are kept out of line (Boxed), behind accessors.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ast/boxed.h"
#include "ast/value.h"
#include "diagnostics/source_manager.h"

namespace chitin::ast {

struct Expr : RareParts {
  enum class Kind : std::uint8_t {
    Number,     // number, with `unit` the unit name written right after it ("" if none): 4 ms
    String,     // "text" (escapes already decoded into text())
    Bool,       // true / false (`boolean`)
    Reference,  // a.b.c: identifiers and dotted paths (path()); a segment may be "*"
    Tuple,      // (a, b, c) or (alpha = 0, a = 3 cm): `children`, names() ("" = positional; none if all are)
    List,       // a, b, c at the top of a property value: `children`
    Unary,      // -x / +x: `op`, children[0]
    Binary,     // x + y, - * / ^: `op`, children[0..1]
    Call,       // sin(x): text() is the function name, `children` the arguments
  };

  Kind kind = Kind::Number;
  char op = 0;             // Unary/Binary operator character
  bool boolean = false;    // Bool
  SourceRange range;
  double number = 0.0;     // Number
  std::string unit;        // Number: unit name written after it (`range` ends with it)
  std::vector<Expr> children;

  /// Number with a unit: where the unit name is (the end of `range`; the whole
  /// range when that does not fit, as for a node made by hand).
  SourceRange unitRange() const {
    if (unit.empty() || range.end_col <= unit.size()) return range;
    SourceRange r = range;
    r.line = r.end_line;
    r.col = r.end_col - static_cast<std::uint32_t>(unit.size());
    return r;
  }

  // The text, path and names are RareParts (text(), path(), segmentRanges(), names()).
  void setText(std::string text) { makeParts().text = std::move(text); }
  void setPath(std::vector<std::string> path, std::vector<SourceRange> segment_ranges) {
    Parts& r = makeParts();
    r.path = std::move(path);
    r.segment_ranges = std::move(segment_ranges);
  }
  void setNames(std::vector<std::string> names) {
    for (const std::string& n : names)
      if (!n.empty()) {  // positional tuples (most of them) keep no names at all
        makeParts().names = std::move(names);
        return;
      }
  }
  /// Frees the sub-expressions and the out-of-line parts, keeping the kind,
  /// the ranges, the number and the unit.
  void releaseParts() {
    std::vector<Expr>().swap(children);
    dropParts();
  }
};

struct TemplateParam {
  std::string name;
  SourceRange range;
  std::optional<Expr> default_value;
};

struct Argument {
  std::string name;  // instantiation arguments are named: LEG lf(side = 1)
  SourceRange range;  // the name
  Expr value;
};

struct Statement {
  enum class Kind : std::uint8_t {
    Property,       // name = value;
    Block,          // KEYWORD name { body }
    Include,        // include "name";
    Const,          // const name = value;
    Template,       // TEMPLATE name(params) [: KIND] { body }
    Instantiation,  // keyword name(args);  (keyword is the template's name)
    Entry,          // a bare expression followed by ';' (e.g. a PANEL's list of paths)
  };

  Kind kind = Kind::Property;
  SourceRange range;       // the whole statement
  std::string keyword;     // Block: its kind ("LINK"); Instantiation: template name; Template: kind of instances
  SourceRange keyword_range;
  std::string name;        // Block/Const/Template/Instantiation name; Property key; Include path
  SourceRange name_range;
  Expr value;              // Property / Const value; Entry expression
  std::vector<Statement> body;          // Block / Template contents

  // ---- filled in by semantic passes ----
  std::optional<Value> evaluated;       // Property / Const / Entry: value after evaluation

  // Template parameters, instantiation arguments and the instantiation chain
  // of a block made from a template are out of line (most statements have
  // none). The const accessors give an empty list when there is none; the
  // mutable ones make the out-of-line part.
  /// Template: its parameters.
  const std::vector<TemplateParam>& params() const { return templated_.get() ? templated_.get()->params : kNoParams; }
  std::vector<TemplateParam>& mutableParams() { return templated_.make().params; }
  /// Instantiation: its arguments.
  const std::vector<Argument>& args() const { return templated_.get() ? templated_.get()->args : kNoArgs; }
  std::vector<Argument>& mutableArgs() { return templated_.make().args; }
  /// Block made from a template: where it was instantiated, outermost first.
  /// Diagnostics inside it add "in instantiation of template 'X' here" notes.
  const std::vector<SourceRange>& instantiatedAt() const {
    return templated_.get() ? templated_.get()->instantiated_at : kNoRanges;
  }
  /// The template names, parallel to instantiatedAt().
  const std::vector<std::string>& instantiatedFrom() const {
    return templated_.get() ? templated_.get()->instantiated_from : kNoNames;
  }
  void setInstantiation(std::vector<SourceRange> at, std::vector<std::string> from) {
    Templated& t = templated_.make();
    t.instantiated_at = std::move(at);
    t.instantiated_from = std::move(from);
  }

private:
  struct Templated {
    std::vector<TemplateParam> params;
    std::vector<Argument> args;
    std::vector<SourceRange> instantiated_at;
    std::vector<std::string> instantiated_from;
  };
  static const std::vector<TemplateParam> kNoParams;
  static const std::vector<Argument> kNoArgs;
  static const std::vector<SourceRange> kNoRanges;
  static const std::vector<std::string> kNoNames;
  Boxed<Templated> templated_;
};

struct File {
  FileId file = kNoFile;
  std::vector<Statement> statements;
};

/// Human-readable dump used by `chitin dump --ast` and by tests.
std::string dumpText(const File& file);
/// JSON dump used by `chitin dump --ast --json`.
std::string dumpJson(const File& file, const SourceManager& sources);

}  // namespace chitin::ast
