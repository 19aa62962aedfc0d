// Builds chitin's AST while ANTLR parses, from the parser's rule events,
// instead of from a finished parse tree (transformer.h).
//
// The parser runs without building a tree (setBuildParseTree(false)); every
// rule it enters and leaves is reported here (see StreamingParser in
// parse.cpp). Finished expressions, statements, parameters and arguments wait
// on stacks until the rule that contains them ends and takes them: a rule's
// own parts are the ones pushed since it was entered. Token texts and
// positions come from the rule's first and last tokens (ctx->start, LT(-1)).
//
// It produces exactly what the Transformer produces from the tree (tests
// compare both, see parse_check.h). It reports nothing: where the Transformer
// would report an error (a number out of range, an expression too deep) it
// only marks itself failed, and the caller parses again the classic way, which
// reports. Rule events arrive from destructors inside the generated parser, so
// nothing here may throw.
#pragma once

#include <cstdint>
#include <vector>

#include "ChitinParser.h"
#include "ast/ast.h"
#include "parse/internal.h"
#include "parse/lexer.h"
#include "parse/transformer.h"

namespace chitin::parse_detail {

class AstBuilder {
public:
  AstBuilder(const antlr4::TokenStream& tokens, const PositionMap& positions) : tokens_(tokens), pos_(positions) {}

  /// A rule was entered.
  void enter() { frames_.push_back({exprs_.size(), stmts_.size(), params_.size(), args_.size()}); }
  /// The rule of `ctx` ended; `last` is its last token.
  void exit(antlr4::ParserRuleContext* ctx, antlr4::Token* last);

  /// False once anything would have been reported.
  bool ok() const { return !failed_; }
  /// After a top-level statement: moves it (if it was not an empty ';') to `out`.
  void takeTopLevel(std::vector<ast::Statement>& out);

private:
  using Parser = chitin_antlr::ChitinParser;

  struct Frame {
    std::size_t exprs, stmts, params, args;
  };
  /// A finished expression with its depth (levels of nodes) and, for a tuple
  /// item or an argument, the name written before it (or null).
  struct Item {
    ast::Expr expr;
    int depth = 1;
    const antlr4::Token* name = nullptr;
  };

  const antlr4::Token* next(const antlr4::Token* t) const { return tokens_.get(t->getTokenIndex() + 1); }
  SourceRange range(const antlr4::Token* t) const { return pos_.token(t); }
  SourceRange range(const antlr4::Token* first, const antlr4::Token* last) const {
    return pos_.token(first).to(pos_.token(last));
  }
  std::string text(const antlr4::Token* t) const { return std::string(pos_.text(t)); }
  /// `name =` at `t`: the optional name of a tuple item or an argument.
  const antlr4::Token* nameBefore(const antlr4::Token* t) const;

  void statement(NodeKind kind, antlr4::ParserRuleContext* ctx, antlr4::Token* last, const Frame& f);
  void expression(NodeKind kind, antlr4::ParserRuleContext* ctx, antlr4::Token* last, const Frame& f);
  /// The expressions pushed since frame `f`, moved into `out` (names into `names` if given).
  void takeExprs(const Frame& f, ast::Expr& out, int& depth, std::vector<std::string>* names);
  void binary(char op);
  void checkDepth(int depth) {
    if (depth - 1 > kMaxDepth) failed_ = true;  // a leaf is depth 1: the limit counts operator levels
  }
  ast::Expr popExpr() {
    ast::Expr e = std::move(exprs_.back().expr);
    exprs_.pop_back();
    return e;
  }

  static const int kMaxDepth;

  const antlr4::TokenStream& tokens_;
  const PositionMap& pos_;
  NodeKinds kinds_;
  bool failed_ = false;
  std::vector<Frame> frames_;
  std::vector<Item> exprs_;
  std::vector<ast::Statement> stmts_;
  std::vector<ast::TemplateParam> params_;
  std::vector<ast::Argument> args_;
};

}  // namespace chitin::parse_detail
