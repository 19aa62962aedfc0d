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

#include <cstdint>
#include <memory>
#include <new>
#include <string_view>
#include <vector>

#include "antlr4-runtime.h"

namespace chitin::parse_detail {

/// One token as the tokenizer makes it: 40 bytes and no heap memory (a
/// CommonToken is 112 bytes and copies into a std::string when copied). Its
/// text is a view of the source text, which must outlive it. Offsets fit 32
/// bits because files are at most parse_limits::kMaxSourceBytes.
class ChitinToken final : public antlr4::Token {
public:
  ChitinToken(const char* source, std::size_t type, std::size_t begin, std::size_t end, std::size_t line,
              std::size_t column, std::size_t index)
      : source_(source),
        type_(static_cast<std::uint32_t>(type)),
        begin_(static_cast<std::uint32_t>(begin)),
        end_(static_cast<std::uint32_t>(end)),
        line_(static_cast<std::uint32_t>(line)),
        column_(static_cast<std::uint32_t>(column)),
        index_(static_cast<std::uint32_t>(index)) {}

  /// The token's bytes (EOF: empty).
  std::string_view view() const { return std::string_view(source_ + begin_, end_ - begin_); }

  std::string getText() const override { return std::string(view()); }
  std::size_t getType() const override { return type_ == kEof ? EOF : type_; }
  std::size_t getLine() const override { return line_; }
  std::size_t getCharPositionInLine() const override { return column_; }
  std::size_t getChannel() const override { return DEFAULT_CHANNEL; }
  std::size_t getTokenIndex() const override { return index_; }
  std::size_t getStartIndex() const override { return begin_; }
  /// Inclusive, as ANTLR has it: begin - 1 for EOF, which may wrap for an empty file.
  std::size_t getStopIndex() const override { return static_cast<std::size_t>(end_) - 1; }
  antlr4::TokenSource* getTokenSource() const override { return nullptr; }  // as CommonToken's with no source
  antlr4::CharStream* getInputStream() const override { return nullptr; }
  std::string toString() const override;

private:
  static constexpr std::uint32_t kEof = static_cast<std::uint32_t>(EOF);
  const char* source_;
  std::uint32_t type_, begin_, end_, line_, column_, index_;
};

/// Tokens of `text`, ending with EOF, with their token indexes set. Start/stop
/// indexes are byte offsets; lines are 1-based, positions in line 0-based
/// bytes. Skipped tokens (whitespace, comments) are dropped; error tokens are
/// kept. `text` must be valid UTF-8 (checkBytes) for multi-byte characters to
/// stay whole. The tokens point into `text`.
std::vector<ChitinToken> tokenize(std::string_view text);

/// Where a scan of a text has got to (see nextToken).
struct ScanState {
  std::size_t i = 0;           // byte offset
  std::size_t line = 1;
  std::size_t line_start = 0;  // byte offset of the current line
  std::size_t index = 0;       // token index of the next token
  bool done = false;           // EOF was produced
};

/// The token of `text` that follows `state`, as tokenize would give it; EOF
/// at the end (and again after that). Same validity rule as tokenize.
ChitinToken nextToken(std::string_view text, ScanState& state);

/// A whole file's tokens in one array, served to the parser. (ANTLR's
/// CommonTokenStream allocates every token separately, which costs more than
/// tokenizing itself on big files.)
class TokenBuffer : public antlr4::TokenStream {
public:
  TokenBuffer(std::string_view text, std::string source_name);

  /// Every token, EOF last.
  const std::vector<ChitinToken>& tokens() const { return tokens_; }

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
  void seek(size_t index) override { p_ = std::min(index, tokens_.size() - 1); }
  size_t size() override { return tokens_.size(); }
  std::string getSourceName() const override { return name_; }

private:
  std::string_view text_;
  std::string name_;
  std::vector<ChitinToken> tokens_;
  size_t p_ = 0;
};

/// Tokens served to the parser as it asks for them, tokenized on demand; the
/// ones before a point the parser has left behind can be dropped
/// (discardBefore), so a big file never has all its tokens in memory at
/// once. Tokens keep their places in memory until dropped. (ChitinToken owns
/// nothing, so dropped tokens are not destroyed one by one.)
class TokenWindow : public antlr4::TokenStream {
public:
  TokenWindow(std::string_view text, std::string source_name) : text_(text), name_(std::move(source_name)) {}
  /// The tokens of `text` from where `start` has got to (a state nextToken
  /// left): the first one served is token start.index, and the ones before it
  /// count as dropped.
  TokenWindow(std::string_view text, std::string source_name, const ScanState& start)
      : text_(text), name_(std::move(source_name)), state_(start), chunks_(start.index >> kChunkBits),
        made_(start.index), dropped_(start.index), first_(start.index), p_(start.index) {}

  /// Drops the tokens before `index`; nothing may refer to them any more.
  void discardBefore(size_t index);

  antlr4::Token* LT(ssize_t k) override;
  antlr4::Token* get(size_t index) const override { return &at(index); }
  antlr4::TokenSource* getTokenSource() const override;
  std::string getText(const antlr4::misc::Interval& interval) override;
  std::string getText() override { return std::string(text_); }
  std::string getText(antlr4::RuleContext* ctx) override { return getText(ctx->getSourceInterval()); }
  std::string getText(antlr4::Token* start, antlr4::Token* stop) override;

  void consume() override;
  size_t LA(ssize_t i) override { return LT(i)->getType(); }
  ssize_t mark() override { return 0; }
  void release(ssize_t) override {}
  size_t index() override { return p_; }
  void seek(size_t index) override { p_ = at(index).getTokenIndex(); }
  /// The tokens made so far (the total is known only at the end).
  size_t size() override { return made_; }
  std::string getSourceName() const override { return name_; }

private:
  // Tokens live in chunks of kChunk; chunk k holds tokens k * kChunk ... and is
  // freed (its slot emptied) once every token in it is dropped.
  static constexpr size_t kChunkBits = 10;
  static constexpr size_t kChunk = size_t{1} << kChunkBits;
  struct Chunk {
    alignas(ChitinToken) unsigned char bytes[kChunk * sizeof(ChitinToken)];
  };
  ChitinToken* slot(size_t index) const {
    return std::launder(reinterpret_cast<ChitinToken*>(chunks_[index >> kChunkBits]->bytes)) + (index & (kChunk - 1));
  }
  /// The token at `index`, tokenizing up to it; EOF past the end.
  ChitinToken& at(size_t index) const {
    if (index >= made_ || index < dropped_) return make(index);
    return *slot(index);
  }
  ChitinToken& make(size_t index) const;

  std::string_view text_;
  std::string name_;
  mutable ScanState state_;
  mutable std::vector<std::unique_ptr<Chunk>> chunks_;
  mutable size_t made_ = 0;  // tokens made so far (EOF is the last one ever made)
  size_t dropped_ = 0;       // tokens before this one are gone
  size_t first_ = 0;         // the first token served (LT(-1) there is null)
  size_t p_ = 0;
};

}  // namespace chitin::parse_detail
