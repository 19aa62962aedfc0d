#include "parse/transformer.h"

#include <charconv>

#include "parse/limits.h"

namespace chitin::parse_detail {

using chitin_antlr::ChitinParser;
using ast::Expr;
using ast::Statement;
using antlr4::tree::ParseTree;
using antlr4::tree::TerminalNode;

// ------------------------------------------------------------------ node kinds

NodeKind NodeKinds::of(ParseTree* node) {
  const std::type_info* type = &typeid(*node);
  for (std::size_t i = 0; i < used_; ++i)
    if (types_[i] == type) return kinds_[i];
  NodeKind kind = classify(node);
  if (used_ < kSlots) {
    types_[used_] = type;
    kinds_[used_] = kind;
    ++used_;
  }
  return kind;
}

NodeKind NodeKinds::classify(ParseTree* node) {
  if (dynamic_cast<TerminalNode*>(node) != nullptr) return NodeKind::Terminal;
  const std::type_info& t = typeid(*node);
  struct Entry {
    const std::type_info& type;
    NodeKind kind;
  };
  static const Entry table[] = {
      {typeid(ChitinParser::IncludeStmtContext), NodeKind::IncludeStmt},
      {typeid(ChitinParser::ConstStmtContext), NodeKind::ConstStmt},
      {typeid(ChitinParser::TemplateStmtContext), NodeKind::TemplateStmt},
      {typeid(ChitinParser::BlockStmtContext), NodeKind::BlockStmt},
      {typeid(ChitinParser::InstantiationStmtContext), NodeKind::InstantiationStmt},
      {typeid(ChitinParser::PropertyStmtContext), NodeKind::PropertyStmt},
      {typeid(ChitinParser::EntryStmtContext), NodeKind::EntryStmt},
      {typeid(ChitinParser::EmptyStmtContext), NodeKind::EmptyStmt},
      {typeid(ChitinParser::PowerExprContext), NodeKind::PowerExpr},
      {typeid(ChitinParser::SignExprContext), NodeKind::SignExpr},
      {typeid(ChitinParser::MulExprContext), NodeKind::MulExpr},
      {typeid(ChitinParser::AddExprContext), NodeKind::AddExpr},
      {typeid(ChitinParser::NumberExprContext), NodeKind::NumberExpr},
      {typeid(ChitinParser::StringExprContext), NodeKind::StringExpr},
      {typeid(ChitinParser::BoolExprContext), NodeKind::BoolExpr},
      {typeid(ChitinParser::CallExprContext), NodeKind::CallExpr},
      {typeid(ChitinParser::ReferenceExprContext), NodeKind::ReferenceExpr},
      {typeid(ChitinParser::EmptyTupleExprContext), NodeKind::EmptyTupleExpr},
      {typeid(ChitinParser::TupleExprContext), NodeKind::TupleExpr},
      {typeid(ChitinParser::ParamListContext), NodeKind::ParamList},
      {typeid(ChitinParser::ParamContext), NodeKind::Param},
      {typeid(ChitinParser::ArgListContext), NodeKind::ArgList},
      {typeid(ChitinParser::ArgContext), NodeKind::Arg},
      {typeid(ChitinParser::ValueListContext), NodeKind::ValueList},
      {typeid(ChitinParser::TupleItemContext), NodeKind::TupleItem},
  };
  for (const Entry& e : table)
    if (e.type == t) return e.kind;
  return NodeKind::Other;
}

// -------------------------------------------------------------------- children

bool Transformer::isExpr(ParseTree* node) {
  NodeKind k = kinds_.of(node);
  return k >= NodeKind::PowerExpr && k <= NodeKind::TupleExpr;
}

TerminalNode* Transformer::token(antlr4::ParserRuleContext* ctx, std::size_t type, std::size_t i) {
  for (ParseTree* c : ctx->children) {
    if (kinds_.of(c) != NodeKind::Terminal) continue;
    auto* leaf = static_cast<TerminalNode*>(c);
    if (leaf->getSymbol()->getType() == type && i-- == 0) return leaf;
  }
  return nullptr;
}

ChitinParser::ExprContext* Transformer::exprChild(antlr4::ParserRuleContext* ctx, std::size_t i) {
  for (ParseTree* c : ctx->children)
    if (isExpr(c) && i-- == 0) return static_cast<ChitinParser::ExprContext*>(c);
  return nullptr;
}

ParseTree* Transformer::child(antlr4::ParserRuleContext* ctx, NodeKind kind) {
  for (ParseTree* c : ctx->children)
    if (kinds_.of(c) == kind) return c;
  return nullptr;
}

// ------------------------------------------------------------------ statements

ast::File Transformer::file(ChitinParser::FileContext* ctx) {
  ast::File out;
  out.file = pos_.file();
  out.statements = statements(ctx);
  return out;
}

ast::Expr Transformer::expressionInput(ChitinParser::ExpressionInputContext* ctx) {
  return valueList(static_cast<ChitinParser::ValueListContext*>(child(ctx, NodeKind::ValueList))).expr;
}

std::vector<Statement> Transformer::statements(antlr4::ParserRuleContext* ctx) {
  std::vector<Statement> out;
  std::size_t count = 0;
  for (ParseTree* c : ctx->children) {
    NodeKind k = kinds_.of(c);
    if (k >= NodeKind::IncludeStmt && k < NodeKind::EmptyStmt) ++count;
  }
  out.reserve(count);
  for (ParseTree* c : ctx->children) {
    NodeKind k = kinds_.of(c);
    if (k < NodeKind::IncludeStmt || k >= NodeKind::EmptyStmt) continue;  // tokens; empty ';' statements
    auto* sctx = static_cast<ChitinParser::StatementContext*>(c);
    Statement& s = out.emplace_back();
    s.range = range(sctx);
    switch (k) {
      case NodeKind::IncludeStmt: includeStmt(static_cast<ChitinParser::IncludeStmtContext*>(c), s); break;
      case NodeKind::ConstStmt: constStmt(static_cast<ChitinParser::ConstStmtContext*>(c), s); break;
      case NodeKind::TemplateStmt: templateStmt(static_cast<ChitinParser::TemplateStmtContext*>(c), s); break;
      case NodeKind::BlockStmt: blockStmt(static_cast<ChitinParser::BlockStmtContext*>(c), s); break;
      case NodeKind::InstantiationStmt:
        instantiationStmt(static_cast<ChitinParser::InstantiationStmtContext*>(c), s);
        break;
      case NodeKind::PropertyStmt: {
        s.kind = Statement::Kind::Property;
        TerminalNode* id = token(sctx, ChitinParser::ID);
        s.name = text(id);
        s.name_range = range(id);
        s.value = valueList(static_cast<ChitinParser::ValueListContext*>(child(sctx, NodeKind::ValueList))).expr;
        break;
      }
      case NodeKind::EntryStmt:
        s.kind = Statement::Kind::Entry;
        s.value = valueList(static_cast<ChitinParser::ValueListContext*>(child(sctx, NodeKind::ValueList))).expr;
        break;
      default: break;
    }
  }
  return out;
}

void Transformer::includeStmt(ChitinParser::IncludeStmtContext* ctx, Statement& s) {
  s.kind = Statement::Kind::Include;
  s.keyword_range = range(token(ctx, ChitinParser::INCLUDE));
  TerminalNode* str = token(ctx, ChitinParser::STRING);
  s.name = decodeString(pos_.text(str->getSymbol()));
  s.name_range = range(str);
}

void Transformer::constStmt(ChitinParser::ConstStmtContext* ctx, Statement& s) {
  s.kind = Statement::Kind::Const;
  s.keyword_range = range(token(ctx, ChitinParser::CONST));
  TerminalNode* id = token(ctx, ChitinParser::ID);
  s.name = text(id);
  s.name_range = range(id);
  s.value = expr(exprChild(ctx)).expr;
}

void Transformer::templateStmt(ChitinParser::TemplateStmtContext* ctx, Statement& s) {
  s.kind = Statement::Kind::Template;
  TerminalNode* id0 = token(ctx, ChitinParser::ID, 0);
  TerminalNode* id1 = token(ctx, ChitinParser::ID, 1);
  s.name = text(id0);
  s.name_range = range(id0);
  if (token(ctx, ChitinParser::COLON) != nullptr && id1 != nullptr) {
    s.keyword = text(id1);
    s.keyword_range = range(id1);
  } else {
    s.keyword = "CHAIN";
    s.keyword_range = range(token(ctx, ChitinParser::TEMPLATE));
  }
  if (auto* params = static_cast<antlr4::ParserRuleContext*>(child(ctx, NodeKind::ParamList))) {
    for (ParseTree* c : params->children) {
      if (kinds_.of(c) != NodeKind::Param) continue;
      auto* p = static_cast<ChitinParser::ParamContext*>(c);
      ast::TemplateParam param;
      TerminalNode* id = token(p, ChitinParser::ID);
      param.name = text(id);
      param.range = range(id);
      if (ChitinParser::ExprContext* value = exprChild(p)) param.default_value = expr(value).expr;
      s.mutableParams().push_back(std::move(param));
    }
  }
  s.body = statements(ctx);
}

// `KEYWORD name ...`: the first two identifiers of a block or an instantiation.
void Transformer::keywordAndName(antlr4::ParserRuleContext* ctx, Statement& s) {
  TerminalNode* id0 = token(ctx, ChitinParser::ID, 0);
  TerminalNode* id1 = token(ctx, ChitinParser::ID, 1);
  s.keyword = text(id0);
  s.keyword_range = range(id0);
  s.name = text(id1);
  s.name_range = range(id1);
}

void Transformer::blockStmt(ChitinParser::BlockStmtContext* ctx, Statement& s) {
  s.kind = Statement::Kind::Block;
  keywordAndName(ctx, s);
  s.body = statements(ctx);
}

void Transformer::instantiationStmt(ChitinParser::InstantiationStmtContext* ctx, Statement& s) {
  s.kind = Statement::Kind::Instantiation;
  keywordAndName(ctx, s);
  if (auto* args = static_cast<antlr4::ParserRuleContext*>(child(ctx, NodeKind::ArgList))) {
    for (ParseTree* c : args->children) {
      if (kinds_.of(c) != NodeKind::Arg) continue;
      auto* a = static_cast<ChitinParser::ArgContext*>(c);
      ast::Argument arg;
      arg.value = expr(exprChild(a)).expr;
      if (TerminalNode* id = token(a, ChitinParser::ID)) {
        arg.name = text(id);
        arg.range = range(id);
      } else {
        arg.range = arg.value.range;
      }
      s.mutableArgs().push_back(std::move(arg));
    }
  }
}

// ----------------------------------------------------------------- expressions

void Transformer::checkDepth(const Built& b) {
  if (b.depth - 1 > parse_limits::kMaxExpressionDepth) {  // a leaf is depth 1: the limit counts operator levels
    report_.error(b.expr.range, "expression too deeply nested (more than " +
                                    std::to_string(parse_limits::kMaxExpressionDepth) + " levels of operators)",
                  {{{}, "split it up with 'const' declarations"}});
    throw StopParsing{};
  }
}

Transformer::Built Transformer::binary(char op, Built left, Built right) {
  Built out;
  out.depth = std::max(left.depth, right.depth) + 1;
  out.expr = parse_detail::binaryExpr(op, std::move(left.expr), std::move(right.expr));
  checkDepth(out);
  return out;
}

Transformer::Built Transformer::valueList(ChitinParser::ValueListContext* ctx) {
  std::size_t count = 0;
  ChitinParser::ExprContext* first = nullptr;
  for (ParseTree* c : ctx->children)
    if (isExpr(c) && count++ == 0) first = static_cast<ChitinParser::ExprContext*>(c);
  if (count == 1) return expr(first);
  Built out;
  out.expr.kind = Expr::Kind::List;
  out.expr.range = range(ctx);
  out.expr.children.reserve(count);
  for (ParseTree* c : ctx->children) {
    if (!isExpr(c)) continue;
    Built b = expr(static_cast<ChitinParser::ExprContext*>(c));
    out.depth = std::max(out.depth, b.depth + 1);
    out.expr.children.push_back(std::move(b.expr));
  }
  return out;
}

Transformer::Built Transformer::expr(ChitinParser::ExprContext* ctx) {
  // Walk down the left spine of + - * / nodes, then build back up.
  struct Step {
    char op;
    ChitinParser::ExprContext* right;
  };
  std::vector<Step> spine;
  ChitinParser::ExprContext* node = ctx;
  NodeKind kind = kinds_.of(node);
  for (;;) {
    char op = 0;
    if (kind == NodeKind::AddExpr) {
      op = static_cast<ChitinParser::AddExprContext*>(node)->op->getType() == ChitinParser::PLUS ? '+' : '-';
    } else if (kind == NodeKind::MulExpr) {
      op = static_cast<ChitinParser::MulExprContext*>(node)->op->getType() == ChitinParser::STAR ? '*' : '/';
    } else {
      break;
    }
    spine.push_back({op, exprChild(node, 1)});
    node = exprChild(node, 0);
    kind = kinds_.of(node);
  }
  Built acc;
  switch (kind) {
    case NodeKind::NumberExpr: numberExpr(static_cast<ChitinParser::NumberExprContext*>(node), acc); break;
    case NodeKind::StringExpr: stringExpr(static_cast<ChitinParser::StringExprContext*>(node), acc); break;
    case NodeKind::BoolExpr: boolExpr(static_cast<ChitinParser::BoolExprContext*>(node), acc); break;
    case NodeKind::CallExpr: callExpr(static_cast<ChitinParser::CallExprContext*>(node), acc); break;
    case NodeKind::ReferenceExpr: referenceExpr(static_cast<ChitinParser::ReferenceExprContext*>(node), acc); break;
    case NodeKind::EmptyTupleExpr:
      acc.expr.kind = Expr::Kind::Tuple;
      acc.expr.range = range(node);
      break;
    case NodeKind::TupleExpr: tupleExpr(static_cast<ChitinParser::TupleExprContext*>(node), acc); break;
    case NodeKind::SignExpr: signExpr(static_cast<ChitinParser::SignExprContext*>(node), acc); break;
    case NodeKind::PowerExpr: powerExpr(static_cast<ChitinParser::PowerExprContext*>(node), acc); break;
    default: break;
  }
  for (auto it = spine.rbegin(); it != spine.rend(); ++it)
    acc = binary(it->op, std::move(acc), expr(it->right));
  return acc;
}

void Transformer::signExpr(ChitinParser::SignExprContext* ctx, Built& out) {
  Built operand = expr(exprChild(ctx));
  out.expr.kind = Expr::Kind::Unary;
  out.expr.op = ctx->op->getType() == ChitinParser::MINUS ? '-' : '+';
  out.expr.range = pos_.token(ctx->op).to(operand.expr.range);
  out.depth = operand.depth + 1;
  out.expr.children.push_back(std::move(operand.expr));
  checkDepth(out);
}

void Transformer::powerExpr(ChitinParser::PowerExprContext* ctx, Built& out) {
  Built base = expr(exprChild(ctx, 0));
  Built exponent = expr(exprChild(ctx, 1));
  out = binary('^', std::move(base), std::move(exponent));
}

void Transformer::numberExpr(ChitinParser::NumberExprContext* ctx, Built& out) {
  Expr& e = out.expr;
  e.kind = Expr::Kind::Number;
  TerminalNode* number = token(ctx, ChitinParser::NUMBER);
  std::string_view digits = pos_.text(number->getSymbol());
  e.range = range(number);
  double value = 0.0;
  auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (ec != std::errc() || end != digits.data() + digits.size()) {
    report_.error(e.range, "number '" + std::string(digits) + "' is out of range");
    value = 0.0;
  }
  e.number = value;
  if (TerminalNode* unit = token(ctx, ChitinParser::ID)) {
    e.unit = text(unit);
    e.range = e.range.to(range(unit));
  }
}

void Transformer::stringExpr(ChitinParser::StringExprContext* ctx, Built& out) {
  Expr& e = out.expr;
  e.kind = Expr::Kind::String;
  TerminalNode* str = token(ctx, ChitinParser::STRING);
  e.range = range(str);
  e.setText(decodeString(pos_.text(str->getSymbol())));
}

void Transformer::boolExpr(ChitinParser::BoolExprContext* ctx, Built& out) {
  Expr& e = out.expr;
  e.kind = Expr::Kind::Bool;
  e.range = range(ctx);
  e.boolean = token(ctx, ChitinParser::TRUE) != nullptr;
}

void Transformer::callExpr(ChitinParser::CallExprContext* ctx, Built& out) {
  out.expr.kind = Expr::Kind::Call;
  out.expr.range = range(ctx);
  out.expr.setText(text(token(ctx, ChitinParser::ID)));
  for (ParseTree* c : ctx->children) {
    if (!isExpr(c)) continue;
    Built arg = expr(static_cast<ChitinParser::ExprContext*>(c));
    out.depth = std::max(out.depth, arg.depth + 1);
    out.expr.children.push_back(std::move(arg.expr));
  }
  checkDepth(out);
}

void Transformer::referenceExpr(ChitinParser::ReferenceExprContext* ctx, Built& out) {
  Expr& e = out.expr;
  e.kind = Expr::Kind::Reference;
  e.range = range(ctx);
  std::size_t segments = (ctx->children.size() + 1) / 2;  // ID ('.' (ID | '*'))*
  std::vector<std::string> path;
  std::vector<SourceRange> ranges;
  path.reserve(segments);
  ranges.reserve(segments);
  for (ParseTree* c : ctx->children) {
    if (kinds_.of(c) != NodeKind::Terminal) continue;
    auto* leaf = static_cast<TerminalNode*>(c);
    std::size_t type = leaf->getSymbol()->getType();
    if (type != ChitinParser::ID && type != ChitinParser::STAR) continue;
    path.push_back(text(leaf));
    ranges.push_back(range(leaf));
  }
  e.setPath(std::move(path), std::move(ranges));
}

void Transformer::tupleExpr(ChitinParser::TupleExprContext* ctx, Built& out) {
  std::size_t count = 0;
  ChitinParser::TupleItemContext* first = nullptr;
  for (ParseTree* c : ctx->children)
    if (kinds_.of(c) == NodeKind::TupleItem && count++ == 0) first = static_cast<ChitinParser::TupleItemContext*>(c);
  // `(x)` is just x: parentheses for grouping, not a 1-tuple.
  if (count == 1 && token(first, ChitinParser::ID) == nullptr) {
    out = expr(exprChild(first));
    return;
  }
  out.expr.kind = Expr::Kind::Tuple;
  out.expr.range = range(ctx);
  out.expr.children.reserve(count);
  std::vector<std::string> names;
  names.reserve(count);
  for (ParseTree* c : ctx->children) {
    if (kinds_.of(c) != NodeKind::TupleItem) continue;
    auto* item = static_cast<ChitinParser::TupleItemContext*>(c);
    Built b = expr(exprChild(item));
    out.depth = std::max(out.depth, b.depth + 1);
    out.expr.children.push_back(std::move(b.expr));
    TerminalNode* name = token(item, ChitinParser::ID);
    names.push_back(name != nullptr ? text(name) : std::string());
  }
  out.expr.setNames(std::move(names));
  checkDepth(out);
}

}  // namespace chitin::parse_detail
