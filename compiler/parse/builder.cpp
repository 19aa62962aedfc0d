#include "parse/builder.h"

#include <algorithm>
#include <charconv>

#include "parse/limits.h"

namespace chitin::parse_detail {

using ast::Expr;
using ast::Statement;
using chitin_antlr::ChitinParser;

const int AstBuilder::kMaxDepth = parse_limits::kMaxExpressionDepth;

void AstBuilder::takeTopLevel(std::vector<Statement>& out) {
  for (Statement& s : stmts_) out.push_back(std::move(s));
  stmts_.clear();
}

const antlr4::Token* AstBuilder::nameBefore(const antlr4::Token* t) const {
  // `(ID '=')? expr`: an expression never contains '=', so an identifier
  // followed by '=' is the name.
  if (t->getType() != ChitinParser::ID) return nullptr;
  return next(t)->getType() == ChitinParser::ASSIGN ? t : nullptr;
}

void AstBuilder::exit(antlr4::ParserRuleContext* ctx, antlr4::Token* last) {
  if (failed_ || frames_.empty()) {
    failed_ = true;
    return;
  }
  const Frame f = frames_.back();
  frames_.pop_back();
  NodeKind kind = kinds_.of(ctx);
  if (kind >= NodeKind::IncludeStmt && kind <= NodeKind::EmptyStmt) {
    statement(kind, ctx, last, f);
  } else if (kind >= NodeKind::PowerExpr && kind <= NodeKind::TupleExpr) {
    expression(kind, ctx, last, f);
  } else if (kind == NodeKind::ValueList) {
    std::size_t count = exprs_.size() - f.exprs;
    if (count == 1) return;  // a single value is itself
    Item list;
    list.expr.kind = Expr::Kind::List;
    list.expr.range = range(ctx->start, last);
    takeExprs(f, list.expr, list.depth, nullptr);
    exprs_.push_back(std::move(list));
  } else if (kind == NodeKind::TupleItem || kind == NodeKind::Arg) {
    const antlr4::Token* name = nameBefore(ctx->start);
    if (kind == NodeKind::TupleItem) {
      exprs_.back().name = name;
      return;
    }
    ast::Argument& arg = args_.emplace_back();
    arg.value = popExpr();
    if (name != nullptr) {
      arg.name = text(name);
      arg.range = range(name);
    } else {
      arg.range = arg.value.range;
    }
  } else if (kind == NodeKind::Param) {
    ast::TemplateParam param;
    param.name = text(ctx->start);
    param.range = range(ctx->start);
    if (last != ctx->start) param.default_value = popExpr();  // ID ('=' expr)?
    params_.push_back(std::move(param));
  }
  // file, paramList, argList: nothing of their own
}

// ------------------------------------------------------------------ statements

void AstBuilder::statement(NodeKind kind, antlr4::ParserRuleContext* ctx, antlr4::Token* last, const Frame& f) {
  if (kind == NodeKind::EmptyStmt) return;  // dropped, as the Transformer drops it
  Statement s;
  s.range = range(ctx->start, last);
  const antlr4::Token* first = ctx->start;
  auto keywordAndName = [&] {
    const antlr4::Token* name = next(first);
    s.keyword = text(first);
    s.keyword_range = range(first);
    s.name = text(name);
    s.name_range = range(name);
  };
  auto takeBody = [&] {
    s.body.reserve(stmts_.size() - f.stmts);
    for (std::size_t i = f.stmts; i < stmts_.size(); ++i) s.body.push_back(std::move(stmts_[i]));
    stmts_.resize(f.stmts);
  };
  switch (kind) {
    case NodeKind::IncludeStmt: {
      s.kind = Statement::Kind::Include;
      s.keyword_range = range(first);
      const antlr4::Token* str = next(first);
      s.name = decodeString(pos_.text(str));
      s.name_range = range(str);
      break;
    }
    case NodeKind::ConstStmt: {
      s.kind = Statement::Kind::Const;
      s.keyword_range = range(first);
      const antlr4::Token* id = next(first);
      s.name = text(id);
      s.name_range = range(id);
      s.value = popExpr();
      break;
    }
    case NodeKind::TemplateStmt: {
      // TEMPLATE ID '(' paramList? ')' (':' ID)? '{' statement* '}'
      s.kind = Statement::Kind::Template;
      const antlr4::Token* id = next(first);
      s.name = text(id);
      s.name_range = range(id);
      // Parameter defaults are expressions, which hold no '{': the first one opens the body.
      std::size_t brace = id->getTokenIndex();
      while (tokens_.get(brace)->getType() != ChitinParser::LBRACE) ++brace;
      if (tokens_.get(brace - 2)->getType() == ChitinParser::COLON) {
        const antlr4::Token* k = tokens_.get(brace - 1);
        s.keyword = text(k);
        s.keyword_range = range(k);
      } else {
        s.keyword = "CHAIN";
        s.keyword_range = range(first);
      }
      if (params_.size() > f.params) {
        std::vector<ast::TemplateParam>& params = s.mutableParams();
        params.reserve(params_.size() - f.params);
        for (std::size_t i = f.params; i < params_.size(); ++i) params.push_back(std::move(params_[i]));
      }
      params_.resize(f.params);
      takeBody();
      break;
    }
    case NodeKind::BlockStmt:
      s.kind = Statement::Kind::Block;
      keywordAndName();
      takeBody();
      break;
    case NodeKind::InstantiationStmt:
      s.kind = Statement::Kind::Instantiation;
      keywordAndName();
      if (args_.size() > f.args) {
        std::vector<ast::Argument>& args = s.mutableArgs();
        args.reserve(args_.size() - f.args);
        for (std::size_t i = f.args; i < args_.size(); ++i) args.push_back(std::move(args_[i]));
      }
      args_.resize(f.args);
      break;
    case NodeKind::PropertyStmt:
      s.kind = Statement::Kind::Property;
      s.name = text(first);
      s.name_range = range(first);
      s.value = popExpr();
      break;
    case NodeKind::EntryStmt:
      s.kind = Statement::Kind::Entry;
      s.value = popExpr();
      break;
    default: break;
  }
  stmts_.push_back(std::move(s));
}

// ----------------------------------------------------------------- expressions

void AstBuilder::takeExprs(const Frame& f, Expr& out, int& depth, std::vector<std::string>* names) {
  std::size_t count = exprs_.size() - f.exprs;
  out.children.reserve(count);
  if (names != nullptr) names->reserve(count);
  for (std::size_t i = f.exprs; i < exprs_.size(); ++i) {
    Item& item = exprs_[i];
    depth = std::max(depth, item.depth + 1);
    out.children.push_back(std::move(item.expr));
    if (names != nullptr) names->push_back(item.name != nullptr ? text(item.name) : std::string());
  }
  exprs_.resize(f.exprs);
}

void AstBuilder::binary(char op) {
  Item right = std::move(exprs_.back());
  exprs_.pop_back();
  Item& left = exprs_.back();
  Item out;
  out.depth = std::max(left.depth, right.depth) + 1;
  out.expr = parse_detail::binaryExpr(op, std::move(left.expr), std::move(right.expr));
  checkDepth(out.depth);
  left = std::move(out);
}

void AstBuilder::expression(NodeKind kind, antlr4::ParserRuleContext* ctx, antlr4::Token* last, const Frame& f) {
  const antlr4::Token* first = ctx->start;
  switch (kind) {
    case NodeKind::AddExpr:
      binary(static_cast<ChitinParser::AddExprContext*>(ctx)->op->getType() == ChitinParser::PLUS ? '+' : '-');
      return;
    case NodeKind::MulExpr:
      binary(static_cast<ChitinParser::MulExprContext*>(ctx)->op->getType() == ChitinParser::STAR ? '*' : '/');
      return;
    case NodeKind::PowerExpr: binary('^'); return;
    case NodeKind::SignExpr: {
      Item& item = exprs_.back();
      antlr4::Token* op = static_cast<ChitinParser::SignExprContext*>(ctx)->op;
      Expr e;
      e.kind = Expr::Kind::Unary;
      e.op = op->getType() == ChitinParser::MINUS ? '-' : '+';
      e.range = pos_.token(op).to(item.expr.range);
      e.children.push_back(std::move(item.expr));
      item.expr = std::move(e);
      item.depth += 1;
      checkDepth(item.depth);
      return;
    }
    case NodeKind::TupleExpr: {
      // `(x)` is just x: parentheses for grouping, not a 1-tuple.
      if (exprs_.size() - f.exprs == 1 && exprs_.back().name == nullptr) return;
      Item tuple;
      tuple.expr.kind = Expr::Kind::Tuple;
      tuple.expr.range = range(first, last);
      std::vector<std::string> names;
      takeExprs(f, tuple.expr, tuple.depth, &names);
      tuple.expr.setNames(std::move(names));
      checkDepth(tuple.depth);
      exprs_.push_back(std::move(tuple));
      return;
    }
    case NodeKind::CallExpr: {
      Item call;
      call.expr.kind = Expr::Kind::Call;
      call.expr.range = range(first, last);
      call.expr.setText(text(first));
      takeExprs(f, call.expr, call.depth, nullptr);
      checkDepth(call.depth);
      exprs_.push_back(std::move(call));
      return;
    }
    default: break;
  }
  Item& item = exprs_.emplace_back();
  Expr& e = item.expr;
  switch (kind) {
    case NodeKind::NumberExpr: {
      e.kind = Expr::Kind::Number;
      std::string_view digits = pos_.text(first);
      e.range = range(first);
      double value = 0.0;
      auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
      if (ec != std::errc() || end != digits.data() + digits.size()) failed_ = true;  // reported by the Transformer
      e.number = value;
      if (last != first) {  // NUMBER ID
        e.unit = text(last);
        e.range = e.range.to(range(last));
      }
      break;
    }
    case NodeKind::StringExpr:
      e.kind = Expr::Kind::String;
      e.range = range(first);
      e.setText(decodeString(pos_.text(first)));
      break;
    case NodeKind::BoolExpr:
      e.kind = Expr::Kind::Bool;
      e.range = range(first, last);
      e.boolean = first->getType() == ChitinParser::TRUE;
      break;
    case NodeKind::ReferenceExpr: {
      // ID ('.' (ID | '*'))*
      e.kind = Expr::Kind::Reference;
      e.range = range(first, last);
      std::size_t begin = first->getTokenIndex(), end = last->getTokenIndex() + 1;
      std::size_t segments = (end - begin + 1) / 2;
      std::vector<std::string> path;
      std::vector<SourceRange> ranges;
      path.reserve(segments);
      ranges.reserve(segments);
      for (std::size_t i = begin; i < end; ++i) {
        const antlr4::Token* t = tokens_.get(i);
        std::size_t type = t->getType();
        if (type != ChitinParser::ID && type != ChitinParser::STAR) continue;
        path.push_back(text(t));
        ranges.push_back(range(t));
      }
      e.setPath(std::move(path), std::move(ranges));
      break;
    }
    case NodeKind::EmptyTupleExpr:
      e.kind = Expr::Kind::Tuple;
      e.range = range(first, last);
      break;
    default: failed_ = true; break;
  }
}

}  // namespace chitin::parse_detail
