// Pass 6: checks every object of the namespace against the schema table
// (compiler/schema/schema.h):
//   - the block kind exists ("did you mean"; a template name used as a block
//     kind gets a hint to instantiate it) and may stand where it is;
//   - every property is known (open blocks take extra numeric parameters), has
//     the right type and dimension; enum values are known names;
//   - required properties are present; absent ones get their default.
// It normalises values in place for later passes: bare numbers take the
// expected dimension, periods given as frequencies become times, enum names
// become Symbols, named tuples are put in field order with every name set.
// Filled-in defaults are Namespace-owned statements (PropertySlot::defaulted),
// one per schema property shared by every object that takes it, with no
// source position; the CHAIN parent default is per chain, at the chain's name.
#pragma once

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "passes/bind_names.h"

namespace chitin {

void checkSchema(ast::File& file, Namespace& names, DiagnosticEngine& diags);

}  // namespace chitin
