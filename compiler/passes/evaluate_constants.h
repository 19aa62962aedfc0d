// Pass 3: evaluates `const` declarations and every property / entry value that
// is not inside a TEMPLATE body into `Statement::evaluated`.
//
// A const is visible in the block where it is declared and in every block nested
// in it, from its declaration on. Redefining it in the same block is an error;
// an inner block may shadow it (with a warning). Using it before its declaration
// is an error that points at the declaration. Template bodies and instantiation
// arguments are left alone: instantiate_templates evaluates them.
#pragma once

#include <vector>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "passes/evaluate_expression.h"

namespace chitin {

void evaluateConstants(ast::File& file, DiagnosticEngine& diags);

// ---- building blocks, shared with instantiate_templates ----

/// Marks every const declared in `body` as Pending in `scope` (the innermost level
/// should be the block that holds `body`), so an early use is reported as such.
void declarePendingConsts(const std::vector<ast::Statement>& body, Scope& scope);

/// Evaluates a Const statement and defines it in `scope`, reporting a
/// redefinition at the same level (error) or the shadowing of an outer const (warning).
void evaluateConstStatement(ast::Statement& st, Scope& scope, DiagnosticEngine& diags);

/// Evaluates a Property or Entry statement's value into `st.evaluated`.
void evaluateValueStatement(ast::Statement& st, const Scope& scope, DiagnosticEngine& diags);

}  // namespace chitin
