// The two ways the parser builds a file's AST, selectable for tests and the
// fuzz target: from the parser's rule events without a parse tree (the normal
// path, builder.h), or from a complete parse tree (transformer.h, the path
// that also reports every error). No ANTLR type appears here.
#pragma once

#include <optional>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "diagnostics/source_manager.h"

namespace chitin::parse_detail {

enum class ParsePath {
  Auto,       // what parseFile does: Streaming (Split for a big file), and Tree when that gives up
  Streaming,  // without a tree, on one thread; nullopt (and nothing reported) where it gives up
  Split,      // Streaming, in pieces on two threads however small the file
  Tree,       // with a tree and the Transformer, as for a file with errors
};

/// parseFile along a chosen path.
std::optional<ast::File> parseFileVia(ParsePath path, FileId file, const SourceManager& sources,
                                      DiagnosticEngine& diags);

}  // namespace chitin::parse_detail
