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

/// Tokens of `text`, ending with EOF, with their token indexes set. Start/stop
/// indexes are byte offsets; lines are 1-based, positions in line 0-based
/// bytes. Skipped tokens (whitespace, comments) are dropped; error tokens are
/// kept. `text` must be valid UTF-8 (checkBytes) for multi-byte characters to
/// stay whole.
std::vector<antlr4::CommonToken> tokenize(std::string_view text);

/// A whole file's tokens in one array, served to the parser. (ANTLR's
/// CommonTokenStream allocates every token separately, which costs more than
/// tokenizing itself on big files.)
class TokenBuffer : public antlr4::TokenStream {
public:
  TokenBuffer(std::string_view text, std::string source_name);

  /// Every token, EOF last.
  const std::vector<antlr4::Token*>& tokens() const { return pointers_; }

  antlr4::Token* LT(ssize_t k) override;
  antlr4::Token* get(size_t index) const override;
  antlr4::TokenSource* getTokenSource() const override;
  std::string getText(const antlr4::misc::Interval& interval) override;
  std::string getText() override;
  std::string getText(antlr4::RuleContext* ctx) override;
  std::string getText(antlr4::Token* start, antlr4::Token* stop) override;

  void consume() override;
  size_t LA(ssize_t i) override { return LT(i)->getType(); }
  ssize_t mark() override { return 0; }
  void release(ssize_t) override {}
  size_t index() override { return p_; }
  void seek(size_t index) override { p_ = std::min(index, pointers_.size() - 1); }
  size_t size() override { return pointers_.size(); }
  std::string getSourceName() const override { return name_; }

private:
  std::string_view text_;
  std::string name_;
  std::vector<antlr4::CommonToken> storage_;
  std::vector<antlr4::Token*> pointers_;
  size_t p_ = 0;
};

}  // namespace chitin::parse_detail
