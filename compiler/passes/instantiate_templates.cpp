#include "passes/instantiate_templates.h"

#include <algorithm>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "diagnostics/suggest.h"
#include "passes/evaluate_constants.h"
#include "passes/evaluate_expression.h"
#include "schema/schema.h"

namespace chitin {
namespace {

// ---- templates visible at a point: a persistent chain like Scope ----

struct TemplateNode {
  std::string name;
  const ast::Statement* decl = nullptr;  // nullptr: declared later in a visible block (pending)
  SourceRange declared_at;
  Scope values;  // consts visible at the declaration: the body and defaults see these
  unsigned level = 0;
  std::shared_ptr<const TemplateNode> next;
};
using TemplatePtr = std::shared_ptr<const TemplateNode>;

struct Templates {
  TemplatePtr head;
  unsigned level = 0;

  Templates nested() const { return {head, level + 1}; }

  /// The declared template `name`, else a pending one, else nullptr.
  TemplatePtr lookup(const std::string& name) const {
    TemplatePtr pending;
    for (TemplatePtr n = head; n; n = n->next) {
      if (n->name != name) continue;
      if (n->decl != nullptr) return n;
      if (!pending) pending = n;
    }
    return pending;
  }

  /// A declared template of this name in the innermost level, or nullptr.
  const TemplateNode* local(const std::string& name) const {
    for (const TemplateNode* n = head.get(); n != nullptr && n->level == level; n = n->next.get()) {
      if (n->decl != nullptr && n->name == name) return n;
    }
    return nullptr;
  }

  void define(std::string name, const ast::Statement* decl, SourceRange at, Scope values) {
    auto node = std::make_shared<TemplateNode>();
    node->name = std::move(name);
    node->decl = decl;
    node->declared_at = at;
    node->values = std::move(values);
    node->level = level;
    node->next = head;
    head = std::move(node);
  }

  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const TemplateNode* n = head.get(); n != nullptr; n = n->next.get()) {
      if (n->decl == nullptr) continue;
      bool seen = false;
      for (const std::string& s : out) seen = seen || s == n->name;
      if (!seen) out.push_back(n->name);
    }
    return out;
  }
};

struct Context {
  Scope values;
  Templates templates;
  std::vector<SourceRange> at;         // instantiation chain, outermost first
  std::vector<std::string> from;       // template names, parallel to `at`
  bool evaluate = false;  // false at file level: evaluate_constants already did the values
};

class Instantiator {
public:
  explicit Instantiator(DiagnosticEngine& diags) : diags_(diags) {}

  void walk(std::vector<ast::Statement>& body, Context& ctx) {
    declarePendingConsts(body, ctx.values);
    for (const ast::Statement& st : body) {
      if (st.kind == ast::Statement::Kind::Template) {
        ctx.templates.define(st.name, nullptr, st.name_range, Scope());
      }
    }
    for (ast::Statement& st : body) {
      switch (st.kind) {
        case ast::Statement::Kind::Const:
          if (ctx.evaluate || !st.evaluated) {
            evaluateConstStatement(st, ctx.values, diags_);
          } else {
            // Already evaluated (and any redefinition reported): just make it visible.
            Binding b;
            b.kind = Binding::Kind::Const;
            b.name = st.name;
            b.value = *st.evaluated;
            b.declared_at = st.name_range;
            ctx.values.define(std::move(b));
          }
          break;
        case ast::Statement::Kind::Property:
        case ast::Statement::Kind::Entry:
          if (ctx.evaluate || !st.evaluated) evaluateValueStatement(st, ctx.values, diags_);
          break;
        case ast::Statement::Kind::Block: {
          if (!ctx.at.empty()) {
            st.setInstantiation(ctx.at, ctx.from);
          }
          Context child{ctx.values.nested(), ctx.templates.nested(), ctx.at, ctx.from, ctx.evaluate};
          walk(st.body, child);
          break;
        }
        case ast::Statement::Kind::Template: declareTemplate(st, ctx); break;
        case ast::Statement::Kind::Instantiation: instantiate(st, ctx); break;
        case ast::Statement::Kind::Include: break;  // gone after expand_includes
      }
    }
  }

private:
  void declareTemplate(const ast::Statement& st, Context& ctx) {
    for (std::size_t j = 0; j < st.params().size(); ++j) {
      for (std::size_t i = 0; i < j; ++i) {
        if (st.params()[i].name == st.params()[j].name) {
          diags_.error(st.params()[j].range, "duplicate parameter '" + st.params()[j].name + "' in template '" +
                                               st.name + "'")
              .note("the first one is here", st.params()[i].range);
          break;
        }
      }
    }
    if (schema::findBlock(st.name) != nullptr) {
      // `BODY b(...)` would make the template's kind, while `BODY b { ... }` stays a BODY: never what was meant.
      diags_.error(st.name_range, "template '" + st.name + "' has the name of a block kind; choose another name");
      return;
    }
    if (const TemplateNode* previous = ctx.templates.local(st.name)) {
      diags_.error(st.name_range, "redefinition of template '" + st.name + "' in the same block")
          .note("the previous definition is here", previous->declared_at);
      return;  // the first definition stays in force
    }
    ctx.templates.define(st.name, &st, st.name_range, ctx.values);
  }

  void pushContext(DiagnosticNote note) {
    contexts_.push_back(note);
    diags_.pushContext(std::move(note));
  }

  void popContext() {
    contexts_.pop_back();
    diags_.popContext();
  }

  void reportTooDeep(const ast::Statement& st) {
    // Report with a short chain instead of one note per level: take this pass's
    // context notes off the engine for this one diagnostic.
    for (std::size_t i = 0; i < contexts_.size(); ++i) diags_.popContext();
    SourceRange at = st.keyword_range.valid() ? st.keyword_range : st.range;
    Diagnostic& d = diags_.error(at, "template instantiation nested deeper than " +
                                         std::to_string(kMaxTemplateDepth) + " levels");
    constexpr std::size_t kShown = 3;
    std::size_t n = contexts_.size();
    for (std::size_t k = 0; k < n; ++k) {
      std::size_t i = n - 1 - k;  // innermost first
      if (k < kShown || i == 0) {
        d.note(contexts_[i].message, contexts_[i].range);
      } else if (k == kShown) {
        d.note("... " + std::to_string(n - kShown - 1) + " more instantiations ...");
      }
    }
    d.note("is a template instantiating itself without end?");
    for (const DiagnosticNote& note : contexts_) diags_.pushContext(note);
  }

  void instantiate(ast::Statement& st, const Context& ctx) {
    SourceRange site = st.keyword_range.valid() ? st.keyword_range : st.range;
    if (ctx.at.size() >= static_cast<std::size_t>(kMaxTemplateDepth)) {
      if (!depth_reported_) reportTooDeep(st);
      depth_reported_ = true;
      return;
    }
    if (instances_ >= kMaxTemplateInstances) {
      if (!budget_reported_) {
        diags_.error(site, "more than " + std::to_string(kMaxTemplateInstances) +
                               " template instances in one description");
        budget_reported_ = true;
      }
      return;
    }
    TemplatePtr node = ctx.templates.lookup(st.keyword);
    if (!node) {
      Diagnostic& d = diags_.error(site, "unknown template '" + st.keyword + "'");
      if (auto s = nearest(st.keyword, ctx.templates.names())) d.note("did you mean '" + *s + "'?");
      return;
    }
    if (node->decl == nullptr) {
      diags_.error(site, "template '" + st.keyword + "' is used before its declaration")
          .note("'" + st.keyword + "' is declared here", node->declared_at);
      return;
    }
    const ast::Statement& tmpl = *node->decl;
    const std::vector<ast::TemplateParam>& params = tmpl.params();

    // Bind the arguments, evaluated where the instance is written.
    std::vector<std::optional<Value>> bound(params.size());
    std::vector<SourceRange> bound_at(params.size());
    std::size_t next_positional = 0;
    bool named_seen = false;
    for (const ast::Argument& arg : st.args()) {
      SourceRange arg_at = arg.range.valid() ? arg.range.to(arg.value.range) : arg.value.range;
      std::size_t target = 0;
      if (arg.name.empty()) {
        if (named_seen) {
          diags_.error(arg.value.range, "a positional argument cannot follow a named argument");
          continue;
        }
        if (next_positional >= params.size()) {
          diags_.error(arg.value.range, "too many arguments for template '" + tmpl.name + "': it takes " +
                                            std::to_string(params.size()))
              .note("'" + tmpl.name + "' is declared here", tmpl.name_range);
          continue;
        }
        target = next_positional++;
      } else {
        named_seen = true;
        bool found = false;
        for (std::size_t i = 0; i < params.size() && !found; ++i) {
          if (params[i].name == arg.name) {
            target = i;
            found = true;
          }
        }
        if (!found) {
          std::vector<std::string> names;
          for (const ast::TemplateParam& p : params) names.push_back(p.name);
          Diagnostic& d = diags_.error(arg.range.valid() ? arg.range : arg.value.range,
                                       "template '" + tmpl.name + "' has no parameter '" + arg.name + "'");
          if (auto s = nearest(arg.name, names)) d.note("did you mean '" + *s + "'?");
          d.note("'" + tmpl.name + "' is declared here", tmpl.name_range);
          continue;
        }
      }
      if (bound[target]) {
        diags_.error(arg_at, "argument '" + params[target].name + "' is given twice")
            .note("it is first given here", bound_at[target]);
        continue;
      }
      bound[target] = evaluate(arg.value, ctx.values, diags_);
      bound_at[target] = arg_at;
    }
    for (std::size_t i = 0; i < params.size(); ++i) {
      if (bound[i] || params[i].default_value) continue;
      diags_.error(st.name_range.valid() ? st.name_range : site,
                   "template '" + tmpl.name + "' needs argument '" + params[i].name + "'")
          .note("parameter '" + params[i].name + "' has no default", params[i].range);
      bound[i] = Value::makeError(st.range);
    }
    ++instances_;

    ast::Statement block;
    block.kind = ast::Statement::Kind::Block;
    block.range = st.range;
    block.keyword = tmpl.keyword.empty() ? "CHAIN" : tmpl.keyword;
    block.keyword_range = st.keyword_range;
    block.name = st.name;
    block.name_range = st.name_range;
    std::vector<SourceRange> at = ctx.at;
    at.push_back(st.range);
    std::vector<std::string> from = ctx.from;
    from.push_back(tmpl.name);
    block.setInstantiation(std::move(at), std::move(from));
    block.body = tmpl.body;

    pushContext({st.range, "in instantiation of template '" + tmpl.name + "' here"});
    Scope inner = node->values.nested();
    for (std::size_t i = 0; i < params.size(); ++i) {
      Binding b;
      b.kind = Binding::Kind::Parameter;
      b.name = params[i].name;
      b.declared_at = params[i].range;
      b.value = bound[i] ? *bound[i] : evaluate(*params[i].default_value, inner, diags_);
      inner.define(std::move(b));  // a duplicate parameter was reported at the template
    }
    Context child{inner, Templates{node, node->level + 1}, block.instantiatedAt(),
                  block.instantiatedFrom(), true};
    st = std::move(block);  // the template body is copied; now fill it in place
    walk(st.body, child);
    popContext();
  }

  DiagnosticEngine& diags_;
  std::vector<DiagnosticNote> contexts_;  // this pass's notes currently on diags_
  int instances_ = 0;
  bool budget_reported_ = false;
  bool depth_reported_ = false;
};

/// Drops instantiations that failed (their error is reported), outside template bodies.
void removeFailedInstantiations(std::vector<ast::Statement>& body) {
  body.erase(std::remove_if(body.begin(), body.end(),
                            [](const ast::Statement& st) {
                              return st.kind == ast::Statement::Kind::Instantiation;
                            }),
             body.end());
  for (ast::Statement& st : body) {
    if (st.kind == ast::Statement::Kind::Block) removeFailedInstantiations(st.body);
  }
}

}  // namespace

void instantiateTemplates(ast::File& file, DiagnosticEngine& diags) {
  Instantiator inst(diags);
  Context top;
  inst.walk(file.statements, top);
  removeFailedInstantiations(file.statements);
}

}  // namespace chitin
