#include "parse/lexer.h"

#include "ChitinLexer.h"
#include "parse/limits.h"
#include "support/internal_error.h"

namespace chitin::parse_detail {

using chitin_antlr::ChitinLexer;

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isIdStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool isIdChar(char c) { return isIdStart(c) || isDigit(c); }

std::size_t keywordOrId(std::string_view word) {
  switch (word.size()) {
    case 4:
      if (word == "true") return ChitinLexer::TRUE;
      break;
    case 5:
      if (word == "const") return ChitinLexer::CONST;
      if (word == "false") return ChitinLexer::FALSE;
      break;
    case 7:
      if (word == "include") return ChitinLexer::INCLUDE;
      break;
    case 8:
      if (word == "TEMPLATE") return ChitinLexer::TEMPLATE;
      break;
    default: break;
  }
  return ChitinLexer::ID;
}

std::size_t punctuation(char c) {
  switch (c) {
    case '{': return ChitinLexer::LBRACE;
    case '}': return ChitinLexer::RBRACE;
    case '(': return ChitinLexer::LPAREN;
    case ')': return ChitinLexer::RPAREN;
    case ';': return ChitinLexer::SEMI;
    case ',': return ChitinLexer::COMMA;
    case '.': return ChitinLexer::DOT;
    case '=': return ChitinLexer::ASSIGN;
    case ':': return ChitinLexer::COLON;
    case '+': return ChitinLexer::PLUS;
    case '-': return ChitinLexer::MINUS;
    case '*': return ChitinLexer::STAR;
    case '/': return ChitinLexer::SLASH;
    case '^': return ChitinLexer::CARET;
    default: return 0;
  }
}

std::size_t utf8Length(unsigned char lead) {
  if (lead < 0xC0) return 1;
  if (lead < 0xE0) return 2;
  if (lead < 0xF0) return 3;
  return 4;
}

// The scanner proper: calls emit(type, begin, end, line, column) for the next
// token, and returns false once that was EOF. Run to the end twice by
// tokenize (once to count, once to fill), and a token at a time by TokenWindow.
template <typename Emit>
bool scanOne(std::string_view text, ScanState& state, Emit&& emit) {
  if (state.done) return false;
  const std::size_t n = text.size();
  std::size_t& i = state.i;
  std::size_t& line = state.line;
  std::size_t& line_start = state.line_start;
  auto at = [&](std::size_t k) { return k < n ? text[k] : '\0'; };

  // Advances line bookkeeping over text[from, to).
  auto countLines = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k)
      if (text[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
  };
  auto token = [&](std::size_t type, std::size_t begin, std::size_t end) {
    emit(type, begin, end, line, begin - line_start);
    countLines(begin, end);
  };

  while (i < n) {
    const char c = text[i];
    // whitespace: [ \t\r\n\f\uFEFF]+
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f') {
      ++i;
      continue;
    }
    if (c == '\n') {
      ++i;
      ++line;
      line_start = i;
      continue;
    }
    if (c == '\xef' && at(i + 1) == '\xbb' && at(i + 2) == '\xbf') {
      i += 3;
      continue;
    }
    const std::size_t begin = i;
    if (isIdStart(c)) {
      while (i < n && isIdChar(text[i])) ++i;
      token(keywordOrId(text.substr(begin, i - begin)), begin, i);
      return true;
    }
    if (isDigit(c) || (c == '.' && isDigit(at(i + 1)))) {
      // DIGITS ('.' DIGITS)? EXPONENT?  |  '.' DIGITS EXPONENT?
      if (c != '.') {
        while (i < n && isDigit(text[i])) ++i;
        if (at(i) == '.' && isDigit(at(i + 1))) {
          ++i;
          while (i < n && isDigit(text[i])) ++i;
        }
      } else {
        ++i;
        while (i < n && isDigit(text[i])) ++i;
      }
      if (i < n && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t k = i + 1;
        if (at(k) == '+' || at(k) == '-') ++k;
        if (isDigit(at(k))) {
          i = k;
          while (i < n && isDigit(text[i])) ++i;
        }
      }
      token(ChitinLexer::NUMBER, begin, i);
      return true;
    }
    if (c == '"') {
      // '"' (~["\\\r\n] | '\\' ~[\r\n])* '"', else an unterminated string
      ++i;
      std::size_t type = ChitinLexer::UNTERMINATED_STRING;
      while (i < n) {
        char d = text[i];
        if (d == '"') {
          ++i;
          type = ChitinLexer::STRING;
          break;
        }
        if (d == '\r' || d == '\n') break;
        if (d == '\\') {
          char e = at(i + 1);
          if (i + 1 >= n || e == '\r' || e == '\n') {
            ++i;  // a trailing backslash belongs to the unterminated string
            break;
          }
          i += 2;
          continue;
        }
        ++i;
      }
      token(type, begin, i);
      return true;
    }
    if (c == '/' && at(i + 1) == '/') {
      while (i < n && text[i] != '\r' && text[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && at(i + 1) == '*') {
      std::size_t close = text.find("*/", i + 2);
      if (close == std::string_view::npos) {
        token(ChitinLexer::UNTERMINATED_COMMENT, begin, n);
        i = n;
        return true;
      } else {
        countLines(i, close + 2);
        i = close + 2;
      }
      continue;
    }
    if (std::size_t type = punctuation(c)) {
      ++i;
      token(type, begin, i);
      return true;
    }
    // Anything else is one invalid character (a whole UTF-8 sequence).
    std::size_t len = utf8Length(static_cast<unsigned char>(c));
    i = std::min(n, i + len);
    token(ChitinLexer::ERROR_CHAR, begin, i);
    return true;
  }

  emit(antlr4::Token::EOF, n, n, line, n - line_start);
  state.done = true;
  return false;
}

template <typename Emit>
void scan(std::string_view text, Emit&& emit) {
  ScanState state;
  while (scanOne(text, state, emit)) {
  }
}

}  // namespace

std::vector<ChitinToken> tokenize(std::string_view text) {
  static_assert(parse_limits::kMaxSourceBytes < UINT32_MAX, "ChitinToken keeps offsets in 32 bits");
  // Counting first costs one more scan (a few ms per MB) and saves regrowing
  // the array, whose size is hard to guess: dense text has a token every 3 bytes.
  std::size_t count = 0;
  scan(text, [&](std::size_t, std::size_t, std::size_t, std::size_t, std::size_t) { ++count; });
  std::vector<ChitinToken> tokens;
  tokens.reserve(count);
  const char* source = text.data();
  scan(text, [&](std::size_t type, std::size_t begin, std::size_t end, std::size_t line, std::size_t column) {
    tokens.emplace_back(source, type, begin, end, line, column, tokens.size());
  });
  return tokens;
}

ChitinToken nextToken(std::string_view text, ScanState& state) {
  const char* source = text.data();
  if (state.done) {  // EOF again
    const std::size_t n = text.size();
    return ChitinToken(source, antlr4::Token::EOF, n, n, state.line, n - state.line_start, state.index - 1);
  }
  std::size_t type = 0, begin = 0, end = 0, line = 0, column = 0;
  scanOne(text, state, [&](std::size_t t, std::size_t b, std::size_t e, std::size_t l, std::size_t c) {
    type = t, begin = b, end = e, line = l, column = c;
  });
  return ChitinToken(source, type, begin, end, line, column, state.index++);
}

std::string ChitinToken::toString() const {
  // CommonToken's format, without its escapes: [@index,start:stop='text',<type>,line:column]
  std::string body = getType() == EOF ? std::string("<EOF>") : getText();
  return "[@" + std::to_string(index_) + "," + std::to_string(begin_) + ":" +
         std::to_string(static_cast<long long>(end_) - 1) + "='" + body + "',<" +
         std::to_string(static_cast<long long>(getType())) + ">," + std::to_string(line_) + ":" +
         std::to_string(column_) + "]";
}

// ---------------------------------------------------------------- TokenBuffer

namespace {

// The parser asks the stream for a token source only to find a token factory
// (for tokens conjured during error recovery, see ChitinErrorStrategy).
class NoTokenSource : public antlr4::TokenSource {
public:
  std::unique_ptr<antlr4::Token> nextToken() override {
    return std::make_unique<antlr4::CommonToken>(antlr4::Token::EOF);
  }
  size_t getLine() const override { return 0; }
  size_t getCharPositionInLine() override { return 0; }
  antlr4::CharStream* getInputStream() override { return nullptr; }
  std::string getSourceName() override { return ""; }
  antlr4::TokenFactory<antlr4::CommonToken>* getTokenFactory() override {
    return antlr4::CommonTokenFactory::DEFAULT.get();
  }
};

NoTokenSource no_token_source;

}  // namespace

TokenBuffer::TokenBuffer(std::string_view text, std::string source_name)
    : text_(text), name_(std::move(source_name)), tokens_(tokenize(text)) {}

antlr4::Token* TokenBuffer::LT(ssize_t k) {
  if (k == 0) return nullptr;
  ssize_t i = k > 0 ? static_cast<ssize_t>(p_) + k - 1 : static_cast<ssize_t>(p_) + k;
  if (i < 0) return nullptr;
  if (static_cast<size_t>(i) >= tokens_.size()) return &tokens_.back();
  return &tokens_[static_cast<size_t>(i)];
}

antlr4::Token* TokenBuffer::get(size_t index) const {
  return const_cast<ChitinToken*>(&tokens_[std::min(index, tokens_.size() - 1)]);
}

antlr4::TokenSource* TokenBuffer::getTokenSource() const { return &no_token_source; }

void TokenBuffer::consume() {
  if (tokens_[p_].getType() == antlr4::Token::EOF) throw antlr4::IllegalStateException("cannot consume EOF");
  ++p_;
}

std::string TokenBuffer::getText(const antlr4::misc::Interval& interval) {
  if (interval.a < 0 || interval.b < interval.a || tokens_.empty()) return "";
  antlr4::Token* first = get(static_cast<size_t>(interval.a));
  antlr4::Token* last = get(static_cast<size_t>(interval.b));
  return getText(first, last);
}

std::string TokenBuffer::getText() { return std::string(text_); }

std::string TokenBuffer::getText(antlr4::RuleContext* ctx) { return getText(ctx->getSourceInterval()); }

std::string TokenBuffer::getText(antlr4::Token* start, antlr4::Token* stop) {
  if (start == nullptr || stop == nullptr) return "";
  size_t b = std::min(start->getStartIndex(), text_.size());
  size_t e = stop->getType() == antlr4::Token::EOF ? text_.size() : std::min(stop->getStopIndex() + 1, text_.size());
  return e > b ? std::string(text_.substr(b, e - b)) : std::string();
}

// ---------------------------------------------------------------- TokenWindow

ChitinToken& TokenWindow::make(size_t index) const {
  CHITIN_ASSERT(index >= dropped_, "token window: token already dropped");
  while (made_ <= index) {
    if (made_ > dropped_ && slot(made_ - 1)->getType() == antlr4::Token::EOF) return *slot(made_ - 1);
    if ((made_ >> kChunkBits) == chunks_.size()) chunks_.emplace_back(new Chunk);  // not value-initialised: no memset
    new (slot(made_)) ChitinToken(nextToken(text_, state_));
    ++made_;
  }
  return *slot(index);
}

void TokenWindow::discardBefore(size_t index) {
  if (made_ == 0) return;
  index = std::min(index, made_ - 1);  // keep the last token made
  if (index <= dropped_) return;
  for (size_t k = dropped_ >> kChunkBits; k < (index >> kChunkBits); ++k) chunks_[k].reset();
  dropped_ = index;
}

antlr4::Token* TokenWindow::LT(ssize_t k) {
  if (k == 0) return nullptr;
  ssize_t i = k > 0 ? static_cast<ssize_t>(p_) + k - 1 : static_cast<ssize_t>(p_) + k;
  // Nothing before the first token, as at the start of a file (ANTLR asks for
  // LT(-1) when a rule ends, even one that fails before consuming anything).
  if (i < static_cast<ssize_t>(first_)) return nullptr;
  return &at(static_cast<size_t>(i));
}

antlr4::TokenSource* TokenWindow::getTokenSource() const { return &no_token_source; }

void TokenWindow::consume() {
  if (at(p_).getType() == antlr4::Token::EOF) throw antlr4::IllegalStateException("cannot consume EOF");
  ++p_;
}

std::string TokenWindow::getText(const antlr4::misc::Interval& interval) {
  if (interval.a < 0 || interval.b < interval.a) return "";
  return getText(get(static_cast<size_t>(interval.a)), get(static_cast<size_t>(interval.b)));
}

std::string TokenWindow::getText(antlr4::Token* start, antlr4::Token* stop) {
  if (start == nullptr || stop == nullptr) return "";
  size_t b = std::min(start->getStartIndex(), text_.size());
  size_t e = stop->getType() == antlr4::Token::EOF ? text_.size() : std::min(stop->getStopIndex() + 1, text_.size());
  return e > b ? std::string(text_.substr(b, e - b)) : std::string();
}

}  // namespace chitin::parse_detail

// ---------------------------------------------------------------------------
// Cross-check against the generated lexer (lexer_check.h).

#include "parse/lexer_check.h"

namespace chitin::parse_detail {

namespace {

// Whether checkBytes would let `text` through to the tokenizer (both lexers
// assume valid UTF-8; ANTLR's input stream throws on anything else).
bool cleanUtf8(std::string_view text) {
  const std::size_t n = text.size();
  auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  auto cont = [&](std::size_t i, unsigned char lo = 0x80, unsigned char hi = 0xBF) {
    return i < n && byte(i) >= lo && byte(i) <= hi;
  };
  for (std::size_t i = 0; i < n;) {
    unsigned char c = byte(i);
    std::size_t len = 0;
    if (c == 0) return false;
    if (c < 0x80) len = 1;
    else if (c >= 0xC2 && c <= 0xDF) len = cont(i + 1) ? 2 : 0;
    else if (c == 0xE0) len = cont(i + 1, 0xA0) && cont(i + 2) ? 3 : 0;
    else if ((c >= 0xE1 && c <= 0xEC) || c == 0xEE || c == 0xEF) len = cont(i + 1) && cont(i + 2) ? 3 : 0;
    else if (c == 0xED) len = cont(i + 1, 0x80, 0x9F) && cont(i + 2) ? 3 : 0;
    else if (c == 0xF0) len = cont(i + 1, 0x90) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    else if (c >= 0xF1 && c <= 0xF3) len = cont(i + 1) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    else if (c == 0xF4) len = cont(i + 1, 0x80, 0x8F) && cont(i + 2) && cont(i + 3) ? 4 : 0;
    if (len == 0) return false;
    i += len;
  }
  return true;
}

}  // namespace

bool tokenizersAgree(std::string_view text, std::string* difference) {
  if (!cleanUtf8(text)) return true;  // never tokenized: checkBytes rejects it first
  std::vector<ChitinToken> mine = tokenize(text);

  // One token at a time (checkTokens, TokenWindow) must give the same tokens.
  ScanState state;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    ChitinToken t = nextToken(text, state);
    const ChitinToken& m = mine[i];
    if (t.getType() != m.getType() || t.getStartIndex() != m.getStartIndex() ||
        t.getStopIndex() != m.getStopIndex() || t.getLine() != m.getLine() ||
        t.getCharPositionInLine() != m.getCharPositionInLine() || t.getTokenIndex() != m.getTokenIndex()) {
      if (difference) *difference = "token " + std::to_string(i) + ": nextToken differs from tokenize";
      return false;
    }
  }

  antlr4::ANTLRInputStream input;
  input.load(std::string(text));
  ChitinLexer lexer(&input);
  lexer.removeErrorListeners();
  std::vector<std::unique_ptr<antlr4::Token>> theirs;
  for (;;) {
    theirs.push_back(lexer.nextToken());
    if (theirs.back()->getType() == antlr4::Token::EOF) break;
  }

  auto describe = [&](const antlr4::Token* t, std::string_view body) {
    return "type " + std::to_string(static_cast<long long>(t->getType())) + " '" + std::string(body) +
           "' line " + std::to_string(t->getLine());
  };
  std::size_t count = std::max(mine.size(), theirs.size());
  for (std::size_t i = 0; i < count; ++i) {
    if (i >= mine.size() || i >= theirs.size()) {
      if (difference) *difference = "token " + std::to_string(i) + ": one tokenizer ended early";
      return false;
    }
    const antlr4::Token* a = &mine[i];
    const antlr4::Token* b = theirs[i].get();
    std::string_view a_text = a->getType() == antlr4::Token::EOF
                                  ? std::string_view()
                                  : text.substr(a->getStartIndex(), a->getStopIndex() + 1 - a->getStartIndex());
    std::string b_text = b->getType() == antlr4::Token::EOF ? std::string() : b->getText();
    if (a->getType() != b->getType() || a_text != b_text || a->getLine() != b->getLine()) {
      if (difference)
        *difference = "token " + std::to_string(i) + ": hand-written " + describe(a, a_text) + ", generated " +
                      describe(b, b_text);
      return false;
    }
  }
  return true;
}

}  // namespace chitin::parse_detail
