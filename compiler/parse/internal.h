// Internal to compiler/parse/: shared by the pre-scan, the error strategy and
// the transformer. ANTLR types may appear here; this header is never included
// from outside this folder.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "antlr4-runtime.h"
#include "ast/ast.h"
#include "diagnostics/diagnostics.h"
#include "diagnostics/source_manager.h"
#include "parse/lexer.h"

namespace chitin::parse_detail {

/// `left op right`, spanning both operands (both parse paths build it this way).
inline ast::Expr binaryExpr(char op, ast::Expr left, ast::Expr right) {
  ast::Expr out;
  out.kind = ast::Expr::Kind::Binary;
  out.op = op;
  out.range = left.range.to(right.range);
  out.children.reserve(2);
  out.children.push_back(std::move(left));
  out.children.push_back(std::move(right));
  return out;
}

/// Thrown to stop parsing once a file has had too many syntax errors.
struct StopParsing {};

/// Converts token positions (byte offsets into the file, see lexer.h) to
/// chitin's 1-based SourceRanges.
class PositionMap {
public:
  PositionMap(FileId file, const SourceFile& source) : file_(file), source_(&source) {}

  std::size_t byteOffset(std::size_t index) const {
    return index < source_->text.size() ? index : source_->text.size();
  }
  /// The range of bytes [begin, end).
  SourceRange bytes(std::size_t begin, std::size_t end) const;
  /// A one-column range at byte offset `at`.
  SourceRange point(std::size_t at) const { return bytes(at, at + 1); }
  /// The range of a token (EOF: a point at the end of the text).
  SourceRange token(const antlr4::Token* t) const;
  /// A one-column range just after a token: where a missing ';' belongs.
  SourceRange after(const antlr4::Token* t) const;
  /// The source bytes of a token.
  std::string_view text(const antlr4::Token* t) const;
  std::size_t tokenBegin(const antlr4::Token* t) const;
  std::size_t tokenEnd(const antlr4::Token* t) const;

  FileId file() const { return file_; }
  const SourceFile& source() const { return *source_; }

private:
  FileId file_;
  const SourceFile* source_;
  mutable std::size_t hint_ = 0;  // the line index bytes() found last
};

/// Reports syntax errors for one file and enforces the per-file cap.
class Reporter {
public:
  Reporter(DiagnosticEngine& diags, const PositionMap& positions) : diags_(diags), pos_(positions) {}

  /// Reports an error; after the cap it adds a "stopping" note and throws StopParsing.
  /// `notes` are attached before the cap check, so they are never lost.
  void error(SourceRange at, std::string message, std::vector<DiagnosticNote> notes = {});
  int count() const { return count_; }
  const PositionMap& positions() const { return pos_; }

private:
  DiagnosticEngine& diags_;
  const PositionMap& pos_;
  int count_ = 0;
};

/// How a token is named in messages: "';'", "identifier 'foo'", "end of file".
std::string describeToken(const antlr4::Token* t, const PositionMap& positions);

/// Byte-level checks before tokenizing: size limit, UTF-8, NUL bytes.
/// Returns false after reporting an error.
bool checkBytes(FileId file, const SourceFile& source, DiagnosticEngine& diags);

/// Token-level checks before parsing, on the tokens of `text` (tokenized as
/// it goes): error tokens, string escapes, braces and the nesting limit.
/// Returns false when anything was reported. `top_level`, if given, gets the
/// number of '}' and of ';' not following ';' or '}' outside every block: at
/// least the number of non-empty top-level statements of a file that parses.
bool checkTokens(std::string_view text, Reporter& report, std::size_t* top_level = nullptr);

/// Where a file may be cut, so that its pieces are parsed on their own (on
/// several threads): just after a top-level statement (a ';' or '}' outside
/// every block and bracket), the first such place at or after byte `wanted`.
struct SplitPoint {
  std::size_t wanted = 0;     // in: the byte offset to cut near
  bool found = false;         // out: a place was found (and `state` is set)
  ScanState state;            // out: the scan just after that statement (state.index: the next token)
  std::size_t ends_before = 0;  // out: top-level statement ends counted before the cut
};
/// checkTokens, also finding the cut of each of `splits` (`wanted` ascending).
/// A cut that would fall at or before the previous one is left not found.
bool checkTokens(std::string_view text, Reporter& report, std::size_t* top_level, std::vector<SplitPoint>* splits);

/// Decodes the escapes of a well-formed STRING token's text (quotes included).
std::string decodeString(std::string_view quoted);

}  // namespace chitin::parse_detail
