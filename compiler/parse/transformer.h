// Turns ANTLR's parse tree into chitin's AST, attaching a SourceRange to
// every node. Runs only on trees that parsed without syntax errors.
#pragma once

#include "ChitinBaseVisitor.h"
#include "ChitinParser.h"
#include "ast/ast.h"
#include "parse/internal.h"

namespace chitin::parse_detail {

class Transformer : public chitin_antlr::ChitinBaseVisitor {
public:
  explicit Transformer(Reporter& report) : report_(report), pos_(report.positions()) {}

  ast::File file(chitin_antlr::ChitinParser::FileContext* ctx);
  ast::Expr expressionInput(chitin_antlr::ChitinParser::ExpressionInputContext* ctx);

  // Statement alternatives: each fills *stmt_.
  antlrcpp::Any visitIncludeStmt(chitin_antlr::ChitinParser::IncludeStmtContext* ctx) override;
  antlrcpp::Any visitConstStmt(chitin_antlr::ChitinParser::ConstStmtContext* ctx) override;
  antlrcpp::Any visitTemplateStmt(chitin_antlr::ChitinParser::TemplateStmtContext* ctx) override;
  antlrcpp::Any visitBlockStmt(chitin_antlr::ChitinParser::BlockStmtContext* ctx) override;
  antlrcpp::Any visitInstantiationStmt(chitin_antlr::ChitinParser::InstantiationStmtContext* ctx) override;
  antlrcpp::Any visitPropertyStmt(chitin_antlr::ChitinParser::PropertyStmtContext* ctx) override;
  antlrcpp::Any visitEntryStmt(chitin_antlr::ChitinParser::EntryStmtContext* ctx) override;
  antlrcpp::Any visitEmptyStmt(chitin_antlr::ChitinParser::EmptyStmtContext* ctx) override;

  // Leaf and bracket alternatives of `expr`: each fills *expr_.
  antlrcpp::Any visitNumberExpr(chitin_antlr::ChitinParser::NumberExprContext* ctx) override;
  antlrcpp::Any visitStringExpr(chitin_antlr::ChitinParser::StringExprContext* ctx) override;
  antlrcpp::Any visitBoolExpr(chitin_antlr::ChitinParser::BoolExprContext* ctx) override;
  antlrcpp::Any visitCallExpr(chitin_antlr::ChitinParser::CallExprContext* ctx) override;
  antlrcpp::Any visitReferenceExpr(chitin_antlr::ChitinParser::ReferenceExprContext* ctx) override;
  antlrcpp::Any visitEmptyTupleExpr(chitin_antlr::ChitinParser::EmptyTupleExprContext* ctx) override;
  antlrcpp::Any visitTupleExpr(chitin_antlr::ChitinParser::TupleExprContext* ctx) override;
  antlrcpp::Any visitSignExpr(chitin_antlr::ChitinParser::SignExprContext* ctx) override;
  antlrcpp::Any visitPowerExpr(chitin_antlr::ChitinParser::PowerExprContext* ctx) override;

private:
  /// An expression under construction with its depth (levels of nodes).
  struct Built {
    ast::Expr expr;
    int depth = 1;
  };

  std::vector<ast::Statement> statements(const std::vector<chitin_antlr::ChitinParser::StatementContext*>& list);
  Built valueList(chitin_antlr::ChitinParser::ValueListContext* ctx);
  /// Any expression. Chains of left-associative operators (a + b + c ...) nest
  /// to the left in ANTLR's tree; they are walked in a loop, not recursively.
  Built expr(chitin_antlr::ChitinParser::ExprContext* ctx);
  Built binary(char op, Built left, Built right);
  /// Stops with an error when an expression has grown too deep for later passes.
  void checkDepth(const Built& b);

  SourceRange range(antlr4::tree::TerminalNode* node) const { return pos_.token(node->getSymbol()); }
  SourceRange range(antlr4::ParserRuleContext* ctx) const {
    return pos_.token(ctx->start).to(pos_.token(ctx->stop));
  }
  std::string text(antlr4::tree::TerminalNode* node) const { return std::string(pos_.text(node->getSymbol())); }

  Reporter& report_;
  const PositionMap& pos_;
  ast::Statement* stmt_ = nullptr;  // output of the statement visitors
  bool stmt_skip_ = false;          // the statement was an empty ';'
  Built* expr_ = nullptr;           // output of the primary visitors
};

}  // namespace chitin::parse_detail
