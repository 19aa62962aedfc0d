// Pass 4: turns every `LEG leftfront(side = 1, x = 12 cm);` into a Block.
//
// The block has the template's kind (`TEMPLATE LEG(...) : KIND`, default CHAIN),
// the instance's name, and a copy of the template body in which the parameters
// are bound: arguments are evaluated where the instance is written, defaults in
// the template's own scope (they may use earlier parameters). Every const,
// property and entry of the copy is evaluated; instantiations inside it are
// expanded in turn, at most kMaxTemplateDepth deep. The new block and every block
// inside it get their instantiation chain (setInstantiation: instantiatedAt() /
// instantiatedFrom(), outermost first), and every diagnostic about the copy
// carries "in instantiation of template 'X' here" notes for the whole chain.
//
// TEMPLATE statements are scoped like consts (their block and nested blocks,
// from the declaration on; a template is visible in its own body). They stay in
// the AST, unexpanded: later passes skip Statement::Kind::Template. After this
// pass no Instantiation statement is left outside template bodies: one that
// failed (unknown template, nesting limit) is removed after its error. Each
// limit is reported once per file. A template may not take the name of a block
// kind (`TEMPLATE BODY(...)`): that declaration is reported and ignored.
#pragma once

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"

namespace chitin {

inline constexpr int kMaxTemplateDepth = 64;
/// Total instances one file may create (guards against exponential templates).
inline constexpr int kMaxTemplateInstances = 10000;

void instantiateTemplates(ast::File& file, DiagnosticEngine& diags);

}  // namespace chitin
