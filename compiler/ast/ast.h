// chitin's own syntax tree. The parser (compiler/parse/) builds it from ANTLR's
// parse tree; no ANTLR type appears here or anywhere outside compiler/parse/.
//
// Nodes are plain values (copyable), so template instantiation can copy a
// template body and bind its parameters without aliasing the original.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ast/value.h"
#include "diagnostics/source_manager.h"

namespace chitin::ast {

struct Expr {
  enum class Kind {
    Number,     // number, with `unit` the unit name written right after it ("" if none): 4 ms
    String,     // "text" (escapes already decoded into `text`)
    Bool,       // true / false (`boolean`)
    Reference,  // a.b.c: identifiers and dotted paths (`path`); a segment may be "*"
    Tuple,      // (a, b, c) or (alpha = 0, a = 3 cm): `children`, `names` ("" = positional)
    List,       // a, b, c at the top of a property value: `children`
    Unary,      // -x / +x: `op`, children[0]
    Binary,     // x + y, - * / ^: `op`, children[0..1]
    Call,       // sin(x): `text` is the function name, `children` the arguments
  };

  Kind kind = Kind::Number;
  SourceRange range;

  double number = 0.0;            // Number
  std::string unit;               // Number: unit name written after it
  SourceRange unit_range;         // Number: where the unit name is
  bool boolean = false;           // Bool
  std::string text;               // String contents, Call function name
  std::vector<std::string> path;  // Reference segments
  std::vector<SourceRange> segment_ranges;  // Reference: one per segment
  std::vector<std::string> names;  // Tuple element names, parallel to children
  char op = 0;                     // Unary/Binary operator character
  std::vector<Expr> children;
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
  enum class Kind {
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
  std::vector<TemplateParam> params;    // Template
  std::vector<Argument> args;           // Instantiation

  // ---- filled in by semantic passes ----
  std::optional<Value> evaluated;       // Property / Const / Entry: value after evaluation
  /// Block made from a template: where it was instantiated, outermost first.
  /// Diagnostics inside it add "in instantiation of template 'X' here" notes.
  std::vector<SourceRange> instantiated_at;
  std::vector<std::string> instantiated_from;  // template names, parallel to instantiated_at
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
