// Pass 3: evaluates `const` declarations and every property / entry value that
// is not inside a TEMPLATE body into `Statement::evaluated`.
//
// A const is visible in the block where it is declared and in every block nested
// in it, from its declaration on. Redefining it in the same block is an error;
// an inner block may shadow it (with a warning). Using it before its declaration
// is an error that points at the declaration. Template bodies and instantiation
// arguments are left alone: instantiate_templates evaluates them. A `--set`
// of a top-level const (ConstOverride) replaces its value here.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "passes/evaluate_expression.h"

namespace chitin {

/// `--set NAME=VALUE` for a const of the file's top level: the value replaces
/// the const's own before anything uses it, so every use changes.
struct ConstOverride {
  Value value;       // evaluated, SI
  SourceRange range; // the NAME in the command line
};

/// `overrides` (may be null) by const name; one that names no top-level const
/// is an error with "did you mean".
void evaluateConstants(ast::File& file, DiagnosticEngine& diags,
                       const std::map<std::string, ConstOverride>* overrides = nullptr);

// ---- building blocks, shared with instantiate_templates ----

/// Marks every const declared in `body` as Pending in `scope` (the innermost level
/// should be the block that holds `body`), so an early use is reported as such.
void declarePendingConsts(const std::vector<ast::Statement>& body, Scope& scope);

/// Evaluates a Const statement and defines it in `scope`, reporting a
/// redefinition at the same level (error) or the shadowing of an outer const (warning).
/// `replacement` (may be null) is used instead of the statement's own value.
void evaluateConstStatement(ast::Statement& st, Scope& scope, DiagnosticEngine& diags,
                            const Value* replacement = nullptr);

/// Evaluates a Property or Entry statement's value into `st.evaluated`.
void evaluateValueStatement(ast::Statement& st, const Scope& scope, DiagnosticEngine& diags);

}  // namespace chitin
