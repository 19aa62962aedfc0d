// Cross-check of chitin's hand-written tokenizer (lexer.cpp) against the
// lexer ANTLR generates from grammar/Chitin.g4. For tests and the fuzz
// target; no ANTLR type appears here.
#pragma once

#include <string>
#include <string_view>

namespace chitin::parse_detail {

/// Tokenizes `text` both ways (and the hand-written way also a token at a
/// time, as nextToken does, which must match tokenize exactly). Returns true when both give the same token
/// types, texts and lines (or when `text` is not valid UTF-8 or holds a NUL:
/// such text is rejected before tokenizing); otherwise false, with the first
/// difference described in `difference`.
bool tokenizersAgree(std::string_view text, std::string* difference);

}  // namespace chitin::parse_detail
