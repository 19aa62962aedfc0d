#include "parse/lexer.h"

#include "ChitinLexer.h"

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

}  // namespace

std::vector<std::unique_ptr<antlr4::Token>> tokenize(std::string_view text) {
  std::vector<std::unique_ptr<antlr4::Token>> tokens;
  tokens.reserve(text.size() / 4 + 1);
  const std::size_t n = text.size();
  std::size_t i = 0;
  std::size_t line = 1;
  std::size_t line_start = 0;
  auto at = [&](std::size_t k) { return k < n ? text[k] : '\0'; };

  // Advances line bookkeeping over text[from, to).
  auto countLines = [&](std::size_t from, std::size_t to) {
    for (std::size_t k = from; k < to; ++k)
      if (text[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
  };
  auto emit = [&](std::size_t type, std::size_t begin, std::size_t end) {
    auto t = std::make_unique<antlr4::CommonToken>(std::pair<antlr4::TokenSource*, antlr4::CharStream*>{nullptr, nullptr},
                                                   type, antlr4::Token::DEFAULT_CHANNEL, begin, end - 1);
    t->setLine(line);
    t->setCharPositionInLine(begin - line_start);
    tokens.push_back(std::move(t));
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
      emit(keywordOrId(text.substr(begin, i - begin)), begin, i);
      continue;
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
      emit(ChitinLexer::NUMBER, begin, i);
      continue;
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
      emit(type, begin, i);
      continue;
    }
    if (c == '/' && at(i + 1) == '/') {
      while (i < n && text[i] != '\r' && text[i] != '\n') ++i;
      continue;
    }
    if (c == '/' && at(i + 1) == '*') {
      std::size_t close = text.find("*/", i + 2);
      if (close == std::string_view::npos) {
        emit(ChitinLexer::UNTERMINATED_COMMENT, begin, n);
        i = n;
      } else {
        countLines(i, close + 2);
        i = close + 2;
      }
      continue;
    }
    if (std::size_t type = punctuation(c)) {
      ++i;
      emit(type, begin, i);
      continue;
    }
    // Anything else is one invalid character (a whole UTF-8 sequence).
    std::size_t len = utf8Length(static_cast<unsigned char>(c));
    i = std::min(n, i + len);
    emit(ChitinLexer::ERROR_CHAR, begin, i);
  }

  auto eof = std::make_unique<antlr4::CommonToken>(std::pair<antlr4::TokenSource*, antlr4::CharStream*>{nullptr, nullptr},
                                                   antlr4::Token::EOF, antlr4::Token::DEFAULT_CHANNEL, n, n - 1);
  eof->setLine(line);
  eof->setCharPositionInLine(n - line_start);
  tokens.push_back(std::move(eof));
  return tokens;
}

}  // namespace chitin::parse_detail
