// libFuzzer target: the whole front end on arbitrary bytes. Any crash,
// sanitizer report, internal compiler error or hang is a bug.
//
// It runs runFrontEnd (compiler/passes/pipeline.h): parse, then every semantic
// pass, then the AST dumps and the diagnostic rendering. It also checks that
// the hand-written tokenizer and the ANTLR-generated lexer agree on the input,
// and that the parser builds the same AST with and without a parse tree.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "parse/lexer_check.h"
#include "parse/parse_check.h"
#include "passes/pipeline.h"
#include "support/internal_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);

  std::string difference;
  if (size <= 8192 && !chitin::parse_detail::tokenizersAgree(text, &difference)) {
    std::fprintf(stderr, "tokenizers disagree: %s\n", difference.c_str());
    std::abort();
  }

  // The parser's two ways of building the AST (parse_check.h) must agree.
  if (size <= 8192) {
    using chitin::parse_detail::ParsePath;
    chitin::SourceManager both;
    chitin::DiagnosticEngine tree_diags(both), streaming_diags(both);
    chitin::FileId file = both.add("fuzz.chitin", text);
    auto tree = chitin::parse_detail::parseFileVia(ParsePath::Tree, file, both, tree_diags);
    auto streamed = chitin::parse_detail::parseFileVia(ParsePath::Streaming, file, both, streaming_diags);
    // (Streaming may give up where the tree path parses: parseFile then takes that path.)
    if (streamed && (!tree || chitin::ast::dumpJson(*tree, both) != chitin::ast::dumpJson(*streamed, both))) {
      std::fprintf(stderr, "the streamed AST differs from the tree's\n");
      std::abort();
    }
    // The same, cut in two and parsed on two threads.
    chitin::DiagnosticEngine split_diags(both);
    auto split = chitin::parse_detail::parseFileVia(ParsePath::Split, file, both, split_diags);
    if (split && (!tree || chitin::ast::dumpJson(*tree, both) != chitin::ast::dumpJson(*split, both))) {
      std::fprintf(stderr, "the AST parsed on two threads differs from the tree's\n");
      std::abort();
    }
  }

  chitin::SourceManager sources;
  chitin::DiagnosticEngine diags(sources);
  chitin::FileId id = sources.add("fuzz.chitin", std::move(text));
  chitin::FrontEndOptions options;
  try {
    auto description = chitin::runFrontEnd(id, options, sources, diags);
    if (description) {
      std::string dump = chitin::ast::dumpText(description->ast);
      dump += chitin::ast::dumpJson(description->ast, sources);
    }
  } catch (const chitin::InternalError& e) {
    std::fprintf(stderr, "internal compiler error: %s\n", e.what());
    std::abort();
  }
  std::ostringstream rendered;
  diags.render(rendered, false);
  return 0;
}
