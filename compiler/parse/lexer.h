// chitin's tokenizer: a hand-written equivalent of the lexer rules of
// grammar/Chitin.g4, producing the same token types (ChitinLexer::ID, ...).
//
// Why not ANTLR's generated lexer: on this project's machines it needs about
// 1 us per token plus a UTF-32 copy of the whole file, which alone would blow
// the parse-time budget for big generated files. This one works on the UTF-8
// bytes directly and is about 20x faster. The generated ChitinLexer is still
// built; tests (parse_lexer_test.cpp) and the fuzz target check that both
// produce the same tokens, so Chitin.g4 stays the definition.
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "antlr4-runtime.h"

namespace chitin::parse_detail {

/// Tokens of `text`, ending with EOF. Start/stop indexes are byte offsets;
/// lines are 1-based, positions in line 0-based bytes. Skipped tokens
/// (whitespace, comments) are dropped; error tokens are kept.
/// `text` must be valid UTF-8 (checkBytes) for multi-byte characters to stay whole.
std::vector<std::unique_ptr<antlr4::Token>> tokenize(std::string_view text);

}  // namespace chitin::parse_detail
