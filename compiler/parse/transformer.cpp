#include "parse/transformer.h"

#include <charconv>

#include "parse/limits.h"

namespace chitin::parse_detail {

using chitin_antlr::ChitinParser;
using ast::Expr;
using ast::Statement;

// ------------------------------------------------------------------ statements

ast::File Transformer::file(ChitinParser::FileContext* ctx) {
  ast::File out;
  out.file = pos_.file();
  out.statements = statements(ctx->statement());
  return out;
}

ast::Expr Transformer::expressionInput(ChitinParser::ExpressionInputContext* ctx) {
  return valueList(ctx->valueList()).expr;
}

std::vector<Statement> Transformer::statements(const std::vector<ChitinParser::StatementContext*>& list) {
  std::vector<Statement> out;
  out.reserve(list.size());
  for (ChitinParser::StatementContext* s : list) {
    Statement stmt;
    stmt.range = range(s);
    stmt_ = &stmt;
    stmt_skip_ = false;
    s->accept(this);
    if (!stmt_skip_) out.push_back(std::move(stmt));
  }
  return out;
}

antlrcpp::Any Transformer::visitIncludeStmt(ChitinParser::IncludeStmtContext* ctx) {
  Statement& s = *stmt_;
  s.kind = Statement::Kind::Include;
  s.keyword_range = range(ctx->INCLUDE());
  s.name = decodeString(pos_.text(ctx->STRING()->getSymbol()));
  s.name_range = range(ctx->STRING());
  return nullptr;
}

antlrcpp::Any Transformer::visitConstStmt(ChitinParser::ConstStmtContext* ctx) {
  Statement& s = *stmt_;
  s.kind = Statement::Kind::Const;
  s.keyword_range = range(ctx->CONST());
  s.name = text(ctx->ID());
  s.name_range = range(ctx->ID());
  s.value = expr(ctx->expr()).expr;
  return nullptr;
}

antlrcpp::Any Transformer::visitTemplateStmt(ChitinParser::TemplateStmtContext* ctx) {
  Statement* s = stmt_;
  s->kind = Statement::Kind::Template;
  auto ids = ctx->ID();
  s->name = text(ids[0]);
  s->name_range = range(ids[0]);
  if (ctx->COLON() != nullptr && ids.size() > 1) {
    s->keyword = text(ids[1]);
    s->keyword_range = range(ids[1]);
  } else {
    s->keyword = "CHAIN";
    s->keyword_range = range(ctx->TEMPLATE());
  }
  if (ChitinParser::ParamListContext* params = ctx->paramList()) {
    for (ChitinParser::ParamContext* p : params->param()) {
      ast::TemplateParam param;
      param.name = text(p->ID());
      param.range = range(p->ID());
      if (p->expr() != nullptr) param.default_value = expr(p->expr()).expr;
      s->params.push_back(std::move(param));
    }
  }
  std::vector<Statement> body = statements(ctx->statement());
  s->body = std::move(body);
  stmt_ = s;
  stmt_skip_ = false;
  return nullptr;
}

antlrcpp::Any Transformer::visitBlockStmt(ChitinParser::BlockStmtContext* ctx) {
  Statement* s = stmt_;
  s->kind = Statement::Kind::Block;
  auto ids = ctx->ID();
  s->keyword = text(ids[0]);
  s->keyword_range = range(ids[0]);
  s->name = text(ids[1]);
  s->name_range = range(ids[1]);
  std::vector<Statement> body = statements(ctx->statement());
  s->body = std::move(body);
  stmt_ = s;
  stmt_skip_ = false;
  return nullptr;
}

antlrcpp::Any Transformer::visitInstantiationStmt(ChitinParser::InstantiationStmtContext* ctx) {
  Statement& s = *stmt_;
  s.kind = Statement::Kind::Instantiation;
  auto ids = ctx->ID();
  s.keyword = text(ids[0]);
  s.keyword_range = range(ids[0]);
  s.name = text(ids[1]);
  s.name_range = range(ids[1]);
  if (ChitinParser::ArgListContext* args = ctx->argList()) {
    for (ChitinParser::ArgContext* a : args->arg()) {
      ast::Argument arg;
      arg.value = expr(a->expr()).expr;
      if (a->ID() != nullptr) {
        arg.name = text(a->ID());
        arg.range = range(a->ID());
      } else {
        arg.range = arg.value.range;
      }
      s.args.push_back(std::move(arg));
    }
  }
  return nullptr;
}

antlrcpp::Any Transformer::visitPropertyStmt(ChitinParser::PropertyStmtContext* ctx) {
  Statement& s = *stmt_;
  s.kind = Statement::Kind::Property;
  s.name = text(ctx->ID());
  s.name_range = range(ctx->ID());
  s.value = valueList(ctx->valueList()).expr;
  return nullptr;
}

antlrcpp::Any Transformer::visitEntryStmt(ChitinParser::EntryStmtContext* ctx) {
  Statement& s = *stmt_;
  s.kind = Statement::Kind::Entry;
  s.value = valueList(ctx->valueList()).expr;
  return nullptr;
}

antlrcpp::Any Transformer::visitEmptyStmt(ChitinParser::EmptyStmtContext*) {
  stmt_skip_ = true;
  return nullptr;
}

// ----------------------------------------------------------------- expressions

void Transformer::checkDepth(const Built& b) {
  if (b.depth > parse_limits::kMaxExpressionDepth) {
    report_.error(b.expr.range, "expression too deeply nested (more than " +
                                    std::to_string(parse_limits::kMaxExpressionDepth) + " levels of operators)",
                  {{{}, "split it up with 'const' declarations"}});
    throw StopParsing{};
  }
}

Transformer::Built Transformer::binary(char op, Built left, Built right) {
  Built out;
  out.expr.kind = Expr::Kind::Binary;
  out.expr.op = op;
  out.expr.range = left.expr.range.to(right.expr.range);
  out.depth = std::max(left.depth, right.depth) + 1;
  out.expr.children.reserve(2);
  out.expr.children.push_back(std::move(left.expr));
  out.expr.children.push_back(std::move(right.expr));
  checkDepth(out);
  return out;
}

Transformer::Built Transformer::valueList(ChitinParser::ValueListContext* ctx) {
  auto items = ctx->expr();
  if (items.size() == 1) return expr(items[0]);
  Built out;
  out.expr.kind = Expr::Kind::List;
  out.expr.range = range(ctx);
  out.expr.children.reserve(items.size());
  for (ChitinParser::ExprContext* e : items) {
    Built b = expr(e);
    out.depth = std::max(out.depth, b.depth + 1);
    out.expr.children.push_back(std::move(b.expr));
  }
  return out;
}

namespace {

// The operands and operator of a left-associative binary node, or null.
ChitinParser::ExprContext* leftOperand(ChitinParser::ExprContext* ctx, char& op,
                                       ChitinParser::ExprContext*& right) {
  if (auto* add = dynamic_cast<ChitinParser::AddExprContext*>(ctx)) {
    op = add->op->getType() == ChitinParser::PLUS ? '+' : '-';
    right = add->expr(1);
    return add->expr(0);
  }
  if (auto* mul = dynamic_cast<ChitinParser::MulExprContext*>(ctx)) {
    op = mul->op->getType() == ChitinParser::STAR ? '*' : '/';
    right = mul->expr(1);
    return mul->expr(0);
  }
  return nullptr;
}

}  // namespace

Transformer::Built Transformer::expr(ChitinParser::ExprContext* ctx) {
  // Walk down the left spine of + - * / nodes, then build back up.
  struct Step {
    char op;
    ChitinParser::ExprContext* right;
  };
  std::vector<Step> spine;
  ChitinParser::ExprContext* node = ctx;
  for (;;) {
    char op = 0;
    ChitinParser::ExprContext* right = nullptr;
    ChitinParser::ExprContext* left = leftOperand(node, op, right);
    if (left == nullptr) break;
    spine.push_back({op, right});
    node = left;
  }
  Built acc;
  Built* saved = expr_;
  expr_ = &acc;
  node->accept(this);
  expr_ = saved;
  for (auto it = spine.rbegin(); it != spine.rend(); ++it)
    acc = binary(it->op, std::move(acc), expr(it->right));
  return acc;
}

antlrcpp::Any Transformer::visitSignExpr(ChitinParser::SignExprContext* ctx) {
  Built& out = *expr_;
  Built operand = expr(ctx->expr());
  out.expr.kind = Expr::Kind::Unary;
  out.expr.op = ctx->op->getType() == ChitinParser::MINUS ? '-' : '+';
  out.expr.range = pos_.token(ctx->op).to(operand.expr.range);
  out.depth = operand.depth + 1;
  out.expr.children.push_back(std::move(operand.expr));
  checkDepth(out);
  return nullptr;
}

antlrcpp::Any Transformer::visitPowerExpr(ChitinParser::PowerExprContext* ctx) {
  Built& out = *expr_;
  Built base = expr(ctx->expr(0));
  Built exponent = expr(ctx->expr(1));
  out = binary('^', std::move(base), std::move(exponent));
  return nullptr;
}

antlrcpp::Any Transformer::visitNumberExpr(ChitinParser::NumberExprContext* ctx) {
  Expr& e = expr_->expr;
  e.kind = Expr::Kind::Number;
  std::string_view digits = pos_.text(ctx->NUMBER()->getSymbol());
  e.range = range(ctx->NUMBER());
  double value = 0.0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    report_.error(e.range, "number '" + std::string(digits) + "' is out of range");
    value = 0.0;
  }
  e.number = value;
  if (ctx->ID() != nullptr) {
    e.unit = text(ctx->ID());
    e.unit_range = range(ctx->ID());
    e.range = e.range.to(e.unit_range);
  }
  return nullptr;
}

antlrcpp::Any Transformer::visitStringExpr(ChitinParser::StringExprContext* ctx) {
  Expr& e = expr_->expr;
  e.kind = Expr::Kind::String;
  e.range = range(ctx->STRING());
  e.text = decodeString(pos_.text(ctx->STRING()->getSymbol()));
  return nullptr;
}

antlrcpp::Any Transformer::visitBoolExpr(ChitinParser::BoolExprContext* ctx) {
  Expr& e = expr_->expr;
  e.kind = Expr::Kind::Bool;
  e.range = range(ctx);
  e.boolean = ctx->TRUE() != nullptr;
  return nullptr;
}

antlrcpp::Any Transformer::visitCallExpr(ChitinParser::CallExprContext* ctx) {
  Built& out = *expr_;
  out.expr.kind = Expr::Kind::Call;
  out.expr.range = range(ctx);
  out.expr.text = text(ctx->ID());
  for (ChitinParser::ExprContext* a : ctx->expr()) {
    Built arg = expr(a);
    out.depth = std::max(out.depth, arg.depth + 1);
    out.expr.children.push_back(std::move(arg.expr));
  }
  checkDepth(out);
  return nullptr;
}

antlrcpp::Any Transformer::visitReferenceExpr(ChitinParser::ReferenceExprContext* ctx) {
  Expr& e = expr_->expr;
  e.kind = Expr::Kind::Reference;
  e.range = range(ctx);
  for (antlr4::tree::ParseTree* child : ctx->children) {
    auto* leaf = dynamic_cast<antlr4::tree::TerminalNode*>(child);
    if (leaf == nullptr) continue;
    std::size_t type = leaf->getSymbol()->getType();
    if (type != ChitinParser::ID && type != ChitinParser::STAR) continue;
    e.path.push_back(text(leaf));
    e.segment_ranges.push_back(range(leaf));
  }
  return nullptr;
}

antlrcpp::Any Transformer::visitEmptyTupleExpr(ChitinParser::EmptyTupleExprContext* ctx) {
  Expr& e = expr_->expr;
  e.kind = Expr::Kind::Tuple;
  e.range = range(ctx);
  return nullptr;
}

antlrcpp::Any Transformer::visitTupleExpr(ChitinParser::TupleExprContext* ctx) {
  Built& out = *expr_;
  auto items = ctx->tupleItem();
  // `(x)` is just x: parentheses for grouping, not a 1-tuple.
  if (items.size() == 1 && items[0]->ID() == nullptr) {
    out = expr(items[0]->expr());
    return nullptr;
  }
  out.expr.kind = Expr::Kind::Tuple;
  out.expr.range = range(ctx);
  out.expr.children.reserve(items.size());
  out.expr.names.reserve(items.size());
  for (ChitinParser::TupleItemContext* item : items) {
    Built b = expr(item->expr());
    out.depth = std::max(out.depth, b.depth + 1);
    out.expr.children.push_back(std::move(b.expr));
    out.expr.names.push_back(item->ID() != nullptr ? text(item->ID()) : std::string());
  }
  checkDepth(out);
  return nullptr;
}

}  // namespace chitin::parse_detail
