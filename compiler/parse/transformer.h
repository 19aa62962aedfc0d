// Turns ANTLR's parse tree into chitin's AST, attaching a SourceRange to
// every node. Runs only on trees that parsed without syntax errors.
#pragma once

#include <typeinfo>

#include "ChitinParser.h"
#include "ast/ast.h"
#include "parse/internal.h"

namespace chitin::parse_detail {

/// What a parse-tree node is, told from its dynamic type. The generated
/// accessors (ctx->ID(), ctx->expr(), ...) and the visitor's accept() each
/// dynamic_cast every child they look at, which took about a sixth of the parse
/// time of big files; this looks the type up once per node, by the address of
/// its type_info, in a small cache filled with exact typeid comparisons.
enum class NodeKind : unsigned char {
  Other,
  Terminal,
  // statement alternatives
  IncludeStmt, ConstStmt, TemplateStmt, BlockStmt, InstantiationStmt, PropertyStmt, EntryStmt, EmptyStmt,
  // expr alternatives
  PowerExpr, SignExpr, MulExpr, AddExpr, NumberExpr, StringExpr, BoolExpr, CallExpr, ReferenceExpr,
  EmptyTupleExpr, TupleExpr,
  // other rules
  ParamList, Param, ArgList, Arg, ValueList, TupleItem,
};

class NodeKinds {
public:
  NodeKind of(antlr4::tree::ParseTree* node);

private:
  static NodeKind classify(antlr4::tree::ParseTree* node);

  static constexpr std::size_t kSlots = 64;
  const std::type_info* types_[kSlots] = {};
  NodeKind kinds_[kSlots] = {};
  std::size_t used_ = 0;
};

class Transformer {
public:
  explicit Transformer(Reporter& report) : report_(report), pos_(report.positions()) {}

  ast::File file(chitin_antlr::ChitinParser::FileContext* ctx);
  ast::Expr expressionInput(chitin_antlr::ChitinParser::ExpressionInputContext* ctx);

private:
  using Parser = chitin_antlr::ChitinParser;

  /// An expression under construction with its depth (levels of nodes).
  struct Built {
    ast::Expr expr;
    int depth = 1;
  };

  // Statement alternatives: each fills `s`.
  void includeStmt(Parser::IncludeStmtContext* ctx, ast::Statement& s);
  void constStmt(Parser::ConstStmtContext* ctx, ast::Statement& s);
  void templateStmt(Parser::TemplateStmtContext* ctx, ast::Statement& s);
  void keywordAndName(antlr4::ParserRuleContext* ctx, ast::Statement& s);
  void blockStmt(Parser::BlockStmtContext* ctx, ast::Statement& s);
  void instantiationStmt(Parser::InstantiationStmtContext* ctx, ast::Statement& s);

  // Leaf and bracket alternatives of `expr`: each fills `out`.
  void numberExpr(Parser::NumberExprContext* ctx, Built& out);
  void stringExpr(Parser::StringExprContext* ctx, Built& out);
  void boolExpr(Parser::BoolExprContext* ctx, Built& out);
  void callExpr(Parser::CallExprContext* ctx, Built& out);
  void referenceExpr(Parser::ReferenceExprContext* ctx, Built& out);
  void tupleExpr(Parser::TupleExprContext* ctx, Built& out);
  void signExpr(Parser::SignExprContext* ctx, Built& out);
  void powerExpr(Parser::PowerExprContext* ctx, Built& out);

  /// The statements among ctx's children, in order (empty ';' dropped).
  std::vector<ast::Statement> statements(antlr4::ParserRuleContext* ctx);
  Built valueList(Parser::ValueListContext* ctx);
  /// Any expression. Chains of left-associative operators (a + b + c ...) nest
  /// to the left in ANTLR's tree; they are walked in a loop, not recursively.
  Built expr(Parser::ExprContext* ctx);
  Built binary(char op, Built left, Built right);
  /// Stops with an error when an expression has grown too deep for later passes.
  void checkDepth(const Built& b);

  // Children by kind, as the generated accessors find them, without their
  // dynamic_casts and vectors.
  bool isExpr(antlr4::tree::ParseTree* node);
  /// The i-th terminal child of token type `type`, or null (ctx->ID(i) ...).
  antlr4::tree::TerminalNode* token(antlr4::ParserRuleContext* ctx, std::size_t type, std::size_t i = 0);
  /// The i-th expression child, or null (ctx->expr(i)).
  Parser::ExprContext* exprChild(antlr4::ParserRuleContext* ctx, std::size_t i = 0);
  /// The first child of kind `kind`, or null.
  antlr4::tree::ParseTree* child(antlr4::ParserRuleContext* ctx, NodeKind kind);

  SourceRange range(antlr4::tree::TerminalNode* node) const { return pos_.token(node->getSymbol()); }
  SourceRange range(antlr4::ParserRuleContext* ctx) const {
    return pos_.token(ctx->start).to(pos_.token(ctx->stop));
  }
  std::string text(antlr4::tree::TerminalNode* node) const { return std::string(pos_.text(node->getSymbol())); }

  Reporter& report_;
  const PositionMap& pos_;
  NodeKinds kinds_;
};

}  // namespace chitin::parse_detail
